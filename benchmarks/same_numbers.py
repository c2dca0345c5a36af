"""Same numbers: the case files of two wetsim trees compared number for number.

A change that claims "behaviour unchanged" (a refactoring, a move of code) is checked
here.  Two modes:

* ``--reference REF``: solve a representative subset of the default study (the first
  cases of every solver of ``config/config.yaml``, ``--per-solver`` of each) with the
  commit ``REF`` (exported with ``git archive``) and with this tree, side by side, each
  case in a process of its own with the same numba thread count, after a warm-up that
  compiles or loads every kernel (a kernel compiled in the process that uses it and one
  loaded from numba's cache can differ in the last bits), and compare;
* ``--compare A B``: compare two folders of case files (for instance the
  ``results/cases`` of two full runs of the default study).

Every variable of a case file is compared (wall time aside) and every global attribute
but the provenance ones (versions, commit, hashes, history, the solver's name).  A pair
is *identical* when every number has the same 64-bit pattern, else the largest absolute
difference is given; a case that ran out of time in either tree (its result depends on
the machine's speed) is compared by status only.  Writes a table (one row per case),
``same_numbers.csv`` and ``.md`` (``--quick``: ``same_numbers_quick.*``, one case of each
solver with ``--reference``), and exits 1 when a pair differs by more than
``--tolerance`` (0: bit for bit).

Run from the repository root::

    python -m benchmarks.same_numbers --reference pre-architecture
    python -m benchmarks.same_numbers --compare /old/results/cases results/cases --tolerance 1e-12
"""

import math
import os
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from benchmarks.harness import ROOT, parser, stem, write_table
from wetsim.cases.solver import solver_name
from wetsim.studies.grid import expand_config

#: Global attributes that say where a file comes from, not what it holds.
PROVENANCE = {"history", "numba_version", "numba_threads", "fastmath", "wetsim_version",
              "git_commit", "git_dirty", "python_version", "numpy_version", "scipy_version",
              "xarray_version", "netCDF4_version", "solver", "code_hash"}
#: Variables that depend on the machine, not on the numbers.
TIMING = {"wall_time"}


def compare_files(first, second):
    """``(verdict, largest difference, what differs)`` of two case files."""
    with xr.open_dataset(first) as a, xr.open_dataset(second) as b:
        if "time_limit" in (a.attrs.get("status"), b.attrs.get("status")):
            same = a.attrs.get("status") == b.attrs.get("status")
            return ("time-limited" if same else "different"), math.nan, "status"
        differs, largest = [], 0.0
        for name in sorted(set(a.attrs) | set(b.attrs)):
            if name not in PROVENANCE and a.attrs.get(name) != b.attrs.get(name):
                differs.append(f"attribute {name}")
        for name in sorted(set(a.variables) | set(b.variables)):
            if name in TIMING:
                continue
            if name not in a.variables or name not in b.variables:
                differs.append(f"variable {name} in one file only")
                continue
            x, y = a[name].values, b[name].values
            if x.shape != y.shape:
                differs.append(f"{name}: shape {x.shape} against {y.shape}")
                continue
            if x.dtype.kind == "f" and y.dtype.kind == "f":
                x64, y64 = x.astype(np.float64), y.astype(np.float64)
                if not np.array_equal(x64.view(np.uint64), y64.view(np.uint64)):
                    both = np.isfinite(x64) & np.isfinite(y64)
                    if not np.array_equal(np.isnan(x64), np.isnan(y64)):
                        differs.append(f"{name}: NaN in one file only")
                        largest = math.inf
                    else:
                        largest = max(largest, float(np.max(np.abs(x64[both] - y64[both]),
                                                            initial=0.0)))
                        differs.append(name)
            elif not np.array_equal(x, y):
                differs.append(name)
                largest = math.inf
        if not differs:
            return "identical", 0.0, ""
        return "different", largest, "; ".join(differs[:6])


def compare_folders(first, second):
    """Rows ``(case_id, verdict, largest difference, what differs)`` of the case files
    the two folders share, and the case ids found in one folder only."""
    a = {path.stem: path for path in Path(first).glob("*.nc")}
    b = {path.stem: path for path in Path(second).glob("*.nc")}
    rows = [(case_id, *compare_files(a[case_id], b[case_id])) for case_id in sorted(a.keys() & b.keys())]
    return rows, sorted(a.keys() ^ b.keys())


def representative_cases(per_solver, max_softness=1e3):
    """``{case_id: identity}``: ``per_solver`` cases of every solver of the default study
    (the accuracy-cost rungs included), spread evenly over its cases in the order of
    softness up to ``max_softness`` (beyond, a case takes minutes), read with this tree's
    wetsim."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    studies, rungs = expand_config(config)
    cases = {case_id: case for study in studies.values() for case_id, case in study.items()}
    cases.update((rung.case_id, rung.case) for rung in rungs)
    by_solver = {}
    for case_id, case in sorted(cases.items(), key=lambda item: (item[1].softness, item[0])):
        if case.softness <= max_softness or case.substrate.kind == "liquid":
            by_solver.setdefault(solver_name(case), []).append((case_id, case))
    chosen = {}
    for candidates in by_solver.values():
        count = min(per_solver, len(candidates))
        for index in sorted({round(k * (len(candidates) - 1) / max(1, count - 1))
                             for k in range(count)}):
            case_id, case = candidates[index]
            chosen[case_id] = case.identity()
    return chosen


#: Compiles (or loads from numba's cache) every kernel of a tree: its warm-up function,
#: wherever the tree keeps it (``wetsim.cli.warmup`` since 0.7, ``wetsim.warmup`` before).
WARM_UP = ("try:\n    from wetsim.cli.warmup import warm_up\n"
           "except ImportError:\n    from wetsim.warmup import warm_up\n"
           "warm_up(); warm_up()")


def solve_with(tree, cases, folder, threads):
    """Solve ``cases`` with the wetsim of ``tree`` (its ``src`` first on the path), one
    process per case, after the tree's warm-up has compiled or loaded every kernel (a
    kernel compiled in the process that uses it and one loaded from numba's cache can
    differ in the last bits: 1e-10 in a rigid case's theta_L)."""
    folder.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "NUMBA_NUM_THREADS": str(threads),
           "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
    subprocess.run([sys.executable, "-c", WARM_UP], env=env, cwd=tree, check=True,
                   capture_output=True)
    inputs = folder / "inputs"
    inputs.mkdir(exist_ok=True)
    for case_id, identity in cases.items():
        mapping = inputs / f"{case_id}.yaml"
        mapping.write_text(yaml.safe_dump(identity))
        subprocess.run([sys.executable, "-m", "wetsim.cli", "solve", str(mapping), "-o",
                        str(folder / f"{case_id}.nc")], env=env, cwd=tree, check=True,
                       capture_output=True)
        print(f"{tree.name}: {case_id}", file=sys.stderr)


def export(reference, folder):
    """The tree of the commit ``reference``, exported into ``folder``."""
    archive = folder / "reference.tar"
    subprocess.run(["git", "-C", str(ROOT), "archive", "-o", str(archive), reference],
                   check=True)
    tree = folder / "reference"
    with tarfile.open(archive) as handle:
        handle.extractall(tree, filter="data")
    return tree


def main(argv=None):
    arguments = parser(__doc__)
    mode = arguments.add_mutually_exclusive_group(required=True)
    mode.add_argument("--reference", help="a git commit or tag to solve the subset with")
    mode.add_argument("--compare", nargs=2, metavar=("A", "B"), type=Path,
                      help="two folders of case files")
    arguments.add_argument("--per-solver", type=int, default=3,
                           help="cases of each solver in the subset (default 3; --quick: 1)")
    arguments.add_argument("--max-softness", type=float, default=1e3,
                           help="largest softness of the subset (default 1e3)")
    arguments.add_argument("--threads", type=int, default=1, help="numba threads (default 1)")
    arguments.add_argument("--tolerance", type=float, default=0.0,
                           help="largest difference allowed (default 0: bit for bit)")
    args = arguments.parse_args(argv)
    if args.compare:
        rows, unmatched = compare_folders(*args.compare)
    else:
        cases = representative_cases(1 if args.quick else args.per_solver,
                                     args.max_softness)
        with tempfile.TemporaryDirectory() as scratch:
            scratch = Path(scratch)
            reference = export(args.reference, scratch)
            solve_with(reference, cases, scratch / "reference_cases", args.threads)
            solve_with(ROOT, cases, scratch / "this_tree_cases", args.threads)
            rows, unmatched = compare_folders(scratch / "reference_cases",
                                              scratch / "this_tree_cases")
    name = stem("same_numbers", args.quick)
    columns = ["case_id", "verdict", "largest_difference", "differs"]
    write_table(args.output_dir, name, (columns, [dict(zip(columns, row)) for row in rows]))
    verdicts = [row[1] for row in rows]
    worst = max((row[2] for row in rows if not math.isnan(row[2])), default=0.0)
    print(f"{len(rows)} case files compared: {verdicts.count('identical')} identical, "
          f"{verdicts.count('different')} different (largest difference {worst:.3g}), "
          f"{verdicts.count('time-limited')} time-limited in both; "
          f"{len(unmatched)} in one folder only")
    for row in rows:
        if row[1] == "different":
            print(f"  {row[0]}: {row[2]:.3g} ({row[3]})")
    failed = any(row[1] == "different" and not row[2] <= args.tolerance for row in rows)
    return 1 if failed or unmatched else 0


if __name__ == "__main__":
    sys.exit(main())
