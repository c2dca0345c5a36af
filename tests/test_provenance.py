"""Provenance of results, reruns that reproduce them bit for bit, and progress reports.

A case file says which code made it (wetsim version, git commit, dirty
tree, library versions, hashes of its case and of its solver's code); the
same case solved again in a new process gives the same numbers to the bit,
and reports every continuation step as it goes; the code hash of a solver
changes when, and only when, code that solver runs changes.
"""

import io as text_io
import math
import shutil
import subprocess
import sys
from pathlib import Path

import netCDF4
import numba
import numpy as np
import pytest
import scipy
import xarray as xr
import yaml

import wetsim
from wetsim import outputs
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import SOLVERS, solve_case
from wetsim.cli.main import StepPrinter
from wetsim.io import netcdf, provenance
from wetsim.io.provenance import (
    code_hash,
    imported_modules,
    module_path,
    solver_modules,
    source_hash,
)
from wetsim.numerics.continuation import ContinuationStep

ROOT = Path(__file__).resolve().parents[1]

RIGID = {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "fast",
         "substrate": {"kind": "rigid", "theta_S": 2.5}}
COUPLED = {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "fast",
           "substrate": {"kind": "elastic", "softness": 0.3, "h_over_a": 100,
                         "transmission": "normal"}}
ANALYTIC = {"model": "analytic", "theta_Y": 0.96, "gamma_SV": 1.0,
            "substrate": {"kind": "elastic", "softness": 1.0, "transmission": "vectorial"}}


def git(*args):
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def analytic_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("provenance") / "case.nc"
    netcdf.write_case(solve_case(case_from_mapping(ANALYTIC)), path)
    return netcdf.open_case(path)


def test_a_case_file_records_the_versions_it_was_made_with(analytic_file):
    attrs = analytic_file.attrs
    for module in (wetsim, np, scipy, numba, xr, netCDF4):
        assert attrs[f"{module.__name__}_version"] == module.__version__
    assert attrs["python_version"] == ".".join(map(str, sys.version_info[:3]))


@pytest.mark.skipif(not (ROOT / ".git").exists(), reason="not run from a git checkout")
def test_a_case_file_records_the_commit_and_whether_the_tree_was_dirty(analytic_file):
    assert analytic_file.attrs["git_commit"] == git("rev-parse", "HEAD").stdout.strip()
    dirty = bool(git("status", "--porcelain").stdout.strip())
    assert analytic_file.attrs["git_dirty"] == ("true" if dirty else "false")


def test_the_case_hash_is_that_of_the_identity(analytic_file):
    same = case_from_mapping({**ANALYTIC, "substrate": {**ANALYTIC["substrate"]}})
    other = case_from_mapping({**ANALYTIC, "theta_Y": 0.9600001})
    assert analytic_file.attrs["case_hash"] == provenance.case_hash(same.identity())
    assert analytic_file.attrs["case_hash"] != provenance.case_hash(other.identity())
    assert analytic_file.attrs["code_hash"] == code_hash("analytic")


def test_a_study_dataset_records_the_commits_of_its_cases(tmp_path):
    paths = []
    for softness in (0.1, 1.0):
        case = case_from_mapping({**ANALYTIC, "substrate": {**ANALYTIC["substrate"],
                                                             "softness": softness}})
        paths.append(tmp_path / f"{softness}.nc")
        netcdf.write_case(solve_case(case), paths[-1])
    ds = netcdf.combine_cases(paths, "two")
    commit = provenance.git_state()[0] or "none: not run from a git checkout"
    dirty = "+dirty" if provenance.git_state()[1] == "true" else ""
    assert ds.attrs["case_git_commits"] == commit + dirty
    assert ds.attrs["wetsim_version"] == wetsim.__version__


def solve_in_a_new_process(mapping, folder, name):
    """``wetsim solve`` of ``mapping`` in a process of its own; the case file, opened."""
    case_file, output = folder / f"{name}.yaml", folder / f"{name}.nc"
    case_file.write_text(yaml.safe_dump(mapping))
    proc = subprocess.run([sys.executable, "-m", "wetsim.cli.main", "solve", str(case_file), "-o",
                           str(output)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc, netcdf.open_case(output)


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """name -> the two (process, case file) of one case solved twice, each in a new process,
    after a process that puts every kernel in numba's cache (a kernel compiled in the process
    that uses it can differ from the cached one in the last bits: docs/findings.md)."""
    folder = tmp_path_factory.mktemp("reruns")
    subprocess.run([sys.executable, "-c", "from wetsim.cli.warmup import warm_up; warm_up()"],
                   check=True, capture_output=True)
    return {name: [solve_in_a_new_process(mapping, folder, f"{name}{run}") for run in (1, 2)]
            for name, mapping in (("rigid", RIGID), ("coupled", COUPLED))}


@pytest.mark.parametrize("name", ["rigid", "coupled"])
def test_a_rerun_gives_the_same_numbers_bit_for_bit(two_runs, name):
    (_, first), (_, second) = two_runs[name]
    assert first.attrs["status"] == "converged"
    assert set(first.variables) == set(second.variables)
    for name in first.variables:
        if name == "wall_time":
            continue
        a, b = first[name].values, second[name].values
        if a.dtype.kind == "f":   # bit for bit: the same 64-bit patterns, NaN included
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
        else:
            assert np.array_equal(a, b), name
    assert first.attrs == second.attrs


def test_solve_reports_every_continuation_step_on_stderr(two_runs):
    proc, ds = two_runs["coupled"][0]
    lines = proc.stderr.splitlines()
    # docs/theory.md (N6): the continuation at 4 times the spacing, then the case's nodes
    steps = [line for line in lines if line.startswith("continuation at 4h: step ")]
    assert len(steps) == int(ds.continuation_steps.values.ravel()[0])
    assert any(line.startswith("solve: step 1: softness 0.3 of 0.3") for line in lines)
    softness = [float(line.split("softness ")[1].split(" of")[0]) for line in steps]
    assert softness == sorted(softness) and math.isclose(softness[-1], 0.3, rel_tol=1e-3)
    assert all("Newton iterations, residual" in line for line in steps)
    assert any(line.startswith("error estimate at 2h: step ") for line in lines)


class Terminal(text_io.StringIO):
    def isatty(self):
        return True


def test_in_a_terminal_the_steps_redraw_one_bar_per_continuation():
    stream = Terminal()
    printer = StepPrinter(stream)
    for label in ("solve", "error estimate at 2h"):
        for step, softness in enumerate((0.01, 1.0, 100.0), start=1):
            printer(label, ContinuationStep(step, softness, 100.0, 4, 1e-11, True, 0.1 * step))
    printer.close()
    lines = stream.getvalue().split("\n")
    assert len(lines) == 3 and lines[-1] == ""          # one line per continuation
    redraws = lines[0].split("\r")[1:]
    assert len(redraws) == 3
    # log10 softness from -2 to 2: the bar is empty, half full, full
    assert [r.split("[")[1].split("]")[0].count("#") for r in redraws] == [0, 12, 24]


def test_every_module_the_solvers_import_is_in_some_code_hash():
    """No numerical module escapes the hashes (scene and validation define cases only)."""
    hashed = set().union(*(solver_modules(solver) for solver in SOLVERS))
    assert imported_modules("wetsim.cases.solver") - hashed <= {"wetsim.cases.case"}


@pytest.fixture()
def package_copy(tmp_path):
    copy = tmp_path / "wetsim"
    shutil.copytree(provenance.PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    return copy


#: The coupled solvers of the elastic layer: linear (a wedge, a drop) and neo-Hookean.
ELASTIC_DFT = {"dft_elastic", "dft_elastic_drop", "dft_elastic_neo_hookean"}


@pytest.mark.parametrize("module, changed", [
    ("wetsim.kernels.layer", ELASTIC_DFT | {"continuum"}),
    ("wetsim.physics.interface", ELASTIC_DFT | {"dft_rigid", "dft_lens", "dft_drop"}),
    ("wetsim.numerics.assembly", ELASTIC_DFT | {"dft_rigid", "dft_lens", "dft_drop"}),
    ("wetsim.physics.lens", {"dft_lens"}),
    ("wetsim.physics.drop", {"dft_drop", "dft_elastic_drop"}),
    ("wetsim.physics.wedge", ELASTIC_DFT | {"analytic", "dft_lens", "continuum"}),
    ("wetsim.physics.continuum", ELASTIC_DFT | {"continuum"}),
    ("wetsim.physics.finite_strain", {"dft_elastic_neo_hookean"}),
    ("wetsim.cases.solver", set(SOLVERS)),
    ("wetsim.outputs.common", set()),
    ("wetsim.studies.scenes", set()),
])
def test_a_change_of_code_changes_the_hash_of_the_solvers_that_run_it(package_copy, module,
                                                                        changed):
    before = {solver: code_hash.__wrapped__(solver, package_copy) for solver in SOLVERS}
    with open(module_path(module, package_copy), "a") as handle:
        handle.write("\n# a change\n")
    after = {solver: code_hash.__wrapped__(solver, package_copy) for solver in SOLVERS}
    assert {solver for solver in SOLVERS if before[solver] != after[solver]} == changed


#: Every figure and table the pipeline draws, by the name of its output module.
OUTPUTS = sorted({*outputs.names("figure"), *outputs.names("table"), "accuracy_cost"})
FIGURES = {*outputs.names("figure"), "accuracy_cost"}


@pytest.mark.parametrize("module, redrawn", [
    ("wetsim.outputs.drops", {"drops"}),
    ("wetsim.outputs.fig2_liquid_vs_solid_angle", {"fig2_liquid_vs_solid_angle"}),
    ("wetsim.outputs.limits", {"limits", "fig4_angles_vs_softness"}),  # its caption quotes it
    ("wetsim.outputs.cases", {"cases", "hard_cases"}),      # the same table of other studies
    ("wetsim.outputs.style", FIGURES),
    ("wetsim.outputs.common", set(OUTPUTS)),
    ("wetsim.physics.elastic", set()),
    ("wetsim.kernels.layer", set()),
])
def test_a_change_of_drawing_code_redraws_the_figures_or_tables(package_copy, module, redrawn):
    """The rerun trigger of a figure or table rule (workflow/rules/common.smk, drawing_code):
    the source hash of its own output module and of what that imports."""
    def hashes():
        return {name: source_hash((f"wetsim.outputs.{name}",), package_copy) for name in OUTPUTS}

    before = hashes()
    with open(module_path(module, package_copy), "a") as handle:
        handle.write("\n# a change\n")
    after = hashes()
    assert {name for name in OUTPUTS if before[name] != after[name]} == redrawn
