"""The continuum ridge (docs/theory.md section 4.7): a membrane of tension on the elastic
solid, pulled by the liquid's line force.

Truths: the equal-tension half-space ridge in closed form (R3, from the Fourier transform
of (E2) and the auxiliary functions of the sine and cosine integrals, coded here from
scipy's ``sici``), the thin layer's ridge (R3b) approached at its asymptotic order, the
tilt split (C5) on a local foundation, the force the bulk must carry, and Neumann's
triangle closed at the tip of the exact membrane in the soft limit.
"""

import math
import re

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.special import sici

from wetsim.cases.case import ParameterError, case_from_mapping
from wetsim.cases.resolution import PRESETS
from wetsim.cases.solver import (
    MISMATCH_DISTANCES,
    continuum_pull_angle,
    solve_case,
    solver_name,
)
from wetsim.io.case_file import write_case
from wetsim.io.netcdf import open_case
from wetsim.kernels.layer import node_weights
from wetsim.physics import continuum, corner, wedge

DEFAULT = PRESETS["default"]


def depth_below_tip(x, softness, tension, force):
    """(R3): u_z(0) - u_z(x) of the equal-tension half-space under a concentrated force."""
    ell = 1.5 * softness * tension
    X = np.abs(x) / ell
    si, ci = sici(X)
    g = -ci * np.cos(X) - (si - math.pi / 2) * np.sin(X)
    return force * ell / (math.pi * tension) * (g + np.log(X) + np.euler_gamma)


def half_space_depths(resolution, softness, tension, theta_L, probe):
    """The solved ridge's depth below its tip at ``probe`` (a), a cubic spline in ln x of
    the dry side's nodes (the profile is smooth there)."""
    x, c = continuum.ridge_nodes(resolution, softness, math.inf, tension)
    ridge = continuum.solve_ridge(softness, math.inf, tension, tension,
                                  continuum.bulk_force(theta_L, tension, tension), x, c)
    dry = x > 0
    return CubicSpline(np.log(x[dry]), -ridge.profile()[dry])(np.log(probe))


@pytest.mark.parametrize("softness, tension, theta_L", [(1000.0, 1.0, math.pi / 2),
                                                         (30.0, 0.4, 1.1)])
def test_equal_tension_half_space_ridge_is_the_closed_form(softness, tension, theta_L):
    """From 0.1 a to 100 elastocapillary lengths the profile converges at order 2 to (R3),
    and its Richardson extrapolation is (R3) within 1e-6 of the depth at the far end."""
    ell = 1.5 * softness * tension
    probe = np.geomspace(0.1, 100 * ell, 60)
    exact = depth_below_tip(probe, softness, tension, math.sin(theta_L))
    coarse, fine = (half_space_depths(DEFAULT.refined(f), softness, tension, theta_L, probe)
                    for f in (1, 2))
    order = math.log2(np.max(np.abs(coarse - exact)) / np.max(np.abs(fine - exact)))
    assert 1.8 < order < 2.2
    extrapolated = fine + (fine - coarse) / 3
    assert np.max(np.abs(extrapolated - exact)) < 1e-6 * exact[-1]


def test_thin_layer_ridge_tends_to_its_closed_form_at_second_order():
    """On a layer much thinner than lambda = (s Gamma h^3)^(1/4) the ridge is (R3b); the
    tip's height differs from it by O((h/lambda)^2): halving h/lambda quarters it."""
    h, tension = 10.0, 1.0
    misses = []
    for softness in (1.6e4, 2.56e5):          # h/lambda = 0.158, 0.079
        lam = (softness * tension * h ** 3) ** 0.25
        x, c = continuum.ridge_nodes(DEFAULT, softness, h, tension)
        ridge = continuum.solve_ridge(softness, h, tension, tension, (0.0, 1.0), x, c)
        xi = np.abs(x) / (math.sqrt(2) * lam)
        exact = lam / (2 * math.sqrt(2) * tension) * np.exp(-xi) * (np.cos(xi) - np.sin(xi))
        misses.append(ridge.height / exact[c] - 1)
        assert np.max(np.abs(ridge.u_z - exact)) < 1.2 * abs(misses[-1]) * exact[c]
    assert abs(misses[0]) < 0.02
    assert 3.5 < misses[0] / misses[1] < 4.5


@pytest.mark.parametrize("gamma_wet, gamma_dry", [(2.0, 1.0), (4.0, 1.0), (3.0, 2.0)])
def test_tilts_split_as_the_root_of_the_tension_ratio(gamma_wet, gamma_dry):
    """(C5) on the half-space: near the line (chords of a, elastocapillary length 1.5e3-6e3 a)
    the slope ratio is sqrt(Gamma_wet/Gamma_dry) to 0.2 % (7e-4 measured; on chords of 3 a
    1.8e-3, the chord's share of the elastocapillary length), and the two tensions carry
    the line force."""
    x, c = continuum.ridge_nodes(DEFAULT, 1000.0, math.inf, max(gamma_wet, gamma_dry))
    ridge = continuum.solve_ridge(1000.0, math.inf, gamma_wet, gamma_dry, (0.0, 1.0), x, c)
    wet, dry = ridge.slopes(1.0)
    assert dry / wet == pytest.approx(corner.tilt_ratio(gamma_wet, gamma_dry), rel=2e-3)
    assert gamma_wet * wet + gamma_dry * dry == pytest.approx(1.0, rel=2e-3)


@pytest.mark.parametrize("h_over_a, spread, exact", [(300.0, 0.0, False), (300.0, 1.0, True),
                                                     (math.inf, 1.0, False)])
def test_the_bulk_carries_the_line_force(h_over_a, spread, exact):
    """(R2), (R4): the tractions on the bulk, load and tension, add up to the liquid's pull
    plus the tension's jump, whatever the membrane's shape."""
    theta_L, gamma_wet, gamma_dry = 1.3, 1.7, 0.7
    x, c = continuum.ridge_nodes(DEFAULT, 100.0, h_over_a, gamma_wet)
    ridge = continuum.solve_ridge(100.0, h_over_a, gamma_wet, gamma_dry,
                                  continuum.bulk_force(theta_L, gamma_wet, gamma_dry), x, c,
                                  spread=spread, exact=exact)
    w = node_weights(x)
    F_x, F_z = ridge.force
    assert (F_x, F_z) == pytest.approx((-math.cos(theta_L) + gamma_dry - gamma_wet,
                                        math.sin(theta_L)), abs=1e-15)
    t_x, t_z = ridge.membrane.traction(ridge.u_z)
    assert w @ (continuum.line_load(x, c, F_z, spread) + t_z) == pytest.approx(F_z, abs=1e-10)
    assert ridge.tension_force() == pytest.approx((0.0, 0.0), abs=1e-10)


@pytest.mark.parametrize("gamma_wet, gamma_dry", [(1.0, 1.0), (2.0, 0.7)])
def test_the_exact_membranes_derivatives_are_its_tractions(gamma_wet, gamma_dry):
    """(R1a): the exact membrane's Jacobian against central differences of its traction, on
    a ridge with slopes up to about 2."""
    x = np.linspace(-20.0, 20.0, 81)
    membrane = continuum.Membrane(x, 40, gamma_wet, gamma_dry, exact=True)
    u_z = 30.0 / (1.0 + (x / 8.0) ** 2)
    step = 1e-6
    for derivative, component in zip(membrane.derivatives(u_z), range(2)):
        derivative = derivative.toarray()
        for j in (10, 40, 55):
            bump = np.zeros_like(x)
            bump[j] = step
            difference = (membrane.traction(u_z + bump)[component]
                          - membrane.traction(u_z - bump)[component]) / (2 * step)
            assert np.max(np.abs(derivative[:, j] - difference)) < 1e-6


def test_small_slopes_make_the_exact_membrane_linear():
    """Tilts of 1e-3: the exact membrane's ridge is the linear one to O(tilt^2)."""
    x, c = continuum.ridge_nodes(DEFAULT, 1.0, 100.0, 1.0)
    linear, exact = (continuum.solve_ridge(1.0, 100.0, 1.0, 1.0, (0.0, 2e-3), x, c, exact=e)
                     for e in (False, True))
    assert exact.iterations >= 1
    assert np.max(np.abs(exact.u_z - linear.u_z)) < 1e-5 * linear.height


def test_young_and_vectorial_tensions_give_their_horizontal_forces():
    """(R2) with (T8): at Young's angle no horizontal force with normal transmission's
    tensions; -(1 + cos theta_Y) with vectorial transmission's, the f_t of (T5)."""
    theta_Y, gamma_SV = 0.96, 1.0
    for transmission, expected in (("normal", 0.0), ("vectorial", -(1 + math.cos(theta_Y)))):
        wet, dry = corner.effective_tensions(theta_Y, gamma_SV, transmission)
        assert continuum.bulk_force(theta_Y, wet, dry)[0] == pytest.approx(expected, abs=1e-15)


def test_a_spread_force_tilts_the_faces_less_by_the_lorentzians_far_weight():
    """Between the spread's width b and the elastocapillary length the faces are straight,
    and spreading the force over a Lorentzian moves the slope at x by the weight of the
    load beyond the line, 2 b/(pi x) of it (that part pulls the other face): the slope
    changes by (2/pi)(b/x), relatively, to O(b/x)^2 and O(x/ell)."""
    x, c = continuum.ridge_nodes(DEFAULT, 1000.0, math.inf, 1.0)
    sharp, spread = (continuum.solve_ridge(1000.0, math.inf, 1.0, 1.0,
                                           continuum.bulk_force(1.2, 1.0, 1.0), x, c, spread=b)
                     for b in (0.0, 1.0))
    for distance in (30.0, 100.0):
        slope_sharp, slope_spread = (np.interp(distance, x, np.gradient(ridge.u_z, x))
                                     for ridge in (sharp, spread))
        change = 1 - slope_spread / slope_sharp
        assert change * distance == pytest.approx(2 / math.pi, rel=0.1)


@pytest.mark.parametrize("gamma_wet, gamma_dry", [(0.0, 1.0), (1.0, -0.5)])
def test_a_membrane_without_tension_is_refused(gamma_wet, gamma_dry):
    x, c = continuum.ridge_nodes(DEFAULT, 10.0, math.inf, 1.0)
    with pytest.raises(ValueError, match="tensions must be positive"):
        continuum.solve_ridge(10.0, math.inf, gamma_wet, gamma_dry, (0.0, 1.0), x, c)


def test_a_continuum_case_carries_its_angles_with_honest_error_bars():
    """theta_Y = pi/2 with normal transmission: both faces have the tension gamma_SV, the pull
    is vertical, and on the half-space the faces' chords at 1 a are (R3)'s.  The case's
    Richardson estimate bounds its distance to (R3)."""
    case = case_from_mapping({"model": "continuum", "theta_Y": math.pi / 2, "gamma_SV": 0.8,
                              "substrate": {"kind": "elastic", "softness": 300.0}})
    result = solve_case(case)
    assert result.status == "converged" and solver_name(case) == "continuum"
    tilt = math.atan(depth_below_tip(np.array([1.0]), 300.0, 0.8, 1.0)[0])
    for name, exact in (("theta_SL", tilt), ("theta_SV", tilt),
                        ("theta_S", math.pi - 2 * tilt), ("theta_L", math.pi / 2 + tilt)):
        assert result.values[name] == pytest.approx(exact, abs=1e-3), name
    for name, exact in (("theta_S", math.pi - 2 * tilt), ("theta_L", math.pi / 2 + tilt)):
        assert abs(result.values[name] - exact) < 3 * result.values[f"{name}_error"], name
    assert (result.values["f_x"], result.values["f_z"]) == pytest.approx((0.0, 1.0), abs=1e-15)


@pytest.mark.parametrize("source, expected", [
    ("young", lambda c: c.theta_Y),
    ("wedge", lambda c: (lambda a: a.theta_L - a.theta_SL)(
        wedge.solve(c.theta_Y, c.gamma_SV, c.softness, c.transmission, c.closure_k))),
    (1.2, lambda c: 1.2)])
def test_the_pull_takes_its_angle_from_the_source_named(source, expected):
    case = case_from_mapping({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "substrate": {"kind": "elastic", "softness": 30.0},
                              "line_force": {"liquid_angle": source}})
    assert continuum_pull_angle(case) == pytest.approx(expected(case), abs=1e-15)


def test_the_soft_limits_pull_balances_neumanns_triangle():
    """With normal transmission the soft limit's pull is the liquid-vapour direction of
    Neumann's triangle: with the faces' tensions along the tilted faces the line is in
    equilibrium (C3)."""
    case = case_from_mapping({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "substrate": {"kind": "elastic", "softness": 30.0},
                              "line_force": {"liquid_angle": "neumann"}})
    pull = continuum_pull_angle(case)
    _, _, theta_SL, theta_SV = corner.normal_soft_limit(case.theta_Y, case.gamma_SV)
    balance = (np.array(continuum.line_force(pull))
               + case.gamma_SL * np.array([-math.cos(theta_SL), -math.sin(theta_SL)])
               + case.gamma_SV * np.array([math.cos(theta_SV), -math.sin(theta_SV)]))
    assert np.max(np.abs(balance)) < 1e-12


@pytest.mark.parametrize("change, message", [
    ({"line_force": {"liquid_angle": "eq8"}},
     "case.line_force.liquid_angle = 'eq8' is not one of young, neumann, wedge"),
    ({"line_force": {"spread": "1 um"}}, "case.line_force.spread"),
    ({"line_force": {"spread": -1.0}}, "case.line_force.spread"),
    ({"line_force": {"liquid_angle": 4.0}}, "case.line_force.liquid_angle"),
    ({"substrate": {"kind": "rigid"}}, "the continuum model is an elastic solid"),
    ({"substrate": {"kind": "elastic", "softness": 0}}, "softness in (0, inf)"),
    ({"gamma_SV": 0.7, "line_force": {"liquid_angle": "neumann"}},
     "case.line_force.liquid_angle = neumann"),
    ({"model": "dft"}, "only a continuum case (model: continuum) takes a line force"),
    ({"membrane": "stiff"}, "case.membrane = 'stiff' is not one of linear, exact"),
    ({"gamma_SV": 0.3}, "gamma_SL = gamma_SV - cos(theta_Y) = -0.273"),   # no wet tension
    ({"drop": {"half_width": 100}}, "a continuum drop's apparent angle comes from its tips'"),
    ({"drop": {"half_width": 100}, "line_force": {"spread": 1.0}}, "its force concentrated"),
    ({"drop": {"half_width": 100}, "line_force": {},
      "substrate": {"kind": "elastic", "softness": 30.0, "transmission": "vectorial"}},
     "a drop on an elastic layer takes normal transmission"),
    ({"model": "analytic", "line_force": None, "drop": {"half_width": 100}},
     "a drop needs model dft or continuum"),
])
def test_a_continuum_case_with_bad_input_is_refused_naming_the_key(change, message):
    mapping = {"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
               "substrate": {"kind": "elastic", "softness": 30.0},
               "line_force": {"liquid_angle": "young"}, **change}
    with pytest.raises(ParameterError, match=re.escape(message)):
        case_from_mapping(mapping)


@pytest.mark.parametrize("transmission", ["normal", "vectorial"])
def test_a_coupled_ridge_is_the_continuum_ridge_away_from_the_line(transmission):
    """A second method: beyond the DFT's exact near field (50 a) a coupled wedge's stress is
    the continuum's (docs/theory.md (H3)), so its ridge at softness 1 (h = 30 a, a ridge of
    about 1 a) is the continuum ridge of its tensions (T8) and net force to the far field
    of the difference in how the two spread the force near the line: a dipole of a few a,
    at 50 a a fraction 1e-2 of the height.  Nearer the line they part more."""
    case = case_from_mapping({
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
        "resolution": {"preset": "default", "extent": 100.0, "tolerance": 1e-10},
        "substrate": {"kind": "elastic", "softness": 1.0, "h_over_a": 30.0,
                      "transmission": transmission}})
    result = solve_case(case)
    assert result.status == "converged"
    near, far = (result.values[f"continuum_mismatch_{d:g}a"] for d in MISMATCH_DISTANCES)
    assert far < 1e-2 * result.values["ridge_height"]
    assert near >= far
    if transmission == "normal":      # the scenes' continuum pulls at Young's angle: (R2)
        f_x, f_z = result.values["f_x"], result.values["f_z"]   # with F_x = 0 holds
        assert abs(f_x) < 1e-3 and abs(f_z / math.sin(case.theta_Y) - 1) < 4e-3


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (math.pi - 0.1, 0.2)])
def test_a_soft_half_space_carries_the_whole_line_force(theta_Y, gamma_SV):
    """Conservation and a second method on the half-space at softness 1e4, where the ridge
    spreads over the elastocapillary length 3 softness Gamma / 2 (1.5e4 a): the bulk carries
    the liquid's pull, f_z = sin(theta_Y) to the wedge's line-force error at the fast preset
    (docs/theory.md 4.6), and the ridge beyond 50 a is the continuum ridge of that force to
    1e-2 of its height.  Both fail when the solid stops at the gauge's 10 interface extents
    (2e4 a, about one elastocapillary length), where the membrane's slope passes a third of
    the pull out of the solid (docs/theory.md section 5.1)."""
    case = case_from_mapping({
        "model": "dft", "theta_Y": theta_Y, "gamma_SV": gamma_SV, "resolution": "fast",
        "substrate": {"kind": "elastic", "softness": 1e4, "h_over_a": math.inf}})
    result = solve_case(case)
    assert result.status == "converged"
    assert abs(result.values["f_x"]) < 1e-3
    assert result.values["f_z"] == pytest.approx(math.sin(theta_Y), rel=1e-2)
    assert result.values["continuum_mismatch_50a"] < 1e-2 * result.values["ridge_height"]


def test_a_membrane_belongs_to_the_continuum_and_an_exact_one_names_its_case():
    base = {"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
            "substrate": {"kind": "elastic", "softness": 30.0}}
    linear, exact = (case_from_mapping({**base, "membrane": m}) for m in ("linear", "exact"))
    assert linear == case_from_mapping(base) and linear.case_id() != exact.case_id()
    assert exact.case_id().endswith("_exact_default")
    assert case_from_mapping(exact.identity()) == exact
    with pytest.raises(ParameterError, match=r"case\.membrane: only a continuum case"):
        case_from_mapping({**base, "model": "dft", "membrane": "exact"})


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (1.309, 0.703), (2.0, 1.0)])
def test_the_exact_membrane_pulled_at_youngs_angle_closes_neumanns_triangle(theta_Y, gamma_SV):
    """In the soft limit the exact membrane (R1a) of the faces' tensions, pulled at Young's
    angle (no horizontal force, (R2)), meets the liquid at the tip in Neumann's triangle
    (W11): at softness 1e6 on the half-space the angles on chords of 0.1 a are Neumann's to
    3e-4 rad (the elastic bending within the chord and the tip's discretisation)."""
    case = case_from_mapping({"model": "continuum", "theta_Y": theta_Y, "gamma_SV": gamma_SV,
                              "membrane": "exact", "measure_distance": 0.1,
                              "substrate": {"kind": "elastic", "softness": 1e6}})
    result = solve_case(case)
    theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
    assert result.status == "converged" and result.iterations > 1
    assert result.values["theta_L"] == pytest.approx(theta_L, abs=3e-4)
    assert result.values["theta_S"] == pytest.approx(theta_S, abs=3e-4)


def test_an_exact_membrane_that_stops_short_fails_its_case_and_says_why(monkeypatch, tmp_path):
    monkeypatch.setattr(continuum, "MAX_NEWTON", 1)
    case = case_from_mapping({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "membrane": "exact",
                              "substrate": {"kind": "elastic", "softness": 1e3}})
    result = solve_case(case)
    assert (result.status, result.converged) == ("max_iterations", False)
    assert "did not converge in 1 iterations" in result.reason and result.residual > 0
    write_case(result, tmp_path / "case.nc")
    stored = open_case(tmp_path / "case.nc")
    assert int(stored.converged.squeeze()) == 0 and stored.attrs["reason"] == result.reason
    assert np.isnan(stored.theta_L.values).all()


def test_the_tips_balance_pulls_at_youngs_angle_in_the_soft_limit():
    """(R7): the pull whose tip meets eq. 3 at the tip's own solid angle.  In the soft limit
    the exact membrane pulled at Young's angle closes Neumann's triangle at the tip, and
    eq. 3 at Neumann's solid angle is Neumann's liquid angle (paper, supplement), so the
    balance pulls at theta_Y: to 1e-5 rad at softness 1e6 on chords of 0.1 a."""
    case = case_from_mapping({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "membrane": "exact", "measure_distance": 0.1,
                              "line_force": {"liquid_angle": "tip"},
                              "substrate": {"kind": "elastic", "softness": 1e6}})
    result = solve_case(case)
    assert result.status == "converged" and "tip's balance" in result.resolution
    assert result.values["pull_angle"] == pytest.approx(0.96, abs=1e-5)
    assert result.values["theta_L"] == pytest.approx(wedge.neumann_angles(0.96, 1.0)[0],
                                                     abs=3e-4)


def drop_result(softness, half_width=100.0, resolution="fast"):
    return solve_case(case_from_mapping({
        "model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0, "membrane": "exact",
        "drop": {"half_width": half_width}, "resolution": resolution,
        "substrate": {"kind": "elastic", "softness": softness, "h_over_a": 1e4}}))


def test_a_continuum_drop_is_youngs_on_a_stiff_layer_and_pulls_with_no_net_force():
    """(R8): two lines 2R apart and the Laplace pressure sin(theta)/R under the drop.  The
    lines' pull balances the pressure exactly (the wet parts of the hats add up to 2R),
    and on a stiff layer (softness 1e-3) the apparent angle is Young's to 1e-4 rad."""
    result = drop_result(1e-3)
    assert result.status == "converged" and result.case.line_force.liquid_angle == "tip"
    assert abs(result.values["f_z"]) < 1e-12
    assert result.values["theta_macro"] == pytest.approx(0.96, abs=1e-4)
    assert result.values["laplace_pressure"] == pytest.approx(
        math.sin(result.values["theta_macro"]) / 100.0, rel=1e-12)


def test_a_soft_continuum_drop_sinks_into_a_lens_on_a_level_bath():
    """gamma/(E R) = 1e3: the apparent angle tends to that of a liquid lens on a level bath,
    theta_L + theta_S - pi with Neumann's angles (docs/theory.md 4.5; 0.4298 here), and
    the angle at a to Neumann's liquid angle; at R = 100 a within 3e-3 and 5e-3 rad (the
    chord of a on a tip curved on the drop's scale)."""
    result = drop_result(1e5)
    theta_L, theta_S = wedge.neumann_angles(0.96, 1.0)
    assert result.values["theta_macro"] == pytest.approx(theta_L + theta_S - math.pi, abs=3e-3)
    assert result.values["theta_L"] == pytest.approx(theta_L, abs=5e-3)
    assert result.values["dimple_depth"] > 0


def test_a_layers_profile_reaches_a_hundred_thicknesses_and_is_flat_there():
    """Profiles from 0.1 a to 100 h: the nodes start at the resolution's spacing (0.05 a)
    and reach 100 h, where the layer's ridge has decayed to 1e-4 of its height."""
    x, c = continuum.ridge_nodes(DEFAULT, 100.0, 1000.0, 1.0)
    assert x[c + 1] - x[c] <= 0.1 and x[-1] >= 100 * 1000.0
    ridge = continuum.solve_ridge(100.0, 1000.0, 1.0, 1.0, (0.0, 1.0), x, c)
    assert np.max(np.abs(ridge.u_z[np.abs(x) >= 20 * 1000.0])) < 1e-4 * ridge.height
