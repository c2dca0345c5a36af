"""Surface response of an incompressible elastic solid to a line traction.

Geometry and conventions
------------------------
The solid fills ``-h < z < 0`` (a layer bonded to a rigid base at ``z = -h``)
or ``z < 0`` (the half-space, ``h = inf``); ``z`` points up, out of the
solid.  A traction ``(t_x, t_z)`` is the force per unit length of the
undeformed surface applied *to* the solid (``t_z > 0`` pulls the surface
up).  The solid is incompressible with shear modulus ``mu = E/3``.

Units: lengths in the molecular size ``a``; tractions in ``gamma/a``;
displacements in ``a``.  The only material parameter is the softness
``gamma/(E a)``.  The Green's functions below are for ``E = 1`` and a unit
line force: ``u_a(x) = (f_b / E) G_ab(x)``, so they are dimensionless.
``G_ab(x)`` is the displacement component ``a`` at ``x`` due to a unit
force in direction ``b`` at ``x = 0``.

Fourier kernel (``u^(k) = K(k) t^(k) / E``, mode ``exp(i k x)``,
``q = |k| h``, ``D = cosh 2q + 2 q^2 + 1``)::

    K_xx = 3 (sinh 2q + 2q) / (2 |k| D)      K_xz = +3 i sgn(k) q^2 / (|k| D)
    K_zx = -3 i sgn(k) q^2 / (|k| D)         K_zz = 3 (sinh 2q - 2q) / (2 |k| D)

This is docs/theory.md section 3, (E1), with ``mu = E/3``; it was re-derived
independently (stream function and a Chebyshev collocation of the primitive
equations, see ``tests/test_elastic.py``), signs included.  The coupling
means an upward pull draws surface material towards the load.

Symmetries: mirror symmetry makes ``G_xx, G_zz`` even and ``G_xz, G_zx`` odd;
Maxwell-Betti reciprocity gives ``G_ab(x) = G_ba(-x)``, hence
``G_zx(x) = -G_xz(x) = G_xz(-x)``.

Real space
----------
The layer kernels depend on ``x`` only through ``xi = x/h``.  The diagonal
ones are split as ``g(xi) = (3/(4 pi)) E1(xi^2/4) + r(xi)``: the first term
is the exact transform of ``(3/2) erf(s)/s`` (``s = k h``), it carries the
Flamant log singularity ``-(3/(2 pi)) ln|xi|`` and has closed-form first
and second antiderivatives.  The remainder ``r`` is the transform of an even
function, analytic in the strip ``|Im s| < 0.739`` (first zero of ``D``) and
decaying like ``s exp(-2 s)``, so the trapezoidal rule in ``s`` converges
geometrically; ``r`` and its antiderivatives are tabulated once (per process,
about 0.2 s) on ``0 <= xi <= 60`` and interpolated by quintic Hermite
polynomials.  All layer Green's functions decay like ``exp(-0.739 |x|/h)``
and are set to zero beyond ``|x| = 60 h``.  ``G_xz`` is smooth (no
singularity), tabulated the same way.

Half-space: ``G_xx = G_zz = -(3/(2 pi)) ln(|x| / L)``, ``G_xz = G_zx = 0``.

Gauge
-----
The layer needs none: ``u`` is the displacement relative to the rigid base
and vanishes far from the load.  The half-space displacement is defined up
to a rigid translation proportional to the net force; the gauge is set by
``ref_length = L``: a point force gives zero displacement at ``|x| = L``.
Changing ``L`` to ``L'`` adds ``(3/(2 pi)) ln(L'/L) F_a`` to ``u_a`` at every
point (``F_a`` the net force in direction ``a``).  The layer with
``|x| << h`` equals the half-space with ``L = h exp(2 pi c_a / 3)``
(per component, ``c_a`` from :func:`near_field_constants`).

Influence matrix
----------------
The traction is piecewise linear on the nodes (hat functions; the first and
last hats are half hats, the traction is zero outside the nodes).  The
displacement at target ``x_i`` is ``u = softness * M t`` with the exact
integral of each hat against the Green's function:

* elements shorter than ``h/10``: exact log moments plus 8-point Gauss for
  the smooth remainder when the target is within 3 element lengths, 8-point
  Gauss on the full kernel otherwise;
* elements of length ``>= h/10`` (only for the layer): exact formula from the
  first and second antiderivatives of ``g`` (no quadrature at all, valid for
  elements much longer than ``h``).
"""

import functools
import hashlib
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numba import prange

from wetsim.kernels.jit import jit, jit_parallel

__all__ = [
    "HALF_SPACE",
    "MU",
    "Green",
    "fourier_kernel",
    "half_space_green",
    "layer_green",
    "near_field_constants",
    "node_weights",
    "influence_matrix",
    "displacement",
]

HALF_SPACE = math.inf
MU = 1.0 / 3.0  # shear modulus in units of E (incompressible)
FLAMANT = 3.0 / (2.0 * math.pi)  # u_z = -FLAMANT (f/E) ln|x| on the half-space

_EULER = 0.5772156649015329
_LN2 = math.log(2.0)

# trapezoidal rule in s = k h, tabulation in xi = x/h
_DS = 0.04
_SMAX = 24.0
_XIMAX = 60.0
_DXI = 0.02
_LARGE = 0.1  # elements of length >= _LARGE * h use the antiderivative formula
_NEAR = 3.0  # log moments + smooth quadrature when distance <= _NEAR * length
_NGAUSS = 8
# beyond _FAR element lengths the kernel varies little over the element: _NGAUSS_FAR points
# (their error ~ (length / 2 distance)^8, below 1e-10 of the element's integral)
_FAR = 10.0
_NGAUSS_FAR = 4


@dataclass(frozen=True)
class Green:
    """The four components of a Green's tensor (arrays of the same shape)."""

    xx: np.ndarray
    xz: np.ndarray
    zx: np.ndarray
    zz: np.ndarray


def _check_h(h_over_a):
    h = float(h_over_a)
    if not (h > 0.0):
        raise ValueError(f"h_over_a must be positive (or HALF_SPACE), got {h_over_a!r}")
    return h


# ---------------------------------------------------------------------------
# Fourier kernel
# ---------------------------------------------------------------------------


def _sinh_minus(y):
    """sinh(y) - y for y >= 0, without cancellation for small y."""
    y = np.asarray(y, dtype=float)
    out = np.empty_like(y)
    small = y < 1.0
    ys = y[small]
    term = ys**3 / 6.0
    acc = term.copy()
    for n in range(2, 12):  # y^(2n+1)/(2n+1)!, to y^23/23!
        term = term * ys * ys / ((2 * n) * (2 * n + 1))
        acc += term
    out[small] = acc
    yl = np.minimum(y[~small], 700.0)
    out[~small] = np.sinh(yl) - yl
    return out


def _scaled_parts(q):
    """(N_xx, N_zz, N_xz, Dn), all multiplied by 2 exp(-2q), for q >= 0.

    N_xx = sinh 2q + 2q, N_zz = sinh 2q - 2q, N_xz = 2 q^2, Dn = D.
    """
    q = np.asarray(q, dtype=float)
    big = 2.0 * q > 300.0  # exp(-2q) < 1e-130: dropped (avoids underflow)
    e = np.where(big, 0.0, np.exp(-np.minimum(2.0 * q, 300.0)))
    one_m_e2 = np.where(big, 1.0, -np.expm1(-np.minimum(4.0 * q, 600.0)))
    n_xx = one_m_e2 + 4.0 * q * e
    n_zz = np.where(big, one_m_e2 - 4.0 * q * e, 2.0 * e * _sinh_minus(np.where(big, 0.0, 2.0 * q)))
    n_xz = 4.0 * q * q * e
    dn = 1.0 + e * e + 2.0 * e * (2.0 * q * q + 1.0)
    return n_xx, n_zz, n_xz, dn


def fourier_kernel(k, h_over_a):
    """Fourier kernel ``K_ab(k)`` with ``u^_a = sum_b K_ab t^_b`` (E = 1).

    ``k`` in 1/a, result in a (per unit E).  Complex for the off-diagonal
    terms.  At ``k = 0`` the layer gives ``K_xx = 3 h``, ``K_zz = K_xz = 0``;
    the half-space kernel ``3/(2|k|)`` is infinite there.
    """
    h = _check_h(h_over_a)
    k = np.asarray(k, dtype=float)
    ak = np.abs(k)
    sg = np.sign(k)
    if math.isinf(h):
        with np.errstate(divide="ignore"):
            kd = np.where(ak > 0, 1.5 / np.where(ak > 0, ak, 1.0), np.inf)
        z = np.zeros_like(ak, dtype=complex)
        return Green(xx=kd, xz=z, zx=z.copy(), zz=kd.copy())
    q = ak * h
    n_xx, n_zz, n_xz, dn = _scaled_parts(q)
    pos = ak > 0
    inv = 1.0 / np.where(pos, ak, 1.0)
    kxx = np.where(pos, 1.5 * n_xx / dn * inv, 3.0 * h)
    kzz = np.where(pos, 1.5 * n_zz / dn * inv, 0.0)
    kxz = np.where(pos, 1.5 * n_xz / dn * inv, 0.0) * sg
    return Green(xx=kxx, xz=1j * kxz, zx=-1j * kxz, zz=kzz)


# ---------------------------------------------------------------------------
# Tabulation of the smooth parts (once per process)
# ---------------------------------------------------------------------------


#: erf and erfc elementwise (math's: the tabulation needs a few hundred values, and a case's
#: job then imports no scipy.special).
_erf = np.vectorize(math.erf, otypes=[float])
_erfc = np.vectorize(math.erfc, otypes=[float])


def _remainder_spectra(s):
    """R_xx, R_zz (kernel minus (3/2) erf(s)/s) and sigma = 3 s/D, in s = k h."""
    s = np.asarray(s, dtype=float)
    n_xx, n_zz, n_xz, dn = _scaled_parts(s)
    pos = s > 0
    inv = 1.0 / np.where(pos, s, 1.0)
    e = np.exp(-2.0 * s)
    # direct form for s <= 1, difference form (no cancellation) for s > 1
    erf_over = np.where(pos, _erf(s) * inv, 2.0 / math.sqrt(math.pi))
    k_xx = np.where(pos, 1.5 * n_xx / dn * inv, 3.0)
    k_zz = np.where(pos, 1.5 * n_zz / dn * inv, 0.0)
    r_xx_d = k_xx - 1.5 * erf_over
    r_zz_d = k_zz - 1.5 * erf_over
    erfc_term = 1.5 * _erfc(s) * inv
    r_xx_f = -3.0 * inv * e * (1.0 + e - 2.0 * s + 2.0 * s * s) / dn + erfc_term
    r_zz_f = -3.0 * inv * e * (1.0 + e + 2.0 * s + 2.0 * s * s) / dn + erfc_term
    far = s > 1.0
    r_xx = np.where(far, r_xx_f, r_xx_d)
    r_zz = np.where(far, r_zz_f, r_zz_d)
    sigma = np.where(pos, 1.5 * n_xz / dn * inv, 0.0)  # = 3 s / D
    return r_xx, r_zz, sigma


def _spectral_values(xi):
    """Trapezoidal-rule values at xi >= 0 of the 9 tabulated functions and
    their first two derivatives: array (9, 3, len(xi)).

    Order: r_xx, r_zz, g_xz, W1r_xx, W1r_zz, W1_xz, W2r_xx, W2r_zz, W2_xz
    (W1 = first antiderivative from 0, W2 = second).
    """
    xi = np.asarray(xi, dtype=float)
    m = int(round(_SMAX / _DS))
    s = _DS * np.arange(1, m + 1)
    r_xx, r_zz, sig = _remainder_spectra(s)
    r0_xx, r0_zz, _ = _remainder_spectra(np.zeros(1))
    r0_xx, r0_zz = float(r0_xx[0]), float(r0_zz[0])
    c = _DS / math.pi
    arg = np.outer(xi, s)
    cs = np.cos(arg)
    sn = np.sin(arg)
    half = np.sin(0.5 * arg)
    one_m_cos = 2.0 * half * half
    inv_s = 1.0 / s
    out = np.empty((9, 3, xi.size))
    for j, (rr, r0) in enumerate(((r_xx, r0_xx), (r_zz, r0_zz))):
        out[j, 0] = c * (0.5 * r0 + cs @ rr)
        out[j, 1] = c * (-(sn @ (rr * s)))
        out[j, 2] = c * (-(cs @ (rr * s * s)))
        out[3 + j, 0] = c * (0.5 * r0 * xi + sn @ (rr * inv_s))
        out[3 + j, 1] = out[j, 0]
        out[3 + j, 2] = out[j, 1]
        out[6 + j, 0] = c * (0.25 * r0 * xi * xi + one_m_cos @ (rr * inv_s * inv_s))
        out[6 + j, 1] = out[3 + j, 0]
        out[6 + j, 2] = out[j, 0]
    # xz: g = -(1/pi) int_0^inf sigma sin(s xi) ds (odd, smooth)
    out[2, 0] = -c * (sn @ sig)
    out[2, 1] = -c * (cs @ (sig * s))
    out[2, 2] = c * (sn @ (sig * s * s))
    out[5, 0] = -c * (one_m_cos @ (sig * inv_s))
    out[5, 1] = out[2, 0]
    out[5, 2] = out[2, 1]
    out[8, 0] = -c * ((xi[:, None] - sn * inv_s) @ (sig * inv_s))
    out[8, 1] = out[5, 0]
    out[8, 2] = out[2, 0]
    return out


def _quintic_coefficients(f, d, dxi):
    """Per-interval coefficients c0..c5 (in t = (xi - xi_k)/dxi) of the quintic
    Hermite interpolant of values f, first derivatives d[0], second d[1]."""
    f0, f1 = f[:-1], f[1:]
    p0, p1 = d[0][:-1] * dxi, d[0][1:] * dxi
    s0, s1 = d[1][:-1] * dxi**2, d[1][1:] * dxi**2
    c0 = f0
    c1 = p0
    c2 = 0.5 * s0
    # remaining c3, c4, c5 from the conditions at t = 1
    a = f1 - (c0 + c1 + c2)
    b = p1 - (c1 + 2 * c2)
    g = s1 - 2 * c2
    c3 = 10 * a - 4 * b + 0.5 * g
    c4 = -15 * a + 7 * b - g
    c5 = 6 * a - 3 * b + 0.5 * g
    return np.stack([c0, c1, c2, c3, c4, c5], axis=-1)


@functools.lru_cache(maxsize=1)
def _tables():
    """(coef (9, n_int, 6), ext (9, 2)) with ext = value and slope at XIMAX
    (:func:`_computed_tables`), kept on disk beside the compiled kernels: a case's job
    loads them instead of computing them (0.2-0.3 s).  The file's name holds a hash of this
    module's source and numpy's version, so a change of either computes them anew; where
    the folder cannot be written they are computed in every process."""
    key = hashlib.sha256(Path(__file__).read_bytes() + np.__version__.encode()).hexdigest()
    path = Path(__file__).with_name("__pycache__") / f"layer_tables.{key[:16]}.npz"
    try:
        with np.load(path) as stored:
            return stored["coef"], stored["ext"]
    except (OSError, KeyError, ValueError):
        pass
    coef, ext = _computed_tables()
    try:
        path.parent.mkdir(exist_ok=True)
        handle, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        with os.fdopen(handle, "wb") as file:
            np.savez(file, coef=coef, ext=ext)
        os.replace(tmp, path)        # whole or absent, whatever job writes it at once
    except OSError:
        pass
    return coef, ext


def _computed_tables():
    """The quintic Hermite tables of the 9 smooth parts (:func:`_spectral_values`)."""
    n = int(round(_XIMAX / _DXI))
    xi = _DXI * np.arange(n + 1)
    v = _spectral_values(xi)
    coef = np.empty((9, n, 6))
    for j in range(9):
        coef[j] = _quintic_coefficients(v[j, 0], (v[j, 1], v[j, 2]), _DXI)
    ext = np.ascontiguousarray(v[:, :2, -1])
    # beyond XIMAX the kernels are zero: r, g -> 0, W1 -> const, W2 -> linear
    ext[0:3, :] = 0.0
    ext[3:6, 1] = 0.0
    return np.ascontiguousarray(coef), ext


@functools.lru_cache(maxsize=2)
def _gauss(points=_NGAUSS):
    t, w = np.polynomial.legendre.leggauss(points)
    return 0.5 * (t + 1.0), 0.5 * w


# ---------------------------------------------------------------------------
# Compiled scalar kernels
# ---------------------------------------------------------------------------


@jit
def _ein_series(y):
    """Ein(y) = int_0^y (1 - exp(-t))/t dt by its power series (0 <= y < 2)."""
    a = y
    acc = y
    n = 1
    while True:
        a = -a * y / (n + 1)
        n += 1
        term = a / n
        acc += term
        if abs(term) <= 1e-17 * abs(acc) or n > 60:
            break
    return acc


@jit
def _e1_fraction(y):
    """E1(y) by its continued fraction, evaluated backwards (2 <= y <= 45)."""
    depth = 40 if y < 5.0 else 20
    f = y + 2.0 * depth + 1.0
    for n in range(depth, 0, -1):
        f = y + 2.0 * n - 1.0 - n * n / f
    return math.exp(-y) / f


@jit
def _ein(y):
    """Ein(y) = E1(y) + ln y + euler (entire), y >= 0."""
    if y < 2.0:
        return _ein_series(y)
    if y > 45.0:
        return math.log(y) + _EULER
    return _e1_fraction(y) + math.log(y) + _EULER


@jit
def _e1(y):
    """Exponential integral E1(y), y > 0 (set to 0 beyond y = 45, E1 < 6e-22)."""
    if y < 2.0:
        return _ein_series(y) - math.log(y) - _EULER
    if y > 45.0:
        return 0.0
    return _e1_fraction(y)


@jit
def _tab(coef, j, xa):
    """Tabulated function j at 0 <= xa <= XIMAX (Horner)."""
    kf = xa / _DXI
    k = int(kf)
    nint = coef.shape[1]
    if k >= nint:
        k = nint - 1
    t = kf - k
    c = coef[j, k]
    return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))))


@jit
def _layer_g(coef, xi):
    """(g_xx, g_zz, g_xz) of the layer at xi = x/h, xi != 0."""
    xa = abs(xi)
    y = 0.25 * xa * xa
    tpart = (0.75 / math.pi) * _e1(y)
    if xa >= _XIMAX:
        return tpart, tpart, 0.0
    sg = 1.0 if xi > 0 else -1.0
    return (
        tpart + _tab(coef, 0, xa),
        tpart + _tab(coef, 1, xa),
        sg * _tab(coef, 2, xa),
    )


@jit
def _layer_s(coef, xi):
    """Smooth parts (g_aa + (3/2pi) ln|xi|, aa = xx, zz) at xi (any, incl. 0)."""
    xa = abs(xi)
    y = 0.25 * xa * xa
    tpart = (0.75 / math.pi) * (_ein(y) - _EULER + 2.0 * _LN2)
    if xa >= _XIMAX:
        return tpart, tpart
    return tpart + _tab(coef, 0, xa), tpart + _tab(coef, 1, xa)


@jit
def _layer_w(coef, ext, xi):
    """First and second antiderivatives (from 0) of g_xx, g_zz, g_xz at xi."""
    xa = abs(xi)
    sg = 1.0 if xi > 0 else -1.0
    y = 0.25 * xa * xa
    c = 0.75 / math.pi
    if xa > 0.0:
        e1 = _e1(y)
        ex = math.exp(-y) if y < 700.0 else 0.0
        w1t = c * (xa * e1 + 2.0 * math.sqrt(math.pi) * math.erf(0.5 * xa))
        w2t = c * (0.5 * xa * xa * e1 + 2.0 * ex
                   + 2.0 * math.sqrt(math.pi) * xa * math.erf(0.5 * xa) - 2.0)
    else:
        w1t = 0.0
        w2t = 0.0
    if xa < _XIMAX:
        w1 = (_tab(coef, 3, xa), _tab(coef, 4, xa), _tab(coef, 5, xa))
        w2 = (_tab(coef, 6, xa), _tab(coef, 7, xa), _tab(coef, 8, xa))
    else:
        dx = xa - _XIMAX
        w1 = (ext[3, 0], ext[4, 0], ext[5, 0])
        w2 = (ext[6, 0] + ext[6, 1] * dx, ext[7, 0] + ext[7, 1] * dx,
              ext[8, 0] + ext[8, 1] * dx)
    # parity: W1 odd, W2 even for xx, zz; W1 even, W2 odd for xz
    return (sg * (w1t + w1[0]), sg * (w1t + w1[1]), w1[2],
            w2t + w2[0], w2t + w2[1], sg * w2[2])


@jit
def _log_moments(tau):
    """(J0 - J1, J1) with J0 = int_0^1 ln|tau - t| dt, J1 = int_0^1 t ln|tau - t| dt."""
    u1 = tau
    u0 = tau - 1.0
    f1 = u1 * math.log(abs(u1)) - u1 if u1 != 0.0 else 0.0
    f0 = u0 * math.log(abs(u0)) - u0 if u0 != 0.0 else 0.0
    h1 = 0.5 * u1 * u1 * math.log(abs(u1)) - 0.25 * u1 * u1 if u1 != 0.0 else 0.0
    h0 = 0.5 * u0 * u0 * math.log(abs(u0)) - 0.25 * u0 * u0 if u0 != 0.0 else 0.0
    j0 = f1 - f0
    j1 = tau * j0 - (h1 - h0)
    return j0 - j1, j1


@jit_parallel
def _assemble(xt, xn, h, half, log_ref, coef, ext, gt, gw, gt_far, gw_far):
    """Influence matrix (2M, 2N) for unit softness; see module docstring.  Gauss rules: ``gt,
    gw`` within ``_FAR`` element lengths of the target, ``gt_far, gw_far`` beyond."""
    m = xt.size
    n = xn.size
    out = np.zeros((2 * m, 2 * n))
    inv_h = 0.0 if half else 1.0 / h
    log_h = 0.0 if half else math.log(h)
    kf = 3.0 / (2.0 * math.pi)
    for i in prange(m):
        xi_t = xt[i]
        for e in range(n - 1):
            xl = xn[e]
            xr = xn[e + 1]
            dl = xr - xl
            a_xx0 = 0.0
            a_xx1 = 0.0
            a_zz0 = 0.0
            a_zz1 = 0.0
            a_xz0 = 0.0
            a_xz1 = 0.0
            if (not half) and dl >= _LARGE * h:
                # exact: antiderivatives of the kernel, y = x_i - x'
                b = xi_t - xl
                a = xi_t - xr
                wb = _layer_w(coef, ext, b * inv_h)
                wa = _layer_w(coef, ext, a * inv_h)
                for c in range(3):
                    p1b = h * wb[c]
                    p1a = h * wa[c]
                    d2 = h * h * (wb[3 + c] - wa[3 + c]) / dl
                    i0 = p1b - d2
                    i1 = d2 - p1a
                    if c == 0:
                        a_xx0 = i0
                        a_xx1 = i1
                    elif c == 1:
                        a_zz0 = i0
                        a_zz1 = i1
                    else:
                        a_xz0 = i0
                        a_xz1 = i1
            else:
                dist = max(xl - xi_t, xi_t - xr, 0.0)
                near = dist <= _NEAR * dl
                if near:
                    # -(3/2pi) int ln|x_i - x'| (shape) dx', x' = xl + dl t
                    mom0, mom1 = _log_moments((xi_t - xl) / dl)
                    half_log = 0.5 * math.log(dl)
                    a_xx0 = -kf * dl * (half_log + mom0)
                    a_xx1 = -kf * dl * (half_log + mom1)
                    a_zz0 = a_xx0
                    a_zz1 = a_xx1
                qt, qw = (gt_far, gw_far) if dist > _FAR * dl else (gt, gw)
                for q in range(qt.size):
                    t = qt[q]
                    w = qw[q] * dl
                    y = xi_t - (xl + dl * t)
                    if half:
                        if near:
                            gxx = kf * log_ref
                        else:
                            gxx = -kf * (math.log(abs(y)) - log_ref)
                        gzz = gxx
                        gxz = 0.0
                    else:
                        if near:
                            sxx, szz = _layer_s(coef, y * inv_h)
                            gxx = sxx + kf * log_h
                            gzz = szz + kf * log_h
                            xa = abs(y) * inv_h
                            if xa < _XIMAX:
                                gxz = _tab(coef, 2, xa) * (1.0 if y > 0 else -1.0)
                            else:
                                gxz = 0.0
                        else:
                            gxx, gzz, gxz = _layer_g(coef, y * inv_h)
                    w0 = w * (1.0 - t)
                    w1 = w * t
                    a_xx0 += w0 * gxx
                    a_xx1 += w1 * gxx
                    a_zz0 += w0 * gzz
                    a_zz1 += w1 * gzz
                    a_xz0 += w0 * gxz
                    a_xz1 += w1 * gxz
            out[i, e] += a_xx0
            out[i, e + 1] += a_xx1
            out[m + i, n + e] += a_zz0
            out[m + i, n + e + 1] += a_zz1
            out[i, n + e] += a_xz0
            out[i, n + e + 1] += a_xz1
            out[m + i, e] -= a_xz0
            out[m + i, e + 1] -= a_xz1
    return out


@jit_parallel
def _green_points(x, h, coef):
    n = x.size
    out = np.empty((3, n))
    for i in prange(n):
        if x[i] == 0.0:
            out[0, i] = np.inf
            out[1, i] = np.inf
            out[2, i] = 0.0
        else:
            gxx, gzz, gxz = _layer_g(coef, x[i] / h)
            out[0, i] = gxx
            out[1, i] = gzz
            out[2, i] = gxz
    return out


# ---------------------------------------------------------------------------
# Public API
# ---------------------------------------------------------------------------


def half_space_green(x, ref_length=1.0):
    """Closed-form half-space Green's functions (E = 1, unit line force).

    ``G_xx = G_zz = -(3/(2 pi)) ln(|x|/ref_length)``, ``G_xz = G_zx = 0``
    (incompressible: no normal-tangential coupling).  ``+inf`` at ``x = 0``.
    """
    x = np.abs(np.asarray(x, dtype=float))
    pos = x > 0
    g = np.where(pos, -FLAMANT * np.log(np.where(pos, x, 1.0) / ref_length), np.inf)
    z = np.zeros_like(g)
    return Green(xx=g, xz=z, zx=z.copy(), zz=g.copy())


def layer_green(x, h_over_a, ref_length=1.0):
    """Real-space surface Green's functions of the bonded layer (E = 1).

    ``x`` (in a, any shape), ``h_over_a`` the thickness (``HALF_SPACE`` for
    the half-space, which then uses ``ref_length``).  ``G_ab(x)`` is the
    displacement ``u_a`` at ``x`` (in a) for a unit line force (in E a) in
    direction ``b`` at 0.  Accuracy about 1e-13 absolute.
    """
    h = _check_h(h_over_a)
    if math.isinf(h):
        return half_space_green(x, ref_length)
    xa = np.asarray(x, dtype=float)
    coef, _ = _tables()
    v = _green_points(np.ascontiguousarray(xa.ravel()), h, coef)
    shp = xa.shape
    gxz = v[2].reshape(shp)
    return Green(xx=v[0].reshape(shp), xz=gxz, zx=-gxz, zz=v[1].reshape(shp))


def near_field_constants():
    """``(c_xx, c_zz)`` with ``G_aa(x; h) = -(3/(2pi)) ln(|x|/h) + c_aa + O((x/h)^2)``."""
    coef, _ = _tables()
    base = 0.75 / math.pi * (2.0 * _LN2 - _EULER)
    return base + float(coef[0, 0, 0]), base + float(coef[1, 0, 0])


def node_weights(x_nodes):
    """Integrals of the hat functions (half hats at the ends): ``F = w @ t``."""
    x = np.asarray(x_nodes, dtype=float)
    d = np.diff(x)
    w = np.zeros_like(x)
    w[:-1] += 0.5 * d
    w[1:] += 0.5 * d
    return w


def influence_matrix(x_nodes, h_over_a, softness=1.0, *, ref_length=1.0, x_eval=None):
    """Dense influence matrix of the surface displacement.

    ``x_nodes``: strictly increasing nodes (in a) carrying the piecewise-
    linear traction; ``x_eval``: target points (default: the nodes).
    Returns ``M`` of shape ``(2 M, 2 N)`` such that
    ``[u_x; u_z] = M @ [t_x; t_z]`` (u in a at the targets, t in gamma/a at
    the nodes), i.e. blocks ``[[xx, xz], [zx, zz]]``, scaled by
    ``softness = gamma/(E a)``.  ``h_over_a = HALF_SPACE`` uses the gauge
    ``ref_length`` (see module docstring).  Nodes symmetric about the middle one (and no
    ``x_eval``): only the rows from the middle on are integrated, the others are their
    mirror images (:func:`_mirrored`).
    """
    h = _check_h(h_over_a)
    xn = np.ascontiguousarray(np.asarray(x_nodes, dtype=float))
    if xn.ndim != 1 or xn.size < 2 or not np.all(np.diff(xn) > 0):
        raise ValueError("x_nodes must be a strictly increasing 1-D array of >= 2 nodes")
    xt = xn if x_eval is None else np.ascontiguousarray(np.asarray(x_eval, dtype=float).ravel())
    coef, ext = _tables()
    half = math.isinf(h)
    if half and not ref_length > 0:
        raise ValueError("ref_length must be positive")
    args = (1.0 if half else h, half, math.log(ref_length), coef, ext, *_gauss(),
            *_gauss(_NGAUSS_FAR))
    if x_eval is None and xn.size % 2 == 1 and np.array_equal(xn, -xn[::-1]):
        m = _mirrored(_assemble(xn[xn.size // 2:], xn, *args))
    else:
        m = _assemble(xt, xn, *args)
    if softness != 1.0:
        m *= softness
    return m


def _mirrored(upper):
    """The influence matrix on nodes symmetric about the middle one, ``x_{N-1-i} = -x_i``,
    from its rows at the middle node and beyond, ``upper`` (2 (N+1)/2, 2 N): the mirror
    takes target ``i`` to ``N-1-i`` and hat ``j`` to ``N-1-j``, under which ``G_xx``,
    ``G_zz`` are even and ``G_xz``, ``G_zx`` odd (module docstring)."""
    m, n = upper.shape[0] // 2, upper.shape[1] // 2
    blocks = upper.reshape(2, m, 2, n)
    sign = np.array([[1.0, -1.0], [-1.0, 1.0]])[:, None, :, None]
    lower = sign * blocks[:, :0:-1, :, ::-1]
    return np.concatenate([lower, blocks], axis=1).reshape(2 * n, 2 * n)


def displacement(x_nodes, t_x, t_z, h_over_a, softness=1.0, *, ref_length=1.0,
                 matrix=None, x_eval=None):
    """Surface displacement ``(u_x, u_z)`` (in a) for nodal tractions (gamma/a).

    Pass ``matrix`` (from :func:`influence_matrix`, already scaled by its
    softness) to reuse it; otherwise it is built.
    """
    tx = np.asarray(t_x, dtype=float)
    tz = np.asarray(t_z, dtype=float)
    if matrix is None:
        matrix = influence_matrix(x_nodes, h_over_a, softness,
                                  ref_length=ref_length, x_eval=x_eval)
    u = matrix @ np.concatenate([tx, tz])
    m = u.size // 2
    return u[:m], u[m:]
