"""Kernel f, its moments P and Q, the half-plane potential (docs/theory.md section 2.1)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from wetsim.kernels import potentials as pt


@pytest.fixture(autouse=True)
def _raise_numpy_errors():
    old = np.seterr(all="raise")
    yield
    np.seterr(**old)


def _f_definition(r):
    """Line integral of the cut pair potential, normalised: (4/pi) int_{r^2+y^2>=1} (r^2+y^2)^-3 dy."""
    y0 = math.sqrt(max(0.0, 1.0 - r * r))
    integral = quad(lambda y: (r * r + y * y) ** -3, y0, np.inf, epsabs=0.0, epsrel=1e-13)[0]
    return 2.0 * 4.0 / math.pi * integral


def _radial(g, a, b):
    """int_a^b g dr with quad, split at the cut-off r = 1."""
    total = 0.0
    for lo, hi in ((a, min(b, 1.0)), (max(a, 1.0), b)):
        if lo < hi:
            total += quad(g, lo, hi, epsabs=1e-16, epsrel=1e-13, limit=200)[0]
    return total


def test_f_at_zero_and_continuity_at_cutoff():
    assert pt.f(0.0) == pytest.approx(8.0 / (5.0 * math.pi), rel=1e-15)
    assert pt.F0 == pytest.approx(8.0 / (5.0 * math.pi), rel=1e-15)
    assert pt.f(1.0) == pytest.approx(1.5, rel=1e-15)
    # f has a square-root approach to 3/2 from below (f' ~ 1/sqrt(1 - r)).
    below = pt.f(1.0 - 1e-12)
    assert below < 1.5 and 1.5 - below < 1e-5


@pytest.mark.parametrize("r", [1e-3, 0.05, 0.3, 0.59, 0.61, 0.8, 0.99, 0.999999, 1.0, 1.7, 10.0])
def test_f_is_the_integrated_pair_potential(r):
    assert pt.f(r) == pytest.approx(_f_definition(r), rel=1e-12)


def test_f_smooth_across_the_series_switch():
    r = np.array([0.6 - 1e-13, 0.6, 0.6 + 1e-13])
    vals = pt.f(r)
    assert np.ptp(vals) < 1e-13


def test_normalisation_and_P_inf():
    assert _radial(lambda r: r * r * pt.f_scalar(r), 0.0, np.inf) == pytest.approx(1.0, rel=1e-12)
    assert _radial(lambda r: r * pt.f_scalar(r), 0.0, np.inf) == pytest.approx(pt.P_INF, rel=1e-12)
    assert pt.P_INF == pytest.approx(8.0 / (3.0 * math.pi), rel=1e-15)


@pytest.mark.parametrize("rho", [1e-6, 1e-4, 0.01, 0.2, 0.5, 0.6, 0.75, 0.95, 0.999, 1.0, 1.3, 4.0])
def test_P_is_the_first_moment_of_f(rho):
    expected = _radial(lambda s: s * pt.f_scalar(s), 0.0, rho)
    assert abs(pt.P(rho) - expected) <= 1e-14 * max(1.0, expected) + 1e-13 * expected


def test_Q_is_the_tail():
    rho = np.array([0.0, 1e-8, 0.3, 0.9, 1.0, 1.5, 3.0])
    assert np.allclose(pt.Q(rho) + pt.P(rho), pt.P_INF, rtol=0, atol=1e-15)
    # Q(rho) = int_rho^inf s f(s) ds by quadrature of the kernel (D1), not (D4)'s closed form
    for value in rho:
        tail = _radial(lambda s: s * pt.f_scalar(s), value, np.inf)
        assert pt.Q(value) == pytest.approx(tail, rel=1e-12)
    outside = rho[rho >= 1.0]
    assert np.allclose(pt.Q(outside), 0.5 / outside**3, rtol=1e-15, atol=0)
    assert pt.Q(0.0) == pytest.approx(pt.P_INF, rel=1e-15)
    assert pt.Q(np.nextafter(1.0, 0.0)) == pytest.approx(0.5, rel=1e-14)


def test_dP_drho_is_rho_f():
    rho = np.array([0.1, 0.45, 0.7, 0.9, 1.4])
    h = 1e-6
    dP = (pt.P(rho + h) - pt.P(rho - h)) / (2 * h)
    assert np.allclose(dP, rho * pt.f(rho), rtol=1e-8, atol=0)


def test_array_and_scalar_forms_agree():
    r = np.linspace(0.0, 3.0, 36).reshape(3, 12, 1)
    out = pt.f(r)
    assert out.shape == r.shape
    # same formula; fused multiply-adds may differ by an ulp once inlined
    assert np.allclose(out, np.vectorize(pt.f_scalar)(r), rtol=1e-15, atol=0)
    assert isinstance(pt.P(0.5), float)
    assert pt.half_plane(-0.25) == pytest.approx(pt.half_plane_scalar(-0.25), rel=1e-15)


def _half_plane_paper(z):
    """Supplement: Phi^H(z) = 2 int_z^inf r arccos(z/r) phi~(r) dr with phi~ = -f (z >= 0)."""
    return _radial(lambda r: 2.0 * r * math.acos(min(1.0, z / r)) * pt.f_scalar(r), z, np.inf)


@pytest.mark.parametrize("z", [0.0, 0.2, 0.5, 0.999, 1.0, 1.001, 1.5, 4.0])
def test_half_plane_closed_form(z):
    closed = 8.0 / 3.0 - 2.0 * z if z <= 1.0 else 2.0 / (3.0 * z**3)
    assert pt.half_plane(z) == pytest.approx(closed, rel=1e-15)
    assert pt.half_plane(z) == pytest.approx(_half_plane_paper(z), rel=1e-11)
    # inside: the whole plane (16/3 = 2 pi P_inf) minus the mirror point's value.
    assert pt.half_plane(-z) == pytest.approx(2.0 * math.pi * pt.P_INF - _half_plane_paper(z), rel=1e-11)


def test_half_plane_integral_and_whole_plane():
    assert _radial(pt.half_plane_scalar, 0.0, np.inf) == pytest.approx(2.0, rel=1e-13)
    assert pt.half_plane(0.0) == pytest.approx(math.pi * pt.P_INF, rel=1e-15)
    assert 2.0 * math.pi * pt.P_INF == pytest.approx(16.0 / 3.0, rel=1e-15)


def test_tension_coefficients():
    assert pt.A_LL == 1.0
    assert pt.beta(0.0) == pytest.approx(1.0)
    assert pt.beta(math.pi / 2) == pytest.approx(0.5)
    assert pt.beta(math.pi) == pytest.approx(0.0, abs=1e-16)
    theta_Y, gamma_SV = 0.96, 1.3
    gamma_SL = gamma_SV - math.cos(theta_Y)
    a_ll, a_ss, a_ls = pt.tension_coefficients(theta_Y, gamma_SV)
    # supplement: int r^2 phi~_LS = -(gamma + gamma_SV - gamma_SL)/2
    assert (a_ll, a_ss) == (1.0, gamma_SV)
    assert a_ls == pytest.approx((1.0 + gamma_SV - gamma_SL) / 2.0, rel=1e-15)
