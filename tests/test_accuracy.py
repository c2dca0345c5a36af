"""Error bars that can be trusted, and the accuracy-cost analysis (wetsim.studies.accuracy,
wetsim.outputs.accuracy_cost).

The Richardson estimates stored with every DFT case are checked against
errors known independently: on a flat rigid solid Young's law is exact, so
``|theta_L - theta_Y|`` is the true error; on an elastic layer the true
error is the distance to the extrapolation of two finer solves.
"""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from wetsim.cases import solver
from wetsim.cases.case import ParameterError, case_from_mapping
from wetsim.cases.resolution import PRESETS, measured_rows
from wetsim.cases.solver import solve_case
from wetsim.outputs import accuracy_cost
from wetsim.physics.elastic import contact_angles
from wetsim.studies import accuracy
from wetsim.studies.grid import expand_config


@pytest.mark.parametrize("preset", ["fast", "default"])
@pytest.mark.parametrize("theta_Y", [0.3, 0.96, 2.6])
def test_richardson_estimate_is_within_3x_of_the_young_error(theta_Y, preset):
    result = solve_case(case_from_mapping({"model": "dft", "theta_Y": theta_Y, "gamma_SV": 1.0,
                                           "substrate": {"kind": "rigid"},
                                           "resolution": preset}))
    true_error = abs(result.values["theta_L"] - theta_Y)      # Young's law is exact here
    assert true_error > 1e-6                                    # a discretisation error to find
    assert 1 / 3 < result.values["theta_L_error"] / true_error < 3


def test_a_ratio_whose_fourth_power_leaves_its_range_is_estimated_at_order_2():
    """growth_ratio 1.48 (the coarsest rung of the accuracy ladders): the solve at four
    times the spacing would need 1.48^4 = 4.8 > 4, so the estimate takes order 2 from the
    solves at h and 2h (it failed the whole case before)."""
    result = solve_case(case_from_mapping({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                                           "substrate": {"kind": "rigid"},
                                           "resolution": {"growth_ratio": 1.48}}))
    assert result.status == "converged"
    assert result.values["theta_L_order"] == 2.0
    true_error = abs(result.values["theta_L"] - 0.96)
    assert 1 / 3 < result.values["theta_L_error"] / true_error < 3


def test_coupled_estimates_of_theta_L_and_theta_S_are_within_3x_of_the_true_error():
    """The error of a solve at twice the default spacing against the extrapolation of the
    default and accurate solves (independent solves of one refinement family); the fast
    preset, whose knobs' errors partly cancel, has an error bar that covers its error."""
    mapping = {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
               "substrate": {"kind": "elastic", "softness": 3.0, "h_over_a": 100}}
    coarse = PRESETS["default"].refined(0.5)
    resolutions = {"coarse": coarse.as_dict(), "fast": "fast", "default": "default",
                   "accurate": "accurate"}
    results = {name: solve_case(case_from_mapping({**mapping, "resolution": resolution}))
               for name, resolution in resolutions.items()}
    assert all(r.converged for r in results.values())
    for name in ("theta_L", "theta_S"):
        reference, _ = accuracy.extrapolate(
            [1.0, 0.5], [results[p].values[name] for p in ("default", "accurate")])
        true_error = abs(results["coarse"].values[name] - reference)
        estimate = results["coarse"].values[f"{name}_error"]
        assert 1 / 3 < estimate / true_error < 3, (name, estimate, true_error)
        assert abs(results["fast"].values[name] - reference) < 3 * (
            results["fast"].values[f"{name}_error"])


def test_the_estimate_of_a_short_dft_region_covers_its_truncation():
    """docs/theory.md (M4b): with the DFT stress cut at 1.5 a, the angles' error is the
    truncation (1e-3 rad, a hundred times the spacing's at the default spacing), which a
    refinement of the spacing cannot see; the case's estimate is within a factor 3 of its
    distance to the same nodes' solve with the DFT region out to 12 a, whose own
    truncation is below 3e-5 rad (the dft_extent ladders: steps of 1e-4 and 1e-5 from 3 to 6
    and 6 to 12 a)."""
    mapping = {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
               "substrate": {"kind": "elastic", "softness": 10.0, "h_over_a": 1000}}
    short, long = (solve_case(case_from_mapping({**mapping, "resolution": {"dft_extent": d}}))
                   for d in (1.5, 12.0))
    assert short.converged and long.converged
    for name in ("theta_L", "theta_S"):
        truncation = abs(short.values[name] - long.values[name])
        assert truncation > 3e-4, name                      # the truncation to be found
        assert 1 / 3 < short.values[f"{name}_error"] / truncation < 3, (
            name, short.values[f"{name}_error"], truncation)


def test_extrapolation_recovers_a_closed_form_limit():
    """f(h) = 1 + 3 h^2 - 5 h^3: the order is observed from three rungs and the limit found."""
    steps = [0.04, 0.02, 0.01, 0.005]
    values = [1.0 + 3 * h ** 2 - 5 * h ** 3 for h in steps]
    reference, order = accuracy.extrapolate(steps, values)
    assert order == pytest.approx(2.0, abs=0.2)
    assert abs(reference - 1.0) < 0.05 * abs(values[-1] - 1.0)
    # first order (a truncated far field): f = 2 + h
    reference, order = accuracy.extrapolate([1e-3, 5e-4, 2.5e-4], [2.001, 2.0005, 2.00025])
    assert order == pytest.approx(1.0, abs=1e-6) and reference == pytest.approx(2.0, abs=1e-12)
    # changes of both signs: no asymptotic range to extrapolate from, the finest rung stands
    reference, order = accuracy.extrapolate([4.0, 2.0, 1.0], [1.0, 1.001, 1.0004])
    assert reference == 1.0004 and math.isnan(order)


def test_ladder_steps_shrink_towards_the_exact_problem():
    for knob, coarse, fine in [("spacing_at_line", 0.1, 0.05), ("growth_ratio", 1.06, 1.03),
                               ("extent", 500, 1000), ("dft_extent", 3, 6),
                               ("tolerance", 1e-7, 1e-9), ("refinement", 1, 2)]:
        assert accuracy.ladder_step(knob, fine) < accuracy.ladder_step(knob, coarse)


def test_pareto_front_keeps_only_points_nothing_beats():
    seconds = np.array([1.0, 2.0, 3.0, 2.5, 4.0])
    errors = np.array([1e-2, 1e-3, 1e-4, 2e-3, 1e-4])
    front = accuracy.pareto_front(seconds, errors)
    assert list(front) == [True, True, True, False, False]


def test_target_error_picks_a_measured_setting_that_meets_it():
    """The cheapest measured setting whose worst error over the kind's cases meets the target."""
    from wetsim.cases.resolution import measured_settings, setting_for_error

    for kind in ("rigid", "normal", "vectorial"):
        rows = [row for row in measured_settings() if row[0] == kind]
        target = sorted(worst for _, _, worst, _ in rows)[len(rows) // 2]
        chosen = setting_for_error(target, kind)

        def key(values):
            return tuple(f"{v:.6g}" for v in values)     # the table keeps 6 digits

        cost = {key(values.values()): (worst, seconds) for _, values, worst, seconds in rows}
        worst, seconds = cost[key(getattr(chosen, k) for k in rows[0][1])]
        assert worst <= target
        assert seconds == min(s for w, s in cost.values() if w <= target)
    case = case_from_mapping({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                              "substrate": {"kind": "rigid"},
                              "resolution": {"target_error": 1e-3}})
    assert case.case_id().startswith("dft_tY0.96_gSV1_rigid")
    with pytest.raises(ParameterError, match="target_error = 1e-12: no measured setting"):
        case_from_mapping({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                           "substrate": {"kind": "rigid"}, "resolution": {"target_error": 1e-12}})
    with pytest.raises(ParameterError, match="expected a number > 0"):
        case_from_mapping({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                           "substrate": {"kind": "rigid"}, "resolution": {"target_error": -1}})
    assert math.isfinite(chosen.extent)


def test_proposed_presets_are_the_cheapest_combinations_that_meet_each_target():
    """Two knobs whose errors add: the proposal is found by hand (brute force is exact)."""
    def row(knob, value, error, seconds):
        return dict(label="case", kind="rigid", knob=knob, value=value,
                    knob_error_theta_L=error, seconds=seconds)

    rows = [row("preset", "default", 3e-4, 1.0),
            # spacing: error 4e-4, 1e-4 (default), 2.5e-5 at cost 0.5, 1, 2
            row("spacing_at_line", 0.1, 4e-4, 0.5), row("spacing_at_line", 0.05, 1e-4, 1.0),
            row("spacing_at_line", 0.025, 2.5e-5, 2.0),
            # extent: error 2e-4, 1e-4 (default), 5e-5 at cost 0.8, 1, 1.25
            row("extent", 1000, 2e-4, 0.8), row("extent", 2000, 1e-4, 1.0),
            row("extent", 4000, 5e-5, 1.25)]
    _, (loose, tight, impossible) = accuracy_cost.propose_presets(
        rows, {"loose": 7e-4, "tight": 1.6e-4, "impossible": 1e-6})
    # loose: (0.1, 1000) errs 6e-4 at 0.4 s, the cheapest of all
    assert (loose["spacing_at_line"], loose["extent"]) == (0.1, 1000) and loose["reachable"]
    assert loose["predicted_seconds_rigid"] == pytest.approx(0.4)
    # tight: (0.05, 4000) errs 1.5e-4 at 1.25 s beats (0.025, 2000) at 2 s, (0.025, 1000) 1.6 s
    assert (tight["spacing_at_line"], tight["extent"]) == (0.05, 4000)
    assert tight["predicted_error"] == pytest.approx(1.5e-4)
    assert not impossible["reachable"]
    assert (impossible["spacing_at_line"], impossible["extent"]) == (0.025, 4000)


#: Rungs of the shipped table that the test below solves again: (label, knob, value),
#: cheap ones (a rigid solid; an elastic one whose solid is graded at the tip, (M3a)).
SHIPPED_RUNGS = [("flat_tY0.96", "spacing_at_line", "0.2"),
                 ("normal_s10", "refinement", "0.5")]


@pytest.mark.parametrize("label, knob, value", SHIPPED_RUNGS)
def test_the_shipped_accuracy_table_is_what_the_code_computes(label, knob, value):
    """``wetsim/data/accuracy_cost.csv`` (which ``{target_error: ...}`` reads) holds this
    code's numbers: a rung solved again gives its theta_L and theta_S to 1e-9 rad.  A change
    of the numerics that moves them fails here until the table is regenerated (README)."""
    config = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    _, rungs = expand_config(config)
    rung = next(r for r in rungs if (r.label, r.knob, str(r.value)) == (label, knob, value))
    row = next(r for r in measured_rows() if (r["label"], r["knob"], r["value"]) == (
        label, knob, value))
    result = solve_case(rung.case)
    for name in ("theta_L", "theta_S"):
        assert result.values[name] == pytest.approx(float(row[name]), abs=1e-9), name


def test_a_target_error_is_met_on_the_cases_that_bracket_the_softness():
    """{target_error: e} holds a case to the representative cases of its kind up to the
    first softness at or above its own (docs/theory.md section 7.4): the chosen setting's
    errors, read from the table's rows of those cases alone, meet the smallest target that
    can be met there."""
    from wetsim.cases.resolution import KNOBS, measured_settings, setting_for_error

    rows = [row for row in measured_rows() if row["kind"] == "vectorial"]
    softnesses = sorted({float(row["softness"]) for row in rows})
    for softness, bracket in ((softnesses[0] / 10, softnesses[:1]),
                              (softnesses[0] * 2, softnesses[:2]), (math.inf, softnesses)):
        target = min(w for kind, _, w, _ in measured_settings(softness) if kind == "vectorial")
        chosen = setting_for_error(target, "vectorial", softness=softness)
        errors = [max(float(row["error_theta_L"]), float(row["error_theta_S"])) for row in rows
                  if float(row["softness"]) in bracket and all(
                      f"{float(row[k]):.6g}" == f"{getattr(chosen, k):.6g}" for k in KNOBS)]
        assert errors and max(errors) <= target, softness


def _shipped_references(label, quantity):
    """Each knob's extrapolated reference of ``quantity`` on the shipped table's ``label``,
    and its value at the default preset."""
    rows = [r for r in measured_rows() if r["label"] == label and r["status"] == "converged"]
    default = next(float(r[quantity]) for r in rows
                   if (r["knob"], r["value"]) == ("preset", "default"))
    references = {}
    for knob in dict.fromkeys(r["knob"] for r in rows if r["knob"] != "preset"):
        ladder = [r for r in rows if r["knob"] == knob]
        references[knob] = accuracy.extrapolate(
            [accuracy.ladder_step(knob, float(r["value"])) for r in ladder],
            [float(r[quantity]) for r in ladder])[0]
    return references, default


@pytest.mark.parametrize("theta_Y", [0.3, 0.96, 2.6])
def test_the_case_reference_finds_young_on_a_flat_solid(theta_Y):
    """(M6) on the shipped ladders of a flat rigid solid, where Young's law is exact: the
    reference is within a tenth of the default preset's error of theta_Y.  (The sum of the
    spacing knobs' own extrapolations is off by 15-25 % of it: their errors do not add.)"""
    references, default = _shipped_references(f"flat_tY{theta_Y:g}", "theta_L")
    reference = accuracy.case_reference(references, default)
    assert abs(reference - theta_Y) < 0.1 * abs(default - theta_Y)


def test_the_case_reference_is_the_refined_limit_at_the_vectorial_soft_end():
    """Vectorial transmission at softness 10 (h/a 1000), where the spacing knobs interact
    most: the shipped reference of theta_L and theta_S lies nearer a solve at four times
    the default's resolution (1147 solid nodes, by Newton from the default's solution)
    than the default itself does.  (The sum of the spacing knobs' extrapolations does not,
    on theta_S.)  Not nearer by much: there the ladder's three rungs are short of the
    asymptotic range (theta_L converges at order 0.75, then 1.2; docs/findings.md), so the
    reference carries about half the default's error."""
    label = "vectorial_s10"
    config = yaml.safe_load((Path(__file__).parents[1] / "config" / "accuracy.yaml").read_text())
    case = case_from_mapping({"model": "dft", **config["convergence"]["cases"][label]})
    coarse, start, _ = solver._continued(case, None, None)
    problem, fine = solver._elastic_solve(case, case.resolution.refined(4), None, None,
                                          "refined", near=(coarse, start.z))
    assert fine.converged
    for name, value in zip(("theta_L", "theta_S"), contact_angles(problem, fine, 1.0)):
        references, default = _shipped_references(label, name)
        reference = accuracy.case_reference(references, default)
        assert abs(reference - value) < abs(default - value), name
