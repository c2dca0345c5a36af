"""Tests of wetsim.kernels.layer: the layer kernel, its real-space Green's functions
and the influence matrix, against truths derived independently (boundary-value
problem, Flamant, incompressibility, reciprocity, parity, scipy quadrature)."""

import cmath
import math
import warnings

import numpy as np
import pytest
from scipy import integrate, optimize, special

from wetsim.kernels import layer as el

FLAMANT = 3.0 / (2.0 * math.pi)
MU = 1.0 / 3.0  # E = 1


@pytest.fixture(autouse=True)
def _raise_numpy_errors():
    old = np.seterr(all="raise")
    try:
        yield
    finally:
        np.seterr(**old)


def log_mesh(dx0=0.05, ratio=1.1, xmax=1e5):
    """Symmetric mesh: spacing dx0 at x = 0 growing geometrically to |x| = xmax."""
    xs = [0.0]
    d = dx0
    while xs[-1] < xmax:
        xs.append(xs[-1] + d)
        d *= ratio
    r = np.array(xs)
    return np.concatenate([-r[:0:-1], r])


def bisect(x, times):
    for _ in range(times):
        x = np.sort(np.concatenate([x, 0.5 * (x[1:] + x[:-1])]))
    return x


def gauss(x, c, w):
    """exp(-(x-c)^2/(2 w^2)), exactly 0 where it would underflow."""
    a = -0.5 * ((x - c) / w) ** 2
    return np.where(a > -600.0, np.exp(np.maximum(a, -600.0)), 0.0)


def kern(k, h, comp):
    """Scalar transcription of docs/theory.md (E1) (E = 1, mu = 1/3), k >= 0;
    for "xz" the imaginary part for k > 0.  Checked against the BVP below."""
    if math.isinf(h):
        return 0.0 if comp == "xz" else 1.5 / k
    q = k * h
    if q == 0.0:
        return 3.0 * h if comp == "xx" else 0.0
    e = math.exp(-2.0 * q)  # numerator and denominator times 2 exp(-2q)
    den = 1.0 + e * e + 2.0 * e * (2.0 * q * q + 1.0)
    if comp == "xx":
        num = 1.0 - e * e + 4.0 * q * e
    elif comp == "zz":
        num = 2.0 * e * (math.sinh(2 * q) - 2 * q) if q < 20 else 1.0 - e * e - 4.0 * q * e
    else:
        num = 4.0 * q * q * e
    return 1.5 * num / (den * k)


def quad(f, a, b, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", integrate.IntegrationWarning)
        return integrate.quad(f, a, b, **kw)[0]


# ---------------------------------------------------------------------------
# Fourier kernel: re-derived from the boundary-value problem
# ---------------------------------------------------------------------------


def stream_function_response(k, h):
    """Surface displacement (2x2, [u_x, u_z] x [t_x, t_z]) of the layer
    -h < z < 0 for traction exp(i k x) at z = 0, rigid base at z = -h.

    u_x = psi', u_z = -i k psi (incompressible), mu lap u = grad p so that
    psi'''' - 2 k^2 psi'' + k^4 psi = 0, p = mu (psi''' - k^2 psi')/(i k);
    sigma_xz = mu (psi'' + k^2 psi), sigma_zz = -p - 2 i mu k psi'.
    """

    def basis(z):  # rows: psi, psi', psi'', psi''' ; columns A, B, C, D
        e, f = np.exp(k * z), np.exp(-k * z)
        return np.array(
            [
                [e, z * e, f, z * f],
                [k * e, e + k * z * e, -k * f, f - k * z * f],
                [k**2 * e, 2 * k * e + k**2 * z * e, k**2 * f, -2 * k * f + k**2 * z * f],
                [k**3 * e, 3 * k**2 * e + k**3 * z * e, -(k**3) * f, 3 * k**2 * f - k**3 * z * f],
            ],
            dtype=complex,
        )

    b0, bh = basis(0.0), basis(-h)
    p0 = MU * (b0[3] - k * k * b0[1]) / (1j * k)
    a = np.array([bh[0], bh[1], MU * (b0[2] + k * k * b0[0]), -p0 - 2j * MU * k * b0[1]])
    out = np.empty((2, 2), complex)
    for col, rhs in enumerate(([0, 0, 1, 0], [0, 0, 0, 1])):
        c = np.linalg.solve(a, np.array(rhs, complex))
        out[0, col] = b0[1] @ c
        out[1, col] = -1j * k * (b0[0] @ c)
    return out


def collocation_response(k, h, n=50):
    """Same problem in primitive variables (u_x, u_z, p), Chebyshev collocation."""
    j = np.arange(n + 1)
    xc = np.cos(np.pi * j / n)
    c = np.r_[2.0, np.ones(n - 1), 2.0] * (-1.0) ** j
    dxm = xc[:, None] - xc[None, :] + np.eye(n + 1)
    d = np.outer(c, 1.0 / c) / dxm
    d -= np.diag(d.sum(axis=1))
    dz = d * 2.0 / h  # z = (xc - 1) h / 2: index 0 is z = 0, index n is z = -h
    d2 = dz @ dz
    eye = np.eye(n + 1)
    m = n + 1
    a = np.zeros((3 * m, 3 * m), complex)
    a[:m, :m] = MU * (d2 - k * k * eye)
    a[:m, 2 * m:] = -1j * k * eye
    a[m:2 * m, m:2 * m] = MU * (d2 - k * k * eye)
    a[m:2 * m, 2 * m:] = -dz
    a[2 * m:, :m] = 1j * k * eye
    a[2 * m:, m:2 * m] = dz
    rhs = np.zeros((3 * m, 2), complex)
    for row in (n, m + n, 0, m):
        a[row] = 0.0
    a[n, n] = 1.0  # u_x(-h) = 0
    a[m + n, m + n] = 1.0  # u_z(-h) = 0
    a[0, :m] = MU * dz[0]  # sigma_xz(0) = t_x
    a[0, m] += MU * 1j * k
    rhs[0, 0] = 1.0
    a[m, m:2 * m] = 2.0 * MU * dz[0]  # sigma_zz(0) = t_z
    a[m, 2 * m] = -1.0
    rhs[m, 1] = 1.0
    sol = np.linalg.solve(a, rhs)
    return np.array([[sol[0, 0], sol[0, 1]], [sol[m, 0], sol[m, 1]]])


def kernel_matrix(k, h):
    g = el.fourier_kernel(np.array([k]), h)
    return np.array([[g.xx[0], g.xz[0]], [g.zx[0], g.zz[0]]])


@pytest.mark.parametrize("k,h", [(0.3, 2.0), (-0.3, 2.0), (1.7, 0.5), (-2.2, 1.3), (0.01, 3.0), (4.0, 2.0)])
def test_fourier_kernel_solves_the_boundary_value_problem(k, h):
    km = kernel_matrix(k, h)
    scale = np.abs(km).max()
    assert np.abs(km - stream_function_response(k, h)).max() < 1e-12 * scale
    assert np.abs(km - collocation_response(k, h)).max() < 1e-8 * scale
    # the scalar transcription used by the references below
    ak = abs(k)
    mine = [kern(ak, h, "xx"), 1j * math.copysign(kern(ak, h, "xz"), k), kern(ak, h, "zz")]
    assert np.allclose(mine, [km[0, 0], km[0, 1], km[1, 1]], rtol=1e-13, atol=0)


def test_fourier_kernel_limits():
    h = 7.0
    # small q: u_z ~ k^2 h^3 t_z/(3 mu), u_x -> h t_x / mu, coupling ~ (3/2) i k h^2 (D -> 2)
    for q in (1e-3, 1e-2):
        k = q / h
        g = el.fourier_kernel(np.array([k, -k]), h)
        assert g.zz[0] == pytest.approx(k * k * h**3 / (3 * MU), rel=3 * q * q)
        assert g.xx[0] == pytest.approx(h / MU, rel=3 * q * q)
        assert g.xz[0] == pytest.approx(1.5j * k * h * h, rel=3 * q * q)
        assert g.xz[1] == pytest.approx(-1.5j * k * h * h, rel=3 * q * q)
    g0 = el.fourier_kernel(np.array([0.0]), h)
    assert g0.xx[0] == pytest.approx(h / MU) and g0.zz[0] == 0.0 and g0.xz[0] == 0.0
    # large q: half-space 1/(2 mu |k|) on both axes, no coupling
    k = np.array([5.0, 20.0, 1e3, 1e9])
    g = el.fourier_kernel(k, h)
    half = 1.0 / (2 * MU * k)
    q = k * h
    bound = 4 * q * q * np.exp(-np.minimum(2 * q, 600.0))  # exponentially small corrections
    assert np.all(np.abs(g.xx / half - 1.0) <= bound + 1e-15)
    assert np.all(np.abs(g.zz / half - 1.0) <= bound + 1e-15)
    assert np.all(np.abs(g.xz) / half <= bound)
    gi = el.fourier_kernel(k, el.HALF_SPACE)
    assert np.allclose(gi.zz, half, rtol=1e-15) and np.all(gi.xz == 0)


def test_fourier_kernel_reciprocal_and_passive():
    """Betti: K_ab(k) = K_ba(-k); passivity: Hermitian, positive definite."""
    k = np.concatenate([-np.logspace(-3, 1.5, 40), np.logspace(-3, 1.5, 40)])
    h = 1.0
    g = el.fourier_kernel(k, h)
    gm = el.fourier_kernel(-k, h)
    assert np.allclose(g.xz, gm.zx, rtol=1e-14, atol=0)
    assert np.allclose(g.xx, gm.xx, rtol=1e-14) and np.allclose(g.zz, gm.zz, rtol=1e-14)
    assert np.allclose(g.zx, np.conj(g.xz), rtol=1e-14, atol=0)
    q = np.abs(k) * h
    det = g.xx * g.zz - np.abs(g.xz) ** 2
    dd = np.cosh(2 * q) + 2 * q * q + 1
    expected = 9 * (np.cosh(2 * q) - 2 * q * q - 1) / (4 * k * k * dd)  # derived by hand
    assert np.all(det > 0) and np.all(g.xx > 0) and np.all(g.zz > 0)
    assert np.allclose(det, expected, rtol=1e-6)


# ---------------------------------------------------------------------------
# Real-space Green's functions
# ---------------------------------------------------------------------------


def green_by_quadrature(x, h, comp):
    """G_ab(x) = (1/2 pi) int K_ab(k) exp(ikx) dk by scipy; the 3/(2k) tail of
    the diagonal kernels is integrated in closed form (cosine integral)."""
    if comp == "xz":
        return -quad(lambda k: kern(k, h, "xz"), 0, 45.0 / h, weight="sin", wvar=x, limit=400,
                     epsabs=1e-15) / math.pi
    a = 1.0 / h
    head = quad(lambda k: kern(k, h, comp), 0, a, weight="cos", wvar=x, limit=400, epsabs=1e-15)
    rest = quad(lambda k: kern(k, h, comp) - 1.5 / k, a, 45.0 / h, weight="cos", wvar=x, limit=800,
                epsabs=1e-15)
    tail = -1.5 * special.sici(a * abs(x))[1]  # int_a^inf 3/(2k) cos(kx) dk
    return (head + rest + tail) / math.pi


@pytest.mark.parametrize("h", [10.0, 1000.0])
def test_layer_green_against_fourier_quadrature(h):
    xs = np.array([0.3, 1.0, 7.0, 25.0, 100.0, 400.0])
    g = el.layer_green(xs, h)
    gm = el.layer_green(-xs, h)
    for comp in ("xx", "zz", "xz"):
        ref = np.array([green_by_quadrature(v, h, comp) for v in xs])
        assert np.abs(getattr(g, comp) - ref).max() < 1e-11
    # parity and reciprocity of the real-space tensor
    assert np.array_equal(g.xx, gm.xx) and np.array_equal(g.zz, gm.zz)
    assert np.array_equal(g.xz, -gm.xz)
    assert np.array_equal(g.zx, -g.xz) and np.array_equal(g.zx, gm.xz)  # G_zx(x) = G_xz(-x)


def test_layer_green_decays_with_the_first_zero_of_D():
    """Far field ~ exp(-y0 |x|/h), cos(y0) = y0 (D(i y0) = 2 (cos^2 y0 - y0^2) = 0).

    docs/theory.md (E1): D = cosh 2q + 2 q^2 + 1 vanishes first at q = +-i y0 off the real
    axis; y0 is the root of cos y = y, found here by Brent's method."""
    y0 = optimize.brentq(lambda y: math.cos(y) - y, 0.0, 1.0, xtol=1e-15)
    assert abs(cmath.cosh(2j * y0) + 2 * (1j * y0) ** 2 + 1) < 1e-14
    h = 10.0
    x = np.array([200.0, 200.0 + h])
    g = el.layer_green(x, h)
    for comp in ("xx", "zz", "xz"):
        v = getattr(g, comp)
        assert -math.log(v[1] / v[0]) == pytest.approx(y0, rel=1e-6)


@pytest.mark.parametrize("h", [el.HALF_SPACE, 1e4, 1e6])
def test_flamant_log_coefficient(h):
    """u_z(x2) - u_z(x1) = -(3/(2 pi)) (f/E) ln(x2/x1) (slope -(3/2pi) f/(E x)),
    for |x| << h; the same coefficient for the tangential response."""
    x1 = np.array([1.0, 2.0, 5.0, 0.1])
    x2 = 1.1 * x1
    g1, g2 = el.layer_green(x1, h), el.layer_green(x2, h)
    expected = -FLAMANT * np.log(x2 / x1)
    assert np.allclose(g2.zz - g1.zz, expected, rtol=1e-4, atol=0)
    assert np.allclose(g2.xx - g1.xx, expected, rtol=1e-4, atol=0)
    # from the influence matrix: a single hat at x = 0 (point-like load)
    x = log_mesh()
    i0 = np.searchsorted(x, 0.0)
    f = el.node_weights(x)[i0]
    tz = np.zeros_like(x)
    tz[i0] = 1.0
    ux, uz = el.displacement(x, np.zeros_like(x), tz, h)
    sel = (x > 3.0) & (x < 30.0)
    xi = x[sel]
    slope_chord = np.diff(uz[sel]) / np.diff(xi)
    flamant_chord = -FLAMANT * f * np.log(xi[1:] / xi[:-1]) / np.diff(xi)
    assert np.allclose(slope_chord, flamant_chord, rtol=1e-4, atol=0)
    if math.isinf(h):
        assert np.all(ux == 0.0)


def test_half_space_is_the_near_field_of_the_layer():
    c_xx, c_zz = el.near_field_constants()
    h = 1e5
    x = np.array([0.5, 3.0, 40.0])
    g = el.layer_green(x, h)
    for comp, c in (("xx", c_xx), ("zz", c_zz)):
        ref_len = h * math.exp(c / FLAMANT)
        half = getattr(el.layer_green(x, el.HALF_SPACE, ref_length=ref_len), comp)
        assert np.allclose(getattr(g, comp), half, rtol=0, atol=(x / h).max() ** 2 * 10)


# ---------------------------------------------------------------------------
# Influence matrix
# ---------------------------------------------------------------------------


def tent_reference(x, h, comp, w):
    """Displacement for t(x) = max(0, 1 - |x|/w) by independent quadrature:
    real space for the half-space, Fourier inversion for the layer."""
    t_hat = lambda k: w * np.sinc(k * w / (2 * math.pi)) ** 2  # noqa: E731
    if math.isinf(h):
        if comp == "xz":
            return 0.0
        f = lambda xp: -FLAMANT * math.log(abs(x - xp)) * (1 - abs(xp) / w)  # noqa: E731
        pts = sorted({x, 0.0}) if -w < x < w else [0.0]
        return quad(f, -w, w, points=pts, limit=400, epsabs=1e-15)
    if comp == "xz":
        return -quad(lambda k: kern(k, h, "xz") * t_hat(k), 0, 45.0 / h, weight="sin", wvar=x,
                     limit=400, epsabs=1e-15) / math.pi
    a = 20.0
    head = quad(lambda k: kern(k, h, comp) * t_hat(k), 0, a, weight="cos", wvar=x, limit=2000,
                epsabs=1e-15)
    # tail: sin^2(kw/2) cos(kx) = cos(kx)/2 - cos(k(x-w))/4 - cos(k(x+w))/4
    g = lambda k: kern(k, h, comp) * 4.0 / (w * k * k)  # noqa: E731
    tail = 0.0
    for coef, om in ((0.5, x), (-0.25, x - w), (-0.25, x + w)):
        if om == 0:
            tail += coef * quad(g, a, np.inf, epsabs=1e-16)
        else:
            tail += coef * quad(g, a, np.inf, weight="cos", wvar=abs(om), limlst=500, epsabs=1e-16)
    return (head + tail) / math.pi


@pytest.mark.parametrize("h", [10.0, 1000.0, el.HALF_SPACE])
def test_piecewise_linear_load_is_integrated_exactly(h):
    """A tent with kinks on nodes is represented exactly by the hats: the
    product integration must reproduce the exact displacement."""
    w = 5.0
    x = np.unique(np.concatenate([log_mesh(), [-w, w]]))
    t = np.maximum(0.0, 1.0 - np.abs(x) / w)
    xe = np.array([0.0, 1.3, 5.0, 9.0, -17.0, 40.0])
    m = el.influence_matrix(x, h, x_eval=xe)
    ux, uz = el.displacement(x, 0 * t, t, h, matrix=m)
    uxx, uzx = el.displacement(x, t, 0 * t, h, matrix=m)
    for j, v in enumerate(xe):
        assert uz[j] == pytest.approx(tent_reference(v, h, "zz", w), abs=1e-11)
        assert uxx[j] == pytest.approx(tent_reference(v, h, "xx", w), abs=1e-11)
        assert ux[j] == pytest.approx(tent_reference(v, h, "xz", w), abs=1e-11)
        assert uzx[j] == pytest.approx(-ux[j], abs=1e-13)  # symmetric load: u_z(t_x) = -u_x(t_z)


def smooth_reference(x, h, comp, kind, w, ends):
    if kind == "gauss":
        t_hat = lambda k: math.sqrt(2 * math.pi) * w * math.exp(-0.5 * (k * w) ** 2)  # noqa: E731
        kmax = 10.0 / w
    else:
        t_hat = lambda k: math.pi * w * math.exp(-k * w)  # noqa: E731
        kmax = 40.0 / w
    if math.isinf(h):
        if comp == "xz":
            return 0.0
        if kind == "gauss":
            f = lambda xp: -FLAMANT * math.log(abs(x - xp)) * math.exp(-0.5 * (xp / w) ** 2)  # noqa: E731
            return quad(f, -15 * w, x, epsabs=1e-14, limit=200) + quad(f, x, 15 * w, epsabs=1e-14, limit=200)
        # Lorentzian: closed form (ln convolved with the Poisson kernel) minus the tails off the mesh
        full = -0.75 * w * math.log(x * x + w * w)
        f = lambda xp: -FLAMANT * math.log(abs(x - xp)) / (1 + (xp / w) ** 2)  # noqa: E731
        tails = quad(f, ends[1], np.inf, epsabs=1e-15, limit=200) + quad(f, -np.inf, ends[0], epsabs=1e-15, limit=200)
        return full - tails
    if comp == "xz":
        f = lambda k: kern(k, h, "xz") * t_hat(k)  # noqa: E731
        return -quad(f, 0, min(kmax, 45.0 / h), weight="sin", wvar=x, epsabs=1e-15, limit=400) / math.pi
    f = lambda k: kern(k, h, comp) * t_hat(k)  # noqa: E731
    return quad(f, 0, kmax, weight="cos", wvar=x, epsabs=1e-15, limit=400) / math.pi


@pytest.mark.parametrize("kind", ["gauss", "lorentz"])
@pytest.mark.parametrize("h", [10.0, 1000.0, el.HALF_SPACE])
def test_smooth_loads_converge_to_fourier_reference(kind, h):
    """Gaussian / Lorentzian of width 5 a: second-order convergence under
    bisection of the solver-like mesh, Richardson value within 1e-6."""
    w = 5.0
    load = (lambda x: gauss(x, 0.0, w)) if kind == "gauss" else (lambda x: 1 / (1 + (x / w) ** 2))
    x0 = log_mesh()
    xe = np.array([0.0, 2.0, 5.0, -9.0, 20.0])
    ref = np.concatenate(
        [[smooth_reference(v, h, c, kind, w, (x0[0], x0[-1])) for v in xe] for c in ("zz", "xz", "xx")]
    )
    scale = np.abs(ref).max()
    us = []
    for nb in range(3):
        x = bisect(x0, nb)
        t = load(x)
        m = el.influence_matrix(x, h, x_eval=xe)
        ux, uz = el.displacement(x, 0 * t, t, h, matrix=m)
        uxx, _ = el.displacement(x, t, 0 * t, h, matrix=m)
        us.append(np.concatenate([uz, ux, uxx]))
    err = [np.abs(u - ref).max() / scale for u in us]
    assert err[0] < 3e-3
    for e0, e1 in zip(err[:-1], err[1:]):
        assert math.log2(e0 / e1) == pytest.approx(2.0, abs=0.1)  # order 2
    richardson = (4 * us[2] - us[1]) / 3
    assert np.abs(richardson - ref).max() < 1e-6 * scale


@pytest.mark.parametrize("h", [10.0, 1000.0])
def test_wide_pressure_and_wide_shear(h):
    """Width >> h: a uniform pressure does not move an incompressible bonded
    layer (u_z -> 0 in the middle); a uniform shear gives u_x = h t_x / mu."""
    x = log_mesh(xmax=1e6)
    width = 200.0 * h
    inside = np.abs(x) <= width
    t = np.where(inside, 1.0, 0.0)
    xe = np.array([0.0, 0.1 * h, -3.0 * h, 30.0 * h])
    m = el.influence_matrix(x, h, x_eval=xe)
    ux, uz = el.displacement(x, 0 * t, -t, h, matrix=m)
    assert np.abs(uz).max() < 1e-11 * h
    assert np.abs(ux).max() < 1e-11 * h
    ux, uz = el.displacement(x, t, 0 * t, h, matrix=m)
    assert np.allclose(ux, h / MU, rtol=1e-11)
    assert np.abs(uz).max() < 1e-11 * h
    # contrast: a narrow load (width ~ h) does move the surface, by O(1)
    narrow = np.where(np.abs(x) <= h, 1.0, 0.0)
    _, uzn = el.displacement(x, 0 * t, -narrow, h, matrix=m)
    assert abs(uzn[0]) > 0.1 * h


@pytest.mark.parametrize("h", [2.0, 10.0, 1000.0, el.HALF_SPACE])
def test_reciprocity_on_a_uniform_grid(h):
    """Betti: G_ab(x) = G_ba(-x).  On a uniform grid every interior hat is the
    same shape, so M_ab[i, j] = M_ba[j, i] exactly (interior nodes)."""
    x = np.linspace(-30.0, 30.0, 241)  # spacing 0.25: h = 2 uses the large-element branch
    n = x.size
    m = el.influence_matrix(x, h)
    blocks = {"xx": m[:n, :n], "xz": m[:n, n:], "zx": m[n:, :n], "zz": m[n:, n:]}
    s = slice(1, n - 1)
    scale = np.abs(m).max()
    for ab, ba in (("xx", "xx"), ("zz", "zz"), ("xz", "zx")):
        assert np.abs(blocks[ab][s, s] - blocks[ba][s, s].T).max() < 1e-12 * scale
    # mirror symmetry: G_xz odd, so M_zx = -M_xz on a symmetric grid
    assert np.abs(blocks["zx"] + blocks["xz"]).max() == 0.0


def test_reciprocity_on_the_solver_mesh():
    """Weak form of Betti on a non-uniform mesh: int t1.u2 = int t2.u1 up to the
    discretisation error, which decreases at second order."""
    h = 10.0
    asym = []
    for nb in range(3):
        x = bisect(log_mesh(), nb)
        wts = el.node_weights(x)
        t1z = gauss(x, 3.0, 2.0)
        t2x = gauss(x, -4.0, 3.0)
        t2z = 0.5 * gauss(x, -1.0, 1.5)
        m = el.influence_matrix(x, h)
        u1x, u1z = el.displacement(x, 0 * x, t1z, h, matrix=m)
        u2x, u2z = el.displacement(x, t2x, t2z, h, matrix=m)
        w12 = np.sum(wts * t1z * u2z)
        w21 = np.sum(wts * (t2x * u1x + t2z * u1z))
        asym.append(abs(w12 - w21) / abs(w12))
    assert asym[0] < 1e-2
    assert asym[1] < asym[0] / 3.5 and asym[2] < asym[1] / 3.5


@pytest.mark.parametrize("h", [10.0, el.HALF_SPACE])
def test_parity(h):
    x = log_mesh()
    assert np.array_equal(x, -x[::-1])
    t = gauss(x, 0.0, 3.0) + 0.3 * gauss(np.abs(x), 6.0, 1.0)
    m = el.influence_matrix(x, h, x_eval=x)    # every row integrated (no mirror)
    ux, uz = el.displacement(x, 0 * t, t, h, matrix=m)
    tol = 1e-13 * np.abs(uz).max()
    assert np.abs(uz - uz[::-1]).max() < tol
    assert np.abs(ux + ux[::-1]).max() < tol
    ux, uz = el.displacement(x, t, 0 * t, h, matrix=m)
    tol = 1e-13 * np.abs(ux).max()
    assert np.abs(ux - ux[::-1]).max() < tol
    assert np.abs(uz + uz[::-1]).max() < tol


@pytest.mark.parametrize("h", [10.0, el.HALF_SPACE])
def test_symmetric_nodes_mirror_half_the_rows(h):
    """On nodes symmetric about the line the matrix integrates the rows from the middle on
    and mirrors the rest: the same matrix, to round-off, as every row integrated."""
    x = log_mesh()
    mirrored = el.influence_matrix(x, h, ref_length=100.0)
    direct = el.influence_matrix(x, h, ref_length=100.0, x_eval=x)
    assert np.abs(mirrored - direct).max() < 1e-14 * np.abs(direct).max()
    shifted = x + 1e-3                     # not symmetric: every row integrated
    assert np.array_equal(el.influence_matrix(shifted, h, ref_length=100.0),
                          el.influence_matrix(shifted, h, ref_length=100.0, x_eval=shifted))


def test_product_integration_converges_for_a_concentrated_load():
    """A load of width ~a (like the DFT stress) on meshes refined by bisection:
    second-order convergence of the displacement and its chord slope at x = a."""
    h = 1000.0
    w = 0.5
    xe = np.array([-1.0, 0.0, 1.0, 3.0])
    us = []
    for nb in range(4):
        x = bisect(log_mesh(dx0=0.1), nb)
        t = gauss(x, 0.0, w) * (1.0 + 0.5 * np.tanh(x))
        ux, uz = el.displacement(x, 0.3 * t, t, h, x_eval=xe)
        us.append(np.concatenate([ux, uz, [uz[2] - uz[1]]]))
    d = [np.abs(us[i + 1] - us[i]).max() for i in range(3)]
    assert math.log2(d[0] / d[1]) == pytest.approx(2.0, abs=0.15)
    assert math.log2(d[1] / d[2]) == pytest.approx(2.0, abs=0.15)


def test_branches_agree_at_the_switch():
    """Elements of length >= h/10 use antiderivatives, shorter ones quadrature:
    both must give the same matrix when h crosses the threshold."""
    x = np.linspace(-20.0, 20.0, 41)  # spacing 1 -> threshold at h = 10
    m_lo = el.influence_matrix(x, 10.0 * (1 - 1e-13))
    m_hi = el.influence_matrix(x, 10.0 * (1 + 1e-13))
    assert np.abs(m_lo - m_hi).max() < 1e-11 * np.abs(m_lo).max()


def test_softness_gauge_and_targets():
    x = log_mesh()
    n = x.size
    m1 = el.influence_matrix(x, 100.0)
    assert np.allclose(el.influence_matrix(x, 100.0, softness=2.5), 2.5 * m1, rtol=1e-15, atol=0)
    assert np.allclose(el.influence_matrix(x, 100.0, x_eval=x), m1, rtol=0, atol=1e-14)
    # half-space gauge: changing ref_length is a rigid translation (3/2pi) ln(L'/L) F
    t = gauss(x, 1.0, 2.0)
    f = el.node_weights(x) @ t
    _, u1 = el.displacement(x, 0 * t, t, el.HALF_SPACE, ref_length=1.0)
    _, u2 = el.displacement(x, 0 * t, t, el.HALF_SPACE, ref_length=50.0)
    assert np.allclose(u2 - u1, FLAMANT * math.log(50.0) * f, rtol=1e-12)
    # the closed-form half-space functions
    g = el.half_space_green(np.array([-2.0, 3.0]), ref_length=3.0)
    assert np.allclose(g.zz, [-FLAMANT * math.log(2 / 3), 0.0]) and np.all(g.xz == 0)
    with pytest.raises(ValueError, match="x_nodes must be a strictly increasing 1-D array"):
        el.influence_matrix(x[::-1], 10.0)
    with pytest.raises(ValueError, match="ref_length must be positive"):
        el.influence_matrix(x, el.HALF_SPACE, ref_length=0.0)
    assert m1.shape == (2 * n, 2 * n)
