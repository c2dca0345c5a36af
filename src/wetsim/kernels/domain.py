"""Integrals of the kernel ``f`` over unbounded polygonal domains (docs/theory.md section 2).

For a domain ``D`` the potential is ``I_D(r) = int_D f(|r - r'|) dA'``
(dimensionless; ``Phi_ab(r) = -A_ab I_a(r)``, paper eq. 2).  With
``Q = P_inf - P`` (:mod:`wetsim.kernels.potentials`) the boundary form of
docs/theory.md section 2.2, (D6), is

    I_D(r) = P_inf Omega_D(r) - oint_dD Q(rho) (r' - r).n' / rho^2 ds',
    rho = |r' - r|.

Boundary representation (lengths in the cut-off ``a``): a polyline of
``N >= 1`` vertices, an incoming ray ``{vertices[0] + s dir_in, s >= 0}``
and an outgoing ray ``{vertices[-1] + s dir_out, s >= 0}``.  Traversed
in -> polyline -> out the domain lies on the LEFT, so the outward normal of
a piece with unit tangent ``(tx, tz)`` is ``n = (tz, -tx)``.  The lower
half-plane ``z < 0`` is ``vertices [[0, 0]], dir_in (1, 0), dir_out
(-1, 0)``; a wedge of interior angle ``alpha`` with apex at the origin is
``dir_out = (cos b, sin b)``, ``dir_in = (cos(b + alpha), sin(b + alpha))``.

The boundary is cut into ``N + 1`` straight segments: segment 0 the incoming
ray, segment ``j`` (``1 <= j <= N-1``) the edge from ``vertices[j-1]`` to
``vertices[j]``, segment ``N`` the outgoing ray.  On a segment, seen from a
target ``r``, ``r' - r = t tau + d n``: ``t`` runs along the traversal
direction ``tau`` and ``d = (r' - r).n`` is constant, positive when ``r``
lies on the inner side of the segment's line.

**Evaluation (exact rearrangement of the boundary form).**  On each segment
split ``t`` at the unit circle, ``|t| = t1 = sqrt(1 - d^2)``.

* Outside the circle ``Q = 1/(2 rho^3)``: the integrand is
  ``d/(2 rho^5)``, integrated in closed form through the tail
  ``int_t^inf rho^-5 dt = (2 rho + t) / (3 rho^3 (rho + t)^2)``
  (``t >= 0``, free of the cancellation ``1 - t/rho``).
* Inside, ``Q = P_inf + rho^2 g(rho)`` (``g`` bounded,
  :func:`wetsim.kernels.potentials.q_remainder_scalar`): the ``P_inf`` part is the
  Lorentzian ``d/(d^2 + t^2)``, whose integral is the angle the inner piece
  subtends at ``r``; the remainder ``d int g dt`` is smooth and goes to
  Gauss-Legendre in ``t = t1 sin(theta)`` (fewer nodes on shorter pieces,
  :data:`GAUSS_ORDER_BY_HALF_WIDTH`), which makes the square-root
  behaviour of ``f`` and ``g`` at ``rho = 1`` analytic.
* ``Omega_D`` minus the angles of all inner pieces is ``Omega_1(r)``, the
  angle ``D`` occupies on the unit circle around ``r``, equal to the angle
  of the arc at infinity plus the angles subtended by the outer pieces
  (winding argument on ``D`` minus the unit disc).  Hence

      I_D(r) = P_inf Omega_1(r) - sum_outer d/2 int rho^-5 dt
                                - sum_inner d int g(rho) dt,

  with no Lorentzian and no ``Omega_D`` left: the result is continuous in
  ``r`` across the boundary and exact at vertices (the corner angle is
  implicit), with no tolerance on "being on the boundary".  The angles of a
  run of consecutive edges farther than a from the target telescope
  (:func:`_integral_at`): two arctangents per run, not one per edge.

Derivatives (``f`` is bounded, so ``I_D`` is C^1 across the boundary):
``grad_r I_D = -oint f(rho) n' ds'`` and, for an outward boundary
displacement ``delta_n(s)`` at fixed ``r``, ``delta I_D = oint f(rho)
delta_n ds'``; turning the outgoing ray about its vertex is the displacement
``-s dphi`` (:func:`ray_turn_derivative`, docs/theory.md (D9a)).
"""

import math
from dataclasses import dataclass

import numba
import numpy as np

from wetsim.kernels.jit import jit, jit_parallel
from wetsim.kernels.potentials import P_INF, f_scalar, q_remainder_scalar

#: Largest Gauss-Legendre order of the inner-piece integrals (``rho < 1``).  The
#: integrand is analytic in ``theta``: on a 220-vertex curved boundary with
#: targets on and near it, ``I_D`` agrees with order 64 to 3e-8 (order 8),
#: 3e-12 (12), 9e-16 (16); the gradient to 6e-7, 5e-11, 2e-15.
GAUSS_ORDER = 16
#: Order of the inner-piece rule by the half-width of the piece in ``theta``: a short
#: piece needs fewer nodes.  Over 60000 random pieces the largest absolute error of
#: ``int g dt`` against order 40 is 1e-17 (order 4 up to 0.02), 6e-17 (6, 0.1), 7e-17
#: (8, 0.2), 2e-16 (10, 0.5), 4e-16 (12, 0.8) and 2e-15 (16, up to pi/2), as with order 16
#: everywhere (tests/test_domain.py checks the moments of f too).
GAUSS_ORDER_BY_HALF_WIDTH = ((0.02, 4), (0.1, 6), (0.2, 8), (0.5, 10), (0.8, 12),
                             (math.inf, GAUSS_ORDER))


def gauss_rules(orders_by_half_width):
    """``(nodes, weights, half_widths, orders)`` of Gauss-Legendre rules on [-1, 1]: row k
    (zero-padded) is the rule of ``orders[k]`` nodes for pieces of half-width (in theta)
    up to ``half_widths[k]``; the last half-width must be ``inf``."""
    widths = np.array([w for w, _ in orders_by_half_width], dtype=np.float64)
    orders = np.array([n for _, n in orders_by_half_width], dtype=np.int64)
    if widths[-1] != math.inf:
        raise ValueError("the last half-width of the Gauss-Legendre rules must be inf")
    nodes = np.zeros((len(orders), max(1, orders.max())))
    weights = np.zeros_like(nodes)
    for k, n in enumerate(orders):
        if n:
            nodes[k, :n], weights[k, :n] = np.polynomial.legendre.leggauss(n)
    return nodes, weights, widths, orders


_RULES = gauss_rules(GAUSS_ORDER_BY_HALF_WIDTH)

#: A target is on the boundary (for :func:`solid_angle`) within this
#: fraction of the local edge length (a ray takes its adjacent edge's
#: length, 1 a for the rays of a one-vertex boundary).
ON_BOUNDARY_RTOL = 1e-12


#: ``int_0^inf f(r) dr`` (5/8 inside the core, 3/8 beyond, where f = 3/(2 r^5)).
KERNEL_LINE_INTEGRAL = 1.0


def menger_curvature(before, node, after):
    """Discrete curvature through three points (arrays (M, 2)); > 0 for a solid bump.

    ``kappa = -2 (a x b) / (|a| |b| |a + b|)`` with ``a = node - before``,
    ``b = after - node``, for a surface walked towards +x with the solid
    below: a ridge top (turning clockwise) has kappa > 0.
    """
    a = node - before
    b = after - node
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return -2.0 * cross / (np.hypot(*a.T) * np.hypot(*b.T) * np.hypot(*(a + b).T))


def vertex_deficit(before, node, after):
    """``kappa h^2 / 6``: how much less the potential of a domain is at the vertex
    ``node`` of its polygonal boundary than at a point of the smooth curve that the
    polygon samples (docs/theory.md (D16)); arrays (M, 2).

    Each chord cuts the sagitta ``kappa (s - s_k)(s_(k+1) - s) / 2`` off the domain on
    its convex side; seen from a vertex within a few a, the missing strip weighs
    ``f(|s|)`` times its mean depth ``kappa h^2 / 12``, and ``int f ds`` over the whole
    line is ``2 KERNEL_LINE_INTEGRAL``.  ``kappa`` is the Menger curvature
    (:func:`menger_curvature`: > 0 where the domain, below a boundary
    walked towards +x, bulges), ``h^2`` the mean of the two segments' squared lengths.
    """
    h2 = 0.5 * (np.sum((node - before) ** 2, axis=1) + np.sum((after - node) ** 2, axis=1))
    return (2.0 * KERNEL_LINE_INTEGRAL / 12.0) * h2 * menger_curvature(before, node, after)


@dataclass(frozen=True, eq=False)
class Boundary:
    """Open boundary of an unbounded domain: ray in, polyline, ray out.

    ``vertices`` (N, 2) float64 (x, z) in ``a``, N >= 1, consecutive
    vertices distinct; ``dir_in`` unit vector, the incoming ray is
    ``{vertices[0] + s dir_in, s >= 0}`` (the direction it comes FROM);
    ``dir_out`` unit vector, the outgoing ray ``{vertices[-1] + s dir_out}``.
    The domain lies on the left of the traversal in -> polyline -> out.
    ``dir_in == dir_out`` (parallel rays, ambiguous arc at infinity) is
    rejected.
    """

    vertices: np.ndarray
    dir_in: np.ndarray
    dir_out: np.ndarray

    def __post_init__(self):
        vertices = np.array(self.vertices, dtype=np.float64, order="C")
        dir_in = np.array(self.dir_in, dtype=np.float64)
        dir_out = np.array(self.dir_out, dtype=np.float64)
        if vertices.ndim != 2 or vertices.shape[1] != 2 or len(vertices) < 1:
            raise ValueError(f"vertices must have shape (N >= 1, 2), got {vertices.shape}")
        if not np.all(np.isfinite(vertices)):
            raise ValueError("vertices must be finite")
        for name, v in (("dir_in", dir_in), ("dir_out", dir_out)):
            if v.shape != (2,) or abs(math.hypot(v[0], v[1]) - 1.0) > 1e-12:
                raise ValueError(f"{name} must be a unit vector of shape (2,), got {v}")
        if np.any(np.hypot(*np.diff(vertices, axis=0).T) == 0.0):
            raise ValueError("consecutive vertices must be distinct")
        cross = dir_out[0] * dir_in[1] - dir_out[1] * dir_in[0]
        if abs(cross) <= 1e-12 and dir_out @ dir_in > 0.0:
            raise ValueError("dir_in == dir_out: the arc at infinity is ambiguous")
        object.__setattr__(self, "vertices", vertices)
        object.__setattr__(self, "dir_in", dir_in)
        object.__setattr__(self, "dir_out", dir_out)

    @property
    def n_vertices(self):
        return len(self.vertices)

    def complement(self):
        """Boundary of the complementary domain (same curve, reversed)."""
        return Boundary(self.vertices[::-1], self.dir_out, self.dir_in)


def _segment_table(boundary):
    """Straight segments of ``boundary`` as plain arrays.

    Returns ``start`` (N+1, 2), unit ``tangent`` (N+1, 2) along the
    traversal, and the arclength range ``[s0, s1]`` of each segment from its
    start point: ``(-inf, 0]`` for the incoming ray (start = vertices[0]),
    ``[0, L_j]`` for edges, ``[0, inf)`` for the outgoing ray.
    """
    v = boundary.vertices
    edges = np.diff(v, axis=0)
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    start = np.concatenate([v[:1], v[:-1], v[-1:]])
    tangent = np.concatenate(
        [-boundary.dir_in[None, :], edges / lengths[:, None], boundary.dir_out[None, :]]
    )
    s0 = np.concatenate([[-np.inf], np.zeros(len(lengths)), [0.0]])
    s1 = np.concatenate([[0.0], lengths, [np.inf]])
    return start, tangent, s0, s1


def _arc_at_infinity(boundary):
    """Angle in (0, 2 pi) of the arc at infinity, counter-clockwise from dir_out to dir_in."""
    o, i = boundary.dir_out, boundary.dir_in
    arc = math.atan2(o[0] * i[1] - o[1] * i[0], o[0] * i[0] + o[1] * i[1])
    return arc if arc > 0.0 else arc + 2.0 * math.pi


@jit
def _local(start, tangent, s0, s1, j, rx, rz):
    """``(d, ta, tb)`` of segment ``j`` seen from ``(rx, rz)`` (module docstring)."""
    px = start[j, 0] - rx
    pz = start[j, 1] - rz
    tx = tangent[j, 0]
    tz = tangent[j, 1]
    t_start = px * tx + pz * tz
    d = px * tz - pz * tx
    return d, t_start + s0[j], t_start + s1[j]


@jit
def _sweep(d, p, q):
    """Counter-clockwise angle subtended at the target by ``t in [p, q]``.

    ``atan2(d (q - p), p q + d^2)`` (cross and dot product of the end
    vectors ``p tau + d n``, ``q tau + d n``), with its limits for
    ``p = -inf`` or ``q = inf``.  Valid while the angle is in (-pi, pi),
    true for any straight piece.
    """
    if q == np.inf:
        return math.atan2(d, p)
    if p == -np.inf:
        return math.atan2(d, -q)
    return math.atan2(d * (q - p), p * q + d * d)


@jit
def _tail5(d, t):
    """``int_t^inf (d^2 + s^2)^(-5/2) ds`` for ``t >= 0``, in ``a^-4``."""
    if t == np.inf:
        return 0.0
    rho = math.sqrt(d * d + t * t)
    return (2.0 * rho + t) / (3.0 * rho**3 * (rho + t) ** 2)


@jit
def _moment5(d, p, q):
    """``int_p^q (d^2 + t^2)^(-5/2) dt`` for ``p, q`` of one sign (``a^-4``)."""
    if p >= 0.0:
        return _tail5(d, p) - _tail5(d, q)
    return _tail5(d, -q) - _tail5(d, -p)


@jit
def _moment5_t(d, p, q):
    """``int_p^q t (d^2 + t^2)^(-5/2) dt = [-1/(3 rho^3)]_p^q`` (finite ``p, q``)."""
    return (1.0 / math.sqrt(d * d + p * p) ** 3 - 1.0 / math.sqrt(d * d + q * q) ** 3) / 3.0


@jit
def _inner_radius(d):
    """Half-length ``t1 = sqrt(1 - d^2)`` of the chord of the unit circle (0 if |d| >= 1)."""
    if abs(d) >= 1.0:
        return 0.0
    return math.sqrt((1.0 - d) * (1.0 + d))


@jit
def _inner_interval(t1, na, nb):
    """Midpoint and half-width in ``theta`` of the inner piece ``[na, nb]``,
    ``t = t1 sin(theta)``."""
    theta_a = math.asin(na / t1)
    theta_b = math.asin(nb / t1)
    return 0.5 * (theta_b + theta_a), 0.5 * (theta_b - theta_a)


@jit
def _inner_node(d, t1, mid, half, x):
    """``(t, rho, dt/dtheta)`` at the Gauss-Legendre abscissa ``x`` of the inner piece."""
    theta = mid + half * x
    t = t1 * math.sin(theta)
    return t, min(math.sqrt(d * d + t * t), 1.0), t1 * math.cos(theta)


@jit
def _rule_for(rules, half):
    """Row of ``rules`` (:func:`gauss_rules`) for a piece of half-width ``half``."""
    widths = rules[2]
    k = 0
    while half > widths[k]:
        k += 1
    return k


@jit
def _inner_remainder(d, t1, na, nb, rules):
    """``int_na^nb g(sqrt(d^2 + t^2)) dt`` on the inner piece, ``t = t1 sin(theta)``."""
    mid, half = _inner_interval(t1, na, nb)
    nodes, weights, _, orders = rules
    row = _rule_for(rules, half)
    total = 0.0
    for k in range(orders[row]):
        _, rho, jacobian = _inner_node(d, t1, mid, half, nodes[row, k])
        total += weights[row, k] * q_remainder_scalar(rho) * jacobian
    return half * total


@jit
def _inner_moments(d, t1, na, nb, rules):
    """``(int f dt, int f t dt)`` over the inner piece ``[na, nb]``, ``t = t1 sin(theta)``."""
    mid, half = _inner_interval(t1, na, nb)
    nodes, weights, _, orders = rules
    row = _rule_for(rules, half)
    m0 = 0.0
    m1 = 0.0
    for k in range(orders[row]):
        t, rho, jacobian = _inner_node(d, t1, mid, half, nodes[row, k])
        wf = weights[row, k] * f_scalar(rho) * jacobian
        m0 += wf
        m1 += wf * t
    return half * m0, half * m1


@jit
def _outer_integral(d, t1, ta, tb):
    """``d/2 int rho^-5 dt`` over the outer pieces of ``[ta, tb]`` (``|t| >= t1``, cut at 0)."""
    integral = 0.0
    if ta < -t1:
        integral += 0.5 * d * _moment5(d, ta, min(tb, -t1))
    if tb > t1:
        integral += 0.5 * d * _moment5(d, max(ta, t1), tb)
    return integral


@jit
def _segment_potential(d, ta, tb, rules):
    """Segment part of ``I_D``: ``(angle of outer pieces, boundary integral)``.

    The boundary integral is ``sum_outer d/2 int rho^-5 dt + d int_inner g dt``
    (module docstring); outer pieces are ``|t| >= t1`` cut at ``t = 0``.
    """
    t1 = _inner_radius(d)
    angle = 0.0
    if ta < -t1:
        angle += _sweep(d, ta, min(tb, -t1))
    if tb > t1:
        angle += _sweep(d, max(ta, t1), tb)
    integral = _outer_integral(d, t1, ta, tb)
    na = max(ta, -t1)
    nb = min(tb, t1)
    if na < nb:
        integral += d * _inner_remainder(d, t1, na, nb, rules)
    return angle, integral


@jit
def _polar_angle(x, z):
    """``atan2(z, x)`` in (-pi, pi], pi on the negative x axis whatever the sign of zero."""
    if z == 0.0 and x < 0.0:
        return math.pi
    return math.atan2(z, x)


@jit
def _cut_crossing(ax, az, bx, bz):
    """Jump of :func:`_polar_angle` along the straight piece from ``a`` to ``b`` (not
    through the origin), in turns: +1 when it crosses the negative x axis
    counter-clockwise, -1 clockwise, else 0 (``z = 0`` counts as ``z > 0``)."""
    cross = ax * bz - az * bx
    if az >= 0.0 and bz < 0.0 and cross > 0.0:
        return 1
    if az < 0.0 and bz >= 0.0 and cross < 0.0:
        return -1
    return 0


@jit
def _segment_f_moments(d, ta, tb, rules, with_t):
    """``(int f dt, int f t dt)`` over ``[ta, tb]``; the second only if ``with_t``.

    Outer pieces in closed form (``f = 3/(2 rho^5)``), the inner piece by
    Gauss-Legendre.  ``with_t`` must be False on the incoming ray (its ``t``
    runs to ``-inf``, where :func:`_moment5_t` is not written for it).
    """
    t1 = _inner_radius(d)
    m0 = 0.0
    m1 = 0.0
    if ta < -t1:
        q = min(tb, -t1)
        m0 += 1.5 * _moment5(d, ta, q)
        if with_t:
            m1 += 1.5 * _moment5_t(d, ta, q)
    if tb > t1:
        p = max(ta, t1)
        m0 += 1.5 * _moment5(d, p, tb)
        if with_t:
            m1 += 1.5 * _moment5_t(d, p, tb)
    na = max(ta, -t1)
    nb = min(tb, t1)
    if na < nb:
        i0, i1 = _inner_moments(d, t1, na, nb, rules)
        m0 += i0
        m1 += i1
    return m0, m1


@jit
def _integral_at(start, tangent, s0, s1, arc, rx, rz, rules):
    """``I_D`` at one target (module docstring formula).

    Edges with no inner piece (farther than a from the target) need no angle
    each: the angle of a run of consecutive such edges telescopes to the polar
    angle of its last vertex minus that of its first, plus 2 pi for every
    counter-clockwise crossing of the negative x axis seen from the target
    (minus 2 pi for a clockwise one), since no straight piece subtends pi.
    """
    n = start.shape[0]
    omega1 = arc
    integral = 0.0
    run = -1            # first vertex (row of start) of the open run of far edges
    turns = 0
    for j in range(n):
        d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
        t1 = _inner_radius(d)
        if 0 < j < n - 1 and not (t1 > 0.0 and ta < t1 and tb > -t1):
            if run < 0:
                run = j
                turns = 0
            turns += _cut_crossing(start[j, 0] - rx, start[j, 1] - rz,
                                   start[j + 1, 0] - rx, start[j + 1, 1] - rz)
            integral += _outer_integral(d, t1, ta, tb)
            continue
        if run >= 0:   # the run ends at this segment's start vertex
            omega1 += (_polar_angle(start[j, 0] - rx, start[j, 1] - rz)
                       - _polar_angle(start[run, 0] - rx, start[run, 1] - rz)
                       + 2.0 * math.pi * turns)
            run = -1
        angle, part = _segment_potential(d, ta, tb, rules)
        omega1 += angle
        integral += part
    return P_INF * omega1 - integral


@jit_parallel
def _integral_kernel(start, tangent, s0, s1, arc, targets, rules):
    out = np.empty(targets.shape[0])
    for m in numba.prange(targets.shape[0]):
        out[m] = _integral_at(start, tangent, s0, s1, arc, targets[m, 0], targets[m, 1], rules)
    return out


@jit
def _gradient_at(start, tangent, s0, s1, rx, rz, rules):
    """``grad_r I_D = -sum_segments n int f dt`` at one target (``a^-1``)."""
    gx = 0.0
    gz = 0.0
    for j in range(start.shape[0]):
        d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
        m0, _ = _segment_f_moments(d, ta, tb, rules, False)
        gx -= tangent[j, 1] * m0
        gz += tangent[j, 0] * m0
    return gx, gz


@jit_parallel
def _gradient_kernel(start, tangent, s0, s1, targets, rules):
    out = np.empty((targets.shape[0], 2))
    for m in numba.prange(targets.shape[0]):
        gx, gz = _gradient_at(start, tangent, s0, s1, targets[m, 0], targets[m, 1], rules)
        out[m, 0] = gx
        out[m, 1] = gz
    return out


@jit
def _hat_integrals(start, tangent, s0, s1, j, rx, rz, rules):
    """``(int f phi_start ds, int f phi_end ds)`` on segment ``j`` (``a^-1``).

    On an edge ``phi_start = (tb - t)/L`` and ``phi_end = (t - ta)/L`` are
    the hat functions of its start and end vertex.  A ray moves rigidly
    with its one vertex (``phi = 1``): both slots hold ``int f ds``, and
    the caller uses only the slot of the existing vertex (the end of
    segment 0, the start of segment N).
    """
    d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
    if j == 0 or j == start.shape[0] - 1:
        m0, _ = _segment_f_moments(d, ta, tb, rules, False)
        return m0, m0
    m0, m1 = _segment_f_moments(d, ta, tb, rules, True)
    length = s1[j]
    return (tb * m0 - m1) / length, (m1 - ta * m0) / length


@jit_parallel
def _vertex_derivative_kernel(start, tangent, s0, s1, targets, rules):
    n_seg = start.shape[0]
    n_vert = n_seg - 1
    dx = np.zeros((targets.shape[0], n_vert))
    dz = np.zeros((targets.shape[0], n_vert))
    for m in numba.prange(targets.shape[0]):
        for j in range(n_seg):
            w_start, w_end = _hat_integrals(
                start, tangent, s0, s1, j, targets[m, 0], targets[m, 1], rules
            )
            nx = tangent[j, 1]
            nz = -tangent[j, 0]
            if j >= 1:  # segment j starts at vertex j - 1
                dx[m, j - 1] += nx * w_start
                dz[m, j - 1] += nz * w_start
            if j <= n_vert - 1:  # segment j ends at vertex j
                dx[m, j] += nx * w_end
                dz[m, j] += nz * w_end
    return dx, dz


@jit_parallel
def _ray_turn_kernel(start, tangent, s0, s1, targets, rules):
    out = np.empty(targets.shape[0])
    last = start.shape[0] - 1
    for m in numba.prange(targets.shape[0]):
        d, ta, tb = _local(start, tangent, s0, s1, last, targets[m, 0], targets[m, 1])
        m0, m1 = _segment_f_moments(d, ta, tb, rules, True)
        out[m] = ta * m0 - m1
    return out


@jit_parallel
def _comoving_kernel(start, tangent, s0, s1, vertices, rules):
    out = np.empty((vertices.shape[0], 2))
    for k in numba.prange(vertices.shape[0]):
        rx = vertices[k, 0]
        rz = vertices[k, 1]
        gx, gz = _gradient_at(start, tangent, s0, s1, rx, rz, rules)
        _, w_before = _hat_integrals(start, tangent, s0, s1, k, rx, rz, rules)
        w_after, _ = _hat_integrals(start, tangent, s0, s1, k + 1, rx, rz, rules)
        out[k, 0] = gx + tangent[k, 1] * w_before + tangent[k + 1, 1] * w_after
        out[k, 1] = gz - tangent[k, 0] * w_before - tangent[k + 1, 0] * w_after
    return out


@jit
def _corner_angle(tangent, k):
    """Interior angle of the domain at vertex k: ``pi`` minus the left turn there."""
    ax = tangent[k, 0]
    az = tangent[k, 1]
    bx = tangent[k + 1, 0]
    bz = tangent[k + 1, 1]
    return math.pi - math.atan2(ax * bz - az * bx, ax * bx + az * bz)


@jit
def _solid_angle_at(start, tangent, s0, s1, vertices, scale, arc, rx, rz, rtol):
    for k in range(vertices.shape[0]):  # vertex k joins segments k and k + 1
        tol = rtol * min(scale[k], scale[k + 1])
        if math.hypot(vertices[k, 0] - rx, vertices[k, 1] - rz) <= tol:
            return _corner_angle(tangent, k)
    winding = arc
    for j in range(start.shape[0]):
        d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
        if abs(d) <= rtol * scale[j] and ta <= 0.0 <= tb:
            return math.pi
        winding += _sweep(d, ta, tb)
    if winding > math.pi:
        return 2.0 * math.pi
    return 0.0


@jit_parallel
def _solid_angle_kernel(start, tangent, s0, s1, vertices, scale, arc, targets, rtol):
    out = np.empty(targets.shape[0])
    for m in numba.prange(targets.shape[0]):
        out[m] = _solid_angle_at(
            start, tangent, s0, s1, vertices, scale, arc, targets[m, 0], targets[m, 1], rtol
        )
    return out


def _as_targets(targets):
    t = np.ascontiguousarray(targets, dtype=np.float64)
    if t.ndim != 2 or t.shape[1] != 2:
        raise ValueError(f"targets must have shape (M, 2), got {t.shape}")
    return t


def domain_integral(boundary, targets):
    """``I_D(r) = int_D f(|r - r'|) dA'`` at ``targets`` (M, 2) in ``a``; (M,), dimensionless.

    Boundary form (D6) of docs/theory.md section 2.2, evaluated as in the module
    docstring; exact (to rounding) at any target, on or off the boundary.
    Half-plane: ``h(z)``; whole plane: ``16/3``.
    """
    start, tangent, s0, s1 = _segment_table(boundary)
    return _integral_kernel(
        start, tangent, s0, s1, _arc_at_infinity(boundary), _as_targets(targets), _RULES
    )


def solid_angle(boundary, targets):
    """``Omega_D(r)``, the angle (rad) ``D`` occupies around each target; (M,).

    ``2 pi`` inside, ``0`` outside (winding angle of boundary plus arc at
    infinity, rounded), ``pi`` on a segment's interior and the interior
    corner angle at a vertex; "on" means within ``ON_BOUNDARY_RTOL`` times
    the local edge length.
    """
    start, tangent, s0, s1 = _segment_table(boundary)
    lengths = s1[1:-1]
    if lengths.size:  # a ray takes the length of its adjacent edge
        scale = np.concatenate([lengths[:1], lengths, lengths[-1:]])
    else:
        scale = np.ones(2)
    return _solid_angle_kernel(
        start, tangent, s0, s1, boundary.vertices, scale, _arc_at_infinity(boundary),
        _as_targets(targets), ON_BOUNDARY_RTOL,
    )


def domain_gradient(boundary, targets):
    """``grad_r I_D = -oint f(|r' - r|) n' ds'`` at ``targets``; (M, 2) in ``a^-1``."""
    start, tangent, s0, s1 = _segment_table(boundary)
    return _gradient_kernel(start, tangent, s0, s1, _as_targets(targets), _RULES)


def vertex_derivatives(boundary, targets):
    """``(dI/dx_k, dI/dz_k)``, each (M, N) in ``a^-1``: targets fixed, vertex k moved.

    ``dI_D(r_m) = oint f(|r_m - r'|) delta_n ds'`` for the outward normal
    displacement ``delta_n`` of the boundary: a vertex moved by
    ``(dx, dz)`` displaces its two adjacent edges by the hat function of
    that vertex (linear, 1 at the vertex, 0 at the neighbour), and vertex 0
    (N-1) drags the incoming (outgoing) ray rigidly.  So
    ``dI/dx_k = sum_adjacent n_x int f phi_k ds`` and likewise for z.
    Ray directions stay fixed.
    """
    start, tangent, s0, s1 = _segment_table(boundary)
    return _vertex_derivative_kernel(start, tangent, s0, s1, _as_targets(targets), _RULES)


def ray_turn_derivative(boundary, targets):
    """``dI_D/dphi`` at ``targets`` (M,) when the outgoing ray turns counter-clockwise by
    ``phi`` about its vertex, targets and everything else fixed.

    The ray's point at distance ``s`` moves by ``s dphi`` to the left of the
    traversal, an outward normal displacement ``-s dphi``, so
    ``dI_D/dphi = -int_0^inf f(rho) s ds``; with ``t = t_start + s`` on the ray
    that is ``t_start int f dt - int f t dt`` (both finite: ``f ~ rho^-5``).
    """
    start, tangent, s0, s1 = _segment_table(boundary)
    return _ray_turn_kernel(start, tangent, s0, s1, _as_targets(targets), _RULES)


def comoving_derivative(boundary):
    """Total derivative of ``I_D(vertices[k])`` when vertex k and the target move together.

    ``d I_D(v_k)/d v_k = grad_r I_D(v_k) + (dI/dx_k, dI/dz_k)|_(r = v_k)``;
    (N, 2) in ``a^-1``.
    """
    start, tangent, s0, s1 = _segment_table(boundary)
    return _comoving_kernel(start, tangent, s0, s1, boundary.vertices, _RULES)
