"""Integrals of I_D along depth lines, the far boundary in closed form (docs/theory.md (T3a)).

Truths: the closed forms of a liquid half-plane and quadrant (docs/theory.md (T5)), a
double quadrature of one segment's strip, the node-by-node integral of
:func:`wetsim.physics.transmission.depth_integral` with a fine rule (a second method),
and central differences for the derivatives.
"""

import math

import numpy as np
import pytest
from scipy import integrate

from wetsim.kernels import depth_line
from wetsim.kernels.domain import Boundary
from wetsim.kernels.potentials import beta
from wetsim.physics.transmission import depth_integral, depth_rule, surface_frames

UPPER_HALF_PLANE = Boundary(np.zeros((1, 2)), np.array([-1.0, 0.0]), np.array([1.0, 0.0]))
QUADRANT = Boundary(np.zeros((1, 2)), np.array([-1.0, 0.0]), np.array([0.0, 1.0]))
#: The coupled solver's rule (docs/theory.md (T7)) and a fine one.
COARSE = depth_rule(order=3, near_panels=6, cut_doublings=6)
FINE = depth_rule(order=8, near_panels=64, cut_doublings=12)
THETA_Y = 0.96


def curved_liquid():
    """A liquid on a wavy solid z = 0.2 sin(x) for x < 0 (nodes every 0.05 a), its
    liquid-vapour interface rising from the line at x = 0 and bending (every 0.1 a), the
    rays going on; and points of the solid on both sides with their outward normals."""
    x = np.arange(-8.0, 8.0 + 1e-9, 0.05)
    solid = np.column_stack([x, 0.2 * np.sin(x)])
    _, normals = surface_frames(solid)
    wet = solid[x <= 0.0]
    arc = np.arange(1, 51) * 0.1
    angle = 1.2 + 0.15 * arc
    interface = np.column_stack([-np.cumsum(0.1 * np.cos(angle)), np.cumsum(0.1 * np.sin(angle))])
    vertices = np.concatenate([wet, interface])
    out = vertices[-1] - vertices[-2]
    liquid = Boundary(vertices, np.array([-1.0, 0.0]), out / np.hypot(*out))
    points = np.abs(x) <= 6.0
    return liquid, solid[points], normals[points]


@pytest.mark.parametrize("segment", [
    ((2.0, -1.5), 0.4, (0.0, 2.5)), ((-1.2, 0.3), 2.0, (0.0, 1.0)),
    ((0.5, 1.5), 1.0, (0.0, math.inf)), ((3.0, 0.2), 2.6, (-math.inf, 0.0))])
@pytest.mark.parametrize("normal_angle", [1.5707963, 0.7, 1.9])
def test_a_far_segments_strip_against_a_double_quadrature(segment, normal_angle):
    """C, K0, Ks, Kz of one segment or ray, each the integral over s and z >= 0 of
    rho^-5 times d/2, 1, s or z (w = c + s tau + z n), by scipy's dblquad."""
    c, tau_angle, (s0, s1) = segment
    t = np.array([math.cos(tau_angle), math.sin(tau_angle)])
    n = np.array([math.cos(normal_angle), math.sin(normal_angle)])
    assert depth_line._strip_distance(*c, *t, s0, s1, *n) >= 1.0
    got = depth_line._far_strip(*c, *t, s0, s1, *n)
    nu = np.array([t[1], -t[0]])

    def strip(weight):
        def integrand(z, s):
            w = np.asarray(c) + s * t + z * n
            return weight(s, z, w) / (w @ w) ** 2.5
        return integrate.dblquad(integrand, s0, s1, 0.0, math.inf, epsabs=1e-15,
                                 epsrel=1e-12)[0]

    weights = (lambda s, z, w: 0.5 * (w @ nu), lambda s, z, w: 1.0,
               lambda s, z, w: s, lambda s, z, w: z)
    for value, weight in zip(got, weights):
        assert value == pytest.approx(strip(weight), rel=1e-8, abs=1e-15)


@pytest.mark.parametrize("x", [1.0, 1.5, 3.0])
def test_beside_a_liquid_quadrant_the_dry_side_is_its_closed_form(x):
    """Dry solid beside the quadrant {x < 0, z > 0}, |x| >= a: 1/(4 x^2) (T5).  The wet
    face's ray is in closed form; the liquid-vapour ray, parallel to the depth line, is
    integrated by the rule (the fine one here)."""
    J = depth_line.depth_line_integral(QUADRANT, [[x, 0.0]], [[0.0, 1.0]], FINE)
    assert J[0] == pytest.approx(1.0 / (4.0 * x * x), rel=1e-11)


@pytest.mark.parametrize("d", [1.5, 2.0, 10.0])
@pytest.mark.parametrize("alpha", [0.0, 0.3, 1.0])
def test_below_a_liquid_half_plane_from_depth_d_it_is_exact(d, alpha):
    """From depth d >= 1.5 a along a normal tilted by alpha: int_d^inf h = 1/(3 d^2), over
    cos(alpha) (tests/test_transmission.py), with no depth rule at all."""
    normal = [[math.sin(alpha), math.cos(alpha)]]
    J = depth_line.depth_line_integral(UPPER_HALF_PLANE, [[0.0, -d]], normal, COARSE)
    assert J[0] == pytest.approx(1.0 / (3.0 * d * d * math.cos(alpha)), rel=1e-13)


def test_on_a_curved_liquid_it_agrees_with_the_node_by_node_integral():
    """With a fine rule both methods converge to the same integral; with the solver's
    rule the closed form removes the far boundary's share of the rule's error."""
    liquid, points, normals = curved_liquid()
    exact = depth_integral(THETA_Y, liquid, points, normals, FINE) / -beta(THETA_Y)
    fine = depth_line.depth_line_integral(liquid, points, normals, FINE)
    assert np.max(np.abs(fine - exact)) < 1e-10
    coarse = depth_line.depth_line_integral(liquid, points, normals, COARSE)
    node_by_node = depth_integral(THETA_Y, liquid, points, normals, COARSE) / -beta(THETA_Y)
    assert np.max(np.abs(coarse - exact)) < np.max(np.abs(node_by_node - exact))


def test_a_line_that_crosses_the_liquid_boundary():
    """A liquid boundary that dips below a surface point (its depth line enters the liquid
    again, Omega_D changes along it): against the node-by-node integral, with a fine rule."""
    vertices = np.array([[-3.0, 0.0], [-0.5, 0.0], [0.0, -4.0], [0.5, 0.0], [3.0, 0.0]])
    liquid = Boundary(vertices, np.array([-1.0, 0.0]), np.array([0.0, 1.0]))
    points = np.array([[0.0, 0.0]])
    normals = np.array([[0.0, 1.0]])
    J = depth_line.depth_line_integral(liquid, points, normals, FINE)
    reference = depth_integral(THETA_Y, liquid, points, normals, FINE)
    assert J[0] == pytest.approx(reference[0] / -beta(THETA_Y), rel=1e-9)


def test_the_derivatives_against_central_differences():
    """Vertices moved (a random direction), the lines translated and turned, the outgoing
    ray turned: the integral as computed, differentiated, to 1e-6."""
    liquid, points, normals = curved_liquid()
    J = lambda b=liquid, p=points, n=normals: depth_line.depth_line_integral(b, p, n, COARSE)  # noqa: E731
    dx, dz, moment = depth_line.depth_line_derivatives(liquid, points, normals, COARSE)
    step = 1e-6
    scale = np.max(np.abs(J()))

    def moved(delta):
        return Boundary(liquid.vertices + delta, liquid.dir_in, liquid.dir_out)

    direction = np.random.default_rng(5).normal(size=liquid.vertices.shape)
    numeric = (J(moved(step * direction)) - J(moved(-step * direction))) / (2 * step)
    assert np.max(np.abs(dx @ direction[:, 0] + dz @ direction[:, 1] - numeric)) < 1e-6 * scale
    for axis in range(2):
        shift = step * np.eye(2)[axis]
        numeric = (J(p=points + shift) - J(p=points - shift)) / (2 * step)
        analytic = -(dx if axis == 0 else dz).sum(axis=1)
        assert np.max(np.abs(analytic - numeric)) < 1e-6 * scale

    def turned(vectors, phi):
        c, s = math.cos(phi), math.sin(phi)
        return vectors @ np.array([[c, s], [-s, c]])

    numeric = (J(n=turned(normals, step)) - J(n=turned(normals, -step))) / (2 * step)
    analytic = -np.einsum("mk,mk->m", moment, turned(normals, math.pi / 2))
    assert np.max(np.abs(analytic - numeric)) < 1e-6 * scale

    def ray_turned(phi):
        return Boundary(liquid.vertices, liquid.dir_in, turned(liquid.dir_out[None], phi)[0])

    numeric = (J(ray_turned(step)) - J(ray_turned(-step))) / (2 * step)
    analytic = depth_line.depth_line_ray_turn(liquid, points, normals, COARSE)
    assert np.max(np.abs(analytic - numeric)) < 1e-6 * np.max(np.abs(numeric))
