"""Plain NumPy reference for the domain integral and the interface residual (no numba).

Computes the same quantity as :func:`wetsim.domain.domain_integral` with the
same algorithm and Gauss order, written from the mathematics of the
:mod:`wetsim.domain` and :mod:`wetsim.potentials` docstrings, as whole-array
operations over every (target, segment) pair at once:

    I_D(r) = P_inf Omega_1(r) - sum_outer d/2 int rho^-5 dt - sum_inner d int g(rho) dt,

with, on each segment seen from the target, ``r' - r = t tau + d n``, the
parameter range ``[ta, tb]`` cut at ``|t| = t1 = sqrt(1 - d^2)``:

* outer pieces (``|t| >= t1``): the angle they subtend at the target (added
  to the arc at infinity gives ``Omega_1``) and the closed-form tail
  ``int_t^inf rho^-5 ds = (2 rho + t) / (3 rho^3 (rho + t)^2)``;
* the inner piece (``|t| < t1``): Gauss-Legendre of order
  :data:`GAUSS_ORDER` in ``theta`` with ``t = t1 sin(theta)``, integrand
  ``g(rho) = f(rho)/3 - P_inf / (1 + sqrt(1 - rho^2))``.

Only the inner pieces that exist (``|d| < 1`` and an overlap with the
chord) are sent to the quadrature, as one compressed array.

This module exists to time the compiled kernels against an honest
vectorised baseline and to cross-check them; it is not part of wetsim.
"""

import math

import numpy as np

#: Same order as ``wetsim.domain.GAUSS_ORDER`` (checked by the benchmark).
GAUSS_ORDER = 16
GL_NODES, GL_WEIGHTS = np.polynomial.legendre.leggauss(GAUSS_ORDER)

#: ``P_inf = int_0^inf r f(r) dr``.
P_INF = 8.0 / (3.0 * math.pi)

#: The kernel is summed as its power series below this radius (the
#: closed-form bracket cancels to O(r^5) at small r).
SERIES_RADIUS = 0.6
N_SERIES = 40

#: I_L on a flat stretch of the liquid boundary (pi P_inf).
FLAT_POTENTIAL = 8.0 / 3.0


def _kernel_series_coefficients(n_terms=N_SERIES):
    """``c_n`` with ``f(r) = sum_n c_n r^(2n)``: ``c_n = (8/pi) C(2n, n) 4^-n / (2n + 5)``."""
    n = np.arange(n_terms)
    # C(2n, n) / 4^n = prod_{k<n} (2k + 1)/(2k + 2)
    ratios = np.concatenate([[1.0], np.cumprod((2.0 * n[:-1] + 1.0) / (2.0 * n[:-1] + 2.0))])
    return 8.0 / math.pi * ratios / (2.0 * n + 5.0)


_COEFFS = _kernel_series_coefficients()


def kernel_f(r):
    """Sharp-kink kernel ``f(r)`` on an array of ``r in [0, 1]`` (the inner pieces need no more)."""
    r = np.asarray(r, dtype=np.float64)
    out = np.empty_like(r)
    small = r < SERIES_RADIUS
    x = r[small] ** 2
    acc = np.zeros_like(x)
    for c in _COEFFS[::-1]:
        acc = acc * x + c
    out[small] = acc
    big = ~small
    rb = r[big]
    w = np.sqrt((1.0 - rb) * (1.0 + rb))
    out[big] = (6.0 * np.arcsin(rb) - 2.0 * rb * w * (3.0 + 2.0 * rb * rb)) / (
        2.0 * math.pi * rb**5
    )
    return out


def remainder_g(rho):
    """``g(rho) = (Q(rho) - P_inf) / rho^2 = f/3 - P_inf / (1 + sqrt(1 - rho^2))``, ``rho <= 1``."""
    return kernel_f(rho) / 3.0 - P_INF / (1.0 + np.sqrt((1.0 - rho) * (1.0 + rho)))


def segments(boundary):
    """Start points, unit tangents and ``[s_lo, s_hi]`` of the N+1 straight pieces.

    Piece 0 is the incoming ray (traversed toward ``vertices[0]``, so its
    tangent is ``-dir_in`` and its range ``(-inf, 0]``), pieces 1..N-1 the
    edges, piece N the outgoing ray ``[0, inf)``.
    """
    v = np.asarray(boundary.vertices, dtype=np.float64)
    dir_in = np.asarray(boundary.dir_in, dtype=np.float64)
    dir_out = np.asarray(boundary.dir_out, dtype=np.float64)
    edge = v[1:] - v[:-1]
    length = np.sqrt((edge**2).sum(axis=1))
    origin = np.vstack([v[0], v[:-1], v[-1]])
    tangent = np.vstack([-dir_in, edge / length[:, None], dir_out])
    s_lo = np.concatenate([[-np.inf], np.zeros_like(length), [0.0]])
    s_hi = np.concatenate([[0.0], length, [np.inf]])
    return origin, tangent, s_lo, s_hi


def arc_at_infinity(boundary):
    """Counter-clockwise angle in (0, 2 pi) from ``dir_out`` to ``dir_in``."""
    a = math.atan2(boundary.dir_out[1], boundary.dir_out[0])
    b = math.atan2(boundary.dir_in[1], boundary.dir_in[0])
    return (b - a) % (2.0 * math.pi) or 2.0 * math.pi


def _subtended(d, lo, hi):
    """Angle subtended at the target by ``t in [lo, hi]`` (``lo, hi`` of one sign, may be infinite).

    The ends are ``lo tau + d n`` and ``hi tau + d n``; since ``n`` is
    the right normal of ``tau`` the counter-clockwise angle is
    ``atan2(d (hi - lo), lo hi + d^2)``; an infinite end is replaced by its
    direction (``hi -> +inf``: ``atan2(d, lo)``; ``lo -> -inf``: ``atan2(d, -hi)``).
    """
    lo_inf = np.isneginf(lo)
    hi_inf = np.isposinf(hi)
    lo_f = np.where(lo_inf, 0.0, lo)
    hi_f = np.where(hi_inf, 0.0, hi)
    y = np.where(lo_inf | hi_inf, d, d * (hi_f - lo_f))
    x = np.where(hi_inf, lo_f, np.where(lo_inf, -hi_f, lo_f * hi_f + d * d))
    return np.arctan2(y, x)


def _tail(d, t):
    """``int_t^inf (d^2 + s^2)^(-5/2) ds`` for ``t >= 0`` (0 for ``t = inf``)."""
    finite = np.isfinite(t)
    tf = np.where(finite, t, 1.0)  # placeholder, masked below
    rho = np.sqrt(d * d + tf * tf)
    value = (2.0 * rho + tf) / (3.0 * rho**3 * (rho + tf) ** 2)
    return np.where(finite, value, 0.0)


def domain_integral(boundary, targets, gauss=(GL_NODES, GL_WEIGHTS)):
    """``I_D`` at ``targets`` (M, 2): same quantity as ``wetsim.domain.domain_integral``."""
    nodes, weights = gauss
    targets = np.asarray(targets, dtype=np.float64).reshape(-1, 2)
    origin, tangent, s_lo, s_hi = segments(boundary)

    # (M, S) local coordinates: offset = origin - target = t0 tau + d n, n = (tz, -tx)
    off_x = origin[None, :, 0] - targets[:, None, 0]
    off_z = origin[None, :, 1] - targets[:, None, 1]
    tx, tz = tangent[None, :, 0], tangent[None, :, 1]
    t0 = off_x * tx + off_z * tz
    d = off_x * tz - off_z * tx
    ta = t0 + s_lo[None, :]
    tb = t0 + s_hi[None, :]

    inside = np.abs(d) < 1.0
    t1 = np.where(inside, np.sqrt(np.clip((1.0 - d) * (1.0 + d), 0.0, None)), 0.0)

    omega = np.full(targets.shape[0], arc_at_infinity(boundary))
    integral = np.zeros(targets.shape[0])

    # outer pieces: t <= -t1 and t >= t1 (each of one sign)
    for has, lo, hi, mirrored in (
        (ta < -t1, ta, np.minimum(tb, -t1), True),
        (tb > t1, np.maximum(ta, t1), tb, False),
    ):
        lo_m, hi_m, d_m = lo[has], hi[has], d[has]
        angle = _subtended(d_m, lo_m, hi_m)
        # int_lo^hi rho^-5 as a difference of tails (the negative side mirrored to t >= 0)
        if mirrored:
            moment = _tail(d_m, -hi_m) - _tail(d_m, -lo_m)
        else:
            moment = _tail(d_m, lo_m) - _tail(d_m, hi_m)
        rows = np.nonzero(has)[0]
        omega += np.bincount(rows, weights=angle, minlength=targets.shape[0])
        integral += np.bincount(rows, weights=0.5 * d_m * moment, minlength=targets.shape[0])

    # inner pieces, |t| < t1, Gauss-Legendre in theta with t = t1 sin(theta)
    na = np.maximum(ta, -t1)
    nb = np.minimum(tb, t1)
    has = inside & (na < nb)
    rows = np.nonzero(has)[0]
    d_m, r_m = d[has], t1[has]
    th_a = np.arcsin(np.clip(na[has] / r_m, -1.0, 1.0))
    th_b = np.arcsin(np.clip(nb[has] / r_m, -1.0, 1.0))
    half = 0.5 * (th_b - th_a)
    theta = 0.5 * (th_b + th_a)[:, None] + half[:, None] * nodes[None, :]   # (K, G)
    t = r_m[:, None] * np.sin(theta)
    rho = np.minimum(np.sqrt(d_m[:, None] ** 2 + t * t), 1.0)
    quad = half * ((remainder_g(rho) * np.cos(theta)) @ weights) * r_m
    integral += np.bincount(rows, weights=d_m * quad, minlength=targets.shape[0])

    return P_INF * omega - integral


def interface_nodes(problem, angles):
    """Interface nodes from the segment directions ``angles[:-1]`` (contact line first)."""
    steps = problem.steps[:, None] * np.column_stack([np.cos(angles[:-1]), np.sin(angles[:-1])])
    return problem.solid.contact_line + np.vstack([np.zeros((1, 2)), np.cumsum(steps, axis=0)])


def residual(problem, angles):
    """``I_L + beta I_S - 8/3 + dp`` at the interface nodes of a ``LiquidInterface``."""
    angles = np.asarray(angles, dtype=np.float64)
    lv = interface_nodes(problem, angles)
    far = np.array([math.cos(angles[-1]), math.sin(angles[-1])])
    liquid = problem.solid.liquid_boundary(lv, far)
    solid = problem.solid.boundary()
    return (domain_integral(liquid, lv) + problem.beta * domain_integral(solid, lv)
            - FLAT_POTENTIAL + problem.dp)
