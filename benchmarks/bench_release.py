"""This tree against a previous release, side by side in one run (not a test).

    python -m benchmarks.bench_release --release-src /tmp/old/src [--repeats 3] [--quick] [--output-dir DIR]

``--release-src`` is the ``src`` folder of a checkout of the release (for instance
``git worktree add /tmp/old v0.3.0``).  Each case is solved by ``solve_case`` twice in a
child process per version, the versions alternating, after one untimed warm-up
child per version (numba's disk cache).  The child reports the wall time of both
solves (the first includes loading the compiled kernels from the cache, as in a
pipeline job; the second is the solve alone, which the ratio and the targets use),
the angles and their error estimates, so both the speed ratio and the change of
the results are measured.
Writes ``release.json`` and ``.md`` with the machine, the versions and the load
(``--quick``: the rigid case only, one repeat; ``release_quick.*``).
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

THIS_SRC = ROOT / "src"

CASES = {
    "rigid flat, default": {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
                            "resolution": "default", "substrate": {"kind": "rigid"}},
    **{f"{transmission} softness {softness:g}, h/a 1000, default": {
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": "default",
        "substrate": {"kind": "elastic", "softness": softness, "h_over_a": 1000,
                      "transmission": transmission}}
       for transmission, softness in (("normal", 10.0), ("normal", 1000.0),
                                      ("vectorial", 1000.0))},
}

#: The targets of issue 26 (a case file's wall time at the default resolution, error
#: estimates included, second solve of a process, on 2 cores).
TARGETS = dict(zip(CASES, (0.05, 0.5, 0.8, 2.0)))

CHILD = """
import json, sys, time
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import solve_case
import wetsim
case = case_from_mapping(json.loads(sys.argv[1]))
times = []
for _ in range(2):
    start = time.perf_counter()
    result = solve_case(case)
    times.append(time.perf_counter() - start)
print(json.dumps({"version": wetsim.__version__, "first_seconds": times[0], "seconds": times[1],
                  "status": result.status,
                  **{name: result.values.get(name, float("nan")) for name in
                     ("theta_L", "theta_S", "theta_L_error", "theta_S_error")}}))
"""


def solve(src, mapping):
    """One solve in a child process with ``src`` first on the path: its JSON record."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    proc = subprocess.run([sys.executable, "-c", CHILD, json.dumps(mapping)], env=env,
                          capture_output=True, text=True, check=True)
    return json.loads(proc.stdout.splitlines()[-1])


def main(argv=None):
    arguments = parser(__doc__)
    arguments.add_argument("--release-src", type=Path, required=True,
                           help="the src folder of a checkout of the release")
    arguments.add_argument("--repeats", type=int, default=3)
    args = arguments.parse_args(argv)
    cases = dict(list(CASES.items())[:1]) if args.quick else CASES
    repeats = 1 if args.quick else args.repeats
    versions = {"release": args.release_src, "this tree": THIS_SRC}
    load_before = list(os.getloadavg())
    busy_before = cpu_busy_fraction()
    rows = []
    for name, mapping in cases.items():
        for src in versions.values():
            solve(src, mapping)                       # warm-up: numba's cache
        samples = {label: [] for label in versions}
        for _ in range(repeats):
            for label, src in versions.items():
                samples[label].append(solve(src, mapping))
        old, new = samples["release"], samples["this tree"]
        row = {"case": name, "release_version": old[0]["version"],
               "release_s": [r["seconds"] for r in old], "this_s": [r["seconds"] for r in new],
               "release_first_s": [r["first_seconds"] for r in old],
               "this_first_s": [r["first_seconds"] for r in new],
               "status": sorted({r["status"] for r in old + new}),
               **{f"delta_{name}": new[0][name] - old[0][name] for name in
                  ("theta_L", "theta_S", "theta_L_error", "theta_S_error")},
               "target_s": TARGETS[name]}
        row["ratio"] = statistics.median(row["release_s"]) / statistics.median(row["this_s"])
        rows.append(row)
        print(name, f"{row['ratio']:.2f}x", row["release_s"], row["this_s"], flush=True)
    busy_after = cpu_busy_fraction()
    record = {"benchmark": "release", "timestamp": timestamp(), "machine": machine(),
              "load_average_at_start": load_before, "busy_fraction_before": busy_before,
              "busy_fraction_after": busy_after, "release_src": str(args.release_src),
              "rows": rows}
    lines = ["# This tree against a previous release, side by side", "",
             machine_line(record) + " solve_case in a child process per solve, versions "
             f"alternating, after a warm-up solve each; release {rows[0]['release_version']} "
             f"from {args.release_src}.", ""]
    lines += busy_lines(busy_before, busy_after)
    lines += markdown_table(
        ["case", "release (s)", "this tree (s)", "speed-up (medians)", "target (s)",
         "first solve in a new process: release, this tree (s, medians)",
         "change of theta_L, theta_S (rad)", "change of their error estimates (rad)",
         "status"],
        [[r["case"], ", ".join(f"{x:.2f}" for x in r["release_s"]),
          ", ".join(f"{x:.2f}" for x in r["this_s"]), f"{r['ratio']:.2f}x",
          f"{r['target_s']:g} " + ("met" if statistics.median(r["this_s"]) <= r["target_s"]
                                    else "missed"),
          f"{statistics.median(r['release_first_s']):.2f}, "
          f"{statistics.median(r['this_first_s']):.2f}",
          f"{r['delta_theta_L']:.1e}, {r['delta_theta_S']:.1e}",
          f"{r['delta_theta_L_error']:.1e}, {r['delta_theta_S_error']:.1e}",
          ", ".join(r["status"])]
         for r in rows])
    report = "\n".join(lines) + "\n"
    print(report)
    write_record(args.output_dir, stem("release", args.quick), record, report)


if __name__ == "__main__":
    main()
