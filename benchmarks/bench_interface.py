"""Benchmark of the liquid-vapour interface solver (wetsim.physics.interface) and its numba kernels.

    python -m benchmarks.bench_interface [--quick] [--output-dir DIR]

Writes ``interface.json`` and ``interface.md`` (``--quick``: ``interface_quick.*``, the
'fast' preset only, one repeat, no fresh-cache compile).  What is measured, in one run:

1. compile time of the numba kernels: child processes that import wetsim and
   solve one fast-preset flat case twice, (a) with NUMBA_CACHE_DIR set to a fresh
   empty directory (everything compiles), (b) with the normal cache (hit);
   first solve minus second solve is the compile (or cache-load) cost;
2. wall time of the flat rigid case (theta_Y = 0.96, theta_S = pi) at the
   'fast', 'default' and 'accurate' presets, compiled, with the far-field
   angle error |theta_L - theta_Y|;
3. the numba residual against the plain-NumPy reference residual
   (:mod:`benchmarks.numpy_reference`) at 'default', after checking that they
   agree to 1e-12; and the numba residual with 1 thread against 2 threads.

Timings are repeated and summarised by their median; the two sides of every
comparison are timed alternately in the same loop, so that drifts of a
noisy machine hit both alike.
"""

import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numba
import numpy as np

from benchmarks import numpy_reference
from benchmarks.harness import (
    BUSY_WARNING,
    ROOT,
    alternate,
    alternate_threads,
    batch_size,
    cpu_busy_fraction,
    fmt,
    machine,
    machine_line,
    parser,
    stem,
    summary,
    timestamp,
    write_record,
)
from wetsim.cases.resolution import PRESETS
from wetsim.kernels import domain
from wetsim.physics.interface import SolidShape
from wetsim.physics.rigid_wedge import RigidWedgeProblem

THETA_Y = 0.96
THETA_S = math.pi
AGREEMENT_TOL = 1e-12
DEFAULT_TARGET_S = 1.0

#: Child process of the compile benchmark: one fast-preset flat case, solved twice.
CHILD = f"""
import json, math, time
t0 = time.perf_counter()
from wetsim.physics.interface import SolidShape
from wetsim.physics.rigid_wedge import RigidWedgeProblem
from wetsim.cases.resolution import PRESETS
t1 = time.perf_counter()
problem = RigidWedgeProblem({THETA_Y!r}, SolidShape.wedge({THETA_S!r}), PRESETS["fast"])
first = problem.solve(problem.straight({THETA_Y!r}))
t2 = time.perf_counter()
second = problem.solve(problem.straight({THETA_Y!r}))
t3 = time.perf_counter()
assert first.converged and second.converged
print(json.dumps({{"import_s": t1 - t0, "first_solve_s": t2 - t1, "second_solve_s": t3 - t2}}))
"""


def run_child(env):
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", CHILD], env=env, cwd=ROOT,
                          capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"compile child failed:\n{proc.stderr}")
    record = json.loads(proc.stdout.strip().splitlines()[-1])
    record["process_s"] = elapsed
    record["compile_s"] = record["first_solve_s"] - record["second_solve_s"]
    return record


def bench_compile(repeats, fresh_cache=True):
    """Fresh-cache (unless not ``fresh_cache``) and cache-hit children, alternated."""
    records = {"fresh_cache": [], "cache_hit": []} if fresh_cache else {"cache_hit": []}
    for _ in range(repeats):
        if fresh_cache:
            with tempfile.TemporaryDirectory(prefix="wetsim-numba-cache-") as cache:
                records["fresh_cache"].append(run_child({**os.environ, "NUMBA_CACHE_DIR": cache}))
        records["cache_hit"].append(run_child(dict(os.environ)))
    keys = ("import_s", "first_solve_s", "second_solve_s", "compile_s", "process_s")
    return {"case": f"fast, theta_Y = {THETA_Y}, theta_S = pi",
            **{kind: {k: summary([r[k] for r in runs]) for k in keys}
               for kind, runs in records.items()},
            "note": "compile_s = first solve - second solve in the same child process; "
                    "for cache_hit it is the cost of loading the cached kernels"}


def flat_problem(name):
    return RigidWedgeProblem(THETA_Y, SolidShape.wedge(THETA_S), PRESETS[name])


def bench_solves(names, repeats):
    """Solve wall time per resolution (round-robin over resolutions) and far-field error."""
    problems = {n: flat_problem(n) for n in names}
    times = {n: [] for n in names}
    last = {}
    for n in names:  # warm-up: compiles / loads every kernel the solve uses
        problems[n].solve(problems[n].straight(THETA_Y))
    for _ in range(repeats):
        for n in names:
            p = problems[n]
            start = time.perf_counter()
            last[n] = p.solve(p.straight(THETA_Y))
            times[n].append(time.perf_counter() - start)
    out = {}
    for n in names:
        sol = last[n]
        theta_L = math.pi - sol.far_angle  # flat solid: wet side along -x
        out[n] = {
            "nodes": int(len(problems[n].steps) + 1),
            "wall_s": summary(times[n]),
            "iterations": sol.iterations,
            "converged": sol.converged,
            "residual": sol.residual,
            "theta_L": theta_L,
            "far_angle_error": abs(theta_L - THETA_Y),
        }
    if "default" in out:
        out["default"]["target_s"] = DEFAULT_TARGET_S
        out["default"]["meets_target"] = out["default"]["wall_s"]["median"] <= DEFAULT_TARGET_S
    return out, last


def solution_angles(sol):
    steps = np.diff(sol.lv, axis=0)
    return np.append(np.arctan2(steps[:, 1], steps[:, 0]), sol.far_angle)


def check_agreement(problem, angle_sets):
    worst = 0.0
    for angles in angle_sets:
        diff = np.max(np.abs(numpy_reference.residual(problem, angles) - problem.residual(angles)))
        worst = max(worst, float(diff))
    if not worst <= AGREEMENT_TOL:
        raise AssertionError(f"numpy reference and numba residual differ by {worst:.3e} "
                             f"> {AGREEMENT_TOL:g}")
    return worst


def bench_residual(problem, angles, resolution, repeats):
    numba_call = lambda: problem.residual(angles)  # noqa: E731
    numpy_call = lambda: numpy_reference.residual(problem, angles)  # noqa: E731
    calls = {"numba": (numba_call, batch_size(numba_call)),
             "numpy": (numpy_call, batch_size(numpy_call))}
    s, _ = alternate(calls, repeats)
    return {
        "resolution": resolution, "nodes": int(len(angles)),
        "numba_threads": int(numba.get_num_threads()),
        "numba_s": summary(s["numba"]), "numpy_s": summary(s["numpy"]),
        "calls_per_sample": {n: k for n, (_, k) in calls.items()},
        "ratio_numpy_over_numba": summary([b / a for a, b in zip(s["numba"], s["numpy"])]),
    }


def bench_threads(problem, angles, resolution, repeats):
    counts, s, _ = alternate_threads(lambda: problem.residual(angles), repeats)
    out = {"resolution": resolution, "available_threads": int(numba.config.NUMBA_NUM_THREADS)}
    out.update({name: summary(v) for name, v in s.items()})
    if len(counts) == 2:
        out["speedup_2_over_1"] = summary([a / b for a, b in
                                           zip(s["1_threads"], s["2_threads"])])
    return out


def markdown(r):
    c, s, res, th = r["compile"], r["solve"], r["residual"], r["threads"]
    lines = ["# Interface benchmark", "",
             machine_line(r) + " Medians of repeated runs (the JSON file has every sample).", ""]
    busy = r["other_cpu_busy_fraction"]
    shown = ", ".join(f"{k.replace('_', ' ')} {'n/a' if v is None else f'{v:.0%}'}"
                      for k, v in busy.items())
    if any(v is not None and v > BUSY_WARNING for v in busy.values()):
        lines += [f"**Warning: other jobs were using the CPU during this run ({shown}); "
                  "the timings are not representative.**", ""]
    else:
        lines += [f"CPU busy with other jobs (1 s samples between phases): {shown}.", ""]
    lines += [
        "## Compile time (child process, fast-preset flat case)",
        "",
        "| cache | import | first solve | second solve | first - second | whole process |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for key, label in (("fresh_cache", "fresh (compiles)"), ("cache_hit", "normal (hit)")):
        if key not in c:
            continue
        v = c[key]
        lines.append(f"| {label} | {fmt(v['import_s']['median'])} | "
                     f"{fmt(v['first_solve_s']['median'])} | {fmt(v['second_solve_s']['median'])} | "
                     f"{fmt(v['compile_s']['median'])} | {fmt(v['process_s']['median'])} |")
    lines += [
        "",
        f"## Flat rigid case (theta_Y = {THETA_Y}, theta_S = pi): what accuracy costs in time",
        "",
        "| resolution | nodes | wall time (min) | Newton iterations | residual | abs(theta_L - theta_Y) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for name, v in s.items():
        lines.append(f"| {name} | {v['nodes']} | {fmt(v['wall_s']['median'])} ({fmt(v['wall_s']['min'])}) | {v['iterations']} "
                     f"| {v['residual']:.1e} | {v['far_angle_error']:.2e} |")
    if "default" in s:
        d = s["default"]
        lines += ["", f"Default target <= {d['target_s']:g} s: "
                  f"{'met' if d['meets_target'] else 'NOT met'}."]
    lines += [
        "",
        f"## Residual at '{res['resolution']}' (one evaluation)",
        "",
        f"numba ({res['numba_threads']} threads) {fmt(res['numba_s']['median'])}, "
        f"numpy reference {fmt(res['numpy_s']['median'])}: numpy/numba = "
        f"{res['ratio_numpy_over_numba']['median']:.1f} (median of alternated pairs); "
        f"max abs difference {r['agreement_max_abs']:.1e} (required <= {AGREEMENT_TOL:g}).",
        "",
    ]
    if "speedup_2_over_1" in th:
        lines.append(f"numba 1 thread {fmt(th['1_threads']['median'])}, 2 threads "
                     f"{fmt(th['2_threads']['median'])}: speed-up "
                     f"{th['speedup_2_over_1']['median']:.2f}.")
    else:
        lines.append(f"numba 1 thread {fmt(th['1_threads']['median'])} "
                     f"(only {th['available_threads']} thread available).")
    return "\n".join(lines) + "\n"


def main(argv=None):
    args = parser(__doc__).parse_args(argv)
    names = ("fast",) if args.quick else ("fast", "default", "accurate")
    resolution = names[0] if args.quick else "default"
    reps = ({"compile": 1, "solve": 1, "residual": 2} if args.quick
            else {"compile": 3, "solve": 7, "residual": 21})
    if numpy_reference.GAUSS_ORDER != domain.GAUSS_ORDER:
        raise AssertionError("numpy reference and wetsim.kernels.domain use different Gauss orders")

    load_before = list(os.getloadavg())
    busy = {"before": cpu_busy_fraction()}   # other jobs, sampled while this script idles
    t_start = time.perf_counter()
    solve, solutions = bench_solves(names, reps["solve"])   # also warms the normal cache
    busy["after_solves"] = cpu_busy_fraction()
    print(f"solves done ({time.perf_counter() - t_start:.0f} s)", flush=True)

    problem = flat_problem(resolution)
    start = problem.straight(THETA_Y)
    converged = solution_angles(solutions[resolution])
    perturbed = converged + np.random.default_rng(1).normal(scale=0.02, size=converged.shape)
    agreement = check_agreement(problem, [start, converged, perturbed])
    residual = bench_residual(problem, converged, resolution, reps["residual"])
    threads = bench_threads(problem, converged, resolution, reps["residual"])
    busy["after_residual"] = cpu_busy_fraction()
    print(f"residual benchmarks done ({time.perf_counter() - t_start:.0f} s)", flush=True)

    compile_ = bench_compile(reps["compile"], fresh_cache=not args.quick)
    busy["after_compile"] = cpu_busy_fraction()
    print(f"compile benchmarks done ({time.perf_counter() - t_start:.0f} s)", flush=True)

    result = {
        "benchmark": "interface",
        "timestamp": timestamp(),
        "machine": machine(), "load_average_at_start": load_before,
        "other_cpu_busy_fraction": busy,
        "settings": {"theta_Y": THETA_Y, "theta_S": THETA_S, "repeats": reps,
                     "agreement_tol": AGREEMENT_TOL, "gauss_order": domain.GAUSS_ORDER},
        "agreement_max_abs": agreement,
        "compile": compile_,
        "solve": solve,
        "residual": residual,
        "threads": threads,
        "total_run_s": time.perf_counter() - t_start,
    }
    report = markdown(result)
    print(report)
    write_record(args.output_dir, stem("interface", args.quick), result, report)


if __name__ == "__main__":
    main()
