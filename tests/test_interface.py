"""Sharp-kink DFT liquid interface on rigid solids: Young's law, convergence, forces."""

import math

import numpy as np
import pytest

from wetsim.cases.resolution import PRESETS, Resolution
from wetsim.physics import wedge
from wetsim.physics.interface import SolidShape
from wetsim.physics.rigid_wedge import RigidWedgeProblem
from wetsim.physics.stress import normal_stress, surface_force

FLAT = math.pi


def solve(theta_Y, theta_S=FLAT, resolution=PRESETS["default"]):
    solid = SolidShape.wedge(theta_S)
    problem = RigidWedgeProblem(theta_Y, solid, resolution)
    solution = problem.solve(problem.straight(float(wedge.liquid_angle(theta_S, theta_Y))))
    theta_L = (solid.wet_angle() - solution.far_angle) % (2 * math.pi)
    return solid, solution, theta_L


@pytest.mark.parametrize("theta_Y", [0.3, 0.96, 1.57, 2.4, 2.9])
def test_flat_rigid_solid_gives_young(theta_Y):
    _, solution, theta_L = solve(theta_Y)
    assert solution.converged and solution.residual < 1e-10
    assert abs(theta_L - theta_Y) < 1e-3


@pytest.mark.parametrize("theta_Y", [0.3, 2.4])
def test_young_converges_at_second_order(theta_Y):
    errors = [abs(solve(theta_Y, resolution=PRESETS["default"].refined(factor))[2] - theta_Y)
              for factor in (0.5, 1, 2)]
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    assert all(1.6 < order < 2.4 for order in orders), orders


@pytest.mark.parametrize("theta_Y, theta_S", [(0.5, FLAT), (2.0, FLAT), (0.96, 2.5), (0.5, 2.0)])
def test_exchanging_liquid_and_vapour_maps_theta_Y_to_pi_minus_theta_Y(theta_Y, theta_S):
    """With I_V = 16/3 - I_L - I_S (D3, the whole plane), the residual (D10) of the vapour
    domain is I_V + (1 - beta) I_S - 8/3 = -(I_L + beta I_S - 8/3), and 1 - beta(theta_Y) =
    beta(pi - theta_Y) (D11).  So the interface that solves theta_Y, mirrored in x, solves
    pi - theta_Y with liquid and vapour exchanged: the liquid angles, far and at the line,
    add up to 2 pi - theta_S (the angle the solid leaves free), at any resolution."""
    coarse = PRESETS["default"].refined(0.5)          # an exact symmetry: any resolution
    _, solution, theta_L = solve(theta_Y, theta_S, coarse)
    _, exchanged, theta_L_exchanged = solve(math.pi - theta_Y, theta_S, coarse)
    assert solution.converged and exchanged.converged
    assert theta_L + theta_L_exchanged == pytest.approx(2 * math.pi - theta_S, abs=1e-10)
    assert solution.theta_micro + exchanged.theta_micro == pytest.approx(2 * math.pi - theta_S,
                                                                         abs=1e-10)
    mirrored = exchanged.lv * [-1.0, 1.0]
    distance = np.hypot(*solution.lv.T)
    assert np.all(np.hypot(*(mirrored - solution.lv).T) < 1e-10 * (1.0 + distance))


def test_microscopic_angle_differs_from_young_beyond_the_discretisation_error():
    """docs/theory.md section 2.4: the interface curves within a few a of the line, so the
    angle at the line is not Young's (the docs quote about 0.50 rad for theta_Y = 0.96, a
    measurement).  Checked as a property: theta_micro converges under refinement (each
    halving of the spacing at least halves its change), and its distance to theta_Y is
    many times that change."""
    micro = [solve(0.96, resolution=PRESETS["default"].refined(factor))[1].theta_micro
             for factor in (0.5, 1, 2)]
    changes = np.abs(np.diff(micro))
    assert changes[1] < 0.6 * changes[0]
    assert abs(micro[-1] - 0.96) > 50 * changes[1]
    assert 0.0 < micro[-1] < 0.96       # a wetting liquid meets the solid at a smaller angle


@pytest.mark.parametrize("theta_Y, theta_S, theta_L", [(0.96, 2.5, 1.2745), (2.0, 2.5, 2.329),
                                                       (0.5, 2.0, 1.288)])
def test_rigid_wedge_against_the_independent_prototype(theta_Y, theta_S, theta_L):
    """Converged values of an independent prototype (docs/theory.md section 2.4), not eq. 3."""
    _, solution, measured = solve(theta_Y, theta_S)
    assert solution.converged
    assert measured == pytest.approx(theta_L, abs=1e-3)


def test_rigid_wedge_departs_from_eq3_beyond_the_discretisation_error():
    theta_S = 2.5
    eq3 = float(wedge.liquid_angle(theta_S, 0.96))
    default = solve(0.96, theta_S)[2]
    fine = solve(0.96, theta_S, PRESETS["accurate"])[2]
    assert abs(default - fine) < 2e-4
    assert abs(default - eq3) > 100 * abs(default - fine)


def test_jacobian_matches_finite_differences():
    problem = RigidWedgeProblem(0.96, SolidShape.wedge(2.6), PRESETS["default"].refined(0.5))
    rng = np.random.default_rng(1)
    angles = problem.straight(1.2) + 0.05 * rng.standard_normal(len(problem.steps) + 1)
    jac = problem.jacobian(angles)
    step = 1e-6
    for k in (0, 1, 7, len(angles) // 2, len(angles) - 2, len(angles) - 1):
        ahead, behind = angles.copy(), angles.copy()
        ahead[k] += step
        behind[k] -= step
        column = (problem.residual(ahead) - problem.residual(behind)) / (2 * step)
        assert np.allclose(jac[:, k], column, rtol=1e-5, atol=1e-7 * np.abs(column).max())


@pytest.mark.parametrize("theta_Y", [0.5, 0.96, 2.0])
def test_net_vertical_force_on_a_flat_solid_is_sin_theta_Y(theta_Y):
    solid, solution, _ = solve(theta_Y)
    liquid = solid.liquid_boundary(solution.lv, solution.lv_direction)
    f_x, f_z = surface_force(theta_Y, 1.0, solid, liquid, PRESETS["default"].arclengths())
    assert f_z == pytest.approx(math.sin(theta_Y), abs=1e-4)
    assert abs(f_x) < 1e-12  # normal transmission on a flat solid: no tangential traction


def test_stress_vanishes_far_from_the_line():
    theta_Y, gamma_SV = 0.96, 1.3
    solid, solution, _ = solve(theta_Y)
    liquid = solid.liquid_boundary(solution.lv, solution.lv_direction)
    x = np.array([-300.0, -30.0, 30.0, 300.0])
    points = np.column_stack([x, np.zeros_like(x)])
    sigma = normal_stress(theta_Y, gamma_SV, liquid, solid.boundary(), points, x < 0)
    assert np.all(np.abs(sigma[[0, 3]]) < 1e-6)
    assert np.all(np.abs(sigma) < 1e-3)


@pytest.mark.parametrize("theta_Y, theta_S", [(0.05, FLAT), (3.09, FLAT), (2.9, 1.2), (1.0, 0.5)])
def test_hard_cases_stay_stable(theta_Y, theta_S):
    """Near-total wetting or drying and sharp wedges: converged, finite, ordered."""
    _, solution, theta_L = solve(theta_Y, theta_S)
    assert solution.converged and solution.residual < 1e-10
    assert np.all(np.isfinite(solution.lv))
    assert 0.0 < theta_L < math.pi and 0.0 < solution.theta_micro < math.pi
    if theta_S == FLAT:
        assert abs(theta_L - theta_Y) < 5e-3


def test_nodes_follow_the_resolution():
    resolution = Resolution(spacing_at_line=0.1, growth_ratio=1.1, core=2.0, extent=100.0)
    s = resolution.arclengths()
    steps = np.diff(s)
    assert s[0] == 0.0 and s[-1] == 100.0
    assert np.allclose(steps[s[:-1] < 2.0 - 1e-9], 0.1)
    assert np.all(steps[1:-1] / steps[:-2] <= 1.1 + 1e-12)
    assert len(resolution.refined(2).arclengths()) > 1.8 * len(s)


def test_newton_keeps_the_last_finite_state():
    """A residual that turns NaN along the step is backtracked, never accepted."""
    from wetsim.numerics.newton import newton

    def residual(z):
        return np.array([np.nan if z[0] > 1.5 else z[0] ** 2 - 2.0])

    def jacobian(z):
        return np.array([[2.0 * z[0]]])

    z, norm, _, _, stop = newton(residual, jacobian, [1.0], 1e-12, 50, (1, 10.0))
    assert np.isfinite(z).all() and z[0] == pytest.approx(math.sqrt(2.0), abs=1e-10)
    assert stop == "converged"
    z, norm, _, _, stop = newton(lambda z: np.array([np.nan]), jacobian, [1.0], 1e-12, 5, (1, 10.0))
    assert z[0] == 1.0 and not norm <= 1e-12 and stop == "non_finite"


@pytest.mark.filterwarnings("ignore:Diagonal number 1 is exactly zero")
@pytest.mark.parametrize("jacobian, deadline, stop", [
    (lambda z: np.array([[0.0]]), None, "singular_jacobian"),     # f' = 0: no Newton step
    (lambda z: np.array([[np.nan]]), None, "non_finite"),
    (lambda z: np.array([[1e-3]]), None, "max_iterations"),      # steps far too long, capped
    (lambda z: np.array([[1.0]]), -math.inf, "time_limit"),       # the deadline has passed
])
def test_newton_says_why_it_stopped(jacobian, deadline, stop):
    """Each way Newton can fail on x^2 = 2 is named (the status of a failed case)."""
    from wetsim.numerics.newton import newton

    result = newton(lambda z: z ** 2 - 2.0, jacobian, [1.0], 1e-12, 8, (1, 1e-3),
                    deadline=deadline)
    assert result[4] == stop and not result[1] <= 1e-12


def test_free_interface_chain_rule_matches_finite_differences():
    """FreeInterface.angle_derivatives: derivatives with respect to the nodes 1..N become
    derivatives with respect to the segment angles and the origin (docs/theory.md 2.4)."""
    from wetsim.physics.interface import FreeInterface

    rng = np.random.default_rng(5)
    free = FreeInterface(rng.uniform(0.05, 0.5, 12))
    angles = rng.uniform(0.5, 2.5, free.n_unknowns)
    origin = np.array([0.3, -0.2])
    weights = rng.standard_normal((3, free.n_unknowns - 1, 2))

    def quantities(origin, angles):     # three smooth functions of the nodes 1..N
        nodes = free.nodes(origin, angles)[1:]
        return np.einsum("qjk,jk->q", weights, nodes ** 2)

    nodes = free.nodes(origin, angles)[1:]
    d_dx, d_dz = 2 * weights[:, :, 0] * nodes[:, 0], 2 * weights[:, :, 1] * nodes[:, 1]
    d_angles, d_x, d_z = free.angle_derivatives(d_dx, d_dz, angles)
    step = 1e-6
    for k in range(free.n_unknowns - 1):
        ahead, behind = angles.copy(), angles.copy()
        ahead[k] += step
        behind[k] -= step
        numeric = (quantities(origin, ahead) - quantities(origin, behind)) / (2 * step)
        assert np.allclose(d_angles[:, k], numeric, rtol=1e-7, atol=1e-8)
    for axis, analytic in ((0, d_x), (1, d_z)):
        shift = np.zeros(2)
        shift[axis] = step
        numeric = (quantities(origin + shift, angles) - quantities(origin - shift, angles)) / (
            2 * step)
        assert np.allclose(analytic, numeric, rtol=1e-7, atol=1e-8)
