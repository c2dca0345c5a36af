"""The solid corner's force budget and its soft limits (docs/theory.md section 4.4).

Truths: the paper's eqs. 5-6 and 8 (coded independently in wetsim.physics.wedge),
Neumann's triangle, the closed-form tilt split of a membrane on a local
foundation, and the coupled DFT numerics' own force balance (the membrane on the
elastic half-space, without DFT, is tests/test_continuum.py's).
"""

import math

import numpy as np
import pytest

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import CORNER_DISTANCE, solve_case
from wetsim.numerics import geometry
from wetsim.physics import corner, wedge
from wetsim.physics.elastic import ElasticProblem, contact_angles


def test_a_chord_that_starts_past_a_bend_has_the_direction_beyond_it():
    """The corner angles' chords skip the nose: on a face bent at arclength 1 the chord from
    arclength 2 to 5 has the direction of the second piece, the chord from the line not."""
    face = np.array([[0.0, 0.0], [-1.0, 0.0], [-1.0 - math.cos(0.3), -math.sin(0.3)]])
    ray = face[2] - face[1]
    two_pi = 2 * math.pi
    assert geometry.chord_angle(face, ray, 5.0, 2.0) % two_pi == pytest.approx(math.pi + 0.3,
                                                                               abs=1e-14)
    assert geometry.chord_angle(face, ray, 5.0) % two_pi < math.pi + 0.3 - 0.05


@pytest.mark.parametrize("theta_Y", [0.5, 0.96, 2.0])
@pytest.mark.parametrize("theta_S", [1.2, 2.0, 2.6, math.pi])
def test_liquid_pulls_the_corner_with_its_own_tension(theta_Y, theta_S):
    """(C1): under eq. 3 the paper's eqs. 5-6 are gamma (e_LV + e_wet) in the wet face's
    frame, f_t = 1 + cos theta_L and f_n = sin theta_L."""
    theta_L = float(wedge.liquid_angle(theta_S, theta_Y))
    f_t, f_n = wedge.liquid_on_solid_force(theta_L, theta_S, theta_Y)
    assert f_t == pytest.approx(1.0 + math.cos(theta_L), abs=1e-13)
    assert f_n == pytest.approx(math.sin(theta_L), abs=1e-13)


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (1.2, 1.0), (0.96, 3.0),
                                               (2.0, 1.0)])
def test_symmetric_tilts_reproduce_the_papers_eq8(theta_Y, gamma_SV):
    """(C4) with equal tilts and eq. 3 at the corner is eq. 8 = 0, the analytic soft limit."""
    paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
    theta_L, theta_S, theta_SL, theta_SV = corner.vectorial_soft_limit(theta_Y, gamma_SV,
                                                                       split=False)
    assert theta_S == pytest.approx(paper.theta_S, abs=1e-10)
    assert theta_L == pytest.approx(paper.theta_L, abs=1e-10)
    assert theta_SL == pytest.approx(theta_SV, abs=1e-14)


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (1.2, 1.0), (0.96, 3.0),
                                               (2.0, 1.0)])
def test_vectorial_soft_limit_balances_vertically_with_split_tilts(theta_Y, gamma_SV):
    gamma_wet, gamma_dry = corner.effective_tensions(theta_Y, gamma_SV, "vectorial")
    assert gamma_wet == pytest.approx(gamma_SV + 1.0)
    theta_L, theta_S, theta_SL, theta_SV = corner.vectorial_soft_limit(theta_Y, gamma_SV)
    psi = math.pi + theta_SL - theta_L
    V = corner.corner_force(psi, theta_SL, theta_SV, gamma_wet, gamma_dry)
    assert abs(V[1]) < 1e-12
    assert math.tan(theta_SV) / math.tan(theta_SL) == pytest.approx(
        math.sqrt(gamma_wet / gamma_dry), rel=1e-12)
    assert theta_L == pytest.approx(float(wedge.liquid_angle(theta_S, theta_Y)), abs=1e-14)
    assert theta_S == pytest.approx(math.pi - theta_SL - theta_SV, abs=1e-14)


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.96, 1.0), (0.96, 3.0), (2.0, 1.0)])
def test_normal_soft_limit_is_neumanns_triangle(theta_Y, gamma_SV):
    """(C3): with normal transmission the corner force vanishes altogether."""
    theta_L, theta_S, theta_SL, theta_SV = corner.normal_soft_limit(theta_Y, gamma_SV)
    gamma_wet, gamma_dry = corner.effective_tensions(theta_Y, gamma_SV, "normal")
    V = corner.corner_force(math.pi + theta_SL - theta_L, theta_SL, theta_SV, gamma_wet,
                            gamma_dry)
    assert np.max(np.abs(V)) < 1e-12
    assert math.tan(theta_SV) / math.tan(theta_SL) == pytest.approx(
        math.sqrt(gamma_wet / gamma_dry), rel=1e-10)


@pytest.fixture(scope="module")
def vectorial_soft_case():
    """theta_Y = 1.2 on the half-space at softness 1e3 (elastic length ~ 2e3 a), solved on
    the case's nodes as the solver does (the continuation on coarser nodes, docs/theory.md
    (N6))."""
    case = case_from_mapping({"model": "dft", "theta_Y": 1.2, "gamma_SV": 1.0,
                              "substrate": {"kind": "elastic", "softness": 1e3,
                                            "h_over_a": math.inf, "transmission": "vectorial"}})
    problem, solution, _ = solver._continued(case, None, None)
    assert solution.converged and isinstance(problem, ElasticProblem)
    return problem, solution


def test_dft_window_traction_equals_the_corner_budget(vectorial_soft_case):
    """(C2) as conservation: the vertical traction within |x| < X is the LV pull plus the
    far-field tensions along the faces at X, once F has reached its flat limits."""
    problem, solution = vectorial_soft_case
    z = solution.z
    traction = problem.traction_at(z)
    P = problem.surface(solution.u)
    wet, dry = corner.effective_tensions(1.2, 1.0, "vectorial")
    for X in (10.0, 30.0):
        V = corner.corner_force(solution.angles[-1], *corner.face_tilts(problem.x, P, X),
                                wet, dry)
        assert corner.window_sum(problem.x, traction, X)[1] == pytest.approx(V[1], abs=2e-3)


def test_dft_corner_obeys_the_soft_limit(vectorial_soft_case):
    """Well inside the elastic length the corner is in vertical balance (C4) with the tilts
    split as (C5), and (C4)-(C5) with the DFT's liquid angle at the corner give its solid
    angle; the solid angle at a is blunter (the nose)."""
    problem, solution = vectorial_soft_case
    P = problem.surface(solution.u)
    wet, dry = corner.effective_tensions(1.2, 1.0, "vectorial")
    theta_SL, theta_SV = corner.face_tilts(problem.x, P, 10.0)
    V = corner.corner_force(solution.angles[-1], theta_SL, theta_SV, wet, dry)
    assert abs(V[1]) < 0.02
    assert math.tan(theta_SV) / math.tan(theta_SL) == pytest.approx(corner.tilt_ratio(wet, dry),
                                                                    rel=0.03)
    theta_L_c, theta_S_c, _, _ = contact_angles(problem, solution, 10.0, 5.0)
    limit = corner.vectorial_soft_limit(1.2, 1.0, theta_L=theta_L_c)
    assert limit[1] == pytest.approx(theta_S_c, abs=0.015)
    assert contact_angles(problem, solution, 1.0)[1] > theta_S_c + 0.15


def test_a_case_records_both_scales_which_agree_on_a_nearly_rigid_solid():
    """Every elastic DFT case carries the angles at the corner with their chord and error
    estimates; on a nearly rigid flat solid both scales give Young's angle and a flat solid."""
    result = solve_case(case_from_mapping({
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "fast",
        "substrate": {"kind": "elastic", "softness": 1e-3, "h_over_a": 100,
                      "transmission": "vectorial"}}))
    values = result.values
    assert result.converged and values["corner_distance"] == CORNER_DISTANCE
    assert values["theta_L_at_corner"] == pytest.approx(0.96, abs=2e-3)
    assert values["theta_L_at_corner"] == pytest.approx(values["theta_L"], abs=1e-3)
    assert values["theta_S_at_corner"] == pytest.approx(math.pi, abs=1e-3)
    assert 0.0 <= values["theta_S_at_corner_error"] < 1e-3
    assert 0.0 <= values["theta_L_at_corner_error"] < 1e-3
