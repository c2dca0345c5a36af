"""Analytic wedge model (paper eqs. 3-8) against exact limits and identities."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq, fsolve

from wetsim.physics import wedge

THETA_Y = [0.3, 0.96, 1.57, 2.4, 2.9]
SOFT = math.inf


@pytest.mark.parametrize("theta_Y", THETA_Y)
def test_flat_solid_gives_young_and_the_flat_forces(theta_Y):
    theta_L = float(wedge.liquid_angle(math.pi, theta_Y))
    f_t, f_n = wedge.liquid_on_solid_force(theta_L, math.pi, theta_Y)
    assert theta_L == pytest.approx(theta_Y, abs=1e-12)
    assert f_n == pytest.approx(math.sin(theta_Y), abs=1e-12)
    assert f_t == pytest.approx(1.0 + math.cos(theta_Y), abs=1e-12)
    for transmission in wedge.TRANSMISSIONS:
        f_z = wedge.vertical_force(math.pi, theta_Y, 1.0, transmission)
        assert f_z == pytest.approx(math.sin(theta_Y), abs=1e-12)


@pytest.mark.parametrize("theta_Y", THETA_Y)
@pytest.mark.parametrize("theta_S", [0.4, 1.2, 2.0, 2.7, 3.1])
def test_eq3_balances_the_supplement_forces_on_the_liquid(theta_Y, theta_S):
    """Eq. 3 solves the liquid's force balance (supplement eqs. eqLt, eqLn, fSLt, fSLn)."""
    L = float(wedge.liquid_angle(theta_S, theta_Y))
    c = math.cos(theta_Y)
    g = (1 + math.cos(L + theta_S)) / math.sin(L + theta_S)
    f_SL_t = (1 + c) * math.sin(L) / 2 * ((1 - math.cos(L)) / math.sin(L) + g)
    f_SL_n = (1 + c) * math.cos(L) / 2 * ((1 + math.cos(L)) / math.sin(L) - g) \
        - (1 + math.cos(L)) / math.sin(L)
    assert (1 + math.cos(L)) - (1 + c) + f_SL_t == pytest.approx(0.0, abs=1e-12)
    assert math.sin(L) + f_SL_n == pytest.approx(0.0, abs=1e-12)
    # and the supplement's implicit form of the same balance
    rhs = (1 + math.cos(L)) * (1 + math.tan(L / 2) / math.tan(theta_S / 2))
    assert rhs == pytest.approx(1 + c, rel=1e-12)


@pytest.mark.parametrize("theta_Y", THETA_Y)
def test_eq3_is_symmetric_under_exchange_of_liquid_and_vapour(theta_Y):
    """The vapour corner, of angle 2 pi - theta_S - theta_L, is the liquid corner of Young's
    angle pi - theta_Y (gamma_SL and gamma_SV exchange roles): eq. 3 must map one onto
    the other, theta_L(theta_S, theta_Y) + theta_L(theta_S, pi - theta_Y) = 2 pi - theta_S."""
    theta_S = np.linspace(0.05, math.pi, 200)
    total = wedge.liquid_angle(theta_S, theta_Y) + wedge.liquid_angle(theta_S, math.pi - theta_Y)
    assert np.max(np.abs(total - (2 * math.pi - theta_S))) < 1e-12


def test_eq3_is_monotonic_in_the_solid_angle():
    theta_S = np.linspace(0.05, math.pi, 400)
    for theta_Y in THETA_Y:
        assert np.all(np.diff(wedge.liquid_angle(theta_S, theta_Y)) < 0)


def _tension_sum(angles, theta_Y, gamma_SV):
    """Vector sum of the three tensions pulling on the line, in the model's geometry."""
    gamma_SL = gamma_SV - math.cos(theta_Y)
    wet = math.pi + angles.theta_SL            # direction of the wet solid face
    dry = -angles.theta_SV                     # direction of the dry solid face
    lv = wet - angles.theta_L                  # direction of the liquid-vapour interface
    return (math.cos(lv) + gamma_SL * math.cos(wet) + gamma_SV * math.cos(dry),
            math.sin(lv) + gamma_SL * math.sin(wet) + gamma_SV * math.sin(dry))


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (0.5, 1.2), (2.0, 0.8),
                                               (1.3, 2.0), (2.6, 1.5), (0.2, 1.5)])
def test_normal_soft_limit_is_neumann(theta_Y, gamma_SV):
    soft = wedge.solve(theta_Y, gamma_SV, SOFT, "normal")
    theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
    assert soft.theta_L == pytest.approx(theta_L, abs=1e-10)
    assert soft.theta_S == pytest.approx(theta_S, abs=1e-10)
    # Neumann's triangle: the three tensions balance, both components.
    fx, fz = _tension_sum(soft, theta_Y, gamma_SV)
    assert abs(fx) < 1e-10 and abs(fz) < 1e-10


def test_neumann_of_the_symmetric_case():
    """theta_Y = 0.96, gamma_SV = 1: gamma_1 = gamma_2 = 1, gamma_12 = gamma_SL = 1 - cos theta_Y.

    Supplement eq. neumann1 gives sin theta_1 = sin theta_2, so theta_1 = theta_2 = theta,
    and eq. neumann2 then 2 cos theta + gamma_12 = 0: cos theta = -(1 - cos theta_Y)/2
    in closed form.  docs/theory.md section 1.5 quotes 1.785686."""
    theta_L, theta_S = wedge.neumann_angles(0.96, 1.0)
    closed = math.acos(-(1.0 - math.cos(0.96)) / 2.0)
    assert theta_L == pytest.approx(closed, abs=1e-13)
    assert theta_S == pytest.approx(closed, abs=1e-13)
    assert closed == pytest.approx(1.785686, abs=5e-7)     # the number docs/theory.md quotes


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (0.5, 1.2), (2.0, 0.8),
                                               (1.3, 2.0), (2.6, 1.5), (0.2, 1.5)])
def test_neumann_angles_solve_neumanns_law(theta_Y, gamma_SV):
    """Supplement eqs. neumann1-2, gamma_1 sin theta_1 = gamma_2 sin theta_2 and
    gamma_1 cos theta_1 + gamma_2 cos theta_2 + gamma_12 = 0 (liquid 1 = the liquid,
    gamma_1 = 1; liquid 2 = the solid, gamma_2 = gamma_SV; gamma_12 = gamma_SL).

    Squaring and adding them eliminates theta_2: the law of cosines of the tension
    triangle, cos theta_1 = (gamma_2^2 - gamma_1^2 - gamma_12^2)/(2 gamma_1 gamma_12), and
    likewise for theta_2 -- a closed form independent of eq. explicitneumann."""
    g1, g2, g12 = 1.0, gamma_SV, gamma_SV - math.cos(theta_Y)
    theta_1 = math.acos((g2 * g2 - g1 * g1 - g12 * g12) / (2 * g1 * g12))
    theta_2 = math.acos((g1 * g1 - g2 * g2 - g12 * g12) / (2 * g2 * g12))
    assert g1 * math.sin(theta_1) - g2 * math.sin(theta_2) == pytest.approx(0.0, abs=1e-13)
    assert g1 * math.cos(theta_1) + g2 * math.cos(theta_2) + g12 == pytest.approx(0.0, abs=1e-13)
    assert wedge.neumann_angles(theta_Y, gamma_SV) == pytest.approx((theta_1, theta_2), abs=1e-12)


def test_neumann_refuses_a_missing_triangle():
    with pytest.raises(ValueError, match="no Neumann triangle"):
        wedge.neumann_angles(1.5, 0.05)


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (2.0, 0.8), (0.5, 1.2)])
def test_vectorial_soft_limit_has_no_vertical_force(theta_Y, gamma_SV):
    soft = wedge.solve(theta_Y, gamma_SV, SOFT, "vectorial")
    assert abs(soft.f_z) < 1e-12
    assert 0.0 < soft.theta_S < math.pi
    assert soft.theta_S > wedge.solve(theta_Y, gamma_SV, SOFT, "normal").theta_S


def _supplement_liquid_angle(theta_S, theta_Y):
    """theta_L from the supplement's implicit balance of the liquid corner,
    1 + cos theta_Y = (1 + cos theta_L)(1 + tan(theta_L/2)/tan(theta_S/2)),
    by Brent's method on (0, pi) (not eq. 3).  The right side is
    1 + cos L + sin L / tan(theta_S/2): 2 at L = 0, rising, then falling to 0 at pi,
    so the root in (0, pi) is unique."""
    c = math.cos(theta_Y)

    def balance(L):
        return (1 + math.cos(L)) * (1 + math.tan(L / 2) / math.tan(theta_S / 2)) - (1 + c)

    return brentq(balance, 1e-12, math.pi - 1e-9, xtol=1e-15, rtol=1e-15)


def _supplement_forces(theta_L, theta_S, theta_Y):
    """(f_t, f_n) of the liquid on the solid corner, supplement eqs. fLSt and fLSn
    (the expanded forms, not the compact eqs. 5-6 the package evaluates)."""
    c = math.cos(theta_Y)
    g = (1 + math.cos(theta_L + theta_S)) / math.sin(theta_L + theta_S)
    f_t = (1 + c) / 2 * (1 - math.cos(theta_S) + math.sin(theta_S) * g)
    f_n = ((1 + c) / 2 * (math.sin(theta_S) + math.cos(theta_S) * g)
           + (1 - c) / 2 * (1 + math.cos(theta_L)) / math.sin(theta_L))
    return f_t, f_n


def _vectorial_f_z(theta_L, theta_S, theta_Y, gamma_SV):
    """Paper eq. 8 with the symmetric ridge theta_SL = theta_SV = (pi - theta_S)/2
    (eq. 4, docs/theory.md (W7)), the forces from the supplement."""
    f_t, f_n = _supplement_forces(theta_L, theta_S, theta_Y)
    tilt = (math.pi - theta_S) / 2
    return f_n * math.cos(tilt) + (-f_t - gamma_SV) * math.sin(tilt) - gamma_SV * math.sin(tilt)


def _independent_vectorial_soft_limit(theta_Y, gamma_SV):
    """The soft limit of eq. 4, tan((pi - theta_S)/2) = k s f_z, closed by eq. 8.

    f_z(pi) = sin theta_Y > 0, and as s grows from 0 the root moves continuously
    from theta_S = pi: as s -> inf it reaches the first zero of f_z below pi.  That
    zero is bracketed on a grid of theta_S walked down from pi, then the two
    equations (the liquid's balance and f_z = 0) are solved together for
    (theta_L, theta_S) by fsolve from the bracket."""
    grid = np.linspace(math.pi, 0.05, 600)[1:]
    f_z = [_vectorial_f_z(_supplement_liquid_angle(t, theta_Y), t, theta_Y, gamma_SV)
           for t in grid]
    first = next(i for i, value in enumerate(f_z) if value <= 0.0)
    guess_S = 0.5 * (grid[first - 1] + grid[first])
    c = math.cos(theta_Y)

    def equations(unknowns):
        L, S = unknowns
        return [(1 + math.cos(L)) * (1 + math.tan(L / 2) / math.tan(S / 2)) - (1 + c),
                _vectorial_f_z(L, S, theta_Y, gamma_SV)]

    guess = [_supplement_liquid_angle(guess_S, theta_Y), guess_S]
    root, info, ier, message = fsolve(equations, guess, xtol=1e-14, full_output=True)
    assert ier == 1, message
    assert grid[first] <= root[1] <= grid[first - 1]        # the bracketed root
    return root


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (2.0, 0.8), (0.5, 1.2)])
def test_vectorial_soft_limit_is_the_root_of_eq8_found_independently(theta_Y, gamma_SV):
    """The package's soft limit against the first zero of eq. 8 below theta_S = pi,
    written out here from the supplement (implicit liquid balance, fLSt, fLSn)."""
    theta_L, theta_S = _independent_vectorial_soft_limit(theta_Y, gamma_SV)
    soft = wedge.solve(theta_Y, gamma_SV, SOFT, "vectorial")
    assert soft.theta_S == pytest.approx(theta_S, abs=1e-10)
    assert soft.theta_L == pytest.approx(theta_L, abs=1e-10)
    # and a large finite softness approaches it from the rigid side (eq. 4)
    near = wedge.solve(theta_Y, gamma_SV, 1e8, "vectorial")
    assert theta_S < near.theta_S < theta_S + 1e-6


def test_vectorial_soft_limit_quoted_in_the_theory():
    """docs/theory.md section 1.5 quotes theta_S = 2.577764, theta_L = 1.269292 for
    theta_Y = 0.96, gamma_SV = 1: checked against the independent root, not the package."""
    theta_L, theta_S = _independent_vectorial_soft_limit(0.96, 1.0)
    assert theta_S == pytest.approx(2.577764, abs=5e-7)
    assert theta_L == pytest.approx(1.269292, abs=5e-7)


@pytest.mark.parametrize("theta_Y", THETA_Y)
@pytest.mark.parametrize("theta_S", [0.4, 1.2, 2.0, 2.7, 3.1])
def test_compact_forces_are_the_supplements(theta_Y, theta_S):
    """Eqs. 5-6 (what the package evaluates) against supplement eqs. fLSt and fLSn,
    at the liquid angle of the supplement's implicit balance (docs/theory.md 1.2)."""
    theta_L = _supplement_liquid_angle(theta_S, theta_Y)
    assert float(wedge.liquid_angle(theta_S, theta_Y)) == pytest.approx(theta_L, abs=1e-12)
    f_t, f_n = wedge.liquid_on_solid_force(theta_L, theta_S, theta_Y)
    expected = _supplement_forces(theta_L, theta_S, theta_Y)
    assert (float(f_t), float(f_n)) == pytest.approx(expected, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("transmission", wedge.TRANSMISSIONS)
@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (2.0, 0.8), (0.5, 1.2)])
def test_angles_move_monotonically_from_young_to_the_soft_limit(transmission, theta_Y, gamma_SV):
    softness = np.concatenate([[0.0], np.logspace(-4, 6, 60), [SOFT]])
    angles = [wedge.solve(theta_Y, gamma_SV, s, transmission) for s in softness]
    theta_L = np.array([a.theta_L for a in angles])
    theta_S = np.array([a.theta_S for a in angles])
    assert theta_L[0] == pytest.approx(theta_Y, abs=1e-12) and theta_S[0] == math.pi
    assert np.all(np.diff(theta_S) < 0)
    assert np.all(np.diff(theta_L) > 0)


def test_small_softness_is_linear_in_the_vertical_force():
    """tan((pi - theta_S)/2) -> k s sin(theta_Y) as s -> 0 (eq. 4 with f_z(pi) = sin theta_Y)."""
    for theta_Y in THETA_Y:
        s = 1e-7
        tilt = wedge.solve(theta_Y, 1.0, s, "normal").theta_SL
        assert tilt == pytest.approx(wedge.FLAMANT_K * s * math.sin(theta_Y), rel=1e-5)


def test_closure_depends_on_k_times_softness_only():
    a = wedge.solve(0.96, 1.0, 2.0, "normal", k=0.3)
    b = wedge.solve(0.96, 1.0, 0.6, "normal", k=1.0)
    assert a.theta_S == pytest.approx(b.theta_S, abs=1e-12)


def test_closure_is_satisfied_and_finite_over_the_whole_range():
    for theta_Y in np.linspace(0.01, math.pi - 0.01, 25):
        for gamma_SV in (0.02, 0.3, 1.0, 3.0, 30.0):
            if gamma_SV - math.cos(theta_Y) <= 0:
                continue
            for softness in (0.0, 1e-9, 1e-3, 0.3, 1.0, 30.0, 1e4, 1e9, SOFT):
                for transmission in wedge.TRANSMISSIONS:
                    a = wedge.solve(theta_Y, gamma_SV, softness, transmission)
                    values = np.array(list(a.as_dict().values()))
                    assert np.all(np.isfinite(values))
                    assert 0.0 <= a.theta_S <= math.pi and 0.0 <= a.theta_L <= math.pi
                    if 0.0 < softness < SOFT and 0.0 < a.theta_S:
                        _assert_brackets_the_closure(a, theta_Y, gamma_SV, softness,
                                                     transmission)


def _assert_brackets_the_closure(a, theta_Y, gamma_SV, softness, transmission):
    """tan((pi - theta_S)/2) - k s f_z changes sign within 1e-9 of the tilt (relative,
    or 1e-13 rad absolute, where theta_S = pi - 2 tilt is at the end of float precision)."""
    def closure(theta_S):
        f_z = wedge.vertical_force(theta_S, theta_Y, gamma_SV, transmission)
        return math.tan(0.5 * (math.pi - theta_S)) - wedge.FLAMANT_K * softness * float(f_z)

    tilt = a.theta_SL
    delta = max(1e-9 * tilt, 1e-13)
    below, above = math.pi - 2 * (tilt - delta), math.pi - 2 * (tilt + delta)
    assert closure(below) <= 0.0 <= closure(above)

def test_solve_grid_broadcasts():
    out = wedge.solve_grid(0.96, 1.0, np.array([[0.0, 1.0], [10.0, SOFT]]), "normal")
    assert out["theta_L"].shape == (2, 2)
    assert out["theta_L"][0, 1] == pytest.approx(wedge.solve(0.96, 1.0, 1.0, "normal").theta_L)
