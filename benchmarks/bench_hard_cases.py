"""Hard corners of the coupled solver's range: do they converge, and at what cost?

    .venv/bin/python benchmarks/bench_hard_cases.py

The corners of issue 4's range (softness 1e-3 to 1e4, h/a 10 to 1e4) for
both transmissions, and wetting and non-wetting liquids, at the 'default'
resolution, each solved by continuation from the rigid state.  Per case:
converged, residual, continuation steps, turning points passed (folds),
wall time, the angles at a, the ridge height and the largest displacement
gradient |du/dx| on the surface (linear elasticity assumes it small).  Writes
``results/benchmarks/hard_cases.json`` and ``hard_cases.md``.
"""

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_interface import busy_lines, cpu_busy_fraction, machine, markdown_table  # noqa: E402,E501

from wetsim.continuation import solve_with_continuation  # noqa: E402
from wetsim.coupled import CoupledProblem, contact_angles  # noqa: E402
from wetsim.resolution import PRESETS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "benchmarks"
#: (theta_Y, gamma_SV, transmission, softness, h_over_a)
CASES = [
    (0.96, 1.0, "normal", 1e-3, 10.0),
    (0.96, 1.0, "vectorial", 1e-3, 1e4),
    (0.96, 1.0, "normal", 1e4, 10.0),
    (0.96, 1.0, "normal", 1e4, 1e4),
    (0.96, 1.0, "vectorial", 1e4, 1000.0),
    (0.96, 1.0, "vectorial", 1e4, 10.0),
    (0.3, 1.0, "vectorial", 100.0, 100.0),
    (2.4, 1.0, "normal", 1e3, 100.0),
]


def solve(theta_Y, gamma_SV, transmission, softness, h_over_a):
    start = time.perf_counter()
    problem = CoupledProblem(theta_Y, gamma_SV, softness, h_over_a, PRESETS["default"],
                             transmission=transmission)
    solution = solve_with_continuation(problem, softness)
    wall = time.perf_counter() - start
    theta_L, theta_S, _, _ = contact_angles(problem, solution, 1.0)
    return {"theta_Y": theta_Y, "gamma_SV": gamma_SV, "transmission": transmission,
            "softness": softness, "h_over_a": h_over_a, "converged": bool(solution.converged),
            "residual": solution.residual, "continuation_steps": solution.continuation_steps,
            "folds": solution.folds, "wall_time_s": wall, "theta_L": theta_L,
            "theta_S": theta_S, "ridge_height": float(solution.u[problem.c, 1]),
            "max_displacement_gradient": problem.displacement_gradient(solution.u)}


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    solve(0.96, 1.0, "normal", 1.0, 100.0)          # compile / load the numba cache first
    busy_before = cpu_busy_fraction()
    results = []
    for case in CASES:
        results.append(solve(*case))
        print(results[-1], flush=True)
    busy_after = cpu_busy_fraction()
    record = {"machine": machine(), "busy_fraction_before": busy_before,
              "busy_fraction_after": busy_after, "cases": results}
    (OUT / "hard_cases.json").write_text(json.dumps(record, indent=2))
    lines = ["# Hard cases of the coupled solver (default resolution)", "",
             f"{record['machine']['cpu_model']}, nproc {record['machine']['nproc']}.", ""]
    lines += busy_lines(busy_before, busy_after)
    lines += markdown_table(
        ["theta_Y", "gamma_SV", "transmission", "softness", "h/a", "converged", "residual",
         "steps", "folds", "wall time (s)", "theta_L", "theta_S", "ridge height", "max du/dx"],
        [[f"{r['theta_Y']:g}", f"{r['gamma_SV']:g}", r["transmission"], f"{r['softness']:g}",
          f"{r['h_over_a']:g}", str(int(r["converged"])), f"{r['residual']:.1e}",
          str(r["continuation_steps"]), str(r["folds"]), f"{r['wall_time_s']:.1f}",
          f"{r['theta_L']:.4f}", f"{r['theta_S']:.4f}", f"{r['ridge_height']:.3g}",
          f"{r['max_displacement_gradient']:.3g}"] for r in results])
    (OUT / "hard_cases.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
