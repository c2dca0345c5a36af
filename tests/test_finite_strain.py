"""The neo-Hookean layer by finite elements (docs/theory.md section 3.5).

Truths: the linear layer's Green's function in closed form (:mod:`wetsim.kernels.layer`),
simple shear and a hydrostatic load at finite strain (exact solutions of the
incompressible neo-Hookean solid), the O(strain^2) departure from linear elasticity, and
the mesh's own convergence at its observed order.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from wetsim.cases.resolution import PRESETS
from wetsim.kernels.layer import displacement
from wetsim.numerics.continuation import softness_derivative, solve_with_continuation
from wetsim.physics.elastic import ElasticProblem, LinearSurface
from wetsim.physics.finite_strain import (
    GROWTH,
    MAX_SIZE_IN_H,
    NEAR_IN_H,
    SHEAR_MODULUS,
    NeoHookeanLayer,
    NeoHookeanSurface,
    layer_mesh,
    surface_mesh,
)

WIDTH = 0.5     # of the Gaussian load, in units of the thickness


def gaussian(scale=1.0, width=WIDTH):
    """A normal load of unit force, a Gaussian of ``width`` (no tangential part)."""
    def load(x):
        arg = np.minimum(x**2 / (2 * width**2), 600.0)
        normal = np.where(arg < 600.0, scale * np.exp(-arg) / (width * math.sqrt(2 * math.pi)), 0.0)
        return normal, 0.0 * x
    return load


@pytest.fixture(scope="module")
def layer():
    """A layer of unit thickness, 10 thicknesses to each side, graded to the origin."""
    return NeoHookeanLayer(layer_mesh(1.0, 10.0, tip_size=0.01, growth=1.2, max_size=0.07))


def test_the_mesh_is_graded_to_the_line():
    """Steps from the tip size at the line and the surface, growing by the ratio."""
    mesh = layer_mesh(1.0, 4.0, tip_size=1e-4, growth=1.3)
    x = np.unique(mesh.p[0])
    z = np.unique(mesh.p[1])
    steps = np.diff(x[x >= 0.0])
    assert steps[0] == pytest.approx(1e-4) and np.diff(z)[-1] == pytest.approx(1e-4)
    assert np.all(steps[1:-1] / steps[:-2] <= 1.3 + 1e-9) and steps.max() <= 0.25 + 1e-12
    assert x.min() == -4.0 and x.max() == 4.0 and z.min() == -1.0 and z.max() == 0.0


def test_the_linear_layer_against_its_greens_function(layer):
    """At u = 0 the tangent is the linear incompressible layer: its surface displacement
    under a Gaussian load against the closed-form kernel, to 1e-4 of its largest value."""
    x = np.linspace(-4.0, 4.0, 81)
    fe = layer.surface_displacement(layer.linear_solve(gaussian()), x)
    xs = np.linspace(-12.0, 12.0, 24001)
    ux, uz = displacement(xs, np.zeros_like(xs), gaussian()(xs)[0], 1.0, x_eval=x)
    scale = np.max(np.abs(uz))
    assert np.max(np.abs(fe[:, 1] - uz)) < 1e-4 * scale
    assert np.max(np.abs(fe[:, 0] - ux)) < 1e-4 * scale


@pytest.mark.parametrize("follower", [False, True])
def test_simple_shear_at_finite_strain_is_exact(follower):
    """A tangential traction tau on the top, the sides moved as the exact solution: u_x =
    (tau/mu)(z + h), u_z = 0, p = mu, at a shear of 1.5."""
    layer = NeoHookeanLayer(layer_mesh(1.0, 2.0, tip_size=0.25, growth=1.5))
    shear = 1.5
    tau = shear * SHEAR_MODULUS
    solution = layer.solve(lambda x: (0.0 * x, tau + 0.0 * x), follower=follower,
                           boundary_displacement=lambda X: (shear * (X[1] + 1.0), 0.0 * X[1]),
                           steps=2)
    assert solution.converged
    x = np.linspace(-1.5, 1.5, 13)
    u = layer.surface_displacement(solution.state, x)
    assert np.max(np.abs(u[:, 0] - shear)) < 1e-10 and np.max(np.abs(u[:, 1])) < 1e-10
    points = np.vstack([x, -0.5 + 0.0 * x])
    assert np.max(np.abs(layer.pressure(solution.state, points) - SHEAR_MODULUS)) < 1e-9


@pytest.mark.parametrize("follower", [False, True])
def test_a_uniform_normal_load_is_carried_by_the_pressure(follower):
    """Base and sides held, incompressible: a uniform normal traction T deforms nothing,
    and the pressure is mu - T (P . e_z = (0, mu - p))."""
    layer = NeoHookeanLayer(layer_mesh(1.0, 2.0, tip_size=0.25, growth=1.5))
    T = 0.7
    solution = layer.solve(lambda x: (T + 0.0 * x, 0.0 * x), follower=follower)
    assert solution.converged
    x = np.linspace(-1.5, 1.5, 7)
    assert np.max(np.abs(layer.surface_displacement(solution.state, x))) < 1e-12
    points = np.vstack([x, -0.3 + 0.0 * x])
    assert np.max(np.abs(layer.pressure(solution.state, points) - (SHEAR_MODULUS - T))) < 1e-10


def test_the_neo_hookean_layer_departs_from_the_linear_one_at_second_order():
    """Under the Gaussian load scaled by eps, (u_neo - eps u_lin) / eps^2 tends to a
    constant: at eps and eps/2 it agrees to 10 %, and is not small (the strains are
    eps times about 1).  Newton converges quadratically (the tangent (S2) is consistent)."""
    layer = NeoHookeanLayer(layer_mesh(1.0, 6.0, tip_size=0.02, growth=1.3, max_size=0.2))
    x = np.linspace(-2.0, 2.0, 41)
    linear = layer.surface_displacement(layer.linear_solve(gaussian()), x)
    departures = []
    for eps in (0.1, 0.05):
        solution = layer.solve(gaussian(eps), follower=True)
        assert solution.converged
        r = solution.residuals
        assert all(b <= 10.0 * a * a / r[0] for a, b in zip(r, r[1:]) if a > 1e-11)
        departures.append((layer.surface_displacement(solution.state, x) - eps * linear)
                          / eps**2)
    size = np.max(np.abs(departures[0]))
    assert size > 0.05 * np.max(np.abs(linear))
    assert np.max(np.abs(departures[0] - departures[1])) < 0.1 * size


def test_mesh_convergence_at_its_observed_order():
    """The surface displacement under a narrow load (width 0.05 h) on meshes whose tip
    size and largest step halve and whose growth ratio goes 1.4, 1.2, 1.1: the differences
    shrink at an observed order of at least 2 (P2 elements), towards the closed-form
    kernel."""
    x = np.linspace(-0.5, 0.5, 21)
    load = gaussian(width=0.05)
    values = []
    for refinement in range(3):
        scale = 0.5**refinement
        layer = NeoHookeanLayer(layer_mesh(1.0, 8.0, tip_size=0.01 * scale,
                                           growth=1.0 + 0.4 * scale, max_size=0.4 * scale))
        values.append(layer.surface_displacement(layer.linear_solve(load), x)[:, 1])
    first = np.max(np.abs(values[1] - values[0]))
    second = np.max(np.abs(values[2] - values[1]))
    assert math.log2(first / second) >= 2.0
    xs = np.linspace(-8.0, 8.0, 32001)
    _, uz = displacement(xs, np.zeros_like(xs), load(xs)[0], 1.0, x_eval=x)
    assert np.max(np.abs(values[2] - uz)) < 2.0 * second


# -- the layer seen from the coupled solver's solid nodes (docs/theory.md (S4)-(S6)) -----

#: A small coupled wedge: a layer of 10 a, the fast preset's nodes out to 100 a.
SMALL = replace(PRESETS["fast"], extent=100.0)
H_SMALL = 10.0


def small_wedge(softness, refinement=None, transmission="normal"):
    """The small wedge on the linear layer (``refinement`` None) or on the neo-Hookean
    layer meshed at ``refinement``."""
    problem = ElasticProblem.wedge(0.96, 1.0, softness, H_SMALL, SMALL,
                                   transmission=transmission, horizontal_displacement=True)
    if refinement is not None:
        problem.solid.response = NeoHookeanSurface(problem.x, H_SMALL, refinement)
    return problem


def test_the_surface_mesh_keeps_the_solid_nodes_and_its_sizes():
    """Every solid node is a top vertex, two edges between consecutive nodes at refinement
    1; near the line no element is larger than its size rule allows and no angle is below
    30 degrees less a rounding margin; the mesh is conforming (its only boundary is the
    layer's)."""
    x = small_wedge(0.1).x
    mesh = surface_mesh(x, H_SMALL, refinement=1)
    top = np.sort(mesh.p[0, mesh.p[1] == 0.0])
    assert np.all(np.isin(x, top)) and top[0] < x[0] and top[-1] > x[-1]
    between = (top[:-1] >= x[0]) & (top[1:] <= x[-1])
    assert np.sum(between) >= 2 * (len(x) - 1)
    corners = mesh.p[:, mesh.t].transpose(2, 1, 0)             # element, corner, coord
    centres = corners.mean(axis=1)
    near = np.abs(centres[:, 0]) < NEAR_IN_H * H_SMALL
    corners = corners[near]
    sides = np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)
    distance = np.hypot(*centres[near].T)
    rule = np.minimum(0.5 * (np.diff(x).min() + (GROWTH - 1.0) * distance),
                      0.5 * MAX_SIZE_IN_H * H_SMALL)
    edge_1, edge_2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    area = 0.5 * np.abs(edge_1[:, 0] * edge_2[:, 1] - edge_1[:, 1] * edge_2[:, 0])
    assert np.all(area <= math.sqrt(3.0) / 4.0 * rule**2 * (1 + 1e-9))
    cosines = [np.clip(np.sum((corners[:, (k + 1) % 3] - corners[:, k])
                              * (corners[:, (k + 2) % 3] - corners[:, k]), axis=1)
                       / (sides[:, (k + 1) % 3] * sides[:, k]), -1, 1) for k in range(3)]
    assert np.degrees(np.arccos(np.max(cosines))) > 29.0
    ends = mesh.p[:, mesh.facets[:, mesh.boundary_facets()]]
    on_layer = (np.all(ends[1] == 0.0, axis=0) | np.all(ends[1] == -H_SMALL, axis=0)
                | np.all(np.abs(ends[0]) == top[-1], axis=0))
    assert np.all(on_layer)


def test_the_compliance_at_rest_converges_to_the_kernels_influence_matrix():
    """At u = 0 the tangent surface compliance (S5) is the linear layer's influence matrix
    G (E7), closed form: under smooth tractions on the solid nodes (Gaussians of 0.2 a and
    2 a, normal and tangential) the displacements agree to 3e-4 of their largest value
    at the coupled solver's refinement 1, at least three times better than at 0."""
    problem = small_wedge(0.1)
    n = problem.n_solid
    errors = []
    for refinement in (0, 1):
        compliance = NeoHookeanSurface(problem.x, H_SMALL, refinement).compliance(
            np.zeros(2 * n), 0.1)
        worst = 0.0
        for width in (0.2, 2.0):
            for component in (0, 1):
                t = np.zeros(2 * n)
                arg = np.minimum(problem.x**2 / (2 * width**2), 50.0)
                t[component * n:(component + 1) * n] = np.where(arg < 50.0, np.exp(-arg), 0.0)
                kernel = problem.solid.G @ t
                worst = max(worst, np.max(np.abs(compliance @ t - kernel))
                            / np.max(np.abs(kernel)))
        errors.append(worst)
    assert errors[1] < 3e-4 and errors[1] < errors[0] / 3.0


@pytest.fixture(scope="module")
def coupled():
    """The small wedge on the neo-Hookean layer (the coarse mesh: the departure is the
    constitutive law's on any mesh) and on the same mesh's linear tangent, at
    softness 0.05 and 0.1 (strains 0.02 and 0.04): ``{softness: (neo, linear)}``, each a
    (problem, solution) pair."""
    out = {}
    for softness in (0.05, 0.1):
        neo = small_wedge(softness, refinement=0)
        rest = neo.solid.response.compliance(np.zeros(2 * neo.n_solid), softness).copy()
        linear = small_wedge(softness)
        linear.solid.response = LinearSurface(rest)
        out[softness] = tuple((problem, solve_with_continuation(problem, softness))
                              for problem in (neo, linear))
    return out


def test_the_coupled_finite_strain_departs_from_linear_at_second_order(coupled):
    """Coupled to the DFT, the neo-Hookean layer's displacement departs from that of its
    own linear tangent by O(softness^2) (the strain is O(softness)): over softness^2 the
    departure is the same at 0.05 and 0.1 to 10 %, and not small."""
    departures = []
    for softness, ((_, neo), (_, linear)) in coupled.items():
        assert neo.converged and linear.converged
        departures.append((neo.u - linear.u) / softness**2)
    size = np.max(np.abs(departures[1]))
    assert size > 1e-3 * np.max(np.abs(coupled[0.1][1][1].u)) / 0.1**2
    assert np.max(np.abs(departures[0] - departures[1])) < 0.1 * size


def test_the_coupled_jacobian_and_softness_derivative_are_consistent(coupled):
    """(S5) and (S6) against central differences of the residual (S4) at the neo-Hookean
    solution: along a random direction of the state, and in log-softness."""
    problem, solution = coupled[0.1][0]
    z = solution.z
    direction = np.random.default_rng(7).standard_normal(len(z))
    step = 1e-6
    difference = (problem.residual(z + step * direction)
                  - problem.residual(z - step * direction)) / (2 * step)
    exact = problem.jacobian(z) @ direction
    assert np.max(np.abs(difference - exact)) < 1e-5 * np.max(np.abs(exact))
    derivative = softness_derivative(problem, z)
    rows = []
    for sign in (1.0, -1.0):
        problem.softness = 0.1 * 10.0 ** (sign * step)
        rows.append(problem.residual(z))
    problem.softness = 0.1
    difference = (rows[0] - rows[1]) / (2 * step)
    assert np.max(np.abs(difference - derivative)) < 1e-5 * np.max(np.abs(derivative))
    assert np.max(np.abs(problem.softness_slope(z))) > 1e-3 * np.max(np.abs(derivative))
