"""Config and case validation: bad input is refused with the key and its allowed range."""

import copy
import math
import re
import subprocess
import sys
from dataclasses import fields, replace
from pathlib import Path

import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import update_config, validate

from wetsim import outputs
from wetsim.cases.case import ParameterError, case_from_mapping
from wetsim.cases.resolution import KNOBS, PRESETS, Resolution, measured_rows, resolution_from
from wetsim.studies.grid import (
    FIXED_SUBSTRATE_KEYS,
    RULE_NAMES,
    STUDY_KEYS,
    SWEPT_SUBSTRATE_KEYS,
    default_studies,
    expand_config,
    expand_targets,
    time_limits,
)

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def check(config):
    """What the pipeline does at load time: the schema, then the case grid."""
    validate(config, str(SCHEMA))
    return expand_config(config)[0]


def schema_check(config):
    """The schema alone (workflow/rules/common.smk applies it before wetsim.studies.grid)."""
    validate(copy.deepcopy(config), str(SCHEMA))


def code_check(config):
    """wetsim.studies.grid alone, without the schema: the Python validation must stand on its own."""
    return expand_config(copy.deepcopy(config))[0]


def test_default_config_is_valid():
    cases = check(copy.deepcopy(DEFAULT))
    assert {"fig2", "fig4", "fig4_dft", "fig1"} <= set(cases)
    assert all(len(c) >= 3 for c in cases.values())
    assert len(cases["fig4_dft"]) >= 30  # >= 15 softness values per transmission model


def _edit(path, value):
    config = copy.deepcopy(DEFAULT)
    node = config
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return config


@pytest.mark.parametrize("path, value, words", [
    (("studies", "fig4", "theta_Y"), [math.pi], ["theta_Y", "(0, pi)"]),
    (("studies", "fig4", "theta_Y"), [3.5], ["theta_Y", "(0, pi)"]),
    (("studies", "fig4", "substrate", "softness"), [-1.0], ["softness", "[0, inf]"]),
    (("studies", "fig4", "substrate", "h_over_a"), [0.5], ["h_over_a", "(1, inf]"]),
    (("studies", "fig2", "substrate", "theta_S"), [3.5], ["theta_S", "(0, pi]"]),
    (("studies", "fig4", "gamma_SV"), [0.2], ["gamma_SL", "gamma_SV"]),
])
def test_out_of_range_values_name_the_key_and_range(path, value, words):
    with pytest.raises(ParameterError) as error:
        check(_edit(path, value))
    message = str(error.value)
    for word in words:
        assert word in message
    assert f"studies.{path[1]}" in message


@pytest.mark.parametrize("path, value, code_refuses", [
    (("studies", "fig4", "typo_key"), 1.0, True),
    (("studies", "fig4", "substrate", "softnes"), [1.0], True),
    (("studies", "fig2", "substrate", "softness"), [1.0], True),   # not a rigid key
    (("unknown_top_level",), 1, False),        # only the schema sees the top level
])
def test_unknown_keys_are_refused(path, value, code_refuses):
    config = _edit(path, value)
    with pytest.raises(WorkflowError, match=rf"'{path[-1]}' was unexpected"):
        schema_check(config)
    if code_refuses:
        where = ".".join(path[:-1])
        with pytest.raises(ParameterError, match=rf"{re.escape(where)}: unknown key '{path[-1]}'"):
            code_check(config)


@pytest.mark.parametrize("path, value, schema_says, code_says", [
    (("studies", "fig4", "theta_Y"), "0.96 rad", r"'0\.96 rad' does not match",
     r"theta_Y: expected a number, got '0\.96 rad'"),
    (("studies", "fig4", "substrate", "transmission"), ["elastic"],
     r"'elastic' is not one of \['normal', 'vectorial'\]",
     r"substrate\.transmission = 'elastic' is not one of normal, vectorial"),
    (("studies", "fig4", "substrate", "transmission"), "elastic",
     r"'elastic' is not one of \['normal', 'vectorial'\]",
     r"substrate\.transmission = 'elastic' is not one of normal, vectorial"),
    (("studies", "fig4", "substrate", "softness"), {"logspace": [-2, 3, 2.5]},
     r"2\.5 is not of type 'integer'",
     r"studies\.fig4\.substrate\.softness\.logspace: expected \[start, stop, num\]"),
    (("studies", "fig4", "models"), ["magic"],
     r"'magic' is not one of \['analytic', 'dft', 'continuum'\]",
     r"model = 'magic' is not one of analytic, dft, continuum"),
    (("studies", "fig4", "substrate", "kind"), "plastic",
     r"'plastic' is not one of \['rigid', 'elastic', 'liquid'\]",
     r"studies\.fig4\.substrate\.kind must be one of rigid, elastic, liquid"),
])
def test_wrong_types_are_refused(path, value, schema_says, code_says):
    """Each layer refuses the value with its own message, naming it."""
    config = _edit(path, value)
    with pytest.raises(WorkflowError, match=schema_says):
        schema_check(config)
    with pytest.raises(ParameterError, match=code_says):
        code_check(config)


@pytest.mark.parametrize("path, value, schema_says, code_says", [
    (("time_limit",), 0, "0 is less than the minimum of 1",
     r"time_limit = 0 is outside the allowed range \[1, inf\)"),
    (("studies", "fig2", "time_limit"), -5, "-5 is less than the minimum of 1",
     r"studies\.fig2\.time_limit = -5 is outside the allowed range \[1, inf\)"),
    (("studies", "fig2", "time_limit"), 2.5, "2.5 is not of type 'integer'",
     r"studies\.fig2\.time_limit = 2\.5: expected whole seconds"),
])
def test_a_time_limit_below_one_second_or_not_whole_is_refused(path, value, schema_says,
                                                                code_says):
    config = _edit(path, value)
    with pytest.raises(WorkflowError, match=schema_says):
        schema_check(config)
    with pytest.raises(ParameterError, match=code_says):
        time_limits(config, *expand_config(config))


@pytest.mark.parametrize("kind", ["figures", "tables"])
def test_the_schema_names_no_output_only_their_form(kind):
    """Any output name passes the schema (workflow/rules/common.smk checks it against the
    modules of wetsim.outputs, tests/test_workflow.py); a name that is no module name, or
    an entry without studies, does not."""
    schema_check(_edit((kind,), {"an_output_to_come": {"studies": ["fig2"]}}))
    with pytest.raises(WorkflowError, match="does not match"):
        schema_check(_edit((kind,), {"../fig2": {"studies": ["fig2"]}}))
    with pytest.raises(WorkflowError, match="'studies' is a required property"):
        schema_check(_edit((kind,), {"limits": {}}))


def test_every_output_of_the_default_config_is_an_output_module_of_its_kind():
    for kind in ("figure", "table"):
        assert set(DEFAULT[f"{kind}s"]) <= set(outputs.names(kind)), kind


def test_case_ids_are_stable_and_readable():
    case = case_from_mapping({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {
        "kind": "elastic", "softness": 0.01, "h_over_a": 1000, "transmission": "vectorial"}})
    assert case.case_id() == "analytic_tY0.96_gSV1_elastic-vectorial_s0.01_h1000"
    assert case_from_mapping(case.to_mapping()) == case
    assert case_from_mapping(case.identity()) == case


DFT_CASE = {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
            "substrate": {"kind": "elastic", "softness": 10.0, "h_over_a": 1000}}


@pytest.mark.parametrize("change", [
    {"resolution": "fast"}, {"resolution": "accurate"}, {"resolution": {"extent": 1000}},
    {"resolution": {"tolerance": 1e-9}}, {"measure_distance": 2.0},
    {"theta_Y": 0.9600001}, {"gamma_SV": 1.0000000001},
    {"substrate": {**DFT_CASE["substrate"], "softness": 10.0000001}},
    {"substrate": {**DFT_CASE["substrate"], "horizontal_displacement": True}},
])
def test_every_result_changing_value_changes_the_case_id(change):
    """Two cases that differ in anything that changes their result never share a file."""
    base = case_from_mapping(DFT_CASE)
    other = case_from_mapping({**DFT_CASE, **change})
    assert other.identity() != base.identity()
    assert other.case_id() != base.case_id()


def test_presets_are_named_and_other_resolutions_hashed():
    assert case_from_mapping(DFT_CASE).case_id() == "dft_tY0.96_gSV1_elastic-normal_s10_h1000_default"
    assert case_from_mapping({**DFT_CASE, "resolution": "coarse"}).case_id().endswith("_fast")
    explicit = case_from_mapping({**DFT_CASE, "resolution": {"extent": 1000}}).case_id()
    assert explicit.startswith("dft_tY0.96_gSV1_elastic-normal_s10_h1000_res_")
    assert len(explicit.rsplit("_", 1)[1]) == 8


def test_values_that_do_not_change_a_result_share_the_file():
    """The DFT uses no closure, the analytic model no resolution or chord length."""
    assert (case_from_mapping({**DFT_CASE, "closure_k": 0.3}).case_id()
            == case_from_mapping(DFT_CASE).case_id())
    analytic = {**DFT_CASE, "model": "analytic"}
    assert (case_from_mapping({**analytic, "resolution": "fast", "measure_distance": 3.0})
            .case_id() == case_from_mapping(analytic).case_id())
    assert (case_from_mapping({**analytic, "closure_k": 0.3}).case_id()
            != case_from_mapping(analytic).case_id())


def test_grid_values_equal_to_6_digits_are_different_cases():
    cases = check(_edit(("studies", "fig2", "substrate", "theta_S"), [2.0, 2.0000000001]))["fig2"]
    assert len(cases) == 2 * 2      # two models, two wedge angles, four files


def test_two_studies_mapping_different_cases_to_one_file_are_refused(monkeypatch):
    """A hash collision (forced here) between two studies names both of them."""
    from wetsim.cases.case import Case

    monkeypatch.setattr(Case, "digest", lambda self: "00000000")
    config = {"studies": {"fig2": copy.deepcopy(DEFAULT["studies"]["fig2"])},
              "figures": {}, "tables": {}}
    config["studies"]["other"] = copy.deepcopy(config["studies"]["fig2"])
    config["studies"]["other"]["substrate"]["theta_S"] = [2.0000001]
    config["studies"]["fig2"]["substrate"]["theta_S"] = [2.0000002]
    with pytest.raises(ParameterError) as error:
        check(config)
    assert "studies.fig2" in str(error.value) and "studies.other" in str(error.value)


def test_case_requires_its_keys():
    with pytest.raises(ParameterError, match="case.substrate is required"):
        case_from_mapping({"theta_Y": 1.0, "gamma_SV": 1.0})
    with pytest.raises(ParameterError, match="unknown key 'thetaY'"):
        case_from_mapping({"thetaY": 1.0, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}})


def test_dft_outside_its_softness_range_is_refused():
    config = _edit(("studies", "fig4", "models"), ["analytic", "dft"])
    config["studies"]["fig4"]["substrate"]["softness"] = [1.0, float("inf")]
    with pytest.raises(ParameterError, match="outside the range of the dft model"):
        check(config)


@pytest.mark.parametrize("resolution, schema_says, code_says", [
    ({"spacing_at_line": -0.1}, r"-0\.1 is less than or equal to the minimum of 0",
     r"resolution\.spacing_at_line = -0\.1 is outside the allowed range \(0, 0\.5\]"),
    ({"solid_growth_ratio": 3.0}, r"3\.0 is greater than the maximum of 2",
     r"resolution\.solid_growth_ratio = 3\.0 is outside the allowed range \(1, 2\] \(every "
     r"DFT case also solves at twice the spacing"),
    ({"extent": 5.0}, r"5\.0 is less than the minimum of 10",
     r"resolution\.extent = 5\.0 is outside the allowed range \[10, 1e8\]"),
])
def test_bad_resolution_names_the_key(resolution, schema_says, code_says):
    config = _edit(("studies", "fig2", "resolution"), resolution)
    key = next(iter(resolution))
    with pytest.raises(WorkflowError, match=schema_says) as error:
        schema_check(config)
    assert f"['studies']['fig2']['resolution']['{key}']" in str(error.value)
    with pytest.raises(ParameterError, match=code_says):
        code_check(config)


def test_a_uniform_solid_is_refused():
    """The solid's nodes grow from the tip's spacing (docs/theory.md (M3a)): a ratio of 1
    would never reach spacing_at_line."""
    with pytest.raises(ParameterError, match=r"resolution\.solid_growth_ratio = 1\.0 is outside "
                       r"the allowed range \(1, 2\]"):
        resolution_from({"solid_growth_ratio": 1.0})
    ungraded = resolution_from({"solid_spacing_at_line": 1.0})
    nodes = ungraded.solid_arclengths(2.0, 6.0, softness=1e3)
    assert [round(b - a, 12) for a, b in zip(nodes, nodes[1:])][:20] == [0.05] * 20


# -- the schema and the Python validation accept the same keys and ranges -------------

def _schema():
    return yaml.safe_load(SCHEMA.read_text())


def _explicit_resolution_schema():
    """The resolution's explicit values, defined in the config schema (the case's refers to it)."""
    return _schema()["$defs"]["resolution"]["else"]["else"]["properties"]


def test_the_schema_knows_every_key_the_code_accepts():
    """Keys of the schema against the code's own lists (wetsim.studies.grid, wetsim.cases.resolution)."""
    defs = _schema()["$defs"]
    assert set(defs["study"]["properties"]) == STUDY_KEYS
    branches = {b["if"]["properties"]["kind"]["const"]: set(b["then"]["properties"])
                for b in defs["study"]["properties"]["substrate"]["allOf"]}
    assert branches == {kind: {"kind", *SWEPT_SUBSTRATE_KEYS[kind], *FIXED_SUBSTRATE_KEYS[kind]}
                        for kind in SWEPT_SUBSTRATE_KEYS}
    assert set(_explicit_resolution_schema()) == {f.name for f in fields(Resolution)} | {"preset"}
    ladders = _schema()["properties"]["convergence"]["properties"]["ladders"]["properties"]
    assert set(ladders) == set(KNOBS) | {"refinement"}


#: Values on both sides of every bound of wetsim.cases.resolution.Resolution.__post_init__.
RESOLUTION_EDGES = [
    ("spacing_at_line", v) for v in (0.0, 1e-9, 1.0, 1.0 + 1e-9)] + [
    (k, v) for k in ("growth_ratio", "solid_growth_ratio") for v in (1 - 1e-9, 1.0, 4.0, 4 + 1e-9)] + [
    ("solid_spacing_at_line", v) for v in (0.0, 1e-9, 1.0, 1e3)] + [
    ("dft_extent", v) for v in (1 - 1e-9, 1.0, 100.0, 100 + 1e-7)] + [
    ("core", v) for v in (-1e-9, 0.0, 10.0)] + [
    ("extent", v) for v in (10 - 1e-9, 10.0, 1e8, 1e8 * (1 + 1e-9))] + [
    ("tolerance", v) for v in (0.0, 1e-300, 1e-3 * (1 - 1e-9), 1e-3)] + [
    ("max_iterations", v) for v in (0, 1, 2.5, 60)]


@pytest.mark.parametrize("key, value", RESOLUTION_EDGES)
def test_schema_and_code_agree_on_the_resolution_ranges(key, value):
    """Either both accept a value or both refuse it, at each bound of each range."""
    spec = {key: value}
    config = _edit(("studies", "fig2", "resolution"), spec)
    try:
        schema_check(config)
        schema_accepts = True
    except WorkflowError:
        schema_accepts = False
    try:
        resolution = resolution_from(spec)
        code_accepts = True
    except ParameterError:
        code_accepts = False
    assert schema_accepts == code_accepts, (key, value, schema_accepts, code_accepts)
    if code_accepts:
        assert getattr(resolution, key) == value


# -- every key the configuration reference documents is accepted ----------------------

#: config/README.md, generated from the schemas (docs/config_reference.py).
REFERENCE = (ROOT / "config" / "README.md").read_text()

#: The minimal study that the reference's keys are added to, one at a time.
BASE = {"studies": {"s": {"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}}},
        "figures": {}, "tables": {}}
ELASTIC = {"kind": "elastic", "softness": [0.0, 1.0]}

#: Documented key -> (the path it is set at in BASE, an example value).
DOCUMENTED_KEYS = {
    # top level: time_limit, the convergence section, closure_k, scenes
    "time_limit": (("time_limit",), 600),
    "closure_k": (("closure_k",), 0.3),
    "scene": (("scene",), "config/scenes/paper.yaml"),
    "convergence": (("convergence",), {
        "cases": {"flat": {"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}},
                  "soft": {"theta_Y": 0.96, "gamma_SV": 1.0,
                           "substrate": {"kind": "elastic", "softness": 10, "h_over_a": 1000,
                                         "transmission": "vectorial"}}},
        "ladders": {"refinement": [0.5, 1, 2], "spacing_at_line": [0.2, 0.1, 0.05],
                    "growth_ratio": [1.12, 1.06, 1.03], "extent": [250, 500, 1000],
                    "solid_growth_ratio": [1.48, 1.24, 1.12], "dft_extent": [1.5, 3, 6],
                    "solid_spacing_at_line": [4e-3, 2e-3, 1e-3],
                    "tolerance": [1e-5, 1e-7, 1e-9]}}),
    "figures": (("figures",), {name: {"studies": ["s"]} for name in (
        "fig1_profiles", "fig1c_saturation", "fig2_liquid_vs_solid_angle",
        "fig4_angles_vs_softness")}),
    "tables": (("tables",), {name: {"studies": ["s"]} for name in (
        "limits", "fig2_dft_vs_eq3", "fig4_dft_vs_analytic", "saturation", "hard_cases")}),
    # study keys
    "models": (("studies", "s", "models"), ["analytic", "dft"]),
    "theta_Y": (("studies", "s", "theta_Y"), [0.5, 0.96]),
    "gamma_SV": (("studies", "s", "gamma_SV"), [1.0, 1.5]),
    "measure_distance": (("studies", "s", "measure_distance"), 2.0),
    "study.time_limit": (("studies", "s", "time_limit"), 300),
    "linspace": (("studies", "s", "theta_Y"), {"linspace": [0.5, 1.0, 3]}),
    "logspace": (("studies", "s", "gamma_SV"), {"logspace": [0, 1, 3]}),
    # substrate keys
    "theta_S": (("studies", "s", "substrate"), {"kind": "rigid", "theta_S": [2.0, math.pi]}),
    "softness": (("studies", "s", "substrate"), ELASTIC),
    "h_over_a": (("studies", "s", "substrate"), {**ELASTIC, "h_over_a": [10, math.inf]}),
    "transmission": (("studies", "s", "substrate"),
                     {**ELASTIC, "transmission": ["normal", "vectorial"]}),
    "horizontal_displacement": (("studies", "s", "substrate"),
                                {**ELASTIC, "horizontal_displacement": True}),
    "elasticity": (("studies", "s"), {"theta_Y": 0.96, "gamma_SV": 1.0, "models": ["dft"],
                                      "substrate": {**ELASTIC, "h_over_a": 10,
                                                    "elasticity": "neo_hookean"}}),
    # resolution: presets, explicit values over a preset, a target error
    **{f"resolution={name}": (("studies", "s", "resolution"), name)
       for name in ("fast", "default", "accurate", "coarse", "fine")},
    **{f"resolution.{key}": (("studies", "s", "resolution"), {key: value}) for key, value in (
        ("spacing_at_line", 0.1), ("growth_ratio", 1.06), ("core", 2.0),
        ("extent", 1000.0), ("solid_growth_ratio", 1.24), ("dft_extent", 3.0),
        ("tolerance", 1e-9), ("max_iterations", 40), ("target_error", 1e-3),
        ("solid_spacing_at_line", 2e-3))},
}
#: More documented keys: a study's description, and the preset that explicit resolution
#: values apply over (wetsim.cases.resolution).
OTHER_KEYS = {"description": (("studies", "s", "description"), "a study"),
              "resolution.preset": (("studies", "s", "resolution"),
                                    {"preset": "fast", "tolerance": 1e-10})}


def _with_key(config, name):
    path, value = {**DOCUMENTED_KEYS, **OTHER_KEYS}[name]
    node = config
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = copy.deepcopy(value)
    if name.startswith("resolution"):
        config["studies"]["s"]["models"] = ["dft"]
    return config


def _reference_keys(prefix):
    """The keys of the study configuration's rows of the reference under ``prefix``."""
    study = REFERENCE.split("## A case")[0]
    return set(re.findall(rf"^\| `{re.escape(prefix)}(\w+)`", study, re.MULTILINE))


def test_the_list_of_documented_keys_is_the_references():
    """Every key below is in config/README.md, and every resolution key and substrate key
    of a study there is below (a key added to a schema must be added here)."""
    for name in DOCUMENTED_KEYS:
        key = re.split(r"[.=]", name)[-1]
        assert re.search(rf"\b{key}\b", REFERENCE), name
    resolution = _reference_keys("studies.NAME.resolution.")
    assert resolution == {name.split(".")[1] for name in DOCUMENTED_KEYS
                          if name.startswith("resolution.")} | {"preset"}
    substrate = _reference_keys("studies.NAME.substrate.") - {"kind"}
    assert substrate <= set(DOCUMENTED_KEYS)


def test_the_reference_is_generated_from_the_schemas():
    """config/README.md is what docs/config_reference.py writes from workflow/schemas/."""
    result = subprocess.run([sys.executable, str(ROOT / "docs" / "config_reference.py"),
                             "--check"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("name", [*DOCUMENTED_KEYS, *OTHER_KEYS])
def test_every_documented_key_is_accepted_by_the_schema_and_the_code(name):
    config = _with_key(copy.deepcopy(BASE), name)
    schema_check(config)
    studies = code_check(config)
    if name.startswith("resolution.") and name != "resolution.target_error":
        # the value reaches the case (over the default preset, or the one named)
        (case,) = studies["s"].values()
        spec = dict({**DOCUMENTED_KEYS, **OTHER_KEYS}[name][1])
        preset = PRESETS[spec.pop("preset", "default")]
        assert case.resolution == replace(preset, **spec)
        assert all(getattr(case.resolution, key) == value for key, value in spec.items())


def test_a_config_with_every_documented_key_at_once_is_valid():
    config = copy.deepcopy(BASE)
    config["studies"]["s"] = {"description": "rigid", "models": ["analytic", "dft"],
                              "theta_Y": {"linspace": [0.5, 1.0, 2]}, "gamma_SV": [1.0, 1.2],
                              "measure_distance": 2.0, "time_limit": 300,
                              "resolution": {"preset": "fast", "spacing_at_line": 0.1,
                                             "growth_ratio": 1.06, "core": 2.0, "extent": 1000.0,
                                             "solid_growth_ratio": 1.24, "dft_extent": 3.0,
                                             "tolerance": 1e-9, "max_iterations": 40},
                              "substrate": {"kind": "rigid", "theta_S": [2.5, math.pi]}}
    config["studies"]["e"] = {"models": "dft", "theta_Y": 0.96, "gamma_SV": {"logspace": [0, 0.5, 2]},
                              "resolution": {"target_error": 1e-3},
                              "substrate": {"kind": "elastic", "softness": [0.1, 1.0],
                                            "h_over_a": [100, math.inf],
                                            "transmission": "vectorial",
                                            "horizontal_displacement": True}}
    for name in ("time_limit", "closure_k", "scene", "convergence", "figures", "tables"):
        config[name] = copy.deepcopy(DOCUMENTED_KEYS[name][1])
    schema_check(config)
    studies = code_check(config)
    assert len(studies["s"]) == 2 * 2 * 2 * 2 and len(studies["e"]) == 2 * 2 * 2


@pytest.mark.parametrize("text, number", [("inf", math.inf), (".inf", math.inf),
                                          ("Infinity", math.inf), ("1e3", 1000.0)])
def test_a_number_written_as_text_is_accepted_as_the_documents_write_it(text, number):
    """``h_over_a: inf`` (the documents' spelling; YAML reads it as text) in a study and in a
    case, by the schema and by the code alike."""
    config = _edit(("studies", "fig4", "substrate", "h_over_a"), [text])
    schema_check(config)
    assert {case.h_over_a for case in code_check(config)["fig4"].values()} == {number}
    case = yaml.safe_load(f"theta_Y: 0.96\ngamma_SV: 1.0\nmodel: dft\n"
                          f"substrate: {{kind: elastic, softness: 10, h_over_a: {text}}}\n")
    assert case_from_mapping(case).h_over_a == number


CASE_SCHEMA = ROOT / "workflow" / "schemas" / "case.schema.yaml"
CASES = [
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
      "substrate": {"kind": "elastic", "softness": 10, "h_over_a": 1000}}, True),
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "drop": {"half_width": 1000},
      "substrate": {"kind": "rigid"}, "resolution": {"target_error": 1e-3}}, True),
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 3.0, "substrate": {"kind": "liquid"},
      "resolution": {"preset": "fast", "tolerance": 1e-10}}, True),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid", "theta_S": 2.5},
      "measure_distance": 2.0, "closure_k": 0.3}, True),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}, "colour": "red"}, False),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "plastic"}}, False),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "elastic", "softness": "soft"}},
     False),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "elastic"}}, False),
    ({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "liquid", "softness": 1}}, False),
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"},
      "resolution": "medium"}, False),
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"},
      "resolution": {"spacing_at_line": 0.9}}, False),
    ({"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"},
      "drop": {}}, False),
    ({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
      "substrate": {"kind": "elastic", "softness": 4e4, "h_over_a": 2e4},
      "line_force": {"liquid_angle": "neumann", "spread": 1.0}}, True),
    ({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
      "substrate": {"kind": "elastic", "softness": 10}, "line_force": {"liquid_angle": 1.2}},
     True),
    ({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
      "substrate": {"kind": "elastic", "softness": 10}, "line_force": {"liquid_angle": "eq8"}},
     False),
    ({"model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0,
      "substrate": {"kind": "elastic", "softness": 10}, "line_force": {"spread": "1 um"}},
     False),
]


@pytest.mark.parametrize("case, valid", CASES)
def test_the_case_schema_and_the_code_agree(case, valid):
    """workflow/schemas/case.schema.yaml (which config/README.md documents) accepts the cases
    that wetsim.cases.case accepts, and refuses those it refuses."""
    try:
        validate(copy.deepcopy(case), str(CASE_SCHEMA))
        schema_accepts = True
    except WorkflowError:
        schema_accepts = False
    try:
        case_from_mapping(copy.deepcopy(case))
        code_accepts = True
    except ParameterError:
        code_accepts = False
    assert schema_accepts == code_accepts == valid


@pytest.mark.parametrize("target, message", [
    ({"studies": ["no_such_study"]}, "targets.extra.studies: 'no_such_study' is not one of"),
    ({"studies": ["fig1"], "default": "no"}, "'no' is not of type 'boolean'"),
])
def test_a_bad_target_is_refused_naming_the_key(target, message):
    config = copy.deepcopy(DEFAULT)
    config["targets"] = {"extra": target}
    with pytest.raises((ParameterError, WorkflowError), match=re.escape(message)):
        schema_check(config)
        expand_targets(config)


def test_a_target_may_not_take_the_name_of_a_rule():
    config = copy.deepcopy(DEFAULT)
    config["targets"] = {"table": {"studies": ["fig1"]}}
    with pytest.raises(ParameterError, match="'table' is the name of a rule of the workflow"):
        expand_targets(config)


def test_a_study_leaves_the_default_run_only_if_no_default_target_keeps_it():
    config = copy.deepcopy(DEFAULT)
    config["targets"] = {"apart": {"studies": ["fig1", "fig2"], "default": False},
                         "kept": {"studies": ["fig2"]}}
    studies = default_studies(config, expand_targets(config))
    assert "fig1" not in studies and "fig2" in studies and "fig4" in studies
    assert "vectorial_soft_end" in default_studies(config, {})


def test_the_rule_names_a_target_may_not_take_are_the_workflow_s():
    text = "".join(path.read_text() for path in [ROOT / "Snakefile",
                                                 *(ROOT / "workflow" / "rules").glob("*.smk")])
    assert sorted(re.findall(r"^(?:rule|checkpoint) (\w+):", text, re.MULTILINE)) == sorted(
        RULE_NAMES)


def test_the_default_run_holds_what_the_user_asked_for_and_the_paper_is_a_target():
    """Issue 26's tiers: the default run keeps the paper's studies, the hard cases and what
    accuracy costs in time (a rigid and an elastic case on every ladder); the target
    ``paper`` is Figs. 1, 2 and 4 with their tables; config/accuracy.yaml, merged as
    Snakemake merges a --configfile, adds the shipped study's other representative cases
    on the same ladders."""
    targets = expand_targets(DEFAULT)
    studies = default_studies(DEFAULT, targets)
    paper = set(targets["paper"].studies)
    assert paper == {"fig1", "saturation", "fig2", "fig4", "fig4_dft", "fig4_half_space"}
    assert paper | {"hard_cases_wetting", "hard_cases_nonwetting"} <= set(studies)
    assert {"double_transition", "vectorial_soft_end"}.isdisjoint(studies)
    kinds = {case_from_mapping({"model": "dft", **case}).kind
             for case in DEFAULT["convergence"]["cases"].values()}
    assert {"rigid", "normal"} <= kinds
    full = yaml.safe_load((ROOT / "config" / "accuracy.yaml").read_text())
    merged = copy.deepcopy(DEFAULT)
    update_config(merged, full)
    assert set(DEFAULT["convergence"]["cases"]) < set(merged["convergence"]["cases"])
    assert set(merged["convergence"]["cases"]) == set(
        row["label"] for row in measured_rows())          # the shipped table's cases
    assert merged["convergence"]["ladders"] == DEFAULT["convergence"]["ladders"]


NEO_HOOKEAN = {"theta_Y": 0.96, "gamma_SV": 1.0, "model": "dft",
               "substrate": {"kind": "elastic", "softness": 10.0, "h_over_a": 1000.0,
                             "elasticity": "neo_hookean"}}


@pytest.mark.parametrize("edit, words", [
    ({"substrate": {"elasticity": "hookean"}},
     ["substrate.elasticity = 'hookean'", "linear, neo_hookean"]),
    ({"model": "analytic"}, ["substrate.elasticity = neo_hookean needs model dft"]),
    ({"substrate": {"h_over_a": math.inf}}, ["needs a finite", "h_over_a in (0, inf)"]),
    ({"substrate": {"horizontal_displacement": False}},
     ["horizontal_displacement: false is not allowed with elasticity neo_hookean"]),
    ({"drop": {"half_width": 100.0}}, ["a drop on a neo-Hookean layer"]),
])
def test_a_neo_hookean_solid_outside_its_reach_is_refused(edit, words):
    """Finite strain is the dft model's, on a finite layer, its surface X + u, no drop."""
    mapping = copy.deepcopy(NEO_HOOKEAN)
    for key, value in edit.items():
        if isinstance(value, dict) and key in mapping:
            mapping[key].update(value)
        else:
            mapping[key] = value
    with pytest.raises(ParameterError) as error:
        case_from_mapping(mapping)
    for word in words:
        assert word in str(error.value)


def test_the_elasticity_names_a_neo_hookean_case_and_leaves_linear_ones_alone():
    """A neo-Hookean case says so in its file name and moves its surface by u_x; a linear
    case named ``linear`` is the case that never named it (same identity, same file)."""
    neo = case_from_mapping(NEO_HOOKEAN)
    assert neo.substrate.horizontal_displacement
    assert "elastic-normal-ux-neohookean_s10_h1000" in neo.case_id()
    plain = copy.deepcopy(NEO_HOOKEAN)
    del plain["substrate"]["elasticity"]
    named = copy.deepcopy(plain)
    named["substrate"]["elasticity"] = "linear"
    assert case_from_mapping(named).digest() == case_from_mapping(plain).digest()
    assert case_from_mapping(named).case_id() == case_from_mapping(plain).case_id()
    assert case_from_mapping(neo.to_mapping()) == neo
