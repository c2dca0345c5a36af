"""Integrals of ``I_D`` along depth lines, the far boundary in closed form (docs/theory.md (T3a)).

A depth line starts at a point ``P`` of the solid surface and runs into the solid along
``-n`` (``n`` the solid's outward unit normal): ``r(z) = P - z n``, ``z >= 0``.  Vectorial
transmission needs ``int_0^inf I_D(r(z)) dz`` (docs/theory.md section 4, (T3)), its
derivatives with respect to the boundary's vertices, its first moment in ``z`` of
``grad I_D`` and its derivative when the outgoing ray turns.  Each boundary segment
contributes to ``I_D`` (:mod:`wetsim.kernels.domain`, (D6)):

* a segment within ``a`` of the depth line somewhere (a *near* segment): its share at the
  nodes of a depth rule, as :func:`wetsim.kernels.domain.domain_integral` evaluates it;
* any other segment (*far*: every point of the line is farther than ``a`` from it, so it
  has no inner piece): ``-d/2 int rho^-5 dt`` at every depth.  Over the strip
  ``{segment} x [0, inf)`` the change of variables ``(s, z) -> w = r' - r(z)`` is affine,
  and every integrand is ``|w|^-5`` times an affine function of ``w``, which is a
  divergence: ``|w|^-5 = -div(w |w|^-5)/3`` and ``(m.w) |w|^-5 = -div(m |w|^-3)/3``.  The
  strip's integral is then a sum over its (two or three) straight edges of the moments
  ``int (h^2 + mu^2)^(-k/2) dmu``, k = 3, 5, in closed form: exact, to infinity, with no
  depth rule (docs/theory.md (T3a)).

The angle term of (D6) is local: ``Omega_1 = Omega_D - sum of the inner pieces' angles``,
where ``Omega_D`` (0 in the solid below the liquid) is constant along a line that crosses
no segment; on a line that crosses one beyond its first node it is taken at every node (a
far segment, farther than ``a`` from the line, cannot be crossed by it).

A segment nearly parallel to the depth line (``|tau x n| < PARALLEL_SINE``) is taken as
near: the closed form divides by that sine.  Between ``a`` and ``(1 + BLEND) a`` (and
between one and two times that sine) a segment's share blends the rule's and the closed
form's smoothly, so that F is continuous in the shapes (a switch would jump by the rule's
error, which stalls Newton at that level).
"""

import math

import numba
import numpy as np

from wetsim.kernels.domain import (
    _RULES,
    ON_BOUNDARY_RTOL,
    _arc_at_infinity,
    _hat_integrals,
    _inner_radius,
    _inner_remainder,
    _local,
    _outer_integral,
    _segment_f_moments,
    _segment_table,
    _solid_angle_at,
    _sweep,
    _tail5,
)
from wetsim.kernels.jit import jit, jit_parallel
from wetsim.kernels.potentials import P_INF, Q_scalar

#: A segment whose direction makes a sine below this with the depth line is treated as
#: near (at the rule's nodes): the closed form of a far segment divides by the sine.
PARALLEL_SINE = 0.05
#: From ``a`` to ``(1 + BLEND) a`` (and from ``PARALLEL_SINE`` to twice it) the share goes
#: smoothly from the rule's to the closed form's (:func:`_blend`).
BLEND = 0.5


@jit
def _tail3(h, t):
    """``int_t^inf (h^2 + s^2)^(-3/2) ds = 1/(rho (rho + t))`` for ``t >= 0``."""
    if t == np.inf:
        return 0.0
    rho = math.sqrt(h * h + t * t)
    return 1.0 / (rho * (rho + t))


@jit
def _moments(h, p, q):
    """``(int_p^q (h^2 + s^2)^(-3/2) ds, int_p^q (h^2 + s^2)^(-5/2) ds)``, ``p <= q`` (either
    may be infinite), split at 0 into pieces of one sign."""
    m3 = 0.0
    m5 = 0.0
    if q > 0.0:
        lo = max(p, 0.0)
        m3 += _tail3(h, lo) - _tail3(h, q)
        m5 += _tail5(h, lo) - _tail5(h, q)
    if p < 0.0:
        hi = -min(q, 0.0)
        m3 += _tail3(h, hi) - _tail3(h, -p)
        m5 += _tail5(h, hi) - _tail5(h, -p)
    return m3, m5


@jit
def _distance_to_piece(px, pz, ex, ez, l1, l2):
    """Distance from the origin to ``{p + l e, l in [l1, l2]}`` (``e`` a unit vector)."""
    lam = min(max(-(px * ex + pz * ez), l1), l2)
    return math.hypot(px + lam * ex, pz + lam * ez)


@jit
def _strip_distance(cx, cz, tx, tz, s0, s1, nx, nz):
    """Distance from the origin to the strip ``{c + s tau + z n, s in [s0, s1], z >= 0}``."""
    D = tx * nz - tz * nx
    if D != 0.0:   # the origin inside the strip
        s = -(cx * nz - cz * nx) / D
        z = -(tx * cz - tz * cx) / D
        if s0 <= s <= s1 and z >= 0.0:
            return 0.0
    dist = _distance_to_piece(cx, cz, tx, tz, s0, s1)
    if s0 > -np.inf:
        dist = min(dist, _distance_to_piece(cx + s0 * tx, cz + s0 * tz, nx, nz, 0.0, np.inf))
    if s1 < np.inf:
        dist = min(dist, _distance_to_piece(cx + s1 * tx, cz + s1 * tz, nx, nz, 0.0, np.inf))
    return dist


@jit
def _far_strip(cx, cz, tx, tz, s0, s1, nx, nz):
    """``(C, K0, Ks, Kz)`` of a far segment ``{c + s tau, s in [s0, s1]}`` seen from the depth
    line ``r(z) = -z n`` (lengths relative to ``P``), docs/theory.md (T3a):

    ``C = int_0^inf dz int d/(2 rho^5) ds`` (``d = w.nu``, ``nu = (tau_z, -tau_x)``), and
    ``K_g = int_0^inf dz int g rho^-5 ds`` for ``g = 1, s, z``; ``w = c + s tau + z n``.
    """
    D = tx * nz - tz * nx
    sign = 1.0 if D > 0.0 else -1.0
    # the strip's edges, traversed counter-clockwise: (point, direction, range, normal)
    s5 = 0.0                                   # sum over edges of h M5 (w.N = h)
    v_nu = 0.0                                 # sum of (m.N) M3 for m = nu, m_s, m_z
    v_s = 0.0
    v_z = 0.0
    for edge in range(3):
        if edge == 0:      # z = 0: the segment itself
            px, pz, ex, ez, l1, l2 = cx, cz, tx, tz, s0, s1
            Nx, Nz = sign * tz, -sign * tx
        elif edge == 1:    # s = s1, z from 0 to inf
            if s1 == np.inf:
                continue
            px, pz, ex, ez, l1, l2 = cx + s1 * tx, cz + s1 * tz, nx, nz, 0.0, np.inf
            Nx, Nz = sign * nz, -sign * nx
        else:              # s = s0
            if s0 == -np.inf:
                continue
            px, pz, ex, ez, l1, l2 = cx + s0 * tx, cz + s0 * tz, nx, nz, 0.0, np.inf
            Nx, Nz = -sign * nz, sign * nx
        h = px * Nx + pz * Nz
        foot = px * ex + pz * ez
        m3, m5 = _moments(h, l1 + foot, l2 + foot)
        s5 += h * m5
        v_nu += (tz * Nx - tx * Nz) * m3
        v_s += (nz * Nx - nx * Nz) * m3
        v_z += (-tz * Nx + tx * Nz) * m3
    area = abs(D)
    c_cross_n = cx * nz - cz * nx
    tau_cross_c = tx * cz - tz * cx
    K0 = -s5 / (3.0 * area)
    Ks = (-v_s + c_cross_n * s5) / (3.0 * D * area)
    Kz = (-v_z + tau_cross_c * s5) / (3.0 * D * area)
    C = -v_nu / (6.0 * area)
    return C, K0, Ks, Kz


@jit
def _smoothstep(t):
    """0 for ``t <= 0``, 1 for ``t >= 1``, ``3 t^2 - 2 t^3`` between (C^1)."""
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    return t * t * (3.0 - 2.0 * t)


@jit
def _blend(distance, sine):
    """``(w, dw/d distance, dw/d sine)``: the weight of the closed form for a segment at
    ``distance`` from a depth line, at ``sine`` to it.  0 within ``a`` of the line or below
    ``PARALLEL_SINE``, 1 beyond ``(1 + BLEND) a`` and above twice the sine, a smooth step
    between: the share, and so F, stays continuous when a segment crosses the threshold
    as the state changes (the rule and the closed form differ by the rule's error)."""
    t_distance = (distance - 1.0) / BLEND
    t_sine = (sine - PARALLEL_SINE) / PARALLEL_SINE
    s_distance = _smoothstep(t_distance)
    s_sine = _smoothstep(t_sine)
    slope_distance = (6.0 * t_distance * (1.0 - t_distance) / BLEND * s_sine
                      if 0.0 < t_distance < 1.0 else 0.0)
    slope_sine = (6.0 * t_sine * (1.0 - t_sine) / PARALLEL_SINE * s_distance
                  if 0.0 < t_sine < 1.0 else 0.0)
    return s_distance * s_sine, slope_distance, slope_sine


@jit
def _closed_form_weight(start, tangent, s0, s1, j, px, pz, nx, nz):
    """The weight of the closed form in segment ``j``'s share on the depth line of
    ``(P, n)`` (:func:`_blend`); the rule takes the rest (docs/theory.md (T3a))."""
    tx = tangent[j, 0]
    tz = tangent[j, 1]
    sine = abs(tx * nz - tz * nx)
    if sine < PARALLEL_SINE:
        return 0.0
    distance = _strip_distance(start[j, 0] - px, start[j, 1] - pz, tx, tz, s0[j], s1[j], nx, nz)
    return _blend(distance, sine)[0]


@jit
def _closed_form_weight_gradient(start, tangent, s0, s1, j, px, pz, nx, nz):
    """:func:`_closed_form_weight` and its derivatives: ``(w, dA, dB, dn, dphi)`` with
    respect to the segment's start point and end point (an edge's two vertices; a ray's
    vertex in ``dA``), the line's normal, and the turn of a ray about its vertex.

    The distance's derivative is that of its closest points held at their parameters
    (where the distance is smallest, moving them along the pieces changes it at second
    order)."""
    zero = np.zeros(2)
    tx = tangent[j, 0]
    tz = tangent[j, 1]
    cross = tx * nz - tz * nx
    sine = abs(cross)
    if sine < PARALLEL_SINE:
        return 0.0, zero, zero, zero, 0.0
    cx = start[j, 0] - px
    cz = start[j, 1] - pz
    distance = _strip_distance(cx, cz, tx, tz, s0[j], s1[j], nx, nz)
    if distance < 1.0:
        return 0.0, zero, zero, zero, 0.0
    ray = j == 0 or j == start.shape[0] - 1
    # the closest pair: on the segment at z = 0, or an end of the segment and the line
    lam = min(max(-(cx * tx + cz * tz), s0[j]), s1[j])
    vx = cx + lam * tx
    vz = cz + lam * tz
    best = math.hypot(vx, vz)
    at_end = -1.0            # which end is the closest point (its s), if one
    depth = 0.0
    for end in (s0[j], s1[j]):
        if end == -np.inf or end == np.inf:
            continue
        ex = cx + end * tx
        ez = cz + end * tz
        z = max(0.0, -(ex * nx + ez * nz))
        gap = math.hypot(ex + z * nx, ez + z * nz)
        if gap < best:
            best, vx, vz, at_end, depth = gap, ex + z * nx, ez + z * nz, end, z
    ux = vx / best
    uz = vz / best
    d_distance_A = np.zeros(2)
    d_distance_B = np.zeros(2)
    d_distance_n = np.zeros(2)
    d_distance_phi = 0.0
    length = s1[j]
    if at_end < 0.0 or ray:        # a point of the segment (or a ray's vertex) at depth 0
        point = at_end if at_end >= 0.0 else lam
        share = 0.0 if ray else point / length
        d_distance_A[0], d_distance_A[1] = (1.0 - share) * ux, (1.0 - share) * uz
        d_distance_B[0], d_distance_B[1] = share * ux, share * uz
        if ray:
            d_distance_phi = point * (-tz * ux + tx * uz)
        if at_end >= 0.0:
            d_distance_n[0], d_distance_n[1] = depth * ux, depth * uz
    else:                          # an end of an edge and a point of the line
        if at_end == 0.0:
            d_distance_A[0], d_distance_A[1] = ux, uz
        else:
            d_distance_B[0], d_distance_B[1] = ux, uz
        d_distance_n[0], d_distance_n[1] = depth * ux, depth * uz
    weight, slope_distance, slope_sine = _blend(distance, sine)
    sign = 1.0 if cross > 0.0 else -1.0
    # d sine: tau x dn, and for an edge dtau x n with dtau = (1 - tau tau)(dB - dA)/L
    gx = sign * nz
    gz = -sign * nx
    along = gx * tx + gz * tz
    gx -= along * tx
    gz -= along * tz
    dA = slope_distance * d_distance_A
    dB = slope_distance * d_distance_B
    dn = slope_distance * d_distance_n
    dn[0] += slope_sine * sign * -tz
    dn[1] += slope_sine * sign * tx
    dphi = slope_distance * d_distance_phi
    if ray:
        dphi += slope_sine * sign * (-tz * nz - tx * nx)
    else:
        dA[0] -= slope_sine * gx / length
        dA[1] -= slope_sine * gz / length
        dB[0] += slope_sine * gx / length
        dB[1] += slope_sine * gz / length
    return weight, dA, dB, dn, dphi


@jit
def _crosses(start, tangent, s0, s1, px, pz, nx, nz, z_first):
    """Whether the depth line meets a segment at a depth beyond ``z_first``."""
    for j in range(start.shape[0]):
        if _strip_distance(start[j, 0] - (px - z_first * nx), start[j, 1] - (pz - z_first * nz),
                           tangent[j, 0], tangent[j, 1], s0[j], s1[j], nx, nz) == 0.0:
            return True
    return False


@jit
def _near_share(d, ta, tb, rules):
    """A segment's share of ``P_inf Omega_D - I_D`` at a target: ``P_inf`` times the angle of
    its inner piece, plus its boundary integrals (:mod:`wetsim.kernels.domain`)."""
    t1 = _inner_radius(d)
    share = _outer_integral(d, t1, ta, tb)
    na = max(ta, -t1)
    nb = min(tb, t1)
    if na < nb:
        share += P_INF * _sweep(d, na, nb) + d * _inner_remainder(d, t1, na, nb, rules)
    return share


@jit
def _line_integral(start, tangent, s0, s1, arc, vertices, scale, px, pz, nx, nz,
                   depths, weights, rules):
    """``int_0^inf I_D(P - z n) dz`` on one depth line: far segments in closed form, near
    ones and ``Omega_D`` at the rule's nodes (``depths``, ``weights``)."""
    n_seg = start.shape[0]
    crossing = _crosses(start, tangent, s0, s1, px, pz, nx, nz, depths[0])
    total = 0.0
    omega = 0.0
    for q in range(depths.shape[0]):
        if q == 0 or crossing:    # Omega_D changes along the line only where it crosses
            omega = _solid_angle_at(start, tangent, s0, s1, vertices, scale, arc,
                                    px - depths[q] * nx, pz - depths[q] * nz, ON_BOUNDARY_RTOL)
        total += weights[q] * P_INF * omega
    for j in range(n_seg):
        closed = _closed_form_weight(start, tangent, s0, s1, j, px, pz, nx, nz)
        if closed > 0.0:
            C, _, _, _ = _far_strip(start[j, 0] - px, start[j, 1] - pz, tangent[j, 0],
                                    tangent[j, 1], s0[j], s1[j], nx, nz)
            total -= closed * C
        if closed < 1.0:
            by_rule = 0.0
            for q in range(depths.shape[0]):
                d, ta, tb = _local(start, tangent, s0, s1, j, px - depths[q] * nx,
                                   pz - depths[q] * nz)
                by_rule += weights[q] * _near_share(d, ta, tb, rules)
            total -= (1.0 - closed) * by_rule
    return total


@jit_parallel
def _line_integral_kernel(start, tangent, s0, s1, arc, vertices, scale, points, normals,
                          depths, weights, rules):
    out = np.empty(points.shape[0])
    for m in numba.prange(points.shape[0]):
        out[m] = _line_integral(start, tangent, s0, s1, arc, vertices, scale, points[m, 0],
                                points[m, 1], normals[m, 0], normals[m, 1], depths, weights,
                                rules)
    return out


@jit
def _far_vertex_flux(cx, cz, nx, nz):
    """``int_0^inf (1, z) V(w) dz`` for a vertex farther than ``a`` from the depth line,
    ``V(w) = Q(|w|) w / |w|^2 = w / (2 |w|^5)``, ``w = c + z n``; returns ``(E0x, E0z, E1x,
    E1z)``, docs/theory.md (T3a)."""
    px = -nz                      # n_perp
    pz = nx
    b = cx * px + cz * pz
    zeta = cx * nx + cz * nz
    m3, m5 = _moments(b, zeta, np.inf)
    t = 1.0 / (3.0 * math.sqrt(b * b + zeta * zeta) ** 3)     # int_zeta^inf u rho^-5 du
    a0 = 0.5 * b * m5
    c0 = 0.5 * t
    a1 = 0.5 * b * (t - zeta * m5)
    c1 = 0.5 * (m3 - b * b * m5 - zeta * t)
    return a0 * px + c0 * nx, a0 * pz + c0 * nz, a1 * px + c1 * nx, a1 * pz + c1 * nz


@jit
def _rule_vertex_flux(cx, cz, nx, nz, depths, weights):
    """The rule's ``sum_q w_q (1, z_q) V(c + z_q n)`` (:func:`_far_vertex_flux`), with the
    whole ``Q`` of :func:`wetsim.kernels.potentials.Q_scalar`."""
    e0x = e0z = e1x = e1z = 0.0
    for q in range(depths.shape[0]):
        wx = cx + depths[q] * nx
        wz = cz + depths[q] * nz
        rho2 = wx * wx + wz * wz
        v = weights[q] * Q_scalar(math.sqrt(rho2)) / rho2
        e0x += v * wx
        e0z += v * wz
        e1x += v * depths[q] * wx
        e1z += v * depths[q] * wz
    return e0x, e0z, e1x, e1z


@jit_parallel
def _line_derivative_kernel(start, tangent, s0, s1, points, normals, depths, weights, rules):
    n_seg = start.shape[0]
    n_vert = n_seg - 1
    n_lines = points.shape[0]
    dx = np.zeros((n_lines, n_vert))
    dz = np.zeros((n_lines, n_vert))
    moment = np.zeros((n_lines, 2))
    for m in numba.prange(n_lines):
        px = points[m, 0]
        pz = points[m, 1]
        nx = normals[m, 0]
        nz = normals[m, 1]
        closed = np.empty(n_seg)
        for j in range(n_seg):
            ux = tangent[j, 1]     # the segment's outward normal
            uz = -tangent[j, 0]
            closed[j], dA, dB, dn, _ = _closed_form_weight_gradient(start, tangent, s0, s1, j,
                                                                    px, pz, nx, nz)
            w_start = 0.0
            w_end = 0.0
            z_moment = 0.0
            if closed[j] > 0.0:
                C, K0, Ks, Kz = _far_strip(start[j, 0] - px, start[j, 1] - pz, tangent[j, 0],
                                           tangent[j, 1], s0[j], s1[j], nx, nz)
                if j == 0 or j == n_seg - 1:
                    a = b = 1.5 * K0
                else:
                    b = 1.5 * Ks / s1[j]
                    a = 1.5 * K0 - b
                w_start += closed[j] * a
                w_end += closed[j] * b
                z_moment += closed[j] * 1.5 * Kz
            if closed[j] < 1.0:
                share = 1.0 - closed[j]
                by_rule = 0.0
                for q in range(depths.shape[0]):
                    rx = px - depths[q] * nx
                    rz = pz - depths[q] * nz
                    a, b = _hat_integrals(start, tangent, s0, s1, j, rx, rz, rules)
                    w_start += share * weights[q] * a
                    w_end += share * weights[q] * b
                    m0 = a if j == 0 or j == n_seg - 1 else a + b
                    z_moment += share * weights[q] * depths[q] * m0
                    if closed[j] > 0.0:
                        d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
                        by_rule += weights[q] * _near_share(d, ta, tb, rules)
                if closed[j] > 0.0:   # the blend's own change: -(C - rule) dw
                    gap = -(C - by_rule)
                    first = j - 1 if j >= 1 else 0     # the vertex of dA (a ray's own)
                    dx[m, first] += gap * dA[0]
                    dz[m, first] += gap * dA[1]
                    if 1 <= j <= n_vert - 1:
                        dx[m, j] += gap * dB[0]
                        dz[m, j] += gap * dB[1]
                    moment[m, 0] -= gap * dn[0]
                    moment[m, 1] -= gap * dn[1]
            if j >= 1:   # segment j starts at vertex j - 1
                dx[m, j - 1] += ux * w_start
                dz[m, j - 1] += uz * w_start
            if j <= n_vert - 1:
                dx[m, j] += ux * w_end
                dz[m, j] += uz * w_end
            moment[m, 0] -= ux * z_moment
            moment[m, 1] -= uz * z_moment
        # the flux through the end of a segment, V x dv, cancels between the two segments
        # of a vertex only when both are integrated alike (docs/theory.md (T3a))
        for k in range(n_vert):
            change = closed[k] - closed[k + 1]      # the ending segment's minus the starting one's
            if change == 0.0:
                continue
            cx = start[k + 1, 0] - px
            cz = start[k + 1, 1] - pz
            f0x, f0z, f1x, f1z = _far_vertex_flux(cx, cz, nx, nz)
            r0x, r0z, r1x, r1z = _rule_vertex_flux(cx, cz, nx, nz, depths, weights)
            dx[m, k] += change * (f0z - r0z)
            dz[m, k] -= change * (f0x - r0x)
            moment[m, 0] -= change * (f1z - r1z)
            moment[m, 1] += change * (f1x - r1x)
    return dx, dz, moment


@jit_parallel
def _line_turn_kernel(start, tangent, s0, s1, points, normals, depths, weights, rules):
    last = start.shape[0] - 1
    out = np.zeros(points.shape[0])
    for m in numba.prange(points.shape[0]):
        px = points[m, 0]
        pz = points[m, 1]
        nx = normals[m, 0]
        nz = normals[m, 1]
        closed, _, _, _, dphi = _closed_form_weight_gradient(start, tangent, s0, s1, last,
                                                             px, pz, nx, nz)
        if closed > 0.0:
            C, _, Ks, _ = _far_strip(start[last, 0] - px, start[last, 1] - pz,
                                     tangent[last, 0], tangent[last, 1], s0[last], s1[last],
                                     nx, nz)
            out[m] -= closed * 1.5 * Ks
        if closed < 1.0:
            by_rule = 0.0
            for q in range(depths.shape[0]):
                d, ta, tb = _local(start, tangent, s0, s1, last, px - depths[q] * nx,
                                   pz - depths[q] * nz)
                f0, f1 = _segment_f_moments(d, ta, tb, rules, True)
                out[m] += (1.0 - closed) * weights[q] * (ta * f0 - f1)
                by_rule += weights[q] * _near_share(d, ta, tb, rules)
            if closed > 0.0:    # the blend's own change
                out[m] -= (C - by_rule) * dphi
    return out


def _lines(points, normals):
    points = np.ascontiguousarray(points, dtype=np.float64)
    normals = np.ascontiguousarray(normals, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or normals.shape != points.shape:
        raise ValueError(f"points and normals must both have shape (M, 2), got "
                         f"{points.shape} and {normals.shape}")
    return points, normals


def _rule(rule):
    depths, weights = (np.ascontiguousarray(a, dtype=np.float64) for a in rule)
    if depths.ndim != 1 or depths.shape != weights.shape or not np.all(depths > 0.0):
        raise ValueError("a depth rule is (nodes > 0, weights) of one length")
    return depths, weights


def depth_line_integral(boundary, points, normals, rule):
    """``int_0^inf I_D(P_m - z n_m) dz`` (a) for each depth line; (M,).

    docs/theory.md (T3a): the segments farther than ``a`` from a line in closed form (exact,
    to infinite depth), the others and ``Omega_D`` by ``rule = (nodes, weights)`` of
    ``z`` (the rule of (T3), tail included)."""
    points, normals = _lines(points, normals)
    depths, weights = _rule(rule)
    start, tangent, s0, s1 = _segment_table(boundary)
    lengths = s1[1:-1]
    scale = (np.concatenate([lengths[:1], lengths, lengths[-1:]]) if lengths.size
             else np.ones(2))
    return _line_integral_kernel(start, tangent, s0, s1, _arc_at_infinity(boundary),
                                 boundary.vertices, scale, points, normals, depths, weights,
                                 _RULES)


def depth_line_derivatives(boundary, points, normals, rule):
    """Derivatives of :func:`depth_line_integral` ``J_m`` with the points and normals fixed.

    Returns ``(dx, dz, moment)``: ``dJ_m/dx_k``, ``dJ_m/dz_k`` (M, N) for the boundary's
    vertex ``k`` moved (docs/theory.md (D9), the rays dragged), and ``moment`` (M, 2)
    ``int_0^inf z grad I_D(P_m - z n_m) dz`` (the line's rotation: ``dJ/dn = -moment``).
    The translation of a line is minus the sum of the vertex derivatives."""
    points, normals = _lines(points, normals)
    depths, weights = _rule(rule)
    start, tangent, s0, s1 = _segment_table(boundary)
    return _line_derivative_kernel(start, tangent, s0, s1, points, normals, depths, weights,
                                   _RULES)


def depth_line_ray_turn(boundary, points, normals, rule):
    """``dJ_m/dphi`` (M,) of :func:`depth_line_integral` when the outgoing ray turns
    counter-clockwise by ``phi`` about its vertex (docs/theory.md (D9a))."""
    points, normals = _lines(points, normals)
    depths, weights = _rule(rule)
    start, tangent, s0, s1 = _segment_table(boundary)
    return _line_turn_kernel(start, tangent, s0, s1, points, normals, depths, weights, _RULES)
