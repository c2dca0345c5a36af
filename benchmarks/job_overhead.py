"""What a case job costs beyond its solve: Snakemake's benchmark record of every case job
against the solve time its case file records (issue 26, item 1); and the whole run.

A small study (analytic cases of the Fig. 4 sweep, and DFT cases: rigid wedges and a
coupled layer at the ``fast`` preset; their three datasets, two tables and a figure) is
run from scratch by ``snakemake --cores 2`` with
the default profile, in a fresh folder, with the Snakefile, workflow and profiles of a
tree and its ``src`` first on the path.  For each case job: ``s`` of
``results/benchmarks/cases/<case>.tsv`` (the job's wall time as Snakemake measured it)
minus ``wall_time`` of the case file (the solve).  With ``--reference-src DIR`` (the
``src`` of another checkout, e.g. ``git worktree add /tmp/old before-overhead``) the two
trees are run alternately, ``--repeats`` times each, so that a slow spell of the machine
hits both.  Writes ``job_overhead.{json,md}``.
"""

import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import xarray as xr
import yaml

from benchmarks.harness import (
    ROOT,
    busy_lines,
    cpu_busy_fraction,
    machine,
    machine_line,
    markdown_table,
    parser,
    stem,
    timestamp,
    write_record,
)


def study(quick):
    """The study's config: analytic and DFT cases, two tables and a figure of them."""
    points = 2 if quick else 16
    return {
        "studies": {
            "analytic": {"models": ["analytic"], "theta_Y": [0.96], "gamma_SV": [1.0],
                         "substrate": {"kind": "elastic",
                                       "softness": {"logspace": [-2, 3, points]},
                                       "h_over_a": [1000],
                                       "transmission": ["normal", "vectorial"]}},
            "dft": {"models": ["dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                    "resolution": "fast",
                    "substrate": {"kind": "rigid",
                                  "theta_S": [2.5] if quick else [2.0, 2.5, 3.0, math.pi]}},
            "coupled": {"models": ["dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                        "resolution": "fast",
                        "substrate": {"kind": "elastic",
                                      "softness": [0.1] if quick else [0.1, 1.0, 3.0],
                                      "h_over_a": [100], "transmission": ["normal"]}},
        },
        "figures": {"fig4_angles_vs_softness": {"studies": ["analytic", "coupled"]}},
        "tables": {"limits": {"studies": ["analytic", "coupled"]},
                   "fig2_dft_vs_eq3": {"studies": ["dft"]}},
    }


def run_tree(src, config, folder):
    """Run the study with the tree of ``src`` in ``folder``: the whole run's seconds and,
    per case, (model, job seconds, solve seconds)."""
    tree = Path(src).resolve().parent
    shutil.copy(tree / "Snakefile", folder / "Snakefile")
    for part in ("workflow", "profiles"):
        shutil.copytree(tree / part, folder / part)
    (folder / "config").mkdir()
    (folder / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    env = {**os.environ, "PYTHONPATH": str(Path(src).resolve())}
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2"], cwd=folder,
                          env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake failed in {folder}:\n{proc.stderr[-3000:]}")
    jobs = []
    for record in sorted((folder / "results" / "benchmarks" / "cases").glob("*.tsv")):
        case = record.stem
        job_seconds = float(record.read_text().splitlines()[1].split("\t")[0])
        with xr.open_dataset(folder / "results" / "cases" / f"{case}.nc") as ds:
            solve = float(ds["wall_time"].values.ravel()[0])
        jobs.append((case.split("_")[0], job_seconds, solve))
    return seconds, jobs


def summary(jobs, model):
    """Median and mean of a model's job seconds, solve seconds and overhead."""
    mine = [(job, solve) for kind, job, solve in jobs if kind == model]
    overhead = [job - solve for job, solve in mine]
    return dict(cases=len(mine), median_job_s=statistics.median(j for j, _ in mine),
                median_solve_s=statistics.median(s for _, s in mine),
                median_overhead_s=statistics.median(overhead),
                mean_overhead_s=statistics.fmean(overhead),
                total_overhead_s=sum(overhead))


def main(argv=None):
    ap = parser(__doc__)
    ap.add_argument("--reference-src", type=Path,
                    help="the src folder of the tree to compare with (another checkout)")
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args(argv)
    config = study(args.quick)
    trees = {"this tree": ROOT / "src"}
    if args.reference_src is not None:
        trees["reference"] = args.reference_src
    load_before = list(os.getloadavg())
    busy_before = cpu_busy_fraction()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for repeat in range(1 if args.quick else args.repeats):
            for name, src in trees.items():          # alternated: a slow spell hits both
                seconds, jobs = run_tree(src, config, Path(tempfile.mkdtemp(dir=scratch)))
                for model in ("analytic", "dft"):
                    rows.append(dict(tree=name, repeat=repeat, model=model, run_s=seconds,
                                     **summary(jobs, model)))
                print(name, repeat, f"{seconds:.1f} s", flush=True)
    busy_after = cpu_busy_fraction()
    record = {"benchmark": "job_overhead", "timestamp": timestamp(), "machine": machine(),
              "load_average_at_start": load_before, "busy_fraction_before": busy_before,
              "busy_fraction_after": busy_after,
              "trees": {name: str(Path(src).resolve()) for name, src in trees.items()},
              "config": config, "rows": rows}
    columns = ["tree", "repeat", "model", "cases", "median job (s)", "median solve (s)",
               "median overhead (s)", "mean overhead (s)", "total overhead (s)",
               "whole run (s)"]
    lines = ["# A case job's wall time beyond its solve", "",
             machine_line(record) + " Snakemake's benchmark `s` of each case job minus the "
             "case file's `wall_time` (the solve, its error-estimate solves included); the "
             "whole run: `snakemake --cores 2` from scratch with the default profile, the "
             "trees alternating.", ""]
    lines += busy_lines(busy_before, busy_after)
    lines += markdown_table(columns, [
        [r["tree"], str(r["repeat"]), r["model"], str(r["cases"]),
         *(f"{r[k]:.3f}" for k in ("median_job_s", "median_solve_s", "median_overhead_s",
                                    "mean_overhead_s")),
         f"{r['total_overhead_s']:.1f}", f"{r['run_s']:.1f}"] for r in rows])
    report = "\n".join(lines) + "\n"
    print(report)
    write_record(args.output_dir, stem("job_overhead", args.quick), record, report)


if __name__ == "__main__":
    main()
