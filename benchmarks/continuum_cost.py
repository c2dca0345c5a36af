"""What a continuum case costs (docs/theory.md section 4.7): its ``wall_time`` against the
target of 0.1 s a case (not a test).

    python -m benchmarks.continuum_cost [--reference-src DIR] [--repeats 5] [--quick] [--output-dir DIR]

The cases: the gel scene's tensions (theta_Y 1.309, gamma_SV 0.703, softness 4.27e4) on the
half-space and on films of h/a 2e4, 6e4, 1e5, each with the linear and the exact membrane,
and the exact membrane at theta_Y 0.96, softness 1e3, h/a 1000; each ``solve_case``, its
two error-estimate ridges included, as the pipeline runs it in Snakemake's process.  One
child process per tree and repeat solves every case once untimed (the layer kernels' table
and numba's cache) and then ``--repeats`` times; the reported time is the median.  With
``--reference-src`` (the ``src`` of a checkout of an earlier commit) the two trees' children
alternate, so that a slow spell hits both.  Writes ``continuum_cost.json`` and ``.md``
(``--quick``: one case, one repeat).
"""

import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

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

#: Seconds a case, issue 25's target.
TARGET = 0.1
GEL = {"theta_Y": 1.309, "gamma_SV": 0.703, "softness": 4.27e4}
CASES = {
    f"gel, h/a {h:g}, {membrane}": {
        "model": "continuum", "theta_Y": GEL["theta_Y"], "gamma_SV": GEL["gamma_SV"],
        "membrane": membrane, "line_force": {"liquid_angle": "young"},
        "substrate": {"kind": "elastic", "softness": GEL["softness"], "h_over_a": h}}
    for h in (float("inf"), 2e4, 6e4, 1e5) for membrane in ("linear", "exact")}
CASES["theta_Y 0.96, softness 1e3, h/a 1000, exact"] = {
    "model": "continuum", "theta_Y": 0.96, "gamma_SV": 1.0, "membrane": "exact",
    "line_force": {"liquid_angle": "young"},
    "substrate": {"kind": "elastic", "softness": 1e3, "h_over_a": 1000.0}}

CHILD = """
import json, sys, time
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import solve_case
cases = {name: case_from_mapping(m) for name, m in json.loads(sys.argv[1]).items()}
repeats = int(sys.argv[2])
record = {}
for name, case in cases.items():
    solve_case(case)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = solve_case(case)
        times.append(time.perf_counter() - start)
    record[name] = {"seconds": times, "wall_time": result.wall_time, "status": result.status,
                    "ridge_height": result.values["ridge_height"],
                    "theta_L": result.values["theta_L"]}
print(json.dumps(record))
"""


def run_child(src, cases, repeats):
    """Every case solved ``repeats`` times in one child process with ``src`` on the path."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    proc = subprocess.run([sys.executable, "-c", CHILD, json.dumps(cases), str(repeats)],
                          env=env, capture_output=True, text=True, check=True)
    return json.loads(proc.stdout.splitlines()[-1])


def main(argv=None):
    arguments = parser(__doc__)
    arguments.add_argument("--reference-src", type=Path,
                           help="the src folder of a checkout to compare with")
    arguments.add_argument("--repeats", type=int, default=5)
    args = arguments.parse_args(argv)
    cases = dict(list(CASES.items())[:1]) if args.quick else CASES
    repeats = 1 if args.quick else args.repeats
    trees = {"this tree": ROOT / "src"}
    if args.reference_src:
        trees["reference"] = args.reference_src
    load_before = list(os.getloadavg())
    busy_before = cpu_busy_fraction()
    samples = {label: {name: [] for name in cases} for label in trees}
    records = {}
    for _ in range(2 if args.reference_src and not args.quick else 1):   # alternated halves
        for label, src in trees.items():
            records[label] = run_child(src, cases, repeats)
            for name in cases:
                samples[label][name] += records[label][name]["seconds"]
    busy_after = cpu_busy_fraction()
    rows = []
    for name in cases:
        row = {"case": name, "status": records["this tree"][name]["status"],
               "seconds": samples["this tree"][name],
               "median_s": statistics.median(samples["this tree"][name]),
               "ridge_height": records["this tree"][name]["ridge_height"]}
        if "reference" in trees:
            row["reference_s"] = samples["reference"][name]
            row["reference_median_s"] = statistics.median(samples["reference"][name])
            row["ratio"] = row["reference_median_s"] / row["median_s"]
            row["delta_ridge_height"] = (row["ridge_height"]
                                         - records["reference"][name]["ridge_height"])
        rows.append(row)
    record = {"benchmark": "continuum_cost", "timestamp": timestamp(), "machine": machine(),
              "load_average_at_start": load_before, "busy_fraction_before": busy_before,
              "busy_fraction_after": busy_after, "target_s": TARGET,
              "reference_src": str(args.reference_src or ""), "rows": rows}
    header = ["case", "status", "median (s)", f"target {TARGET:g} s"]
    if "reference" in trees:
        header += ["reference median (s)", "speed-up", "change of the ridge height (a)"]
    table = []
    for r in rows:
        cells = [r["case"], r["status"], f"{r['median_s']:.3f}",
                 "met" if r["median_s"] <= TARGET else "missed"]
        if "reference" in trees:
            cells += [f"{r['reference_median_s']:.3f}", f"{r['ratio']:.2f}x",
                      f"{r['delta_ridge_height']:.2e}"]
        table.append(cells)
    lines = ["# What a continuum case costs", "",
             machine_line(record) + f" solve_case, {repeats} solves per child after an untimed "
             "one" + (f"; this tree and {args.reference_src} alternating"
                      if args.reference_src else "") + ".", ""]
    lines += busy_lines(busy_before, busy_after)
    lines += markdown_table(header, table)
    report = "\n".join(lines) + "\n"
    print(report)
    write_record(args.output_dir, stem("continuum_cost", args.quick), record, report)


if __name__ == "__main__":
    main()
