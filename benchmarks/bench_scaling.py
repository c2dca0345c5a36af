"""How the cost of the DFT solvers grows with the node count.

    python -m benchmarks.bench_scaling [--quick] [--output-dir DIR]   # about 1 minute on 2 cores

The 'default' preset refined by the factors 0.25, 0.5, 1, 2
(``Resolution.refined``: spacings divided by the factor, so the node count
doubles from one rung to the next; 1 is 'default', 2 is 'accurate').  At
every rung:

* the rigid flat case (``RigidWedgeProblem(0.96, SolidShape.wedge(pi), ...)``):
  one residual and one Jacobian at the converged angles, and the whole
  solve from ``straight(0.96)``;
* the coupled case, normal transmission, theta_Y 0.96, gamma_SV 1,
  softness 10, h/a 1000: one residual and one Jacobian at the converged
  state, one LU of the corrector's bordered Jacobian (``scipy lu_factor``)
  back to back and right after the Jacobian's numba kernels (as in Newton,
  where the two thread pools meet), and the whole solve (``ElasticProblem``
  set-up and ``solve_with_continuation`` from the rigid state;
  ``solve_case`` adds the error-estimate solves at 2h and 4h), with its
  numbers of residuals, Jacobians and LU factorisations.

The per-call times are sampled round-robin over the rungs (7 samples of
each; batches of about 0.15 s), so that a slow spell of the machine hits
every rung alike, and summarised by their minimum (other jobs only ever
add time) and median.  The exponent of each quantity is the least-squares
slope of log(minimum time) against log(unknowns).  Writes ``scaling.csv`` and
``scaling_table.md`` (one row per case, rung and quantity), ``scaling.json`` (every
sample), ``scaling.md`` and the log-log plot ``scaling.png`` (``--quick``: the 'fast'
preset refined by 0.5 and 1, two samples; ``scaling_quick.*``).  It runs with one
OpenBLAS thread unless ``OPENBLAS_NUM_THREADS`` is set (``=2`` gives the
OpenBLAS default on 2 cores; the files are then ``scaling_openblas<n>.*``).
"""

import math
import os
import statistics
import time

#: One OpenBLAS thread unless the caller sets OPENBLAS_NUM_THREADS (before numpy loads
#: OpenBLAS): with its default, one thread per core, every timing depends on what ran just
#: before it (the OpenBLAS and numba thread pools compete for the cores; see
#: profile_coupled.md), and the exponents mean nothing.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from scipy.linalg import lu_factor  # noqa: E402

from benchmarks.harness import (  # noqa: E402
    batch_size,
    busy_lines,
    cpu_busy_fraction,
    fmt,
    machine,
    machine_line,
    markdown_table,
    parser,
    sample,
    stem,
    timestamp,
    write_record,
    write_table,
)
from benchmarks.numpy_reference import uncached  # noqa: E402
from benchmarks.tracing import Tracer  # noqa: E402
from wetsim.cases.resolution import PRESETS  # noqa: E402
from wetsim.numerics import newton  # noqa: E402
from wetsim.numerics.continuation import softness_derivative, solve_with_continuation  # noqa: E402
from wetsim.physics.elastic import ElasticProblem  # noqa: E402
from wetsim.physics.interface import SolidShape  # noqa: E402
from wetsim.physics.rigid_wedge import RigidWedgeProblem  # noqa: E402

THETA_Y = 0.96
SOFTNESS = 10.0
H_OVER_A = 1000.0
FACTORS = (0.25, 0.5, 1.0, 2.0)
QUANTITIES = {"rigid": ("residual", "jacobian", "solve"),
              "coupled": ("residual", "jacobian", "lu", "lu_after_jacobian", "solve")}
#: The quantity the exponents are fitted to and the plot shows (minimum over samples: the
#: least disturbed by other jobs, which only ever add time).
STATISTIC = "min_s"


def summarise(wall, cpu, batch):
    return {"median_s": statistics.median(wall), "min_s": min(wall), "samples_s": wall,
            "cpu_median_s": statistics.median(cpu), "cpu_min_s": min(cpu), "batch": batch}


def rigid_setup(resolution, solve_samples):
    """The flat rigid problem, its converged angles and the whole solve's timings."""
    problem = RigidWedgeProblem(THETA_Y, SolidShape.wedge(math.pi), resolution)
    start = problem.straight(THETA_Y)
    solution = problem.solve(start)
    assert solution.converged, solution.stop
    steps = np.diff(solution.lv, axis=0)
    angles = np.append(np.arctan2(steps[:, 1], steps[:, 0]), solution.far_angle)
    wall, cpu = zip(*(sample(lambda: problem.solve(start), 1) for _ in range(solve_samples)))
    out = {"interface_nodes": len(angles), "solid_nodes": 0, "unknowns": len(angles),
           "newton_iterations": solution.iterations,
           "solve": summarise(list(wall), list(cpu), 1)}
    calls = {"residual": lambda: problem.residual(angles),
             "jacobian": lambda: problem.jacobian(angles)}
    return out, calls


def coupled_solve(resolution):
    """Set-up and continuation of the coupled case, with its counts."""
    with Tracer() as tracer:
        tracer.wrap(ElasticProblem, "residual", "residual")
        tracer.wrap(ElasticProblem, "jacobian", "jacobian")
        tracer.wrap(newton, "lu_factor", "lu_factor")
        start, cpu = time.perf_counter(), time.process_time()
        problem = ElasticProblem.wedge(THETA_Y, 1.0, SOFTNESS, H_OVER_A, resolution)
        solution = solve_with_continuation(problem, SOFTNESS)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    assert solution.converged, solution.stop
    counts = {"residual_calls": tracer.counts["residual"],
              "jacobian_calls": tracer.counts["jacobian"],
              "lu_calls": tracer.counts["lu_factor"],
              "continuation_steps": solution.continuation_steps}
    return problem, solution, wall, cpu, counts


def bordered(problem, z):
    """The corrector's matrix at ``z``: the Jacobian, the softness column, the natural row."""
    n = len(z) + 1
    matrix = np.zeros((n, n))
    matrix[:-1, :-1] = problem.jacobian(z)
    matrix[:-1, -1] = softness_derivative(problem, z)
    matrix[-1, -1] = 1.0
    return matrix


def coupled_setup(resolution, solve_samples):
    """The coupled problem at its converged state and the whole solve's timings."""
    walls, cpus = [], []
    for _ in range(solve_samples):
        problem, solution, wall, cpu, counts = coupled_solve(resolution)
        walls.append(wall)
        cpus.append(cpu)
    z = solution.z
    matrix = bordered(problem, z)
    out = {"interface_nodes": problem.n_angles, "solid_nodes": problem.n_solid,
           "unknowns": problem.n_angles + 2 * problem.n_solid, **counts,
           "solve": summarise(walls, cpus, 1)}

    def lu_after_jacobian():
        """The LU timed right after the Jacobian's numba kernels, as in Newton."""
        fresh = bordered(problem, z)
        w, c = time.perf_counter(), time.process_time()
        lu_factor(fresh, check_finite=False)
        return time.perf_counter() - w, time.process_time() - c

    calls = {"residual": uncached(problem, z), "jacobian": lambda: problem.jacobian(z),
             "lu": lambda: lu_factor(matrix, check_finite=False),
             "lu_after_jacobian": lu_after_jacobian}
    return out, calls


def interleaved(rungs_calls, rounds, budget):
    """Round-robin over the rungs and quantities: ``rounds`` samples of each, so that a slow
    spell of the machine hits every rung alike; returns per rung and quantity the summary."""
    batches = [{q: (1 if q in ("jacobian", "lu_after_jacobian") else batch_size(call, budget))
                for q, call in calls.items()} for calls in rungs_calls]
    wall = [{q: [] for q in calls} for calls in rungs_calls]
    cpu = [{q: [] for q in calls} for calls in rungs_calls]
    for _ in range(rounds):
        for i, calls in enumerate(rungs_calls):
            for q, call in calls.items():
                if q == "lu_after_jacobian":
                    w, c = call()
                else:
                    w, c = sample(call, batches[i][q])
                wall[i][q].append(w)
                cpu[i][q].append(c)
    return [{q: summarise(wall[i][q], cpu[i][q], batches[i][q]) for q in calls}
            for i, calls in enumerate(rungs_calls)]


def exponent(unknowns, seconds):
    """Least-squares slope of log(seconds) against log(unknowns)."""
    if len(unknowns) < 2:
        return math.nan
    return float(np.polyfit(np.log(unknowns), np.log(seconds), 1)[0])


def plot(rungs, exponents, path, preset):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 6.2))
    styles = {"residual": ("o", "C0", "-"), "jacobian": ("s", "C1", "-"),
              "lu": ("^", "C2", "--"), "lu_after_jacobian": ("v", "C2", "-"),
              "solve": ("D", "C3", "-")}
    labels = {"residual": "one residual", "jacobian": "one Jacobian",
              "lu": "one LU, back to back", "lu_after_jacobian": "one LU right after a Jacobian",
              "solve": "whole solve"}
    for ax, kind in zip(axes, ("rigid", "coupled")):
        n = np.array([r[kind]["unknowns"] for r in rungs], dtype=float)
        for q in QUANTITIES[kind]:
            t = np.array([r[kind][q][STATISTIC] for r in rungs])
            marker, color, line = styles[q]
            ax.loglog(n, t, marker=marker, color=color, linestyle=line,
                      label=f"{labels[q]}: slope {exponents[kind][q]:.2f}")
        anchor = rungs[0][kind]["residual"][STATISTIC]
        for power, style in ((1, "-."), (2, ":"), (3, "--")):
            ax.loglog(n, anchor * (n / n[0]) ** power, color="0.6", linestyle=style,
                      linewidth=1, label=f"N^{power} (reference)")
        ax.set_xlabel("interface nodes N" if kind == "rigid" else
                      "unknowns N (angles + 2 x solid nodes)")
        ax.set_ylabel("wall time (s), minimum over samples")
        ax.set_title("rigid flat solid" if kind == "rigid" else
                     f"coupled, normal transmission, softness {SOFTNESS:g}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2,
                  frameon=False)
    fig.suptitle(f"Cost against node count ('{preset}' preset refined by "
                 + ", ".join(f"{r['factor']:g}" for r in rungs) + ")", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def cell(entry):
    """``min (median)`` of a timing."""
    return f"{fmt(entry['min_s'])} ({fmt(entry['median_s'])})"


def markdown(record):
    rungs, exps = record["rungs"], record["exponents"]
    lines = ["# Scaling with the node count", "",
             machine_line(record) + f" Total {record['total_run_s']:.0f} s. Preset '{record['preset']}' refined by each factor. Per-call times: "
             f"{record['rounds']} samples each, taken round-robin over the rungs; whole solves: "
             f"2 samples (1 at factors above 1). Cells are the minimum over the samples (median "
             f"in brackets); other jobs only ever add time, so the exponents are fitted to the "
             f"minima. `scaling.json` has every sample and the CPU times.", ""]
    lines += busy_lines(record["busy_fraction_before"], record["busy_fraction_after"])
    lines += ["## Rigid flat case (theta_Y = 0.96)", ""]
    lines += markdown_table(
        ["factor", "spacing at line (a)", "interface nodes", "residual", "Jacobian",
         "solve", "Newton iterations"],
        [[f"{r['factor']:g}", f"{r['spacing_at_line']:g}", str(r["rigid"]["interface_nodes"]),
          cell(r["rigid"]["residual"]), cell(r["rigid"]["jacobian"]), cell(r["rigid"]["solve"]),
          str(r["rigid"]["newton_iterations"])] for r in rungs])
    lines += ["", f"## Coupled case (normal transmission, softness {SOFTNESS:g}, h/a "
              f"{H_OVER_A:g})", ""]
    lines += markdown_table(
        ["factor", "interface nodes", "solid nodes", "unknowns", "residual", "Jacobian",
         "LU back to back", "LU right after a Jacobian", "solve",
         "residuals / Jacobians / LUs in the solve", "continuation steps"],
        [[f"{r['factor']:g}", str(r["coupled"]["interface_nodes"]),
          str(r["coupled"]["solid_nodes"]), str(r["coupled"]["unknowns"]),
          cell(r["coupled"]["residual"]), cell(r["coupled"]["jacobian"]),
          cell(r["coupled"]["lu"]), cell(r["coupled"]["lu_after_jacobian"]),
          cell(r["coupled"]["solve"]),
          f"{r['coupled']['residual_calls']} / {r['coupled']['jacobian_calls']} / "
          f"{r['coupled']['lu_calls']}", str(r["coupled"]["continuation_steps"])]
         for r in rungs])
    lines += ["", "## Fitted exponents (time ~ N^p, least squares in log-log of the minima; "
              "N = interface nodes for the rigid case, unknowns for the coupled case)", ""]
    cpu = record["cpu_exponents"]
    lines += markdown_table(
        ["case", *QUANTITIES["coupled"]],
        [[f"{kind} ({label})", *(f"{e[kind][q]:.2f}" if q in e[kind] else ""
                                 for q in QUANTITIES["coupled"])]
         for kind in ("rigid", "coupled") for label, e in (("wall", exps), ("CPU", cpu))])
    lines += ["", "The CPU time (all threads of the process) is disturbed less by other jobs "
              "than the wall time, but counts the spinning of idle numba and OpenBLAS threads."]
    last = rungs[-1]["coupled"]
    parts = {q: last[f"{q}_calls"] * last[q if q != "lu" else "lu_after_jacobian"][STATISTIC]
             for q in ("residual", "jacobian", "lu")}
    lines += ["", f"At the finest rung the coupled solve's {last['residual_calls']} residuals "
              f"(Newton's and the line search's), "
              f"{last['jacobian_calls']} Jacobians and {last['lu_calls']} LUs account for "
              f"{fmt(parts['residual'])}, {fmt(parts['jacobian'])} and {fmt(parts['lu'])} of its "
              f"{fmt(last['solve'][STATISTIC])} (counts times the minimum times per call at the "
              f"converged state, the LU right after a Jacobian).", "", "![scaling](scaling.png)"]
    return "\n".join(lines) + "\n"


def main(argv=None):
    args = parser(__doc__).parse_args(argv)
    preset = "fast" if args.quick else "default"
    factors = (0.5, 1.0) if args.quick else FACTORS
    budget = 0.02 if args.quick else 0.15
    rounds = 2 if args.quick else 7

    load_before = list(os.getloadavg())
    # compile / load the numba cache
    coupled_solve(PRESETS["fast"])
    busy_before = cpu_busy_fraction()
    begin = time.perf_counter()
    rungs, rigid_calls, coupled_calls = [], [], []
    for factor in factors:
        resolution = PRESETS[preset].refined(factor)
        rung = {"factor": factor, "spacing_at_line": resolution.spacing_at_line,
                "load_average_1min": os.getloadavg()[0]}
        rung["rigid"], calls = rigid_setup(resolution, 1 if args.quick else 3)
        rigid_calls.append(calls)
        rung["coupled"], calls = coupled_setup(resolution, 1 if factor > 1 or args.quick else 2)
        coupled_calls.append(calls)
        rungs.append(rung)
        print(f"factor {factor:g}: {rung['coupled']['unknowns']} unknowns, coupled solve "
              f"{rung['coupled']['solve']['min_s']:.1f} s "
              f"({time.perf_counter() - begin:.0f} s so far)", flush=True)
    for kind, calls in (("rigid", rigid_calls), ("coupled", coupled_calls)):
        for rung, timings in zip(rungs, interleaved(calls, rounds, budget)):
            rung[kind].update(timings)
        print(f"{kind} per-call timings done ({time.perf_counter() - begin:.0f} s so far)",
              flush=True)
    busy_after = cpu_busy_fraction()
    exponents = {kind: {q: exponent([r[kind]["unknowns"] for r in rungs],
                                    [r[kind][q][STATISTIC] for r in rungs])
                        for q in QUANTITIES[kind]} for kind in QUANTITIES}
    cpu_exponents = {kind: {q: exponent([r[kind]["unknowns"] for r in rungs],
                                        [r[kind][q]["cpu_min_s"] for r in rungs])
                            for q in QUANTITIES[kind]} for kind in QUANTITIES}
    record = {"benchmark": "scaling", "timestamp": timestamp(),
              "machine": machine(), "load_average_at_start": load_before,
              "busy_fraction_before": busy_before, "busy_fraction_after": busy_after,
              "preset": preset, "factors": list(factors), "rounds": rounds, "rungs": rungs,
              "exponents": exponents, "cpu_exponents": cpu_exponents,
              "total_run_s": time.perf_counter() - begin}
    name = stem("scaling", args.quick, blas_default="1")
    write_table(args.output_dir, f"{name}_table", table(rungs, exponents))
    args.output_dir.mkdir(parents=True, exist_ok=True)
    plot(rungs, exponents, args.output_dir / f"{name}.png", preset)
    report = markdown(record).replace("(scaling.png)", f"({name}.png)")
    print(report)
    write_record(args.output_dir, name, record, report)


def table(rungs, exponents):
    """``(columns, rows)``: one row per case, rung and quantity."""
    columns = ["case", "factor", "spacing_at_line", "interface_nodes", "solid_nodes",
               "unknowns", "quantity", "min_s", "median_s", "cpu_min_s", "samples", "batch",
               "exponent", "residual_calls", "jacobian_calls", "lu_calls", "continuation_steps"]
    rows = []
    for rung in rungs:
        for kind in QUANTITIES:
            r = rung[kind]
            for q in QUANTITIES[kind]:
                rows.append({"case": kind, "factor": rung["factor"],
                             "spacing_at_line": rung["spacing_at_line"],
                             **{key: r[key] for key in ("interface_nodes", "solid_nodes",
                                                        "unknowns")},
                             "quantity": q, "min_s": r[q]["min_s"], "median_s": r[q]["median_s"],
                             "cpu_min_s": r[q]["cpu_min_s"], "samples": len(r[q]["samples_s"]),
                             "batch": r[q]["batch"], "exponent": exponents[kind][q],
                             **{key: r.get(key, "") for key in (
                                 "residual_calls", "jacobian_calls", "lu_calls",
                                 "continuation_steps")}})
    return columns, rows


if __name__ == "__main__":
    main()
