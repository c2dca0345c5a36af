"""Every benchmark of the package ``benchmarks`` runs at its smoke size (``--quick``).

Each runs as ``python -m benchmarks.<name> --quick --output-dir DIR`` from the
repository root, in a process of its own, and must exit 0 and write the files of
:data:`OUTPUTS`.  The benchmarks are the package's modules (found in its folder; the
repository root is not on the test's path), so a new one fails here
until it has a ``--quick`` mode and an entry in :data:`OUTPUTS`.
"""

import importlib
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr

ROOT = Path(__file__).resolve().parents[1]
#: Modules of the package that are not benchmarks.
HELPERS = {"harness", "tracing", "kernel_split"}
BENCHMARKS = sorted(m.name for m in pkgutil.iter_modules([str(ROOT / "benchmarks")])
                    if m.name not in HELPERS)
#: The files each benchmark writes in a quick run.
OUTPUTS = {
    "bench_interface": ["interface_quick.json", "interface_quick.md"],
    "bench_release": ["release_quick.json", "release_quick.md"],
    "continuum_cost": ["continuum_cost_quick.json", "continuum_cost_quick.md"],
    "finite_strain": ["finite_strain_quick.json", "finite_strain_quick.md"],
    "moved": ["moved_quick.csv", "moved_quick.md"],
    "job_overhead": ["job_overhead_quick.json", "job_overhead_quick.md"],
    "bench_scaling": ["scaling_quick.json", "scaling_quick.md", "scaling_quick.png",
                      "scaling_quick_table.csv", "scaling_quick_table.md"],
    "numpy_reference": ["coupled_residual_quick.json", "coupled_residual_quick.md"],
    "profile_coupled": ["profile_coupled_quick.json", "profile_coupled_quick.md"],
    "same_numbers": ["same_numbers_quick.csv", "same_numbers_quick.md"],
    "vectorial_soft_end": ["vectorial_soft_end_quick.json", "vectorial_soft_end_quick.md"],
}
#: An analytic case, solved once for the comparison of ``same_numbers``.
CASE = "model: analytic\ntheta_Y: 0.96\ngamma_SV: 1.0\nsubstrate: {kind: rigid}\n"
#: A DFT case (its theta_L has an error estimate), for ``moved``.
DFT_CASE = CASE.replace("analytic", "dft") + "resolution: fast\n"


def run(*args, env=None):
    return subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True,
                          env=env, timeout=600)


def extra_arguments(name, tmp_path):
    """What a benchmark needs besides ``--quick``: a release to compare with (this tree's
    own ``src``), two folders of case files."""
    if name == "bench_release":
        return ["--release-src", str(ROOT / "src")]
    if name in ("same_numbers", "moved"):
        return ["--compare", *map(str, two_folders(tmp_path, DFT_CASE if name == "moved"
                                                   else CASE))]
    return []


def two_folders(tmp_path, case):
    """Two folders holding the same case file, solved once."""
    (tmp_path / "case.yaml").write_text(case)
    folders = [tmp_path / "a", tmp_path / "b"]
    for folder in folders:
        folder.mkdir()
    solved = run("-m", "wetsim.cli", "solve", str(tmp_path / "case.yaml"), "-o",
                 str(folders[0] / "case.nc"))
    assert solved.returncode == 0, solved.stderr
    shutil.copy(folders[0] / "case.nc", folders[1] / "case.nc")
    return folders


def test_moved_measures_a_change_in_error_bars(tmp_path, monkeypatch):
    """``moved`` pairs the case files by identity, reads a change of theta_L of three error
    estimates as 3 and a case that stopped converging as a status change, and counts a case
    of one folder only."""
    monkeypatch.syspath_prepend(str(ROOT))
    moved = importlib.import_module("benchmarks.moved")
    first, second = two_folders(tmp_path, DFT_CASE)
    with xr.open_dataset(first / "case.nc") as case:
        original = case.load()

    def variant(theta_Y, folder, name, **changes):
        copy = original.copy()
        copy.attrs = {**original.attrs, "case": original.attrs["case"].replace(
            '"theta_Y": 0.96', f'"theta_Y": {theta_Y}'), **changes}
        copy.to_netcdf(folder / name)
        return copy

    moved_case = original.copy()
    moved_case["theta_L"] = original["theta_L"] + 3.0 * original["theta_L_error"]
    moved_case.to_netcdf(second / "renamed.nc")
    (second / "case.nc").unlink()
    variant(0.7, first, "stopped.nc")
    variant(0.7, second, "stopped.nc", status="stagnation")
    variant(0.5, second, "another.nc")
    rows, statuses, unmatched, dropped = moved.compare_folders(first, second)
    assert [(row["case_id"], row["result"]) for row in rows] == [("renamed", "theta_L")]
    assert rows[0]["change_over_error"] == pytest.approx(3.0, rel=1e-9)
    assert statuses == [("stopped", "converged", "stagnation")]
    assert (unmatched, dropped) == (1, [])


def test_every_benchmark_is_listed():
    assert sorted(OUTPUTS) == BENCHMARKS


@pytest.mark.parametrize("name", BENCHMARKS)
def test_benchmark_runs_at_its_smoke_size(name, tmp_path):
    out = tmp_path / "out"
    proc = run("-m", f"benchmarks.{name}", "--quick", "--output-dir", str(out),
               *extra_arguments(name, tmp_path))
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
    for filename in OUTPUTS[name]:
        assert (out / filename).stat().st_size > 0, filename
