"""Coupled DFT-elasticity solver: exact Jacobian, limits, conservation, transition."""

import math

import numpy as np
import pytest

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cases.resolution import PRESETS
from wetsim.kernels.layer import node_weights
from wetsim.numerics.continuation import solve_near, solve_with_continuation
from wetsim.physics import wedge
from wetsim.physics.elastic import ElasticProblem, contact_angles

THETA_Y = 0.96
COARSE = PRESETS["default"].refined(0.5)


def coupled(softness, transmission="normal", h_over_a=1000.0, resolution=COARSE,
            horizontal_displacement=False):
    problem = ElasticProblem.wedge(THETA_Y, 1.0, softness, h_over_a, resolution,
                             transmission=transmission,
                             horizontal_displacement=horizontal_displacement)
    solution = solve_with_continuation(problem, softness)
    return problem, solution


def net_traction(problem, solution):
    return node_weights(problem.x) @ problem.traction_at(solution.z)


@pytest.mark.parametrize("transmission, horizontal_displacement",
                         [("normal", False), ("vectorial", False), ("normal", True)])
def test_jacobian_matches_finite_differences(transmission, horizontal_displacement):
    problem = ElasticProblem.wedge(THETA_Y, 1.0, 0.5, 100.0, COARSE, transmission=transmission,
                             horizontal_displacement=horizontal_displacement)
    rng = np.random.default_rng(2)
    z = problem.rigid_start()
    z[problem.n_angles:] += 0.05 * rng.standard_normal(2 * problem.n_solid)
    jac = problem.jacobian(z)
    step = 1e-6
    columns = [0, 3, problem.n_angles - 1, problem.n_angles + problem.c,
               problem.n_angles + problem.c + 5,
               problem.n_angles + problem.n_solid + problem.c,
               problem.n_angles + problem.n_solid + problem.c - 7,
               problem.n_angles + problem.n_solid + problem.c + 30]
    for k in columns:
        ahead, behind = z.copy(), z.copy()
        ahead[k] += step
        behind[k] -= step
        column = (problem.residual(ahead) - problem.residual(behind)) / (2 * step)
        assert np.max(np.abs(jac[:, k] - column)) < 1e-6 * max(1.0, np.max(np.abs(column)))


def test_small_softness_gives_young():
    problem, solution = coupled(1e-2)
    theta_L, theta_S, _, _ = contact_angles(problem, solution, 1.0)
    assert solution.converged
    assert abs(theta_L - THETA_Y) < 2e-3
    assert abs(theta_S - math.pi) < 1e-2


@pytest.mark.parametrize("softness, tolerance, horizontal_displacement",
                         [(1.0, 2e-3, False), (30.0, 5e-3, False), (1.0, 2e-3, True)])
def test_net_vertical_traction_is_the_liquid_pull(softness, tolerance, horizontal_displacement):
    """docs/theory.md section 4.1: the solid carries the far-field pull of the interface.

    At the default resolution: coarser solid nodes inside the DFT region act
    as corners at scale a and add a spurious tension (about 1e-2 here)."""
    problem, solution = coupled(softness, resolution=PRESETS["default"],
                                horizontal_displacement=horizontal_displacement)
    f_x, f_z = net_traction(problem, solution)
    far = solution.angles[-1]
    assert solution.converged
    assert f_z == pytest.approx(math.sin(far), abs=tolerance)


def test_vectorial_traction_on_a_nearly_rigid_solid():
    """Flat limit: the tangential force on the solid is gamma (1 + cos theta_Y) towards the liquid."""
    problem, solution = coupled(1e-3, "vectorial")
    f_x, f_z = net_traction(problem, solution)
    assert solution.converged
    assert f_x == pytest.approx(-(1 + math.cos(THETA_Y)), abs=2e-3)
    assert f_z == pytest.approx(math.sin(THETA_Y), abs=5e-3)  # coarse nodes: see above


def test_normal_transmission_moves_from_young_to_neumann():
    angles = []
    for softness in (0.1, 3.0, 1000.0):
        problem, solution = coupled(softness)
        assert solution.converged and solution.residual < 1e-10
        angles.append(contact_angles(problem, solution, 1.0)[:2])
    theta_L, theta_S = np.array(angles).T
    assert np.all(np.diff(theta_L) > 0) and np.all(np.diff(theta_S) < 0)
    neumann_L, neumann_S = wedge.neumann_angles(THETA_Y, 1.0)
    assert abs(theta_L[-1] - neumann_L) < 0.02
    assert abs(theta_S[-1] - neumann_S) < 0.03


def test_vectorial_transmission_deforms_less_than_normal():
    normal_problem, normal = coupled(10.0, "normal")
    vectorial_problem, vectorial = coupled(10.0, "vectorial")
    assert normal.converged and vectorial.converged
    theta_S_normal = contact_angles(normal_problem, normal, 1.0)[1]
    theta_S_vectorial = contact_angles(vectorial_problem, vectorial, 1.0)[1]
    assert theta_S_vectorial > theta_S_normal
    assert theta_S_vectorial < math.pi - 0.1


@pytest.mark.parametrize("theta_Y, gamma_SV, transmission", [(0.3, 1.0, "vectorial"),
                                                              (2.0, 0.5, "normal")])
def test_hard_cases_stay_stable(theta_Y, gamma_SV, transmission):
    """Wetting and non-wetting liquids on a thin, very soft layer: converged and ordered."""
    problem = ElasticProblem.wedge(theta_Y, gamma_SV, 100.0, 100.0, COARSE, transmission=transmission)
    solution = solve_with_continuation(problem, 100.0)
    theta_L, theta_S, _, _ = contact_angles(problem, solution, 1.0)
    assert solution.converged and solution.residual < 1e-10
    assert np.all(np.isfinite(solution.u))
    assert 0.0 < theta_L < math.pi and 0.0 < theta_S < math.pi
    assert problem.surface(solution.u)[problem.c, 1] > 0.0  # the ridge points up


@pytest.mark.parametrize("transmission", ["normal", "vectorial"])
def test_newton_from_another_resolution_finds_the_continuation_solution(transmission):
    """The error-estimate solves start from the solution sampled on their nodes
    (continuation.solve_near): they must land on the state that the continuation from
    the rigid state finds at that resolution."""
    softness = 30.0
    fine, fine_solution = coupled(softness, transmission)
    coarse, by_continuation = coupled(softness, transmission, resolution=COARSE.refined(0.5))
    z_fine = fine_solution.z
    near = solve_near(coarse, softness, fine, z_fine)
    assert near.converged and near.continuation_steps == 1
    assert by_continuation.continuation_steps > 3
    assert np.max(np.abs(near.angles - by_continuation.angles)) < 1e-9
    assert np.max(np.abs(near.u - by_continuation.u)) < 1e-9 * np.max(np.abs(near.u))


def test_newton_from_a_far_state_falls_back_to_the_continuation():
    softness = 30.0
    problem, by_continuation = coupled(softness)
    wrong = problem.rigid_start()
    wrong[:problem.n_angles] += 2.0        # the interface turned by 2 rad: Newton fails
    near = solve_near(problem, softness, problem, wrong)
    assert near.converged and near.continuation_steps > 1
    assert np.max(np.abs(near.angles - by_continuation.angles)) < 1e-9


@pytest.mark.parametrize("transmission, horizontal_displacement",
                         [("normal", False), ("vectorial", False), ("vectorial", True)])
def test_the_line_height_costs_no_digits(transmission, horizontal_displacement):
    """docs/theory.md section 7.2.2: the state holds the displacement relative to the
    line's, and the DFT sees the surface in the line's frame, so that moving the whole
    surface by 1e4 a changes the traction and the liquid's equations by nothing (the
    potentials are translation invariant) and the elastic rows by exactly u / softness:
    Newton's round-off floor does not rise with the ridge."""
    problem = ElasticProblem.wedge(THETA_Y, 1.0, 0.5, 100.0, COARSE, transmission=transmission,
                                   horizontal_displacement=horizontal_displacement)
    rng = np.random.default_rng(3)
    z = problem.rigid_start()
    z[problem.n_angles:] += 0.05 * rng.standard_normal(2 * problem.n_solid)
    moved = z.copy()
    line = problem.n_angles + problem.c
    moved[[line, line + problem.n_solid]] += 1e4
    ni = len(problem.fields(z).r_L)
    residual, residual_moved = problem.residual(z), problem.residual(moved)
    assert np.array_equal(residual[:ni], residual_moved[:ni])
    assert np.array_equal(problem.traction_at(z), problem.traction_at(moved))
    assert np.max(np.abs(residual_moved[ni:] - residual[ni:] - 1e4 / problem.softness)) < 1e-11
    assert np.allclose(problem.split(moved)[1] - problem.split(z)[1], 1e4, rtol=0, atol=1e-11)


@pytest.mark.parametrize("transmission", ["normal", "vectorial"])
def test_the_continuation_on_coarser_nodes_finds_the_case_s_own_solution(transmission):
    """docs/theory.md (N6): the continuation at 4h, Newton at 2h, then Newton on the case's
    nodes land on the state that the continuation on the case's own nodes finds, to the
    tolerance, and the case reports the coarse branch's steps."""
    case = case_from_mapping({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "resolution": "fast",
                              "substrate": {"kind": "elastic", "softness": 30.0, "h_over_a": 100,
                                            "transmission": transmission}})
    labels = []
    problem, solution, branch = solver._continued(case, None, lambda label, step:
                                                  labels.append(label))
    own, by_continuation = solver._elastic_solve(case, case.resolution, None, None, "solve")
    assert solution.converged and by_continuation.continuation_steps > 3
    assert labels[0] == "continuation at 4h" and "newton at 2h" in labels
    assert branch.continuation_steps == labels.count("continuation at 4h")
    assert np.array_equal(problem.x, own.x)
    # both stop where max |R| < tolerance; R_S = u / softness - G t, so u is known to
    # about softness * tolerance (3e-8 a here, of a ridge of 15 a)
    tolerance = case.resolution.tolerance
    assert np.max(np.abs(solution.angles - by_continuation.angles)) < 10 * tolerance
    assert np.max(np.abs(solution.u - by_continuation.u)) < 10 * case.softness * tolerance
