"""Domain integrals I_D, solid angles and derivatives (docs/theory.md section 2)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from wetsim.kernels import domain as dm
from wetsim.kernels import potentials as pt

WHOLE_PLANE = 16.0 / 3.0


@pytest.fixture(autouse=True)
def _raise_numpy_errors():
    old = np.seterr(all="raise")
    yield
    np.seterr(**old)


def lower_half_plane():
    return dm.Boundary([[0.0, 0.0]], [1.0, 0.0], [-1.0, 0.0])


def wedge(alpha, b=0.3):
    """Apex at the origin, faces along angles b and b + alpha, interior between them."""
    return dm.Boundary(
        [[0.0, 0.0]], [math.cos(b + alpha), math.sin(b + alpha)], [math.cos(b), math.sin(b)]
    )


def curved_domain():
    """A liquid-like domain: curved interface from infinity, a kink, a wavy floor."""
    s = np.linspace(0.0, 3.0, 9)
    verts = np.c_[s * math.cos(0.9) + 0.1 * np.sin(2 * s), s * math.sin(0.9) + 0.2 * s**2 / 3]
    verts = np.r_[verts[::-1], [[-0.7, 0.05], [-1.6, -0.1], [-2.5, 0.0]]]
    return dm.Boundary(verts, [math.cos(1.1), math.sin(1.1)], [-1.0, 0.0])


# ---------------------------------------------------------------- brute force


def _in_wedge(p, alpha, b):
    return 0.0 < (math.atan2(p[1], p[0]) - b) % (2.0 * math.pi) < alpha


def _radial_integral(lo, hi):
    """int_lo^hi rho f(rho) drho by quad, cut at rho = 1."""
    total = 0.0
    for a, c in ((lo, min(hi, 1.0)), (max(lo, 1.0), hi)):
        if a < c:
            total += quad(lambda s: s * pt.f_scalar(s), a, c, epsabs=1e-13, epsrel=1e-11, limit=200)[0]
    return total


def _wedge_brute_force(alpha, r, b=0.3):
    """I over the wedge by 2D quadrature in polar coordinates around the target r."""
    r = np.asarray(r, dtype=float)
    faces = [np.array([math.cos(b), math.sin(b)]), np.array([math.cos(b + alpha), math.sin(b + alpha)])]

    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    def along(phi):  # int rho f over the parts of the ray r + rho e(phi) inside the wedge
        e = np.array([math.cos(phi), math.sin(phi)])
        cuts = []
        for u in faces:  # r + rho e = s u, rho > 0, s > 0
            if cross(e, u) != 0.0:
                rho, s = -cross(r, u) / cross(e, u), cross(e, r) / cross(e, u)
                if rho > 0.0 and s > 0.0:
                    cuts.append(rho)
        ends = [0.0, *sorted(cuts), np.inf]
        total = 0.0
        for lo, hi in zip(ends[:-1], ends[1:]):
            probe = 0.5 * (lo + hi) if hi < np.inf else lo + 1.0
            if _in_wedge(r + probe * e, alpha, b):
                total += _radial_integral(lo, hi)
        return total

    # the integrand in phi is smooth between: the apex direction, the face
    # directions (crossings go to infinity) and the unit-circle crossings.
    kinks = [math.atan2(-r[1], -r[0])]
    for u in faces:
        kinks += [math.atan2(u[1], u[0]), math.atan2(-u[1], -u[0])]
        ur = u @ r
        disc = ur * ur - (r @ r - 1.0)
        if disc > 0.0:
            for s in (ur - math.sqrt(disc), ur + math.sqrt(disc)):
                if s > 0.0:
                    kinks.append(math.atan2(s * u[1] - r[1], s * u[0] - r[0]))
    ends = sorted({-math.pi, math.pi, *kinks})
    return sum(
        quad(along, lo, hi, epsabs=1e-13, epsrel=1e-12, limit=200)[0]
        for lo, hi in zip(ends[:-1], ends[1:])
        if hi - lo > 1e-14
    )


# ---------------------------------------------------------------- container


@pytest.mark.parametrize("vertices, dir_in, dir_out, message", [
    (np.zeros((0, 2)), [1.0, 0.0], [-1.0, 0.0], r"vertices must have shape \(N >= 1, 2\), got \(0, 2\)"),
    (np.zeros((3,)), [1.0, 0.0], [-1.0, 0.0], r"vertices must have shape \(N >= 1, 2\), got \(3,\)"),
    ([[0.0, math.nan]], [1.0, 0.0], [-1.0, 0.0], "vertices must be finite"),
    ([[0.0, 0.0]], [1.0, 0.1], [-1.0, 0.0], r"dir_in must be a unit vector of shape \(2,\)"),
    ([[0.0, 0.0]], [1.0, 0.0], [0.0, 0.0, 1.0], r"dir_out must be a unit vector of shape \(2,\)"),
    ([[0.0, 0.0], [0.0, 0.0]], [1.0, 0.0], [-1.0, 0.0], "consecutive vertices must be distinct"),
    ([[0.0, 0.0], [0.0, 1.0]], [1.0, 0.0], [1.0, 0.0], "dir_in == dir_out: the arc at infinity"),
])
def test_boundary_validation(vertices, dir_in, dir_out, message):
    with pytest.raises(ValueError, match=message):
        dm.Boundary(vertices, dir_in, dir_out)


def test_complement_keeps_the_vertices():
    b = curved_domain().complement()
    assert b.vertices.flags.c_contiguous and b.n_vertices == 12


# ---------------------------------------------------------------- half-plane

HEIGHTS = np.array([-4.0, -1.0, -0.6, -1e-6, -1e-9, 0.0, 1e-9, 1e-6, 0.3, 0.999, 1.0, 1.5, 7.0])


def test_half_plane_from_a_ray_pair():
    targets = np.c_[np.full(HEIGHTS.size, 0.37), HEIGHTS]
    values = dm.domain_integral(lower_half_plane(), targets)
    assert np.allclose(values, pt.half_plane(HEIGHTS), rtol=0, atol=1e-12)


def test_half_plane_from_many_collinear_vertices():
    rng = np.random.default_rng(3)
    xs = np.sort(rng.uniform(-4.0, 4.0, 60))[::-1]
    boundary = dm.Boundary(np.c_[xs, np.zeros_like(xs)], [1.0, 0.0], [-1.0, 0.0])
    x_targets = np.r_[xs[[0, 7, 30, 59]], -6.0, 0.123, 5.0]  # above vertices and between
    targets = np.array([[x, z] for x in x_targets for z in HEIGHTS])
    values = dm.domain_integral(boundary, targets)
    assert np.allclose(values, pt.half_plane(targets[:, 1]), rtol=0, atol=1e-12)


def test_tilted_half_plane_depends_on_signed_distance_only():
    phi = 0.7  # boundary line through (1, 2) along (cos phi, sin phi), domain on its left
    t = np.array([math.cos(phi), math.sin(phi)])
    left = np.array([-t[1], t[0]])
    corners = np.array([1.0, 2.0]) + np.outer([-2.0, -0.5, 0.25, 1.5], t)
    boundary = dm.Boundary(corners, -t, t)
    depth = np.array([2.0, 0.8, 1e-9, 0.0, -1e-7, -0.4, -3.0])
    targets = np.array([1.0, 2.0]) + np.outer(depth, left) + 0.3 * t
    assert np.allclose(dm.domain_integral(boundary, targets), pt.half_plane(-depth), rtol=0, atol=1e-12)


def test_half_plane_gradient_is_dh_dz():
    z = np.array([-2.0, -0.5, -1e-8, 0.0, 0.4, 1.0, 3.0])
    expected = np.where(np.abs(z) <= 1.0, -2.0, -2.0 / np.maximum(np.abs(z), 1.0) ** 4)
    grad = dm.domain_gradient(lower_half_plane(), np.c_[np.full(z.size, -0.8), z])
    assert np.allclose(grad[:, 0], 0.0, atol=1e-14)
    assert np.allclose(grad[:, 1], expected, rtol=0, atol=1e-13)


# ---------------------------------------------------------------- wedges


def _wedge_targets(alpha, b=0.3):
    mid = b + alpha / 2

    def at(radius, angle):
        return (radius * math.cos(angle), radius * math.sin(angle))

    return np.array(
        [
            at(0.8, mid),  # inside
            at(2.5, mid),  # inside, beyond the cut-off
            at(0.5, mid + math.pi),  # outside
            at(0.7, b),  # on a face
            at(1.4, b + alpha),  # on the other face
            at(0.01, mid + 0.2),  # near the corner
            at(0.05, b - 0.3),
            at(0.3, b + alpha + 0.4),
        ]
    )


@pytest.mark.parametrize("alpha", [0.5, 1.5, 2.5, 4.0])
def test_wedge_against_brute_force(alpha):
    targets = _wedge_targets(alpha)
    expected = np.array([_wedge_brute_force(alpha, r) for r in targets])
    assert np.allclose(dm.domain_integral(wedge(alpha), targets), expected, rtol=0, atol=1e-8)


@pytest.mark.parametrize("alpha", [0.5, 1.5, 2.5, 4.0])
def test_wedge_apex(alpha):
    apex = np.zeros((1, 2))
    assert dm.solid_angle(wedge(alpha), apex)[0] == pytest.approx(alpha, rel=1e-14)
    # every ray from the apex lies in the wedge for a length 0 or infinity
    assert dm.domain_integral(wedge(alpha), apex)[0] == pytest.approx(pt.P_INF * alpha, rel=1e-14)


@pytest.mark.parametrize("alpha", [0.5, 2.5, 4.0])
def test_wedge_and_complement_fill_the_plane(alpha):
    rng = np.random.default_rng(int(alpha * 10))
    targets = np.r_[_wedge_targets(alpha), rng.normal(scale=1.5, size=(30, 2)), [[0.0, 0.0]]]
    w = wedge(alpha)
    total = dm.domain_integral(w, targets) + dm.domain_integral(w.complement(), targets)
    assert np.allclose(total, WHOLE_PLANE, rtol=0, atol=1e-13)


def test_curved_domain_and_complement_fill_the_plane():
    b = curved_domain()
    rng = np.random.default_rng(5)
    targets = np.r_[b.vertices, 0.5 * (b.vertices[1:] + b.vertices[:-1]), rng.uniform(-3, 3, (40, 2))]
    total = dm.domain_integral(b, targets) + dm.domain_integral(b.complement(), targets)
    assert np.allclose(total, WHOLE_PLANE, rtol=0, atol=1e-13)


def test_gauss_order_is_converged():
    b = curved_domain()
    rng = np.random.default_rng(8)
    targets = np.r_[b.vertices, b.vertices[3] + rng.normal(size=(30, 2)) * np.logspace(-9, 0, 30)[:, None]]
    start, tangent, s0, s1 = dm._segment_table(b)
    high = dm._integral_kernel(
        start, tangent, s0, s1, dm._arc_at_infinity(b), targets, dm.gauss_rules([(math.inf, 48)])
    )
    assert np.allclose(dm.domain_integral(b, targets), high, rtol=0, atol=1e-14)


def test_shorter_rules_on_short_pieces_match_order_40():
    """The inner pieces' order by half-width (domain.GAUSS_ORDER_BY_HALF_WIDTH) against
    order 40 everywhere, for int g dt, int f dt and int f t dt on random pieces, many short."""
    rng = np.random.default_rng(12)
    reference = dm.gauss_rules([(math.inf, 40)])
    worst = 0.0
    for _ in range(4000):
        d = rng.uniform(-1.0, 1.0) * rng.uniform() ** 2
        t1 = math.sqrt((1.0 - d) * (1.0 + d))
        a = rng.uniform(-t1, t1)
        b = min(t1, a + 10.0 ** rng.uniform(-3.0, 0.4))
        results = [(dm._inner_remainder(d, t1, a, b, rules), *dm._inner_moments(d, t1, a, b, rules))
                   for rules in (dm._RULES, reference)]
        worst = max(worst, *np.abs(np.subtract(*results)))
    assert worst < 5e-15


# ---------------------------------------------------------------- solid angle


def test_solid_angle_half_plane():
    targets = np.c_[np.full(HEIGHTS.size, 0.37), HEIGHTS]
    expected = np.where(HEIGHTS < 0, 2 * math.pi, np.where(HEIGHTS > 0, 0.0, math.pi))
    assert np.array_equal(dm.solid_angle(lower_half_plane(), targets), expected)


def test_solid_angle_curved_domain():
    b = curved_domain()
    v = b.vertices
    outside = np.array([[-1.0, 0.5], [0.2, 1.5], [-5.0, 40.0]])  # the "liquid" side
    inside = np.array([[-1.0, -0.5], [3.0, 0.5], [10.0, 1.0]])
    edges = 0.5 * (v[1:] + v[:-1])
    on_rays = np.array([v[0] + 3.0 * b.dir_in, v[-1] + 2.0 * b.dir_out])
    omega = dm.solid_angle(b, np.r_[inside, outside, edges, on_rays, v])
    assert np.array_equal(omega[:3], np.full(3, 2 * math.pi))
    assert np.array_equal(omega[3:6], np.zeros(3))
    assert np.allclose(omega[6 : 6 + len(edges) + 2], math.pi, rtol=1e-15)
    # interior angle at each vertex from its two adjacent directions
    ahead = np.r_[v[1:], [v[-1] + b.dir_out]] - v
    behind = np.r_[[v[0] + b.dir_in], v[:-1]] - v
    expected = (np.arctan2(behind[:, 1], behind[:, 0]) - np.arctan2(ahead[:, 1], ahead[:, 0])) % (2 * math.pi)
    assert np.allclose(omega[-len(v) :], expected, rtol=1e-14)


# ---------------------------------------------------------------- derivatives

STEP = 1e-5


def _derivative_targets(b):
    rng = np.random.default_rng(11)
    v = b.vertices
    return np.r_[rng.uniform(-2.5, 2.5, (8, 2)), v[[0, 4, 9]], v[5:6] + [0.02, -0.01], v[8:9] + [0.0, 1e-7]]


@pytest.mark.parametrize("boundary", [curved_domain(), wedge(4.0)], ids=["curved", "wedge"])
def test_gradient_against_finite_differences(boundary):
    targets = _derivative_targets(curved_domain())
    grad = dm.domain_gradient(boundary, targets)
    for c in range(2):
        e = np.zeros(2)
        e[c] = STEP
        fd = (dm.domain_integral(boundary, targets + e) - dm.domain_integral(boundary, targets - e)) / (2 * STEP)
        assert np.allclose(grad[:, c], fd, rtol=1e-6, atol=1e-8)


def _moved(b, k, c, step):
    v = b.vertices.copy()
    v[k, c] += step
    return dm.Boundary(v, b.dir_in, b.dir_out)


@pytest.mark.parametrize("boundary", [curved_domain(), wedge(1.5)], ids=["curved", "wedge"])
def test_vertex_derivatives_against_finite_differences(boundary):
    targets = _derivative_targets(curved_domain())
    dx, dz = dm.vertex_derivatives(boundary, targets)
    assert dx.shape == dz.shape == (len(targets), boundary.n_vertices)
    for k in range(boundary.n_vertices):
        for c, analytic in ((0, dx), (1, dz)):
            fd = (
                dm.domain_integral(_moved(boundary, k, c, STEP), targets)
                - dm.domain_integral(_moved(boundary, k, c, -STEP), targets)
            ) / (2 * STEP)
            assert np.allclose(analytic[:, k], fd, rtol=1e-6, atol=1e-8)


def test_rigid_translation_of_the_boundary_is_minus_the_gradient():
    b = curved_domain()
    targets = _derivative_targets(b)
    dx, dz = dm.vertex_derivatives(b, targets)
    grad = dm.domain_gradient(b, targets)
    assert np.allclose(dx.sum(axis=1), -grad[:, 0], rtol=0, atol=1e-13)
    assert np.allclose(dz.sum(axis=1), -grad[:, 1], rtol=0, atol=1e-13)


@pytest.mark.parametrize("boundary", [curved_domain(), wedge(2.5)], ids=["curved", "wedge"])
def test_comoving_derivative_against_finite_differences(boundary):
    total = dm.comoving_derivative(boundary)
    for k in range(boundary.n_vertices):
        for c in range(2):
            plus, minus = _moved(boundary, k, c, STEP), _moved(boundary, k, c, -STEP)
            fd = (
                dm.domain_integral(plus, plus.vertices[k : k + 1])[0]
                - dm.domain_integral(minus, minus.vertices[k : k + 1])[0]
            ) / (2 * STEP)
            assert total[k, c] == pytest.approx(fd, rel=1e-6, abs=1e-8)


@pytest.mark.parametrize("boundary", [curved_domain(), wedge(1.5)], ids=["curved", "wedge"])
def test_ray_turn_derivative_against_finite_differences(boundary):
    """docs/theory.md (D9a): turning the outgoing ray about its vertex."""
    targets = np.r_[_derivative_targets(curved_domain()),
                    boundary.vertices[-1:] + np.outer([0.3, 2.0], boundary.dir_out)]
    phi = math.atan2(boundary.dir_out[1], boundary.dir_out[0])

    def turned(step):
        return dm.Boundary(boundary.vertices, boundary.dir_in,
                           [math.cos(phi + step), math.sin(phi + step)])

    fd = (dm.domain_integral(turned(STEP), targets)
          - dm.domain_integral(turned(-STEP), targets)) / (2 * STEP)
    assert np.allclose(dm.ray_turn_derivative(boundary, targets), fd, rtol=1e-6, atol=1e-8)


# ------------------------------------------------- angles of far edges, telescoped

def test_far_edges_crossing_the_cut_of_atan2_give_the_half_plane():
    """A vertical boundary with many vertices passes left of every target, so its far
    edges cross the targets' negative x axis: (D7) must still give h of the depth."""
    rng = np.random.default_rng(5)
    zs = np.sort(rng.uniform(-40.0, 40.0, 150))[::-1]
    boundary = dm.Boundary(np.c_[np.zeros_like(zs), zs], [0.0, 1.0], [0.0, -1.0])  # x > 0
    depth = np.array([0.0, 1e-9, 0.3, 0.99, 1.0, 1.7, 3.0, 12.0])
    targets = np.array([[x, z] for x in depth for z in (zs[40], 0.5 * (zs[70] + zs[71]), 7.3)])
    assert np.allclose(dm.domain_integral(boundary, targets), pt.half_plane(-targets[:, 0]),
                       rtol=0, atol=1e-12)


def _per_segment_integral(boundary, r):
    """(D7) with every piece's angle summed one by one (no telescoping): a second route."""
    start, tangent, s0, s1 = dm._segment_table(boundary)
    omega1, integral = dm._arc_at_infinity(boundary), 0.0
    for j in range(len(start)):
        d, ta, tb = dm._local(start, tangent, s0, s1, j, r[0], r[1])
        angle, part = dm._segment_potential(d, ta, tb, dm._RULES)
        omega1 += angle
        integral += part
    return pt.P_INF * omega1 - integral


def test_telescoped_angles_of_a_spiral_match_the_per_segment_sum():
    """A boundary winding three times around the targets crosses their cut many times."""
    theta = np.arange(0.0, 6.0 * math.pi, 0.2)
    radius = 3.0 + theta / math.pi
    spiral = np.c_[radius * np.cos(theta), radius * np.sin(theta)]
    boundary = dm.Boundary(spiral, [-1.0, 0.0], [math.cos(theta[-1]), math.sin(theta[-1])])
    targets = np.array([[0.1, 0.2], [0.0, 0.0], [-2.5, 0.01], [4.0, -0.3], [-6.2, 1e-12]])
    values = dm.domain_integral(boundary, targets)
    expected = [_per_segment_integral(boundary, r) for r in targets]
    assert np.allclose(values, expected, rtol=0, atol=1e-12)


def _circle_polygon(spacing, radius=20.0, half_angle=1.0):
    """Vertices every ``spacing`` on the circle whose top touches the origin, walked from
    +x to -x with the disc on the left, rays along the tangents at the ends; and the index
    of the top vertex."""
    n = int(round(radius * half_angle / spacing))
    angle = np.linspace(half_angle, -half_angle, 2 * n + 1)
    vertices = np.column_stack([radius * np.sin(angle), radius * (np.cos(angle) - 1.0)])
    dir_in = np.array([math.cos(angle[0]), -math.sin(angle[0])])
    dir_out = np.array([-math.cos(angle[-1]), math.sin(angle[-1])])
    return dm.Boundary(vertices, dir_in, dir_out), vertices, n


def test_vertex_deficit_is_the_polygons_departure_from_the_curve():
    """(D16): at a vertex of a polygon inscribed in a circle (R_c = 20 a) the potential
    falls short of the circle's by kappa h^2 / 6; corrected, it no longer depends on the
    spacing h (to 1e-5 up to h = 0.25 a, where the shortfall is 5e-4), while the raw
    vertex value moves by the full shortfall."""
    def at_top(spacing):
        boundary, vertices, top = _circle_polygon(spacing)
        raw = dm.domain_integral(boundary, vertices[top:top + 1])[0]
        # walked towards +x: the left neighbour first
        deficit = dm.vertex_deficit(vertices[top + 1:top + 2], vertices[top:top + 1],
                                    vertices[top - 1:top])[0]
        return raw, deficit

    raw_fine, deficit_fine = at_top(0.02)
    for spacing in (0.25, 0.1, 0.05):
        raw, deficit = at_top(spacing)
        assert deficit == pytest.approx(spacing ** 2 / (6 * 20.0), rel=1e-3)
        assert raw_fine - raw == pytest.approx(deficit - deficit_fine, rel=0.02)
        assert abs((raw + deficit) - (raw_fine + deficit_fine)) < 0.02 * deficit


def test_the_kernel_integrates_to_one_along_a_line():
    """KERNEL_LINE_INTEGRAL, the weight of (D16): int_0^inf f(r) dr by adaptive quadrature."""
    inside = quad(pt.f_scalar, 0.0, 1.0)[0]
    outside = quad(pt.f_scalar, 1.0, math.inf)[0]
    assert inside == pytest.approx(5.0 / 8.0, rel=1e-10)
    assert inside + outside == pytest.approx(dm.KERNEL_LINE_INTEGRAL, rel=1e-10)
