"""Hard cases stay numerically stable: each ends converged, or says why it did not.

A converged case has its residual below tolerance, finite angles in
(0, pi) and, where an exact limit applies, agrees with it (Young at tiny
softness, Neumann for normal transmission on a very soft half-space).  A
case that did not converge has ``converged = 0``, a ``status`` and a
``reason``, NaN results, and still writes its file; no failure raises.
The corners are those of the ``hard_cases`` studies of config/config.yaml, at
the ``fast`` preset.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cases.resolution import PRESETS
from wetsim.cases.solver import solve_case
from wetsim.cases.status import STATUSES
from wetsim.io import netcdf
from wetsim.io.flags import status_names
from wetsim.numerics.continuation import solve_with_continuation
from wetsim.physics import wedge
from wetsim.physics.elastic import ElasticProblem

ANGLES = ("theta_L", "theta_S", "theta_SL", "theta_SV")


def corner(model, theta_Y, gamma_SV, softness, h_over_a, transmission):
    return case_from_mapping({
        "model": model, "theta_Y": theta_Y, "gamma_SV": gamma_SV, "resolution": "fast",
        "substrate": {"kind": "elastic", "softness": softness, "h_over_a": h_over_a,
                      "transmission": transmission}})


def check_outcome(result):
    """The contract of any case, converged or not."""
    assert result.status in STATUSES
    if result.converged:
        assert result.status == "converged" and result.reason == ""
        assert result.residual <= result.case.resolution.tolerance or result.case.model != "dft"
        for name in ("theta_L", "theta_S"):
            assert 0.0 < result.values[name] < math.pi, name
        for name in ("theta_SL", "theta_SV"):           # face inclinations
            assert abs(result.values[name]) < math.pi / 2, name
        assert all(np.isfinite(v) for v in result.values.values())
    else:
        assert result.status != "converged" and result.reason
        assert all(math.isnan(result.values[name]) for name in ANGLES)


NONWETTING = math.pi - 0.1


@pytest.mark.parametrize("theta_Y, gamma_SV", [(0.1, 1.0), (NONWETTING, 0.2), (NONWETTING, 5.0)])
@pytest.mark.parametrize("transmission", ["normal", "vectorial"])
def test_analytic_corners_reach_their_limits(theta_Y, gamma_SV, transmission):
    rigid = solve_case(corner("analytic", theta_Y, gamma_SV, 1e-4, math.inf, transmission))
    check_outcome(rigid)
    assert rigid.values["theta_L"] == pytest.approx(theta_Y, abs=1e-3)     # Young
    soft, softer = (solve_case(corner("analytic", theta_Y, gamma_SV, s, math.inf, transmission))
                    for s in (1e3, 1e4))
    check_outcome(soft)
    check_outcome(softer)
    if transmission == "normal":
        # Neumann is approached as 1/softness (eq. 4: the tilt's f_z falls as 1/softness);
        # with gamma_SL = 0.005 the Neumann triangle is nearly flat and the approach slow
        for index, limit in enumerate(wedge.neumann_angles(theta_Y, gamma_SV)):
            name = ("theta_L", "theta_S")[index]
            ratio = abs(soft.values[name] - limit) / abs(softer.values[name] - limit)
            assert 7 < ratio < 13, (name, ratio)


@pytest.mark.parametrize("theta_Y, gamma_SV, h_over_a, transmission", [
    (0.1, 1.0, 10, "normal"),            # gamma_SL = 0.005: the liquid nearly wets the solid
    (NONWETTING, 5.0, math.inf, "vectorial"),
])
def test_dft_corners_at_tiny_softness_obey_young(theta_Y, gamma_SV, h_over_a, transmission):
    result = solve_case(corner("dft", theta_Y, gamma_SV, 1e-4, h_over_a, transmission))
    check_outcome(result)
    assert result.converged
    # Young within the case's own error bar (the elastic change is ~1e-4 x softness)
    error = abs(result.values["theta_L"] - theta_Y)
    assert 1 / 3 < result.values["theta_L_error"] / error < 3
    assert result.values["theta_S"] == pytest.approx(math.pi, abs=1e-3)


def test_dft_very_soft_half_space_with_normal_transmission_reaches_neumann():
    """theta_L is Neumann's within its error bar; the solid, pulled by only
    sin(theta_Y) = 0.1, is rounded at the scale a: its angle there lies
    between Neumann's and pi (measured: 3.106 at a, 3.001 at 10 a, Neumann 2.937)."""
    theta_Y, gamma_SV = NONWETTING, 0.2
    result = solve_case(corner("dft", theta_Y, gamma_SV, 1e4, math.inf, "normal"),
                        time_limit=600)
    check_outcome(result)
    assert result.converged
    theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
    assert abs(result.values["theta_L"] - theta_L) < 3 * result.values["theta_L_error"]
    assert theta_S < result.values["theta_S"] < math.pi


def test_an_error_estimate_solve_that_fails_fails_the_case(monkeypatch):
    """docs/theory.md (M4b), section 7.5: the solve at twice the spacing and another DFT
    extent, given one Newton iteration (which cannot converge), fails, and so does the case,
    with the reason naming that solve; its results are NaN."""
    elastic_solve = solver._elastic_solve

    def one_iteration_for_the_truncation(case, resolution, deadline, progress, label, *args,
                                         **kwargs):
        if label == solver.SOLVES[3]:
            resolution = replace(resolution, max_iterations=1)
        return elastic_solve(case, resolution, deadline, progress, label, *args, **kwargs)

    monkeypatch.setattr(solver, "_elastic_solve", one_iteration_for_the_truncation)
    result = solve_case(corner("dft", 0.96, 1.0, 1.0, 100, "normal"))
    assert result.status == "max_iterations" and not result.converged
    assert result.reason.startswith("the error-estimate solve at twice the spacing and "
                                    "another DFT extent: max_iterations"), result.reason
    assert math.isnan(result.values["theta_L"]) and math.isnan(result.values["theta_L_error"])


def test_time_limit_ends_the_case_with_its_status_and_file(tmp_path):
    case = corner("dft", 0.96, 1.0, 3.0, 100, "normal")
    result = solve_case(case, time_limit=0.0)  # past at the first check, on any machine
    check_outcome(result)
    assert result.status == "time_limit" and "softness" in result.reason
    path = tmp_path / f"{case.case_id()}.nc"
    netcdf.write_case(result, path)
    ds = netcdf.open_case(path)
    assert int(ds.converged.squeeze()) == 0 and ds.attrs["status"] == "time_limit"
    assert status_names(ds).ravel()[0] == "time_limit"
    assert ds.attrs["reason"] == result.reason
    assert np.isnan(ds.theta_L).all()


def test_an_exception_inside_a_solver_is_a_failed_case_not_a_crash(monkeypatch, tmp_path):
    def broken(case, deadline=None, progress=None):
        raise FloatingPointError("overflow in the elastic kernel")

    monkeypatch.setitem(solver.SOLVERS, "dft_elastic", solver.Solver(broken, ()))
    case = corner("dft", 0.96, 1.0, 3.0, 100, "normal")
    result = solve_case(case)
    check_outcome(result)
    assert result.status == "error" and "FloatingPointError: overflow" in result.reason
    netcdf.write_case(result, tmp_path / "case.nc")
    assert netcdf.open_case(tmp_path / "case.nc").attrs["status"] == "error"


def test_a_dataset_says_which_nan_is_a_failed_case(tmp_path):
    """NaN in a study dataset is explained: an undefined variable or a case that failed."""
    paths = []
    for softness, limit in ((0.1, None), (3.0, 0.0)):    # 0: past at the first check
        case = corner("dft", 0.96, 1.0, softness, 100, "normal")
        result = solve_case(case, time_limit=limit)
        paths.append(tmp_path / f"{case.case_id()}.nc")
        netcdf.write_case(result, paths[-1])
    ds = netcdf.combine_cases(paths, "mixed")
    assert list(status_names(ds).ravel()) == ["converged", "time_limit"]
    for name, var in ds.data_vars.items():
        if np.isnan(var.values).any():
            assert "not solved where converged = 0" in var.attrs["comment"], name
    assert np.isfinite(ds.theta_L.sel(softness=0.1)).all()


def test_a_dft_solve_runs_blas_on_one_thread(monkeypatch):
    """The LU factorisations of a few hundred unknowns run on one BLAS thread, whatever
    the caller's setting (wetsim.cases.solver.BLAS_THREADS; threads fought numba's)."""
    from threadpoolctl import threadpool_info

    seen = []

    def record(case, deadline=None, progress=None):
        seen.extend(pool["num_threads"] for pool in threadpool_info()
                    if pool["user_api"] == "blas")
        raise RuntimeError("recorded")

    monkeypatch.setitem(solver.SOLVERS, "dft_elastic", solver.Solver(record, ()))
    result = solve_case(corner("dft", 0.96, 1.0, 3.0, 100, "normal"))
    assert result.status == "error" and "recorded" in result.reason
    assert seen and set(seen) == {solver.BLAS_THREADS} == {1}


def test_a_solid_rising_through_the_liquid_ends_the_case_with_the_numbers(tmp_path):
    """theta_Y = 0.1 on a layer of 10 a, vectorial transmission: the pull along the wet
    surface raises it some h from the line through the thin liquid wedge, and the model
    has no state beyond (docs/theory.md section 7.5). The case ends ``interfaces_cross``
    where the interface first crosses the solid, with the numbers, and writes its file."""
    case = corner("dft", 0.1, 1.0, 1e4, 10, "vectorial")
    result = solve_case(case)
    check_outcome(result)
    assert result.status == "interfaces_cross"
    assert "crosses the wet solid surface at x = " in result.reason
    crossed_at = float(result.reason.split("at softness ")[1].split()[0])
    assert result.values["softness_reached"] < crossed_at
    path = tmp_path / "case.nc"
    netcdf.write_case(result, path)
    assert status_names(netcdf.open_case(path)).ravel()[0] == "interfaces_cross"
    # the overlap seen by a second method, the wet surface's height interpolated under the
    # interface nodes: none on the branch at softness 1, and at the state that ended it
    for softness, crosses in ((1.0, False), (1.5, True)):
        problem = ElasticProblem.wedge(0.1, 1.0, softness, 10.0, PRESETS["fast"],
                                       transmission="vectorial")
        solution = solve_with_continuation(problem, softness)
        assert solution.stop == ("interfaces_cross" if crosses else "converged")
        f = problem.fields(solution.z)
        wet = f.P[:problem.c + 1]
        under = np.interp(f.lv[1:, 0], wet[:, 0], wet[:, 1])
        assert bool(np.any(f.lv[1:, 1] < under)) is crosses


@pytest.mark.parametrize("resolution, status, said", [
    # a tolerance below the round-off floor: the first state's residual stops halving
    ({"preset": "fast", "tolerance": 1e-300}, "stagnation", "tolerance 1e-300"),
    # the continuation's step budget spent before the target (MAX_STEPS, cut to 3 here)
    ({"preset": "fast"}, "continuation_stalled", "in 3 steps"),
])
def test_the_continuation_s_stops_end_the_case_with_their_status_and_file(
        resolution, status, said, monkeypatch, tmp_path):
    from wetsim.numerics import continuation

    monkeypatch.setattr(continuation, "MAX_STEPS", 3)
    case = case_from_mapping({
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": resolution,
        "substrate": {"kind": "elastic", "softness": 1000.0, "h_over_a": 100,
                      "transmission": "normal"}})
    result = solve_case(case)
    check_outcome(result)
    assert result.status == status and said in result.reason
    assert result.values["softness_reached"] < 1000.0
    path = tmp_path / "case.nc"
    netcdf.write_case(result, path)
    ds = netcdf.open_case(path)
    assert status_names(ds).ravel()[0] == status and ds.attrs["reason"] == result.reason
