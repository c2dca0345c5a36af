"""The neo-Hookean layer by finite elements (docs/theory.md section 3.5).

Truths: the linear layer's Green's function in closed form (:mod:`wetsim.kernels.layer`),
simple shear and a hydrostatic load at finite strain (exact solutions of the
incompressible neo-Hookean solid), the O(strain^2) departure from linear elasticity, and
the mesh's own convergence at its observed order.
"""

import math

import numpy as np
import pytest

from wetsim.kernels.layer import displacement
from wetsim.physics.finite_strain import SHEAR_MODULUS, NeoHookeanLayer, layer_mesh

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
