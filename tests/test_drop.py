"""A finite drop (docs/theory.md section 4.6). Rigid: Young's law for the apparent angle,
Laplace's law, no net force, the semi-infinite wedge as R grows, the exact Jacobian, the
case file, bad input.  Elastic: the exact Jacobian, the rigid limit, no net force, the
wedge's angles at the line as R grows."""

import functools
import math

import numpy as np
import pytest

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cases.resolution import PRESETS
from wetsim.cases.solver import solve_case, solver_name
from wetsim.cases.validation import ParameterError
from wetsim.numerics import geometry
from wetsim.numerics.continuation import solve_with_continuation
from wetsim.physics.drop import DropProblem
from wetsim.physics.elastic import ElasticProblem
from wetsim.physics.elastic_drop import angles_at, cap_solution, elastic_drop, solid_force
from wetsim.physics.interface import SolidShape
from wetsim.physics.rigid_wedge import RigidWedgeProblem

THETA_Y = 0.96


@pytest.fixture(scope="module")
def drops():
    out = {}
    for R in (100.0, 1e4):
        problem = DropProblem(THETA_Y, 1.0, R, PRESETS["default"])
        out[R] = problem, problem.solve()
    return out


@pytest.mark.parametrize("R", [100.0, 1e4])
def test_the_drop_pulls_the_solid_with_no_net_force(drops, R):
    """The liquid is in equilibrium and the vapour pulls on nothing, so the solid feels no
    net force: the two lines' pull against the Laplace pressure under the drop (D15)."""
    problem, solution = drops[R]
    f_x, f_z = problem.solid_force(solution)
    assert abs(f_z) < 1e-3
    assert f_x == 0.0          # normal transmission on a flat solid: vertical tractions


@pytest.mark.parametrize("R", [100.0, 1e4])
def test_apparent_angle_is_youngs_and_pressure_is_laplaces(drops, R):
    """Thermodynamics: the cap away from the lines is a circle at Young's angle (a 2-D
    line's energy does not change with the drop's size), and its pressure is gamma/R_c,
    both to 1e-3 (issue 14)."""
    problem, solution = drops[R]
    assert solution.converged
    theta_macro, radius = problem.macro(solution)
    assert abs(theta_macro - THETA_Y) < 1e-3
    assert abs(solution.laplace_pressure * radius - 1.0) < 1e-3


def test_a_large_drop_has_the_wedges_angles_at_the_line(drops):
    """At R = 1e4 a the drop's first segment and its chord of a are those of the
    semi-infinite interface on a flat rigid solid at the same resolution, to 1e-3."""
    problem, solution = drops[1e4]
    wedge = RigidWedgeProblem(THETA_Y, SolidShape.wedge(math.pi), PRESETS["default"])
    interface = wedge.solve(wedge.straight(THETA_Y))
    at_a = math.pi - geometry.chord_angle(interface.lv, interface.lv_direction, 1.0)
    assert problem.local_angle(solution, 1.0) == pytest.approx(at_a, abs=1e-3)
    assert problem.micro_angle(solution) == pytest.approx(interface.theta_micro, abs=1e-3)


def test_the_apparent_angle_converges_under_refinement():
    """Halving the spacings shrinks the distance to Young's angle (R = 300 a)."""
    errors = []
    for factor in (0.5, 1.0):
        problem = DropProblem(THETA_Y, 1.0, 300.0, PRESETS["default"].refined(factor))
        solution = problem.solve()
        assert solution.converged
        errors.append(abs(problem.macro(solution)[0] - THETA_Y))
    assert errors[1] < errors[0]


def assert_jacobian_is_exact(problem, z, blocks=None, step=1e-6, directions=4):
    """The problem's Jacobian at ``z`` against central differences of its residual along
    random directions: ``directions`` of them over all unknowns and as many within each of
    ``blocks`` (index arrays), so that an error in any one block of columns stands out of
    the others' sum.  The central difference's own error is O(step**2)."""
    rng = np.random.default_rng(1)
    jacobian = problem.jacobian(z)
    supports = [np.arange(len(z))] + list(blocks or [])
    for support in supports:
        for _ in range(directions):
            v = np.zeros(len(z))
            v[support] = rng.standard_normal(len(support))
            numeric = (problem.residual(z + step * v) - problem.residual(z - step * v)) / (
                2 * step)
            assert np.max(np.abs(jacobian @ v - numeric)) < 1e-6 * np.max(np.abs(numeric))


def test_jacobian_is_exact():
    """Against central differences, DFT and continuum rows, at a perturbed circle."""
    problem = DropProblem(THETA_Y, 1.0, 60.0, PRESETS["fast"])
    z = problem.circle_start(0.9) + 1e-3 * np.sin(np.arange(problem.n_unknowns))
    assert (~problem.dft).any() and problem.dft.any()
    assert_jacobian_is_exact(problem, z)


def drop_case(**changes):
    return {"model": "dft", "theta_Y": THETA_Y, "gamma_SV": 1.0,
            "substrate": {"kind": "rigid"}, "drop": {"half_width": 100}, "resolution": "fast",
            **changes}


def test_case_file_of_a_drop():
    result = solve_case(case_from_mapping(drop_case()))
    assert result.converged and solver_name(result.case) == "dft_drop"
    values = result.values
    assert abs(values["theta_macro"] - THETA_Y) < 1e-3
    for name in ("theta_macro", "theta_L", "laplace_pressure"):
        assert 0 < values[f"{name}_error"] < 1e-3
    # the circular segment of Young's angle, less the thinner wedge within a few a of
    # each line (the angle at the line is 0.49 rad): an O(a/R) deficit
    radius = 100 / math.sin(THETA_Y)
    segment = radius ** 2 * (THETA_Y - math.sin(THETA_Y) * math.cos(THETA_Y))
    assert 0 < segment - values["drop_area"] < 0.02 * segment
    lv_x = result.profiles["lv_x"][1]
    assert lv_x[0] == 100.0 and abs(lv_x[-1]) < 1e-9           # from the line to the axis
    assert result.case.coordinates()["half_width"] == 100.0


@pytest.mark.parametrize("changes, message", [
    ({"substrate": {"kind": "elastic", "softness": 1.0, "transmission": "vectorial"}},
     r"case\.drop: a drop on an elastic layer takes normal transmission"),
    ({"substrate": {"kind": "liquid"}}, r"case\.drop: a drop sits on a flat solid"),
    ({"substrate": {"kind": "rigid", "theta_S": 2.5}}, r"case\.drop: a drop sits on a flat solid"),
    ({"model": "analytic"}, r"case\.drop: a drop needs model dft"),
    ({"drop": {"half_width": 1.0}}, r"case\.drop\.half_width = 1 is outside the allowed range"),
    ({"drop": {"radius": 10}}, r"case\.drop: unknown key 'radius'"),
    ({"drop": {}}, r"case\.drop\.half_width is required"),
])
def test_bad_drops_are_refused_naming_the_key(changes, message):
    with pytest.raises(ParameterError, match=message):
        case_from_mapping(drop_case(**changes))


def solved_study(cases, name, folder):
    """The dataset of a study whose ``cases`` are solved and written to ``folder``."""
    from wetsim.io import netcdf

    paths = []
    for case_id, case in cases.items():
        paths.append(folder / f"{case_id}.nc")
        netcdf.write_case(solve_case(case), paths[-1])
    netcdf.write_study(paths, name, folder / f"{name}.nc")
    return netcdf.open_study(folder / f"{name}.nc")


def test_a_study_of_drops_tabulates_young_and_laplace(tmp_path):
    """The study's half-widths become the half_width coordinate of its dataset, and the
    drops table reads every case from it."""
    from wetsim.outputs import drops
    from wetsim.studies.grid import expand_study

    cases = expand_study("drops", {"models": ["dft"], "theta_Y": [THETA_Y], "gamma_SV": [1.0],
                                   "resolution": "fast", "substrate": {"kind": "rigid"},
                                   "drop": {"half_width": [100, 1000]}})
    dataset = solved_study(cases, "drops", tmp_path)
    assert list(dataset.half_width.values) == [100.0, 1000.0]
    columns, rows = drops.table([dataset])
    assert [row["half_width"] for row in rows] == [100.0, 1000.0]
    for row in rows:
        assert row["converged"] == 1
        assert abs(row["delta_theta_macro"]) < 1e-3 and abs(row["laplace_law"]) < 1e-3
        assert abs(row["f_z"]) < 1e-3
    assert "2 of 2 drops converged" in drops.table_caption((columns, rows), ["drops"])


@functools.cache
def solved_elastic_drop(R, softness, preset="fast", h_over_a=1e4):
    """A converged drop on the layer, solved once per module run (two tests share one), as the
    solver solves it (the continuation on coarser nodes, docs/theory.md (N6))."""
    case = case_from_mapping({"model": "dft", "theta_Y": THETA_Y, "gamma_SV": 1.0,
                              "resolution": preset, "drop": {"half_width": R},
                              "substrate": {"kind": "elastic", "softness": softness,
                                            "h_over_a": h_over_a}})
    problem, solution, _ = solver._continued(case, None, None)
    assert solution.converged
    return problem, solution


def test_elastic_drop_jacobian_is_exact():
    """Against central differences at a perturbed state: the cap, the folded solid, the
    pressure on the wet surface."""
    problem = elastic_drop(THETA_Y, 1.0, 30.0, 0.1, 1000.0, PRESETS["fast"])
    na, ns = problem.n_angles, problem.n_solid
    z = problem.rigid_start() + 1e-4 * np.sin(np.arange(na + 2 * ns))
    # the cap's directions, L and dp, u_x (which enters through u / softness only), u_z
    blocks = [np.arange(0, na - 2), np.array([na - 2, na - 1]), na + np.arange(ns),
              na + ns + np.arange(ns)]
    assert_jacobian_is_exact(problem, z, blocks=blocks)


def test_a_stiff_layer_gives_the_rigid_drop():
    """Softness 1e-3: the elastic drop's angles are the rigid drop's (the ridge is 1e-3 a)."""
    problem, solution = solved_elastic_drop(100.0, 1e-3)
    rigid = DropProblem(THETA_Y, 1.0, 100.0, PRESETS["fast"])
    rigid_solution = rigid.solve()
    cap = cap_solution(problem, solution)
    assert problem.liquid.drop.macro(cap)[0] == pytest.approx(rigid.macro(rigid_solution)[0], abs=1e-4)
    assert angles_at(problem, solution, 1.0)[0] == pytest.approx(
        rigid.local_angle(rigid_solution, 1.0), abs=2e-3)


@pytest.mark.parametrize("R, softness", [(100.0, 1.0), (100.0, 10.0), (100.0, 1e4),
                                         (1e4, 0.01), (1e4, 1.0)])
def test_an_elastic_drop_pulls_the_solid_with_no_net_force(R, softness):
    """The liquid is in equilibrium and the vapour pulls on nothing: the load the layer
    carries, the lines' pull against the Laplace pressure, sums to zero.  The issue asks
    1e-3 gamma; the vertex deficit (D16) and the drop's DFT window bring it below 3e-4
    (without them -2e-3 at R = 100 a, softness 1, and -0.13 at softness 100).  Softness
    1e4 on a small drop (|du/dx| = 4) is the hardest case of the study's grid."""
    problem, solution = solved_elastic_drop(R, softness)
    assert abs(solid_force(problem, solution)[1]) < 5e-4


def test_a_large_drop_has_the_wedges_angles_at_the_line_at_the_same_softness():
    """R = 1e4 a at softness 1: the angles on chords of a (liquid and solid) are those of
    the semi-infinite wedge on the same layer, within 5e-3 (issue 14)."""
    problem, solution = solved_elastic_drop(1e4, 1.0)
    drop_L, drop_S = angles_at(problem, solution, 1.0)[:2]
    wedge = ElasticProblem.wedge(THETA_Y, 1.0, 1.0, 1e4, PRESETS["fast"])
    wedge_solution = solve_with_continuation(wedge, 1.0)
    f = wedge.fields(wedge_solution.z)
    P = f.P
    lv = geometry.chord_angle(f.lv, None, 1.0)
    wet = geometry.chord_angle(P[wedge.c::-1], None, 1.0)
    dry = geometry.chord_angle(P[wedge.c:], None, 1.0)
    assert drop_S == pytest.approx((dry - wet) % (2 * math.pi), abs=5e-3)
    assert drop_L == pytest.approx((wet - lv) % (2 * math.pi), abs=5e-3)


def test_case_file_of_an_elastic_drop():
    result = solve_case(case_from_mapping(drop_case(
        substrate={"kind": "elastic", "softness": 1.0, "h_over_a": 1e4})))
    assert result.converged and solver_name(result.case) == "dft_elastic_drop"
    values = result.values
    assert values["ridge_height"] > 0 and values["dimple_depth"] > 0
    assert values["theta_macro"] < THETA_Y            # the soft solid lowers the cap's angle
    for name in ("theta_macro", "theta_L", "theta_S", "laplace_pressure"):
        assert 0 < values[f"{name}_error"] < 1e-3
    assert {"lv_x", "wet_x", "dry_x", "u_z", "t_z"} <= set(result.profiles)


def test_half_way_interpolates_in_log_softness():
    from wetsim.outputs.double_transition import half_way

    softness = np.array([1.0, 10.0, 100.0])
    assert half_way(softness, np.array([0.0, 1.0, 3.0]), 2.0) == pytest.approx(10 ** 1.5)
    assert math.isnan(half_way(softness, np.array([0.0, 1.0, 3.0]), 5.0))


def test_the_double_transition_study_draws_and_tabulates(tmp_path):
    """A small study of elastic drops (R = 100 a, softness 0.01 to 100), by the DFT and by
    the continuum (docs/theory.md (R8)): the DFT's angle at a moves half-way to Neumann's
    near gamma/(E a) ~ 4, both apparent angles half-way to the lens's near gamma/(E R) ~
    0.5; the net force on the solid stays below 1e-3 gamma; the figure is drawn."""
    from wetsim.outputs import double_transition
    from wetsim.studies.grid import expand_study

    study = {"theta_Y": [THETA_Y], "gamma_SV": [1.0], "resolution": "fast",
             "drop": {"half_width": [100]},
             "substrate": {"kind": "elastic", "softness": [0.01, 1.0, 10.0, 100.0],
                           "h_over_a": [1e4], "transmission": ["normal"]}}
    datasets = [solved_study(expand_study(name, {**study, **extra}), name, tmp_path)
                for name, extra in (("double_transition", {"models": ["dft"]}),
                                    ("continuum", {"models": ["continuum"],
                                                   "membrane": "exact"}))]
    dft, continuum = double_transition.table(datasets)[1]
    assert (dft["model"], continuum["model"]) == ("dft", "continuum")
    assert dft["converged"] == continuum["converged"] == 4
    assert 1.0 < dft["micro_half_softness"] < 10.0
    for row in (dft, continuum):
        assert 0.1 < row["macro_half_softness_over_R"] < 1.0
        assert row["max_abs_f_z"] < 1e-3      # the check of issue 14, in the pipeline's table
    png = tmp_path / "double_transition.png"
    double_transition.draw(datasets, [], [png])
    assert png.stat().st_size > 10_000
    caption = double_transition.figure_caption(datasets)
    assert "half-way at gamma/(E a)" in caption and "DFT against continuum: R = 100 a" in caption
