"""Vectorial force transmission and the Laplace limit of the surface stress.

docs/theory.md sections 4 and 5.
"""

import functools
import math

import numpy as np
import pytest

from wetsim.cases.resolution import PRESETS, Resolution
from wetsim.kernels.domain import Boundary, domain_gradient
from wetsim.kernels.potentials import beta, half_plane
from wetsim.physics.interface import SolidShape
from wetsim.physics.rigid_wedge import RigidWedgeProblem
from wetsim.physics.stress import normal_stress, surface_force
from wetsim.physics.transmission import (
    DEPTH_NODES,
    DEPTH_WEIGHTS,
    depth_integral,
    laplace_stress,
    surface_frames,
    vectorial_traction,
)

UPPER_HALF_PLANE = Boundary(np.zeros((1, 2)), np.array([-1.0, 0.0]), np.array([1.0, 0.0]))
#: Liquid quadrant {x < 0, z > 0}: wet solid surface x < 0, liquid-vapour interface up the z axis.
QUADRANT = Boundary(np.zeros((1, 2)), np.array([-1.0, 0.0]), np.array([0.0, 1.0]))
#: A liquid so far away (z > 1e5) that I_L < 1e-15 on the solid: a dry solid.
NO_LIQUID = Boundary(np.array([[0.0, 1e5]]), np.array([-1.0, 0.0]), np.array([1.0, 0.0]))


def flat_surface(x):
    """Nodes of the flat solid z = 0 at abscissae ``x`` and their frames (t = e_x, n = e_z)."""
    nodes = np.column_stack([x, np.zeros_like(x)])
    return (nodes, *surface_frames(nodes))


def mirrored(resolution):
    """Abscissae ``-s_N .. -s_1, 0, s_1 .. s_N`` from a resolution's node arclengths."""
    s = resolution.arclengths()
    return np.concatenate([-s[:0:-1], s])


def half_plane_depth_integral(d):
    """``int_d^inf h(u) du``: ``2 - 8 d/3 + d^2`` (d <= 1), ``1/(3 d^2)`` (d >= 1)."""
    return np.where(d <= 1.0, 2.0 - 8.0 * d / 3.0 + d * d, 1.0 / (3.0 * np.maximum(d, 1.0) ** 2))


def test_depth_rule_integrates_the_half_plane_potential_to_two():
    assert DEPTH_WEIGHTS @ half_plane(DEPTH_NODES) == pytest.approx(2.0, abs=1e-11)


@pytest.mark.parametrize("theta_Y", [0.5, 2.0])
def test_depth_integral_below_a_liquid_half_plane(theta_Y):
    """F = -2 beta on the surface; from depth d, normal tilted by alpha: -beta H(d)/cos(alpha).

    The tilt and the depth move the kink of I_L (unit circle tangent to the
    liquid boundary) through the quadrature panels.
    """
    x = np.array([-1e3, -2.5, 0.0, 0.3, 40.0])
    nodes, _, normals = flat_surface(x)
    F = depth_integral(theta_Y, UPPER_HALF_PLANE, nodes, normals)
    assert np.allclose(F, -(1.0 + math.cos(theta_Y)), rtol=0, atol=1e-10)
    d = np.linspace(0.0, 1.5, 61)
    for alpha in (0.0, 0.3, 1.0):
        normals = np.tile([math.sin(alpha), math.cos(alpha)], (len(d), 1))
        F = depth_integral(theta_Y, UPPER_HALF_PLANE, np.column_stack([0.0 * d, -d]), normals)
        exact = -beta(theta_Y) * half_plane_depth_integral(d) / math.cos(alpha)
        assert np.max(np.abs(F - exact)) < (1e-8 if alpha == 0.0 else 1e-7)


def test_depth_integral_next_to_a_liquid_quadrant():
    """Exact for |x| >= 1, where f = 3/(2 rho^5) over the whole liquid: dry F = -beta/(4 x^2).

    ``int_0^inf dz int_{x'<0, z'>0} 3/(2 rho^5) = int_x^inf dv/(2 v^3)``; the
    wet side is the half-plane minus the mirror quadrant.  So F -> -2 beta =
    -(1 + cos theta_Y) on the wet side, F -> 0 on the dry side, both as x^-2.
    """
    theta_Y = 0.96
    X = np.array([1.0, 2.0, 5.0, 20.0, 1000.0])
    nodes, _, normals = flat_surface(np.concatenate([-X[::-1], X]))
    F = depth_integral(theta_Y, QUADRANT, nodes, normals)
    b = beta(theta_Y)
    assert np.allclose(F[5:], -b / (4.0 * X**2), rtol=0, atol=1e-9)  # measured <= 7e-10
    assert np.allclose(F[4::-1], -2.0 * b + b / (4.0 * X**2), rtol=0, atol=1e-9)


@functools.lru_cache(maxsize=None)
def flat_equilibrium(theta_Y):
    """Flat rigid solid and the boundary of the equilibrium liquid on it (default resolution)."""
    solid = SolidShape.wedge(math.pi)
    problem = RigidWedgeProblem(theta_Y, solid, PRESETS["default"])
    solution = problem.solve(problem.straight(theta_Y))
    assert solution.converged
    return solid, solid.liquid_boundary(solution.lv, solution.lv_direction)


@pytest.mark.parametrize("theta_Y", [0.5, 0.96, 2.0])
def test_flat_solid_net_tangential_force_is_one_plus_cos_theta_Y_towards_the_liquid(theta_Y):
    solid, liquid = flat_equilibrium(theta_Y)
    x = mirrored(Resolution(spacing_at_line=0.1, growth_ratio=1.2, core=2.0, extent=1000.0))
    nodes, tangents, normals = flat_surface(x)
    traction = vectorial_traction(x, depth_integral(theta_Y, liquid, nodes, normals), tangents)
    net = np.sum(0.5 * (traction[1:] + traction[:-1]) * np.diff(x)[:, None], axis=0)
    assert net[0] == pytest.approx(-(1.0 + math.cos(theta_Y)), abs=1e-5)  # measured <= 1.5e-6
    # no vertical part: the vertical force stays the normal-transmission gamma sin theta_Y
    assert np.all(traction[:, 1] == 0.0)
    _, f_z = surface_force(theta_Y, 1.0, solid, liquid, PRESETS["default"].arclengths())
    assert f_z + net[1] == pytest.approx(math.sin(theta_Y), abs=1e-4)


@pytest.mark.parametrize("theta_Y", [0.5, 2.0])
def test_flat_solid_traction_is_the_column_integrated_body_force_of_the_liquid(theta_Y):
    """-dF/dx (finite differences on nodes) = beta int_0^inf dI_L/dx dz (exact gradient).

    The body force -grad Phi_LS = beta grad I_L of the liquid on the solid,
    summed over the depth of the solid below each surface point: what the
    vectorial model transmits.  The nodal central difference converges at
    second order in the node spacing.
    """
    _, liquid = flat_equilibrium(theta_Y)
    errors = []
    for spacing in (0.1, 0.05):
        x = np.arange(-3.0, 3.0 + 0.5 * spacing, spacing)
        nodes, tangents, normals = flat_surface(x)
        traction = vectorial_traction(x, depth_integral(theta_Y, liquid, nodes, normals),
                                      tangents)
        targets = nodes[:, None, :] - DEPTH_NODES[None, :, None] * normals[:, None, :]
        d_dx = domain_gradient(liquid, targets.reshape(-1, 2))[:, 0].reshape(len(x), -1)
        body = beta(theta_Y) * (d_dx @ DEPTH_WEIGHTS)
        errors.append(np.max(np.abs(traction[1:-1, 0] - body[1:-1])))
        assert np.max(np.abs(body)) > 0.2  # a traction of order gamma/a near the line
    assert errors[1] < 1e-3
    assert 3.0 < errors[0] / errors[1] < 5.0


def test_nodal_traction_integrates_exactly_to_the_net_force():
    """Trapezoid of the nodal traction = -(F t)|_last + (F t)|_first for any nodes and data."""
    rng = np.random.default_rng(3)
    x = np.cumsum(rng.uniform(0.01, 2.0, 40))
    F = rng.standard_normal(40)
    angles = rng.uniform(-0.5, 0.5, 40)
    tangents = np.column_stack([np.cos(angles), np.sin(angles)])
    traction = vectorial_traction(x, F, tangents)
    net = np.sum(0.5 * (traction[1:] + traction[:-1]) * np.diff(x)[:, None], axis=0)
    assert np.allclose(net, -(F[-1] * tangents[-1] - F[0] * tangents[0]), rtol=0, atol=1e-12)
    linear = vectorial_traction(x, 2.0 - 0.3 * x, np.tile([1.0, 0.0], (40, 1)))
    assert np.allclose(linear, [0.3, 0.0], rtol=0, atol=1e-12)


def arc_solid(R, spacing=0.0125, growth=1.05, largest=0.25, core=3.0, half_angle=1.2):
    """Ridge whose surface is a circular arc of radius R (centre (0, -R)) between tangent rays.

    Nodes walked with x increasing (solid on the right), ``spacing`` up to
    arclength ``core`` from the top (node ``k``), then growing to
    ``largest``.  Returns the nodes, their arclengths and the solid's
    :class:`Boundary` (walked backwards: domain on the left).
    """
    steps, s = [], 0.0
    while s < R * half_angle:
        step = spacing if s < core else min(steps[-1] * growth, largest)
        steps.append(step)
        s += step
    half = np.cumsum(steps) * (R * half_angle / s)
    arclength = np.concatenate([-half[::-1], [0.0], half])
    phi = 0.5 * math.pi - arclength / R
    nodes = np.column_stack([R * np.cos(phi), R * np.sin(phi) - R])
    tangents, _ = surface_frames(nodes)
    return nodes, arclength, len(half), Boundary(nodes[::-1], tangents[-1], -tangents[0])


@pytest.mark.parametrize("R", [20.0, 50.0])
def test_curved_dry_solid_stress_tends_to_gamma_SV_times_curvature(R):
    """Ridge top (convex, kappa = 1/R > 0): sigma_s = gamma_SV/R, relative error O(log R/R^2).

    For a circle I_S - 8/3 is odd in kappa, so the correction to
    ``gamma_SV kappa`` is cubic (times a log: int r^4 f dr diverges).  The
    polyline adds about 0.2 (spacing/a)^2 relative (3e-5 here).
    """
    gamma_SV, theta_Y = 1.3, 0.96
    nodes, _, k, solid = arc_solid(R)
    top = nodes[k:k + 1]
    sigma = normal_stress(theta_Y, gamma_SV, NO_LIQUID, solid, top, np.array([False]))[0]
    assert abs(sigma * R / gamma_SV - 1.0) < 0.5 / R**2  # measured 0.16/R^2, 0.28/R^2
    continuum = laplace_stress(nodes, np.zeros(len(nodes), bool), theta_Y, gamma_SV, "normal")
    assert continuum[k] == pytest.approx(gamma_SV / R, rel=1e-8)
    assert np.all(continuum[1:-1] > 0.0)  # the same sign all along the convex arc


@pytest.mark.parametrize("R", [20.0, 50.0])
def test_wet_curved_solid_vectorial_stress_is_gamma_SV_plus_gamma_times_curvature(R):
    """Submerged ridge (liquid = complement of the solid, dp = 0).

    Normal transmission: sigma_s -> gamma_SL/R.  The vectorial traction
    -d(F t)/ds has the normal part F kappa with F -> -(1 + cos theta_Y), so
    the total is (gamma_SL + 1 + cos theta_Y)/R = (gamma_SV + gamma)/R:
    docs/theory.md (T8), not the supplement's "dry region" (where F -> 0
    and only gamma_SV remains).  F itself carries an O(a/R) correction
    (about 0.7 a/R), hence a relative error O(1/R).
    """
    gamma_SV, theta_Y = 1.3, 0.96
    nodes, arclength, k, solid = arc_solid(R)
    liquid = solid.complement()
    near = slice(k - 1, k + 2)
    wet = np.ones(3, bool)
    sigma = normal_stress(theta_Y, gamma_SV, liquid, solid, nodes[near], wet)[1]
    assert abs(sigma * R / (gamma_SV - math.cos(theta_Y)) - 1.0) < 0.5 / R**2
    tangents, normals = (frame[near] for frame in surface_frames(nodes))
    F = depth_integral(theta_Y, liquid, nodes[near], normals)
    assert F[1] == pytest.approx(-(1.0 + math.cos(theta_Y)), rel=1.5 / R)
    traction = vectorial_traction(arclength[near], F, tangents)[1]
    assert abs(traction @ tangents[1]) < 1e-9  # dF/ds = 0 on the top by symmetry
    vectorial = sigma - traction @ normals[1]
    assert abs(vectorial * R / (gamma_SV + 1.0) - 1.0) < 1.0 / R  # measured 0.51/R, 0.48/R
    continuum = laplace_stress(nodes[near], wet, theta_Y, gamma_SV, "vectorial")[1]
    assert continuum == pytest.approx((gamma_SV + 1.0) / R, rel=1e-8)


def test_laplace_stress_of_a_straight_polyline_vanishes():
    s = np.cumsum(np.random.default_rng(5).uniform(0.05, 3.0, 30))
    nodes = np.column_stack([s * math.cos(0.4), s * math.sin(0.4) - 2.0])
    for transmission in ("normal", "vectorial"):
        sigma = laplace_stress(nodes, s < 20.0, 0.96, 1.0, transmission)
        assert np.all(np.abs(sigma) < 1e-12)  # rounding


def test_laplace_stress_on_a_non_uniformly_sampled_circle_is_exact():
    """Three-point (circumscribed circle) curvature: exact on a circle at any spacing.

    Walked clockwise the disc is on the right (a convex solid, +1/R);
    counter-clockwise the solid is the outside (concave, -1/R).
    """
    R, theta_Y, gamma_SV = 7.0, 2.0, 0.8
    phi = np.sort(np.random.default_rng(7).uniform(0.0, 2.0 * math.pi, 50))[::-1]
    nodes = np.column_stack([3.0 + R * np.cos(phi), -1.0 + R * np.sin(phi)])
    wet = np.arange(50) < 25
    expected = np.where(wet, gamma_SV - math.cos(theta_Y), gamma_SV) / R
    sigma = laplace_stress(nodes, wet, theta_Y, gamma_SV, "normal")
    assert np.allclose(sigma[1:-1], expected[1:-1], rtol=1e-10, atol=0)
    assert sigma[0] == sigma[-1] == 0.0  # the ends continue straight
    reverse = laplace_stress(nodes[::-1], wet[::-1], theta_Y, gamma_SV, "vectorial")
    expected = np.where(wet[::-1], gamma_SV + 1.0, gamma_SV) / R
    assert np.allclose(reverse[1:-1], -expected[1:-1], rtol=1e-10, atol=0)


def test_laplace_stress_is_second_order_on_a_graded_ellipse():
    """Smoothly graded spacing: the three-point curvature error falls 4x per halving."""
    a, b = 3.0, 1.0
    errors = []
    for n in (80, 160, 320):
        u = np.linspace(0.2, 2.9, n)
        t = (u + 0.25 * np.sin(u))[::-1]  # clockwise: the ellipse's inside on the right
        nodes = np.column_stack([a * np.cos(t), b * np.sin(t)])
        exact = a * b / (a**2 * np.sin(t) ** 2 + b**2 * np.cos(t) ** 2) ** 1.5
        sigma = laplace_stress(nodes, np.zeros(n, bool), 1.0, 1.0, "normal")
        errors.append(np.max(np.abs(sigma[1:-1] - exact[1:-1])))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((1.7 < orders) & (orders < 2.2)), orders  # measured 1.80, 1.90


def test_laplace_stress_rejects_an_unknown_transmission():
    with pytest.raises(ValueError, match="transmission"):
        laplace_stress(np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]), np.zeros(3, bool), 1.0,
                       1.0, "tangential")
