"""Sharp-kink interaction kernel of the DFT model (docs/theory.md section 2).

The pair potential ``phi(r) = -c/r^6`` for ``r >= a`` (zero inside the
hard core, paper eq. 2) is integrated along the contact line (the y axis)
into a two-dimensional kernel ``f``, normalised so that
``int_0^inf r^2 f(r) dr = 1``.  The tilde potentials of the supplement
(section 1, ``phi~_12(r) = rho_1 rho_2 int phi_12(sqrt(r^2 + y^2)) dy``)
are then ``phi~_ab = -A_ab f`` with the tension coefficients of
:func:`tension_coefficients`.

All lengths are in units of the cut-off ``a``; ``f`` is in ``a^-2`` (per
unit area), ``P``, ``Q`` and the half-plane potential ``h`` are
dimensionless (``f`` integrated over an area).

Every function exists twice over one implementation: ``*_scalar`` is a
numba-compiled scalar function (callable from other kernels), the plain
name maps it over a numpy array of any shape.
"""

import math

import numpy as np

from wetsim.kernels.jit import jit

#: ``P_inf = int_0^inf r f(r) dr = 8/(3 pi)``; ``2 pi P_inf = 16/3`` is the
#: potential of the whole plane.
P_INF = 8.0 / (3.0 * math.pi)

#: ``f(0) = 8/(5 pi)``, the kernel inside the hard core at zero distance.
F0 = 8.0 / (5.0 * math.pi)

#: Below this radius ``f`` is summed as a series; above it the closed form
#: loses at most about 20 ulp (4e-15 relative) to the cancellation in its
#: bracket.
_SERIES_RADIUS = 0.6


def _series_coefficients(n_terms):
    """Coefficients ``b_n`` of ``f(r) = sum_n b_n r^(2n)`` for ``r < 1``.

    The bracket ``B(r) = 3 asin r - r sqrt(1-r^2)(3 + 2 r^2)`` of ``f``
    has ``B'(r) = 8 r^4 / sqrt(1 - r^2)``, so with
    ``1/sqrt(1-x) = sum_n binom(2n, n) x^n / 4^n`` one gets
    ``f = B/(pi r^5) = (8/pi) sum_n binom(2n, n) 4^-n r^(2n) / (2n + 5)``.
    """
    b = np.empty(n_terms)
    central = 1.0  # binom(2n, n) / 4^n
    for n in range(n_terms):
        b[n] = 8.0 / math.pi * central / (2 * n + 5)
        central *= (2 * n + 1) / (2 * n + 2)
    return b


# 0.36^40 < 1e-17: the truncated series is exact to rounding for r < 0.6.
_SERIES = _series_coefficients(40)


@jit
def f_scalar(r):
    """Contact-line-integrated kernel ``f(r)`` (docs/theory.md (D1)), ``a^-2``.

    ``f(r) = 3/(2 r^5)`` for ``r >= 1`` and
    ``f(r) = [6 asin r - 2 r sqrt(1-r^2)(3 + 2 r^2)] / (2 pi r^5)`` for
    ``r < 1``, where the hard core cuts the line integral of ``1/r^6`` at
    ``|y| = sqrt(1 - r^2)``.  ``f`` is continuous (``f(1) = 3/2``), bounded
    (``f(0) = 8/(5 pi)``) and even in ``r``; for ``r < 0.6`` it is summed as
    the power series of :func:`_series_coefficients` because the bracket
    cancels to ``O(r^5)``.
    """
    if r >= 1.0:
        return 1.5 / r**5
    if r < _SERIES_RADIUS:
        x = r * r
        total = 0.0
        for n in range(_SERIES.size - 1, -1, -1):
            total = total * x + _SERIES[n]
        return total
    w = math.sqrt((1.0 - r) * (1.0 + r))
    return (6.0 * math.asin(r) - 2.0 * r * w * (3.0 + 2.0 * r * r)) / (
        2.0 * math.pi * r**5
    )


@jit
def q_remainder_scalar(rho):
    """``g(rho) = (Q(rho) - Q(0)) / rho^2`` for ``0 <= rho <= 1``, bounded.

    Closed form of ``Q`` inside the core (derived by writing ``f`` as the
    cut line integral and integrating in polar coordinates of the (r, y)
    plane, see :func:`Q_scalar`):
    ``Q(rho) = rho^2 f(rho)/3 + P_inf sqrt(1 - rho^2)``, so with
    ``1 - sqrt(1-rho^2) = rho^2 / (1 + sqrt(1-rho^2))``
    ``g(rho) = f(rho)/3 - P_inf / (1 + sqrt(1 - rho^2))`` without
    cancellation.  ``g(0) = f(0)/3 - P_inf/2``, ``g(1) = 1/2 - P_inf``.
    """
    w = math.sqrt((1.0 - rho) * (1.0 + rho))
    return f_scalar(rho) / 3.0 - P_INF / (1.0 + w)


@jit
def Q_scalar(rho):
    """``Q(rho) = int_rho^inf s f(s) ds = P_inf - P(rho)`` (docs/theory.md (D4)).

    ``Q(rho) = 1/(2 rho^3)`` for ``rho >= 1`` and
    ``Q(rho) = rho^2 f(rho)/3 + (8/(3 pi)) sqrt(1 - rho^2)`` for
    ``rho < 1``.  Derivation: ``f(s) = (4/pi) int_{s^2+y^2>=1}
    (s^2+y^2)^-3 dy``; in polar coordinates ``(s, y) = R (cos u, sin u)``,
    ``Q(rho) = (4/(3 pi)) int_{-pi/2}^{pi/2} cos u min(1, cos^3 u/rho^3) du``,
    whose ``cos^4 u / rho^3`` part is ``rho^2 f(rho)/3`` and whose
    ``cos u > rho`` part (only for ``rho < 1``) is ``P_inf sqrt(1 - rho^2)``.
    Dimensionless.
    """
    if rho >= 1.0:
        return 0.5 / rho**3
    return P_INF + rho * rho * q_remainder_scalar(rho)


@jit
def P_scalar(rho):
    """``P(rho) = int_0^rho s f(s) ds`` (docs/theory.md (D4)), dimensionless.

    ``P = P_inf - 1/(2 rho^3)`` for ``rho >= 1`` and ``P = -rho^2 g(rho)``
    (:func:`q_remainder_scalar`) inside the core, accurate to rounding for
    all ``rho`` (``P ~ 4 rho^2 / (5 pi)`` at small ``rho``).
    """
    if rho >= 1.0:
        return P_INF - 0.5 / rho**3
    return -rho * rho * q_remainder_scalar(rho)


@jit
def half_plane_scalar(z):
    """Half-plane potential ``h(z) = int_{half-plane} f dA'`` (docs/theory.md (D5)).

    ``z`` is the signed height of the point above the boundary line, in
    ``a``, positive outside the half-plane.  Supplement section 1,
    ``Phi^H_12(z) = 2 int_z^inf r arccos(z/r) phi~_12(r) dr``, with
    ``phi~ = -f``: ``h(z) = 8/3 - 2 z`` for ``0 <= z <= 1``,
    ``h(z) = 2/(3 z^3)`` for ``z >= 1``, and inside (eq. sym1)
    ``h(-z) = 2 h(0) - h(z) = 16/3 - h(z)``.  ``int_0^inf h dz = 2``.
    """
    s = abs(z)
    if s <= 1.0:
        outside = 8.0 / 3.0 - 2.0 * s
    else:
        outside = 2.0 / (3.0 * s**3)
    if z >= 0.0:
        return outside
    return 16.0 / 3.0 - outside


@jit
def _map(kernel, x):
    """``kernel`` (a compiled scalar function) at every entry of the 1-D array ``x``."""
    out = np.empty_like(x)
    for i in range(x.size):
        out[i] = kernel(x[i])
    return out


def _apply(kernel, x):
    """Map a compiled scalar ``kernel`` over ``x``; float in, float out."""
    a = np.asarray(x, dtype=np.float64)
    out = _map(kernel, np.ascontiguousarray(a).ravel()).reshape(a.shape)
    return float(out) if out.ndim == 0 else out


def f(r):
    """Kernel ``f(r)`` of :func:`f_scalar` on an array of distances ``r >= 0`` (a)."""
    return _apply(f_scalar, r)


def P(rho):
    """``P(rho) = int_0^rho s f(s) ds`` of :func:`P_scalar` on an array."""
    return _apply(P_scalar, rho)


def Q(rho):
    """``Q(rho) = P_inf - P(rho)`` of :func:`Q_scalar` on an array."""
    return _apply(Q_scalar, rho)


def half_plane(z):
    """Half-plane potential ``h(z)`` of :func:`half_plane_scalar` (signed ``z``, a)."""
    return _apply(half_plane_scalar, z)


#: Liquid-liquid tension coefficient (``gamma``, the unit of tension).
A_LL = 1.0


def beta(theta_Y):
    """Liquid-solid coefficient ``beta = (1 + cos theta_Y)/2`` (``theta_Y`` in rad).

    Supplement section 1: ``int_0^inf r^2 phi~_LS dr = -(gamma + gamma_SV -
    gamma_SL)/2 = -gamma (1 + cos theta_Y)/2`` (Young:
    ``cos theta_Y = (gamma_SV - gamma_SL)/gamma``).
    """
    return 0.5 * (1.0 + math.cos(theta_Y))


def tension_coefficients(theta_Y, gamma_SV):
    """``(A_LL, A_SS, A_LS)`` with ``phi~_ab = -A_ab f``, in units of ``gamma``.

    Since ``int_0^inf r^2 f dr = 1``, ``A_ab = -int_0^inf r^2 phi~_ab dr``:
    ``A_LL = 1`` (supplement, ``int r^2 phi~_LL = -gamma``),
    ``A_SS = gamma_SV`` (the solid's self-interaction gives its surface
    tension, supplement eq. laplace) and ``A_LS = beta(theta_Y)``.
    """
    return A_LL, float(gamma_SV), beta(theta_Y)
