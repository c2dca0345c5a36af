"""Plain NumPy reference for the domain integral and the interface residual (no numba).

Computes the same quantity as :func:`wetsim.kernels.domain.domain_integral` with the
same algorithm and Gauss order, written from the mathematics of the
:mod:`wetsim.kernels.domain` and :mod:`wetsim.kernels.potentials` docstrings, as whole-array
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
chord) are sent to the quadrature, as one compressed array.  The depth integral of
vectorial transmission is :func:`depth_line_integral`: the far segments in the closed form
of docs/theory.md (T3a), the near ones at the rule's nodes.

This module exists to time the compiled kernels against an honest
vectorised baseline and to cross-check them; it is not part of wetsim.  Run as a
benchmark of the coupled residual (numba against NumPy, 1 against 2 numba threads)::

    python -m benchmarks.numpy_reference [--quick] [--output-dir DIR]

It writes ``coupled_residual.json`` and ``.md`` (``--quick``: the 'fast' preset, two
samples; ``coupled_residual_quick.*``) and runs with one OpenBLAS thread unless
``OPENBLAS_NUM_THREADS`` is set (n != 1: files ``coupled_residual_openblas<n>.*``).
"""

import math
import os

if __name__ == "__main__":
    # the coupled-residual benchmark: one OpenBLAS thread unless the caller chose (set before
    # numpy loads OpenBLAS; its default thread pool competes with numba's, profile_coupled.md)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from benchmarks.harness import (  # noqa: E402
    alternate,
    alternate_threads,
    batch_size,
    busy_lines,
    cpu_busy_fraction,
    fmt,
    machine,
    machine_line,
    markdown_table,
    parser,
    stem,
    summary,
    timestamp,
    write_record,
)

#: Same order as ``wetsim.kernels.domain.GAUSS_ORDER`` (checked by the benchmark).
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


def _pair_parts(d, ta, tb, gauss=(GL_NODES, GL_WEIGHTS)):
    """Per (target, segment) pair seen as ``(d, ta, tb)`` (arrays of one shape): the angle of
    the outer pieces, their ``d/2 int rho^-5``, the angle of the inner piece and its ``d int g``."""
    nodes, weights = gauss
    inside = np.abs(d) < 1.0
    t1 = np.where(inside, np.sqrt(np.clip((1.0 - d) * (1.0 + d), 0.0, None)), 0.0)
    outer_angle = np.zeros_like(d)
    outer = np.zeros_like(d)
    # outer pieces: t <= -t1 and t >= t1 (each of one sign)
    for has, lo, hi, mirrored in (
        (ta < -t1, ta, np.minimum(tb, -t1), True),
        (tb > t1, np.maximum(ta, t1), tb, False),
    ):
        lo_m, hi_m, d_m = lo[has], hi[has], d[has]
        # int_lo^hi rho^-5 as a difference of tails (the negative side mirrored to t >= 0)
        if mirrored:
            moment = _tail(d_m, -hi_m) - _tail(d_m, -lo_m)
        else:
            moment = _tail(d_m, lo_m) - _tail(d_m, hi_m)
        outer_angle[has] += _subtended(d_m, lo_m, hi_m)
        outer[has] += 0.5 * d_m * moment

    # inner pieces, |t| < t1, Gauss-Legendre in theta with t = t1 sin(theta)
    na = np.maximum(ta, -t1)
    nb = np.minimum(tb, t1)
    has = inside & (na < nb)
    inner_angle = np.zeros_like(d)
    inner = np.zeros_like(d)
    d_m, r_m = d[has], t1[has]
    th_a = np.arcsin(np.clip(na[has] / r_m, -1.0, 1.0))
    th_b = np.arcsin(np.clip(nb[has] / r_m, -1.0, 1.0))
    half = 0.5 * (th_b - th_a)
    theta = 0.5 * (th_b + th_a)[:, None] + half[:, None] * nodes[None, :]   # (K, G)
    t = r_m[:, None] * np.sin(theta)
    rho = np.minimum(np.sqrt(d_m[:, None] ** 2 + t * t), 1.0)
    quad = half * ((remainder_g(rho) * np.cos(theta)) @ weights) * r_m
    inner_angle[has] = _subtended(d_m, na[has], nb[has])
    inner[has] = d_m * quad
    return outer_angle, outer, inner_angle, inner


def _local(origin, tangent, s_lo, s_hi, targets):
    """``(d, ta, tb)`` of every (target, segment) pair, (M, S) each."""
    off_x = origin[None, :, 0] - targets[:, None, 0]
    off_z = origin[None, :, 1] - targets[:, None, 1]
    tx, tz = tangent[None, :, 0], tangent[None, :, 1]
    t0 = off_x * tx + off_z * tz
    d = off_x * tz - off_z * tx
    return d, t0 + s_lo[None, :], t0 + s_hi[None, :]


def domain_integral(boundary, targets, gauss=(GL_NODES, GL_WEIGHTS)):
    """``I_D`` at ``targets`` (M, 2): same quantity as ``wetsim.kernels.domain.domain_integral``."""
    targets = np.asarray(targets, dtype=np.float64).reshape(-1, 2)
    outer_angle, outer, _, inner = _pair_parts(*_local(*segments(boundary), targets), gauss)
    omega = arc_at_infinity(boundary) + outer_angle.sum(axis=1)
    return P_INF * omega - (outer + inner).sum(axis=1)


def interface_nodes(problem, angles):
    """Interface nodes from the segment directions ``angles[:-1]`` (contact line first)."""
    steps = problem.steps[:, None] * np.column_stack([np.cos(angles[:-1]), np.sin(angles[:-1])])
    return problem.solid.contact_line + np.vstack([np.zeros((1, 2)), np.cumsum(steps, axis=0)])


def residual(problem, angles):
    """``I_L + beta I_S - 8/3 + dp`` at the interface nodes of a ``RigidWedgeProblem``."""
    angles = np.asarray(angles, dtype=np.float64)
    lv = interface_nodes(problem, angles)
    far = np.array([math.cos(angles[-1]), math.sin(angles[-1])])
    liquid = problem.solid.liquid_boundary(lv, far)
    solid = problem.solid.boundary()
    return (domain_integral(liquid, lv) + problem.beta * domain_integral(solid, lv)
            - FLAT_POTENTIAL + problem.dp)


# -- coupled residual (wetsim.physics.elastic.ElasticProblem.residual) -----------------
#
# Written from the formulas of the wetsim.physics.elastic and wetsim.physics.transmission
# docstrings.  Only the problem's set-up data are taken from the problem (node
# abscissae, masks, the stress coefficients of eq. hap, the tensions, the
# influence matrix G and the depth rule); every evaluation at a state is done
# here in NumPy.

class _Boundary:
    """The three arrays :func:`domain_integral` reads (vertices, dir_in, dir_out)."""

    def __init__(self, vertices, dir_in, dir_out):
        self.vertices = np.asarray(vertices, dtype=np.float64)
        self.dir_in = np.asarray(dir_in, dtype=np.float64)
        self.dir_out = np.asarray(dir_out, dtype=np.float64)


#: Depth lines per block of :func:`depth_line_integral` in the coupled residual.
LINE_BLOCK = 16


#: As ``wetsim.kernels.depth_line.PARALLEL_SINE`` and ``BLEND``: a segment this close to
#: parallel to a depth line, or within a of it, goes to the rule; the two blend up to twice
#: the sine and (1 + BLEND) a.
PARALLEL_SINE = 0.05
BLEND = 0.5


def _smoothstep(t):
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _distance_to_pieces(p, e, lo, hi):
    """Distance from the origin to ``{p + l e, l in [lo, hi]}`` (arrays (..., 2), (...))."""
    lam = np.clip(-(p * e).sum(axis=-1), lo, hi)
    return np.hypot(p[..., 0] + lam * e[..., 0], p[..., 1] + lam * e[..., 1])


def _strip_distance(c, tau, s_lo, s_hi, n):
    """Distance from the origin to ``{c + s tau + z n, s in [s_lo, s_hi], z >= 0}``."""
    D = _cross(tau, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = -_cross(c, n) / D
        z = -_cross(tau, c) / D
    inside = (D != 0.0) & (s >= s_lo) & (s <= s_hi) & (z >= 0.0)
    dist = _distance_to_pieces(c, tau, s_lo, s_hi)
    for end in (s_lo, s_hi):
        finite = np.isfinite(end)
        corner = c + np.where(finite, end, 0.0)[..., None] * tau
        dist = np.where(finite, np.minimum(dist, _distance_to_pieces(corner, n, 0.0, np.inf)), dist)
    return np.where(inside, 0.0, dist)


def _moment3(h, p, q):
    """``int_p^q (h^2 + s^2)^(-3/2) ds`` (``p <= q``, either infinite), split at 0."""
    def tail(t):   # int_t^inf for t >= 0
        finite = np.isfinite(t)
        rho = np.hypot(h, np.where(finite, t, 0.0))
        return np.where(finite, 1.0 / (rho * (rho + np.where(finite, t, 0.0))), 0.0)
    positive = np.where(q > 0.0, tail(np.maximum(p, 0.0)) - tail(q), 0.0)
    negative = np.where(p < 0.0, tail(-np.minimum(q, 0.0)) - tail(-p), 0.0)
    return positive + negative


def _far_share(c, tau, s_lo, s_hi, n):
    """``int_0^inf dz int d/(2 rho^5) ds`` of far segments (docs/theory.md (T3a)): minus
    one sixth of the sum over the strip's edges of ``(nu . N) int |w|^-3``, over ``|D|``."""
    D = _cross(tau, n)
    sign = np.where(D > 0.0, 1.0, -1.0)[..., None]
    nu = np.stack([tau[..., 1], -tau[..., 0]], axis=-1)
    n_right = np.stack([n[..., 1], -n[..., 0]], axis=-1)
    total = np.zeros(D.shape)
    edges = [(c, tau, s_lo, s_hi, sign * nu, np.ones(D.shape, dtype=bool))]
    for end, side in ((s_hi, 1.0), (s_lo, -1.0)):
        finite = np.isfinite(end)
        corner = c + np.where(finite, end, 0.0)[..., None] * tau
        edges.append((corner, n, np.zeros(D.shape), np.full(D.shape, np.inf),
                      side * sign * n_right, finite))
    for p, e, lo, hi, normal, present in edges:
        h = (p * normal).sum(axis=-1)
        foot = (p * e).sum(axis=-1)
        m3 = _moment3(h, lo + foot, hi + foot)
        total += np.where(present, (nu * normal).sum(axis=-1) * m3, 0.0)
    return -total / (6.0 * np.abs(D))


def depth_line_integral(boundary, points, normals, rule):
    """``int_0^inf I_D(P - z n) dz`` per line: the same quantity as
    ``wetsim.kernels.depth_line.depth_line_integral``, written from docs/theory.md (T3a) as
    whole-array operations: far segments in closed form, near ones by the rule, the two
    blended between a and (1 + BLEND) a (and between one and two PARALLEL_SINE)."""
    depths, weights = rule
    origin, tangent, s_lo, s_hi = segments(boundary)
    c = origin[None, :, :] - points[:, None, :]                       # (M, S, 2)
    tau = np.broadcast_to(tangent[None], c.shape)
    n = np.broadcast_to(normals[:, None, :], c.shape)
    lo = np.broadcast_to(s_lo[None], c.shape[:2])
    hi = np.broadcast_to(s_hi[None], c.shape[:2])
    sine = np.abs(_cross(tau, n))
    closed = (_smoothstep((_strip_distance(c, tau, lo, hi, n) - 1.0) / BLEND)
              * _smoothstep((sine - PARALLEL_SINE) / PARALLEL_SINE))
    far = closed > 0.0
    crossing = np.any(_strip_distance(c + depths[0] * n, tau, lo, hi, n) == 0.0, axis=1)
    # Omega_D at each line's first node (0 in the solid), from the winding of the boundary;
    # at every node of a line that crosses the boundary
    first = points - depths[0] * normals
    integral = P_INF * weights.sum() * _omega(boundary, origin, tangent, s_lo, s_hi, first)
    for m in np.flatnonzero(crossing):
        nodes = points[m] - depths[:, None] * normals[m]
        integral[m] = P_INF * weights @ _omega(boundary, origin, tangent, s_lo, s_hi, nodes)
    integral -= np.bincount(np.nonzero(far)[0], minlength=len(points),
                            weights=closed[far] * _far_share(c[far], tau[far], lo[far], hi[far], n[far]))
    # the near pairs at the rule's nodes: (pair, node) arrays
    line, segment = np.nonzero(closed < 1.0)
    targets = points[line, None, :] - depths[None, :, None] * normals[line, None, :]
    off = origin[segment, None, :] - targets
    t0 = (off * tangent[segment, None, :]).sum(axis=-1)
    d = off[..., 0] * tangent[segment, None, 1] - off[..., 1] * tangent[segment, None, 0]
    _, outer, inner_angle, inner = _pair_parts(d, t0 + s_lo[segment, None], t0 + s_hi[segment, None])
    share = (1.0 - closed[line, segment]) * ((outer + P_INF * inner_angle + inner) @ weights)
    integral -= np.bincount(line, weights=share, minlength=len(points))
    return integral


def _omega(boundary, origin, tangent, s_lo, s_hi, targets):
    """``Omega_D`` at targets off the boundary: 2 pi inside, 0 outside (the winding)."""
    outer_angle, _, inner_angle, _ = _pair_parts(*_local(origin, tangent, s_lo, s_hi, targets))
    winding = arc_at_infinity(boundary) + (outer_angle + inner_angle).sum(axis=1)
    return np.where(winding > math.pi, 2.0 * math.pi, 0.0)


def menger_curvature(before, node, after):
    """``kappa = -2 (a x b) / (|a| |b| |a + b|)``, ``a = node - before``, ``b = after - node``."""
    a = node - before
    b = after - node
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    norm = np.sqrt((a**2).sum(axis=1) * (b**2).sum(axis=1) * ((a + b) ** 2).sum(axis=1))
    return -2.0 * cross / norm


def central_difference(values, x):
    """d values / dx at the nodes: central inside, one-sided at the two ends."""
    out = np.empty_like(values)
    out[1:-1] = (values[2:] - values[:-2]) / (x[2:] - x[:-2])[:, None]
    out[0] = (values[1] - values[0]) / (x[1] - x[0])
    out[-1] = (values[-1] - values[-2]) / (x[-1] - x[-2])
    return out


def unit_tangents(P):
    """Tangent of the circle through a node and its neighbours (``|b| u + |a| v``), normalised;
    the end nodes take their segment's direction."""
    steps = np.diff(P, axis=0)
    lengths = np.sqrt((steps**2).sum(axis=1))
    units = steps / lengths[:, None]
    inner = lengths[1:, None] * units[:-1] + lengths[:-1, None] * units[1:]
    tangents = np.vstack([units[:1], inner, units[-1:]])
    return tangents / np.sqrt((tangents**2).sum(axis=1))[:, None]


def coupled_residual(problem, z):
    """``[R_L; R_S]`` of a ``wetsim.physics.elastic.ElasticProblem`` at the unknowns ``z``.

    ``R_L = I_L + beta I_S - 8/3`` at the interface nodes and
    ``R_S = u / softness - G t`` at the solid nodes, ``t = -sigma (-Z', X')``
    (plus ``-d(F t)/dx`` with vectorial transmission).
    """
    from wetsim.physics.elastic import DEPTH_RULE

    z = np.asarray(z, dtype=np.float64)
    ns, c, x = problem.n_solid, problem.c, problem.x
    elastic_solid = problem.solid
    angles, u = problem.split(z)       # the state's layout is the problem's
    P = np.column_stack([x + u[:, 0] if problem.horizontal_displacement else x, u[:, 1]])

    # interface nodes from the contact line P[c]; the liquid is bounded by the wet solid
    # (in along -x) and the interface (out along the far ray); the solid by the whole surface
    # (in along +x, out along -x)
    steps = problem.liquid.free.steps[:, None] * np.column_stack([np.cos(angles[:-1]), np.sin(angles[:-1])])
    lv = P[c] + np.vstack([np.zeros((1, 2)), np.cumsum(steps, axis=0)])
    far = np.array([math.cos(angles[-1]), math.sin(angles[-1])])
    liquid = _Boundary(np.vstack([P[:c + 1], lv[1:]]), [-1.0, 0.0], far)
    solid = _Boundary(P[::-1], [1.0, 0.0], [-1.0, 0.0])

    r_L = (domain_integral(liquid, lv) + problem.beta * domain_integral(solid, lv)
           - FLAT_POTENTIAL)

    # sigma: eq. (hap) on the field nodes, + tension * curvature on the continuum nodes
    sigma = np.zeros(ns)
    points = P[elastic_solid.field]
    sigma[elastic_solid.field] = (elastic_solid.c_L * domain_integral(liquid, points)
                            + elastic_solid.c_S * domain_integral(solid, points) + elastic_solid.c_0)
    j = np.flatnonzero(elastic_solid.laplace)
    sigma[j] += elastic_solid.tension[j] * menger_curvature(P[j - 1], P[j], P[j + 1])
    tangent = central_difference(P, x)
    traction = -sigma[:, None] * np.column_stack([-tangent[:, 1], tangent[:, 0]])

    if problem.transmission == "vectorial":
        # F = -beta int_0^inf I_L(P - z n) dz near the line, its flat limits beyond
        tangents = unit_tangents(P)
        normals = np.column_stack([-tangents[:, 1], tangents[:, 0]])
        F = np.where(elastic_solid.wet, -2.0 * problem.beta, 0.0)
        d = np.flatnonzero(elastic_solid.depth)
        F[d] = -problem.beta * np.concatenate([
            depth_line_integral(liquid, P[block], normals[block], DEPTH_RULE)
            for block in np.array_split(d, max(1, len(d) // LINE_BLOCK))])
        traction -= central_difference(F[:, None] * tangents, x)

    r_S = u.T.ravel() / problem.softness - elastic_solid.G @ traction.T.ravel()
    return np.concatenate([r_L, r_S])


# -- benchmark of the coupled residual ---------------------------------------

#: Largest |numba - numpy| allowed, relative to max(1, max |R|) of each block
#: (R_L and R_S), before anything is timed.
COUPLED_AGREEMENT_TOL = 1e-12


def uncached(problem, z):
    """``problem.residual`` at ``z`` computed in full at every call: the calls alternate
    between ``z`` and ``z`` moved by one ulp, since the problem keeps the fields of the
    last state it saw (``ElasticProblem.fields``)."""
    states = [z, np.nextafter(z, np.inf)]
    calls = []

    def call():
        calls.append(None)
        return problem.residual(states[len(calls) % 2])
    return call


def _coupled_states(resolution):
    """Problems (normal, vectorial) and the states to check them at: the rigid start, the
    converged normal-transmission state at softness 10 and that state perturbed."""
    from wetsim.cases.resolution import PRESETS
    from wetsim.numerics.continuation import solve_with_continuation
    from wetsim.physics.elastic import ElasticProblem

    problems = {t: ElasticProblem.wedge(0.96, 1.0, 10.0, 1000.0, PRESETS[resolution], transmission=t)
                for t in ("normal", "vectorial")}
    normal = problems["normal"]
    start = normal.rigid_start()
    solution = solve_with_continuation(normal, 10.0, z_start=start)
    if not solution.converged:
        raise RuntimeError(f"the normal-transmission state did not converge: {solution.stop}")
    converged = solution.z
    rng = np.random.default_rng(2)
    perturbed = converged.copy()
    perturbed[:normal.n_angles] += rng.normal(scale=0.01, size=normal.n_angles)
    perturbed[normal.n_angles:] *= 1.0 + rng.normal(scale=0.05, size=2 * normal.n_solid)
    return problems, {"rigid start": start, "converged (normal, softness 10)": converged,
                      "perturbed": perturbed}, solution


def _coupled_agreement(problem, states):
    worst = {}
    for name, z in states.items():
        a = problem.residual(z)
        b = coupled_residual(problem, z)
        na = problem.n_angles
        for block, part in (("R_L", slice(0, na)), ("R_S", slice(na, None))):
            scale = max(1.0, float(np.max(np.abs(a[part]))))
            error = float(np.max(np.abs(a[part] - b[part]))) / scale
            worst[f"{name}: {block}"] = error
    return worst


def coupled_main(argv=None):
    args = parser(__doc__).parse_args(argv)
    resolution = "fast" if args.quick else "default"
    repeats = 2 if args.quick else 15

    load_before = list(os.getloadavg())
    busy_before = cpu_busy_fraction()
    problems, states, solution = _coupled_states(resolution)
    normal = problems["normal"]
    results = {}
    for transmission, problem in problems.items():
        # the vectorial solid has nodes of its own (docs/theory.md (M3f)): the states there
        own = states if problem is normal else {name: problem.sampled(normal, state)
                                                 for name, state in states.items()}
        z = own["converged (normal, softness 10)"]
        agreement = _coupled_agreement(problem, own)
        worst = max(agreement.values())
        if not worst <= COUPLED_AGREEMENT_TOL:
            raise AssertionError(f"{transmission}: numpy reference and numba residual differ by "
                                 f"{worst:.3e} (relative) > {COUPLED_AGREEMENT_TOL:g}: {agreement}")
        numba_call = uncached(problem, z)
        numpy_call = lambda p=problem: coupled_residual(p, z)  # noqa: E731
        calls = {"numba": (numba_call, batch_size(numba_call)),
                 "numpy": (numpy_call, batch_size(numpy_call))}
        s, s_cpu = alternate(calls, repeats)
        counts, t, t_cpu = alternate_threads(numba_call, repeats)
        entry = {
            "unknowns": problem.n_angles + 2 * problem.n_solid,
            "interface_nodes": problem.n_angles, "solid_nodes": problem.n_solid,
            "agreement_relative": agreement, "agreement_max": worst,
            "numba_s": summary(s["numba"]), "numpy_s": summary(s["numpy"]),
            "ratio_numpy_over_numba": summary([b / a for a, b in zip(s["numba"], s["numpy"])]),
            "ratio_numpy_over_numba_cpu": summary([b / a for a, b in
                                                   zip(s_cpu["numba"], s_cpu["numpy"])]),
            "numba_cpu_s": summary(s_cpu["numba"]), "numpy_cpu_s": summary(s_cpu["numpy"]),
            "calls_per_sample": {n: kk for n, (_, kk) in calls.items()},
            **{name: summary(v) for name, v in t.items()},
            **{f"{name}_cpu": summary(v) for name, v in t_cpu.items()},
        }
        if len(counts) == 2:
            entry["speedup_2_over_1"] = summary([a / b for a, b in
                                                 zip(t["1_threads"], t["2_threads"])])
        results[transmission] = entry
        print(f"{transmission}: numpy/numba {entry['ratio_numpy_over_numba']['median']:.1f}",
              flush=True)
    busy_after = cpu_busy_fraction()
    record = {"benchmark": "coupled_residual", "timestamp": timestamp(),
              "machine": machine(), "load_average_at_start": load_before,
              "busy_fraction_before": busy_before, "busy_fraction_after": busy_after,
              "settings": {"resolution": resolution, "theta_Y": 0.96, "gamma_SV": 1.0,
                           "softness": 10.0, "h_over_a": 1000.0, "repeats": repeats,
                           "agreement_tol": COUPLED_AGREEMENT_TOL,
                           "state": "converged normal-transmission state at softness 10 "
                                    f"({solution.continuation_steps} continuation steps)"},
              "results": results}
    lines = ["# Coupled residual: numba against NumPy, 1 against 2 threads", "",
             machine_line(record), "",
             f"`ElasticProblem.residual` at the '{resolution}' resolution (theta_Y = 0.96, "
             f"gamma_SV = 1, h/a = 1000, softness 10) at the converged normal-transmission state, "
             f"against `numpy_reference.coupled_residual` (plain NumPy, the same formulas); both "
             f"agree to {COUPLED_AGREEMENT_TOL:g} (relative to max(1, max |R|) of R_L and of R_S) "
             f"at the rigid start, the converged state and a perturbed state before any timing. "
             f"Medians of {repeats} alternated samples.", ""]
    lines += busy_lines(busy_before, busy_after)
    lines += markdown_table(
        ["transmission", "unknowns", "max difference", "numba", "numpy", "numpy / numba",
         "numpy / numba (CPU time)", "numba 1 thread", "numba 2 threads", "speed-up 2 over 1",
         "CPU time 1 thread / 2 threads"],
        [[tr, str(e["unknowns"]), f"{e['agreement_max']:.1e}", fmt(e["numba_s"]["median"]),
          fmt(e["numpy_s"]["median"]), f"{e['ratio_numpy_over_numba']['median']:.1f}",
          f"{e['ratio_numpy_over_numba_cpu']['median']:.1f}",
          fmt(e["1_threads"]["median"]), fmt(e["2_threads"]["median"]) if "2_threads" in e
          else "n/a", f"{e['speedup_2_over_1']['median']:.2f}" if "speedup_2_over_1" in e
          else "n/a",
          f"{fmt(e['1_threads_cpu']['median'])} / {fmt(e['2_threads_cpu']['median'])}"
          if "2_threads_cpu" in e else "n/a"] for tr, e in results.items()])
    lines += ["", "Wall times are what a run waits for; the CPU time (all threads of the process) "
              "shows the work, including the spinning of idle numba threads. The NumPy reference "
              "runs its array code on one thread (only G @ t may use BLAS threads)."]
    report = "\n".join(lines) + "\n"
    print(report)
    write_record(args.output_dir, stem("coupled_residual", args.quick, blas_default="1"),
                 record, report)


if __name__ == "__main__":
    coupled_main()
