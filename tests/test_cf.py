"""Case files and study datasets pass the IOOS compliance checker (CF 1.11) with no error."""

import json

import numpy as np
import pytest
from compliance_checker.runner import CheckSuite, ComplianceChecker

from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import solve_case
from wetsim.io import netcdf

CheckSuite.load_all_available_checkers()

KINDS = {
    "analytic_rigid": {"model": "analytic", "substrate": {"kind": "rigid", "theta_S": 2.5}},
    "analytic_elastic": {"model": "analytic", "substrate": {"kind": "elastic", "softness": 1.0}},
    "dft_rigid": {"model": "dft", "substrate": {"kind": "rigid"}},
    "dft_normal": {"model": "dft", "substrate": {"kind": "elastic", "softness": 0.1,
                                                 "h_over_a": 100}},
    "dft_vectorial": {"model": "dft", "substrate": {"kind": "elastic", "softness": 0.1,
                                                    "h_over_a": 100,
                                                    "transmission": "vectorial"}},
    "dft_neo_hookean": {"model": "dft", "resolution": {"preset": "fast", "extent": 100.0},
                        "substrate": {"kind": "elastic", "softness": 0.1, "h_over_a": 10,
                                      "elasticity": "neo_hookean"}},
    "analytic_lens": {"model": "analytic", "gamma_SV": 1.5, "substrate": {"kind": "liquid"}},
    "dft_lens": {"model": "dft", "gamma_SV": 1.5, "substrate": {"kind": "liquid"}},
    "dft_drop": {"model": "dft", "substrate": {"kind": "rigid"}, "drop": {"half_width": 50}},
    "continuum": {"model": "continuum", "substrate": {"kind": "elastic", "softness": 100.0,
                                                      "h_over_a": 1000}},
    "continuum_drop": {"model": "continuum", "membrane": "exact", "drop": {"half_width": 100},
                       "substrate": {"kind": "elastic", "softness": 10.0, "h_over_a": 1000}},
}


def cf_problems(path):
    """The checker's failed CF 1.11 checks of one file: ``[(check, messages), ...]``."""
    report = path.with_suffix(".json")
    ComplianceChecker.run_checker(str(path), ["cf:1.11"], 0, "normal",
                                  output_filename=str(report), output_format="json")
    (result,) = json.loads(report.read_text()).values()
    return [(p["name"], p["msgs"]) for level in ("high_priorities", "medium_priorities")
            for p in result[level] if p["msgs"]]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cf")
    paths = {}
    for name, mapping in KINDS.items():
        case = case_from_mapping({"theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "fast",
                                  **mapping})
        paths[name] = folder / f"{name}.nc"
        netcdf.write_case(solve_case(case), paths[name])
    failed = case_from_mapping({"theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "fast",
                                **KINDS["dft_normal"],
                                "substrate": {**KINDS["dft_normal"]["substrate"],
                                              "softness": 3.0}})
    paths["failed"] = folder / "failed.nc"
    netcdf.write_case(solve_case(failed, time_limit=0.0), paths["failed"])  # out of time
    paths["dataset"] = folder / "dataset.nc"
    netcdf.write_study([paths["dft_normal"], paths["failed"]], "mixed", paths["dataset"])
    return paths


@pytest.mark.parametrize("name", [*KINDS, "failed", "dataset"])
def test_every_kind_of_file_is_cf_clean(files, name):
    assert cf_problems(files[name]) == []


def test_a_combined_dataset_keeps_nan_where_a_case_failed(files):
    """Counts that a failed case lacks become NaN in the dataset, never a cast integer."""
    nodes = netcdf.open_study(files["dataset"]).n_nodes.values.ravel()
    assert np.isnan(nodes).sum() == 1                    # the case out of time
    assert nodes[np.isfinite(nodes)][0] == netcdf.open_case(files["dft_normal"]).n_nodes.item()
