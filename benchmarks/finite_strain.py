"""What finite strain changes and costs: the coupled wedge on the neo-Hookean layer against
the linear layer that moves its surface by u_x too, case by case (not a test).

    python -m benchmarks.finite_strain [--softness 1 10 100] [--preset default] [--quick] [--output-dir DIR]

Each case (theta_Y 0.96, gamma_SV 1, h/a 1000, normal and vectorial transmission) is
solved by ``solve_case`` as a pipeline job solves it, error-estimate solves included, on
both layers (``elasticity: linear`` with ``horizontal_displacement: true``, and
``neo_hookean``); the record has each one's status, wall time, angles, error estimates,
largest |du/dx| and (neo-Hookean) largest principal stretch, and the angles' departure
between the two laws over the larger error estimate (docs/theory.md section 3.5).
Writes ``finite_strain.json`` and ``.md`` (``--quick``: normal transmission at softness 0.3
on a layer of 10 a, the fast preset over 100 a).
"""

import math
import os
import time

from benchmarks.harness import (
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
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import solve_case

ANGLES = ("theta_L", "theta_S", "theta_L_at_corner", "theta_S_at_corner")
LAWS = {"linear": {"elasticity": "linear", "horizontal_displacement": True},
        "neo_hookean": {"elasticity": "neo_hookean"}}


def case_mapping(law, transmission, softness, h_over_a, resolution):
    return {"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": resolution,
            "substrate": {"kind": "elastic", "softness": softness, "h_over_a": h_over_a,
                          "transmission": transmission, **LAWS[law]}}


def solved(mapping):
    """The numbers of one case's solve."""
    result = solve_case(case_from_mapping(mapping))
    return {"status": result.status, "reason": result.reason, "warning": result.warning,
            "wall_time": result.wall_time, "iterations": result.iterations,
            "resolution": result.resolution,
            **{name: result.values.get(name, math.nan) for name in ANGLES},
            **{f"{name}_error": result.values.get(f"{name}_error", math.nan)
               for name in ("theta_L", "theta_S")},
            "max_displacement_gradient": result.values.get("max_displacement_gradient"),
            "max_stretch": result.values.get("max_stretch")}


def main():
    arguments = parser(__doc__)
    arguments.add_argument("--softness", type=float, nargs="+", default=[1.0, 10.0, 100.0])
    arguments.add_argument("--preset", default="default")
    arguments.add_argument("--transmissions", nargs="+", default=["normal", "vectorial"])
    args = arguments.parse_args()
    if args.quick:
        grid = [("normal", 0.3)]
        h_over_a, resolution = 10.0, {"preset": "fast", "extent": 100.0}
    else:
        grid = [(t, s) for t in args.transmissions for s in args.softness]
        h_over_a, resolution = 1000.0, args.preset
    load_before = list(os.getloadavg())
    busy_before = cpu_busy_fraction()
    started = timestamp()
    rows = []
    for transmission, softness in grid:
        row = {"transmission": transmission, "softness": softness, "h_over_a": h_over_a}
        for law in LAWS:
            clock = time.perf_counter()
            row[law] = solved(case_mapping(law, transmission, softness, h_over_a, resolution))
            print(f"{transmission} softness {softness:g} {law}: {row[law]['status']} in "
                  f"{time.perf_counter() - clock:.1f} s", flush=True)
        error = max(row["linear"]["theta_S_error"], row["neo_hookean"]["theta_S_error"],
                    row["linear"]["theta_L_error"], row["neo_hookean"]["theta_L_error"])
        row["departure"] = {name: row["neo_hookean"][name] - row["linear"][name]
                            for name in ANGLES}
        row["departure_over_error"] = {name: abs(value) / error
                                       for name, value in row["departure"].items()}
        rows.append(row)
    busy_after = cpu_busy_fraction()
    record = {"benchmark": "finite_strain", "timestamp": started, "machine": machine(),
              "load_average_at_start": load_before, "busy_fraction_before": busy_before,
              "busy_fraction_after": busy_after, "finished": timestamp(),
              "h_over_a": h_over_a, "resolution": resolution, "cases": rows}
    header = ["transmission", "softness", "law", "status", "wall time (s)", "theta_L",
              "theta_S", "theta_S at corner", "theta_S error", "max |du/dx|",
              "largest stretch"]
    lines = []
    for row in rows:
        for law in LAWS:
            r = row[law]
            lines.append([row["transmission"], f"{row['softness']:g}", law, r["status"],
                          f"{r['wall_time']:.1f}", f"{r['theta_L']:.6f}", f"{r['theta_S']:.6f}",
                          f"{r['theta_S_at_corner']:.6f}", f"{r['theta_S_error']:.2g}",
                          f"{r['max_displacement_gradient']:.3g}",
                          "" if r["max_stretch"] is None else f"{r['max_stretch']:.3g}"])
    departures = [[row["transmission"], f"{row['softness']:g}",
                   *(f"{row['departure'][n]:.3g} ({row['departure_over_error'][n]:.2g})"
                     for n in ANGLES)] for row in rows]
    report = "\n".join([
        "# Finite strain: the neo-Hookean layer against the linear one",
        "",
        machine_line(record) + f" Finished {record['finished']}.",
        *busy_lines(busy_before, busy_after),
        "",
        f"h/a {h_over_a:g}, resolution {resolution}; each case's wall time includes its "
        "error-estimate solves. The linear layer moves its surface by u_x too.",
        "",
        *markdown_table(header, lines),
        "",
        "Departure neo-Hookean minus linear, rad (over the larger error estimate):",
        "",
        *markdown_table(["transmission", "softness", *ANGLES], departures),
        "",
    ])
    write_record(args.output_dir, stem("finite_strain", args.quick), record, report)


if __name__ == "__main__":
    main()
