"""Config and case validation: bad input is refused with the key and its allowed range."""

import copy
import math
from pathlib import Path

import pytest
import yaml
from snakemake.utils import validate

from wetsim.scene import ParameterError, case_from_mapping
from wetsim.study import expand_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def check(config):
    """What the pipeline does at load time: the schema, then the case grid."""
    validate(config, str(SCHEMA))
    return expand_config(config)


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


@pytest.mark.parametrize("path, value", [
    (("studies", "fig4", "typo_key"), 1.0),
    (("studies", "fig4", "substrate", "softnes"), [1.0]),
    (("unknown_top_level",), 1),
])
def test_unknown_keys_are_refused(path, value):
    with pytest.raises(Exception) as error:
        check(_edit(path, value))
    assert path[-1] in str(error.value)


@pytest.mark.parametrize("path, value", [
    (("studies", "fig4", "theta_Y"), "0.96"),
    (("studies", "fig4", "substrate", "transmission"), ["elastic"]),
    (("studies", "fig4", "substrate", "softness"), {"logspace": [-2, 3, 2.5]}),
    (("studies", "fig4", "models"), ["magic"]),
])
def test_wrong_types_are_refused(path, value):
    with pytest.raises(Exception) as error:
        check(_edit(path, value))
    assert "valid" in str(error.value).lower() or path[-1] in str(error.value)


def test_case_ids_are_stable_and_readable():
    case = case_from_mapping({"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {
        "kind": "elastic", "softness": 0.01, "h_over_a": 1000, "transmission": "vectorial"}})
    assert case.case_id() == "analytic_tY0.96_gSV1_elastic-vectorial_s0.01_h1000"
    assert case_from_mapping(case.to_mapping()) == case


def test_grid_values_that_collide_in_the_case_id_are_refused():
    config = _edit(("studies", "fig2", "substrate", "theta_S"), [2.0, 2.0000000001])
    with pytest.raises(ParameterError, match="agree to 6 digits"):
        check(config)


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


@pytest.mark.parametrize("resolution, words", [
    ({"spacing_at_line": -0.1}, ["resolution.spacing_at_line", "(0, 1]"]),
    ({"extent": 5.0}, ["resolution.extent", "[10, 1e8]"]),
])
def test_bad_resolution_names_the_key(resolution, words):
    with pytest.raises(ParameterError) as error:
        check(_edit(("studies", "fig2", "resolution"), resolution))
    for word in words:
        assert word in str(error.value)
