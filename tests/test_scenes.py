"""Scenes: physical units to dimensionless cases, the effects each case needs, the plan."""

import copy
import math
import re
from pathlib import Path

import jsonschema
import pytest
import yaml
from snakemake.utils import validate

from wetsim.cases.case import ParameterError
from wetsim.cases.resolution import PRESET_TARGETS
from wetsim.cli.main import main
from wetsim.physics.wedge import FLAMANT_K
from wetsim.studies.grid import expand_study
from wetsim.studies.scenes import load_scene, merge_plans, scene_figures, scene_studies

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "config" / "scenes").glob("*.yaml"))
SCHEMA = ROOT / "workflow" / "schemas" / "scene.schema.yaml"

#: Glycerol on a 3 kPa gel, in SI units for the hand computations.
GAMMA, E, A, H = 64e-3, 3e3, 0.5e-9, 10e-6
GEL = {
    "liquid": {"gamma": "64 mN/m", "theta_Y": "75 deg"},
    "solid": {"gamma_SV": "45 mN/m", "E": "3 kPa", "h": "10 um"},
    "a": "0.5 nm",
    "wants": {"outputs": ["angles", "ridge"]},
}


def scene(**changes):
    """The gel scene with ``section.key`` values changed (None removes the key)."""
    mapping = copy.deepcopy(GEL)
    for path, value in changes.items():
        *sections, key = path.split("__")
        node = mapping
        for section in sections:
            node = node.setdefault(section, {})
        if value is None:
            node.pop(key)
        else:
            node[key] = value
    return mapping


def only_entry(mapping, name="t", model=None):
    """The one planned case of ``model``; by default the tip's (the one not the ridge's
    continuum)."""
    entries = [entry for entry in load_scene(mapping, name).plan().entries
               if (entry.case.model != "continuum" if model is None else
                   entry.case.model == model)]
    assert len(entries) == 1
    return entries[0]


def decision(entry, effect):
    return next(d for d in entry.decisions if d.effect == effect)


# -- units ------------------------------------------------------------------

def test_softness_of_glycerol_on_a_3_kPa_gel_is_gamma_over_E_a():
    (point,) = load_scene(GEL).points
    softness = GAMMA / (E * A)                       # 4.27e4, by the definition
    assert softness == pytest.approx(4.27e4, rel=1e-3)
    assert point.softness == pytest.approx(softness, rel=1e-6)
    assert point.h_over_a == pytest.approx(H / A, rel=1e-6)
    assert point.gamma_SV == pytest.approx(45e-3 / GAMMA, rel=1e-6)
    assert point.gamma_over_Eh == pytest.approx(GAMMA / (E * H), rel=1e-5)
    # Values read from units are rounded to the 6 digits of case ids (relative 5e-6).
    assert point.theta_Y == pytest.approx(75 * math.pi / 180, rel=5e-6)
    assert point.elastocapillary_length.to("m").magnitude == pytest.approx(GAMMA / E)


def test_mixed_units_give_the_same_numbers():
    mixed = scene(liquid__gamma="0.064 N/m", solid__E="0.003 MPa", a="5 angstrom",
                  solid__h="0.01 mm", liquid__theta_Y="1.3089969 rad",
                  solid__gamma_SV="45e-3 N/m")
    assert load_scene(mixed).points == load_scene(GEL).points


def test_a_grid_in_physical_units():
    points = load_scene(scene(solid__E={"logspace": [3, 4, 2], "unit": "Pa"})).points
    assert [p.softness for p in points] == pytest.approx(
        [GAMMA / (1e3 * A), GAMMA / (1e4 * A)], rel=1e-6)


def test_gamma_SL_and_gamma_SV_describe_the_same_solid():
    gamma_SL = 45.0 - 64.0 * math.cos(math.radians(75))          # mN/m, Young's law
    via_SL = scene(solid__gamma_SV=None, solid__gamma_SL=f"{gamma_SL!r} mN/m")
    (point,) = load_scene(via_SL).points
    assert point.gamma_SV == pytest.approx(45 / 64, rel=1e-5)       # to the 6-digit rounding
    assert point.gamma_SL == pytest.approx(gamma_SL / 64, rel=1e-5)


def test_physical_and_dimensionless_scenes_of_one_case_share_its_id():
    physical = load_scene(GEL).plan().cases()
    dimensionless = load_scene({
        "liquid": {"theta_Y": 1.309},
        "solid": {"gamma_SV": 45 / 64, "softness": 42666.7, "h_over_a": 20000},
        "wants": {"outputs": ["angles", "ridge"]},
    }).plan().cases()
    assert physical == dimensionless
    assert len(physical) == 2           # the tip's dft, the ridge's continuum
    assert len(merge_plans([load_scene(GEL, "a").plan(), load_scene(GEL, "b").plan()])) == 2


def test_the_paper_scene_shares_the_cases_of_the_fig4_dft_study():
    paper = load_scene(ROOT / "config" / "scenes" / "paper.yaml").plan().cases()
    study = expand_study("fig4_dft", {
        "models": ["dft"], "theta_Y": [0.96], "gamma_SV": [1.0], "resolution": "default",
        "substrate": {"kind": "elastic", "softness": {"logspace": [-2, 3, 16]},
                      "h_over_a": [1000], "transmission": ["normal", "vectorial"]}})
    assert {case_id: paper[case_id] for case_id in study} == study


# -- refused scenes ---------------------------------------------------------

@pytest.mark.parametrize("changes, words", [
    ({"solid__h": "3 kPa"}, ["scene t.solid.h", "expected a length", "a modulus"]),
    ({"solid__E": "64 mN/m"}, ["scene t.solid.E", "expected a modulus", "a tension"]),
    ({"liquid__gamma": "3 kPa"}, ["scene t.liquid.gamma", "expected a tension"]),
    ({"liquid__theta_Y": "3 um"}, ["scene t.liquid.theta_Y", "expected an angle"]),
    ({"a": "0.5 kg"}, ["scene t.a", "expected a length"]),
    ({"solid__E": 3000}, ["scene t.solid.E", "needs its unit"]),
    ({"solid__E": "kPa"}, ["scene t.solid.E", "with its unit"]),
    ({"solid__E": "3 kPPa"}, ["scene t.solid.E", "known unit"]),
    ({"solid__h": ["10 um", "3 kPa"]}, ["scene t.solid.h[1]", "expected a length"]),
])
def test_a_wrong_dimension_names_the_key(changes, words):
    with pytest.raises(ParameterError) as error:
        load_scene(scene(**changes), "t")
    for word in words:
        assert word in str(error.value)


@pytest.mark.parametrize("changes, words", [
    ({"solid__E": "-3 kPa"}, ["scene t.solid.E", "must be > 0"]),
    ({"solid__E": "0 kPa"}, ["scene t.solid.E", "must be > 0"]),
    ({"liquid__gamma": "-64 mN/m"}, ["scene t.liquid.gamma", "must be > 0"]),
    ({"liquid__theta_Y": "30 deg", "solid__gamma_SV": "50 mN/m"},     # 64 cos 30 deg = 55.4
     ["scene t.solid.gamma_SV", "gamma_SL", "must be > 0"]),
    ({"solid__gamma_SV": None, "solid__gamma_SL": "-1 mN/m"}, ["scene t.solid.gamma_SL", "> 0"]),
    ({"solid__gamma_SV": None, "solid__gamma_SL": "0 mN/m"}, ["scene t.solid.gamma_SL", "> 0"]),
    ({"solid__h": "0.2 nm"}, ["scene t.solid.h", "thicker than the molecular size"]),
    ({"liquid__theta_Y": "190 deg"}, ["scene t.liquid.theta_Y", "(0, pi)"]),
    ({"solid__softness": 3.0}, ["scene t.solid", "not both"]),
    ({"solid__E": None}, ["scene t.solid.E", "required"]),
    ({"solid__modulus": "3 kPa"}, ["scene t.solid", "unknown key 'modulus'"]),
    ({"solid__theta_S": "150 deg"}, ["scene t.solid.theta_S", "rigid"]),
    ({"solid__gamma_SV": 0.7, "liquid__gamma": None, "a": None, "solid__E": None,
      "solid__h": None, "solid__softness": 10.0, "solid__h_over_a": 0.5},
     ["scene t.solid.h_over_a", "(1, inf]"]),
    ({"liquid__gamma": None}, ["scene t.solid.gamma_SV", "needs liquid.gamma"]),
    ({"wants__model": "analytic"}, ["scene t.wants.model", "dft"]),
    ({"wants__accuracy": "ultra"}, ["scene t.wants.accuracy", "fast, default, accurate"]),
])
def test_an_unphysical_scene_names_the_key(changes, words):
    with pytest.raises(ParameterError) as error:
        load_scene(scene(**changes), "t")
    for word in words:
        assert word in str(error.value)


# -- decisions --------------------------------------------------------------

def test_water_on_glass_runs_no_elasticity_at_the_accuracy_it_asks():
    path = ROOT / "config" / "scenes" / "water_on_glass.yaml"
    (entry,) = load_scene(path).plan().entries
    softness = 72e-3 / (70e9 * 0.3e-9)
    tilt = 2 * FLAMANT_K * softness * math.sin(math.radians(25))   # |theta_S - pi|, first order
    assert tilt < PRESET_TARGETS["fast"]
    assert not decision(entry, "elasticity").on
    assert entry.case.substrate.kind == "rigid" and entry.case.model == "analytic"
    # The same glass at a target below its elastic tilt is elastic.
    mapping = yaml.safe_load(path.read_text())
    mapping["wants"]["accuracy"] = "accurate"
    assert tilt > PRESET_TARGETS["accurate"]
    (entry,) = load_scene(mapping).plan().entries
    assert decision(entry, "elasticity").on and entry.case.substrate.kind == "elastic"


def test_an_infinite_modulus_is_a_rigid_solid():
    entry = only_entry(scene(solid__E="inf"))
    assert not decision(entry, "elasticity").on
    assert entry.case.substrate.kind == "rigid"
    assert entry.case.model == "analytic"      # its angles: eq. 3 is exact on a rigid solid
    assert any(warning.startswith("no ridge: the solid is rigid") for warning in entry.warnings)


def test_the_gels_ridge_runs_the_continuum_beside_the_dft_of_its_tip():
    """Each output has its scale: the angles are the tip's (the dft), the ridge spreads over
    gamma/E = 4.3e4 a (the exact membrane pulled at Young's angle, normal transmission)."""
    plan = load_scene(GEL, "t").plan()
    ridge = only_entry(GEL, model="continuum")
    assert ridge.case.membrane == "exact" and ridge.case.line_force.liquid_angle == "young"
    assert decision(ridge, "continuum").on and "Young's angle" in decision(ridge, "continuum").reason
    assert ridge.case.h_over_a == only_entry(GEL).case.h_over_a    # one point, one h
    assert plan.figure_names() == ("ridge",)
    assert sorted(plan.figures()["ridge"]) == ["t_continuum_elastic", "t_dft_elastic"]
    assert plan.micrometres_per_a() == pytest.approx(A * 1e6)
    assert "ridge: the elastic scale gamma/E" in plan.text()


def test_a_ridge_is_the_dfts_where_the_continuum_is_not_right_on_its_scale():
    vectorial = scene(solid__transmission="vectorial", wants__outputs=["ridge"])
    (entry,) = load_scene(vectorial, "t").plan().entries
    assert entry.case.model == "dft" and "nose" in decision(entry, "continuum").reason
    stiff = dimensionless(10.0, ["ridge"])             # gamma/E = 10 a: the tip's own size
    (entry,) = load_scene(stiff, "t").plan().entries
    assert entry.case.model == "dft" and not decision(entry, "continuum").on
    soft = dimensionless(1e3, ["ridge"])
    (entry,) = load_scene(soft, "t").plan().entries
    assert entry.case.model == "continuum"
    beyond = dimensionless(1e6, ["ridge"])             # vectorial, beyond the dft's range
    beyond["solid"]["transmission"] = "vectorial"
    (entry,) = load_scene(beyond, "t").plan().entries
    assert entry.case.model == "continuum"
    assert any("2-9 % from that pull" in warning for warning in entry.warnings)


def test_angles_at_the_corner_run_the_dft_even_near_the_soft_limit():
    """The corner's closed form (C4)-(C5) needs the liquid's angle, which only the dft gives
    (docs/theory.md 4.4); the scene's plan says which scale each output refers to."""
    mapping = dimensionless(1e4, ["corner_angles"])
    mapping["solid"]["transmission"] = "vectorial"
    entry = only_entry(mapping)
    assert entry.case.model == "dft" and "(C4)-(C5)" in decision(entry, "dft").reason
    assert "corner_angles: the corner" in load_scene(mapping, "t").plan().text()


def test_a_requested_model_that_cannot_give_an_output_is_refused_by_name():
    with pytest.raises(ParameterError, match=r"wants\.model = analytic: the ridge needs"):
        load_scene(scene(wants__model="analytic", wants__outputs=["ridge"]))
    with pytest.raises(ParameterError, match=r"wants\.model = continuum: the tip's profiles"):
        load_scene(scene(wants__model="continuum", wants__outputs=["profiles"]))
    with pytest.raises(ParameterError, match=r"wants\.model = continuum: .* no elastic solid"):
        load_scene(scene(solid__E="inf", wants__model="continuum")).plan()


def test_a_drops_apparent_angle_runs_the_dft_drop_on_its_scale():
    """The apparent angle is the drop's, on its scale R: the dft drop within its measured
    half-widths (the continuum drop misses it by more than the targets there), the
    continuum drop with a warning beyond them; the tip's angles, when wanted too, come from
    the single line's case beside it.  Lengths in units: R = 5 um is 1e4 a."""
    mapping = scene(liquid__half_width=["5 um", "0.4 mm"],
                    wants__outputs=["angles", "apparent_angle"])
    plan = load_scene(mapping, "t").plan()
    drops = {entry.case.half_width: entry for entry in plan.entries if entry.case.drop}
    assert sorted(drops) == [1e4, 8e5]
    assert drops[1e4].case.model == "dft" and drops[1e4].case.substrate.kind == "elastic"
    assert "5e-4 to 3.3e-2 rad" in decision(drops[1e4], "drop").reason
    far = drops[8e5]
    assert far.case.model == "continuum" and far.case.membrane == "exact"
    assert far.case.line_force.liquid_angle == "tip"
    assert any("closure" in warning for warning in far.warnings)
    lines = [entry for entry in plan.entries if not entry.case.drop]
    assert [entry.case.model for entry in lines] == ["dft", "dft"]     # the tip, per point
    assert len(plan.cases()) == 3                  # the two points share the line's case
    assert sorted(plan.studies()) == ["t_continuum_elastic_drop", "t_dft_elastic",
                                      "t_dft_elastic_drop"]
    assert "R/a = 1e+04, gamma/(E R) = 4.27" in " ".join(plan.text().split())
    rigid = load_scene(scene(solid__E="inf", liquid__half_width="0.4 mm",
                             wants__outputs=["apparent_angle"]), "t").plan()
    (entry,) = rigid.entries
    assert entry.case.model == "dft" and entry.case.substrate.kind == "rigid"
    assert entry.case.half_width == 8e5 and "Young's to O(a/R)" in decision(entry, "drop").reason


def test_a_swept_drop_draws_its_apparent_angle_against_the_softness():
    mapping = scene(solid__E=["3 kPa", "300 kPa"], liquid__half_width="5 um",
                    wants__outputs=["apparent_angle"])
    plan = load_scene(mapping, "t").plan()
    assert all(entry.case.drop for entry in plan.entries)      # no line's case is wanted
    assert plan.figure_names() == ("apparent_angle",)
    assert plan.figures() == {"apparent_angle": ["t_dft_elastic_drop"]}


@pytest.mark.parametrize("changes, message", [
    ({"wants__outputs": ["apparent_angle"]},
     r"apparent_angle needs the drop's half-width, liquid\.half_width"),
    ({"liquid__half_width": "5 um"}, r"liquid\.half_width: a drop's half-width serves the output"),
    ({"liquid__half_width": "1 mm", "wants__outputs": ["apparent_angle"]},
     r"liquid\.half_width = '1 mm': R/a = 2e\+06 is outside the allowed range \[5, 1e\+06\]"),
    ({"liquid__half_width": "5 um", "solid__transmission": "vectorial",
      "wants__outputs": ["apparent_angle"]}, r"a drop on an elastic solid takes normal"),
    ({"liquid__half_width": "5 um", "solid__E": "inf", "solid__theta_S": "150 deg",
      "wants__outputs": ["apparent_angle"]}, r"a drop sits on a flat solid"),
    ({"liquid__half_width": "5 um", "wants__model": "analytic",
      "wants__outputs": ["apparent_angle"]}, r"wants\.model = analytic: the apparent angle needs"),
])
def test_a_drop_without_what_it_needs_is_refused_naming_the_key(changes, message):
    with pytest.raises(ParameterError, match=message):
        load_scene(scene(**changes), "t")


def test_the_gel_is_elastic_on_a_finite_layer_and_needs_the_dft():
    entry = only_entry(GEL)
    assert decision(entry, "elasticity").on
    assert not decision(entry, "half-space").on        # h = 10 um < 10 gamma/E = 213 um
    assert entry.case.h_over_a == pytest.approx(H / A, rel=1e-6)
    assert decision(entry, "dft").on and entry.case.model == "dft"
    assert not decision(entry, "tangential traction").on
    assert any("strain above 1" in warning for warning in entry.warnings)


def test_a_thickness_far_beyond_gamma_over_E_and_the_solid_extent_is_a_half_space():
    # 10 gamma/E = 213 um and 10 x the half-space solid extent (2e4 a) = 100 um.
    thick = only_entry(scene(solid__h="1 mm"))
    assert decision(thick, "half-space").on and math.isinf(thick.case.h_over_a)
    thinner = only_entry(scene(solid__h="150 um"))
    assert not decision(thinner, "half-space").on and not math.isinf(thinner.case.h_over_a)


def test_vectorial_transmission_switches_the_tangential_traction_on():
    entry = only_entry(scene(solid__transmission="vectorial"))
    assert decision(entry, "tangential traction").on
    assert entry.case.transmission == "vectorial"


def dimensionless(softness, outputs):
    return {"liquid": {"theta_Y": 0.96}, "solid": {"gamma_SV": 1.0, "softness": softness},
            "wants": {"outputs": outputs}}


def test_angles_in_the_soft_limit_run_the_closed_form():
    entry = only_entry(dimensionless(1e7, ["angles"]))
    assert entry.case.model == "analytic" and not decision(entry, "dft").on


def test_angles_near_the_soft_limits_run_the_dft_for_the_closed_forms_miss_the_tip():
    """Within the target of the closed form's soft limit its angles are not the tip's: with
    normal transmission Neumann's law holds beyond the tip, while the dft's angles at a stay
    0.01-0.3 rad from it (docs/findings.md); with vectorial transmission eq. 8's soft limit
    is not even the model's (docs/theory.md 4.4).  Both run the dft."""
    normal = only_entry(dimensionless(1e5, ["angles"]))
    mapping = dimensionless(1e4, ["angles"])
    mapping["solid"]["transmission"] = "vectorial"
    vectorial = only_entry(mapping)
    assert normal.case.model == "dft" and vectorial.case.model == "dft"
    assert "beyond the tip, not at a" in decision(normal, "dft").reason
    assert "not the vectorial model's" in decision(vectorial, "dft").reason


def test_angles_between_the_limits_and_profiles_run_the_dft():
    assert only_entry(dimensionless(1.0, ["angles"])).case.model == "dft"
    assert only_entry(dimensionless(1.0, ["profiles"])).case.model == "dft"


def test_a_profile_beyond_the_dft_range_falls_back_to_the_closed_form_and_says_so():
    entry = only_entry(dimensionless(1e7, ["profiles"]))
    assert entry.case.model == "analytic"
    assert any("no profile" in warning for warning in entry.warnings)


# -- studies, figures, shipped scenes, the command line ----------------------

def tiles(cases):
    """True if the cases fill the Cartesian grid of their coordinates."""
    coordinates = [case.coordinates() for case in cases.values()]
    sizes = [len({c[key] for c in coordinates}) for key in coordinates[0]]
    return math.prod(sizes) == len(cases)


def test_studies_tile_grids_when_decisions_depend_on_two_inputs():
    # The half-space depends on E and h together: E = 1 MPa makes h = 150 um a half-space,
    # E = 3 kPa does not.
    sweep = load_scene(scene(solid__E=["3 kPa", "1 MPa"], solid__h=["10 um", "150 um"]))
    studies = scene_studies(sweep)
    assert all(tiles(cases) for cases in studies.values())
    assert {i for cases in studies.values() for i in cases} == set(sweep.plan().cases())
    assert len(studies) > 1


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_every_shipped_scene_is_valid_and_plans(path):
    mapping = yaml.safe_load(path.read_text())
    schema = yaml.safe_load(SCHEMA.read_text())
    jsonschema.validate(mapping, schema, cls=jsonschema.Draft202012Validator)
    validate(copy.deepcopy(mapping), str(SCHEMA))
    plan = load_scene(path).plan()
    studies = scene_studies(plan.scene)
    assert plan.cases() and all(tiles(cases) for cases in studies.values())
    assert {i for cases in studies.values() for i in cases} == set(plan.cases())
    assert all(set(names) <= set(studies) for names in scene_figures(plan.scene).values())
    assert plan.seconds() > 0 and path.stem in plan.text()


@pytest.mark.parametrize("changes, path, says, loader_says", [
    ({"solid__softness": 3.0}, ["solid"], r"is valid under each of .*'softness'.*'E'",
     "scene t.solid: give E or softness, not both"),
    ({"solid__E": "kPa"}, ["solid", "E"], r"'kPa' is not valid under any of the given schemas",
     "scene t.solid.E: expected a modulus (a pressure) with its unit"),
    ({"colour": "red"}, [], r"Additional properties are not allowed \('colour' was unexpected\)",
     "scene t: unknown key 'colour'"),
])
def test_the_schema_refuses_what_the_loader_refuses(changes, path, says, loader_says):
    schema = yaml.safe_load(SCHEMA.read_text())
    bad = scene(**changes)
    with pytest.raises(jsonschema.ValidationError, match=says) as error:
        jsonschema.validate(bad, schema, cls=jsonschema.Draft202012Validator)
    assert list(error.value.absolute_path) == path
    with pytest.raises(ParameterError, match=re.escape(loader_says)):
        load_scene(bad, "t")


def test_plan_prints_the_cases_effects_and_time(capsys):
    path = ROOT / "config" / "scenes" / "glycerol_on_silicone_gel.yaml"
    assert main(["plan", str(path)]) == 0
    out = capsys.readouterr().out
    for case_id in load_scene(path).plan().cases():
        assert case_id in out
    for words in ("softness gamma/(E a) = 4.27e+04", "[on ] elasticity", "[off] half-space",
                  "[off] tangential traction", "warning: strain above 1", "expected"):
        assert words in out


def test_plan_of_an_unphysical_scene_exits_2_naming_the_key(tmp_path, capsys):
    path = tmp_path / "negative.yaml"
    path.write_text(yaml.safe_dump(scene(solid__E="-3 kPa")))
    assert main(["plan", str(path)]) == 2
    assert "wetsim: error: scene negative.solid.E" in capsys.readouterr().err
    assert [p.name for p in tmp_path.iterdir()] == ["negative.yaml"]   # nothing written
