"""The vectorial half-space's angles under changed numerical cut-offs (a sensitivity study).

    python -m benchmarks.vectorial_soft_end [--quick] [--output-dir DIR]

One case, theta_Y = 1.2, gamma_SV = 1, softness 1e3, vectorial transmission on the
incompressible half-space, solved by continuation from the rigid state with the
cut-offs the pipeline uses and with each cut-off of :data:`CUTOFFS` changed: the DFT
extent (a resolution field) and the depth extent, the near-field extent and the depth
rule (module constants of :mod:`wetsim.physics.elastic`, set for the one solve).  Per
variant: (theta_L, theta_S) on chords of length l from the line and their change from
the pipeline's cut-offs.  The interface extent is max(extent, 2 softness a), so that the
solid (10 times longer on the half-space) reaches past 5 elastic lengths.  Writes
``vectorial_soft_end.json`` and ``.md`` (``--quick``: 'fast' preset, softness 1, one
variant of each kind; ``vectorial_soft_end_quick.*``).
"""

import contextlib
import dataclasses
import math
import os
import time

from benchmarks.harness import (
    machine,
    machine_line,
    markdown_table,
    parser,
    stem,
    timestamp,
    write_record,
)
from wetsim.cases.resolution import PRESETS
from wetsim.numerics.continuation import solve_with_continuation
from wetsim.physics import elastic
from wetsim.physics.elastic import ElasticProblem, contact_angles
from wetsim.physics.transmission import depth_rule

THETA_Y, GAMMA_SV = 1.2, 1.0
CHORDS = (1.0, 3.0, 10.0, 30.0, 100.0)
#: The pipeline's cut-offs (no change), then each variant: (label, module constants of
#: wetsim.physics.elastic, resolution changes).
BASELINE = ("as in the pipeline", {}, {})
CUTOFFS = (
    ("dft_extent 3 a", {}, {"dft_extent": 3.0}),
    ("dft_extent 12 a", {}, {"dft_extent": 12.0}),
    ("depth extent 24 a", {"DEPTH_EXTENT": 24.0}, {}),
    ("depth extent 48 a", {"DEPTH_EXTENT": 48.0}, {}),
    ("near field 100 a", {"NEAR_FIELD_EXTENT": 100.0}, {}),
    ("depth rule 81 nodes", {"DEPTH_RULE": depth_rule(order=4, near_panels=8,
                                                       cut_doublings=6)}, {}),
)
#: The variants of a quick run: one resolution change, one module constant.
QUICK = ("dft_extent 3 a", "depth extent 24 a")


@contextlib.contextmanager
def constants(**values):
    """Set module constants of wetsim.physics.elastic for the block (a sensitivity study only)."""
    saved = {name: getattr(elastic, name) for name in values}
    for name, value in values.items():
        setattr(elastic, name, value)
    try:
        yield
    finally:
        for name, value in saved.items():
            setattr(elastic, name, value)


def resolution_for(softness, preset, **changes):
    """The preset with the interface extent max(extent, 2 softness a), so that the solid
    (10 times longer) reaches past 5 elastic lengths, and the tolerance 1e-11 raised in
    proportion above softness 1e3, where the residual's round-off floor (displacements of
    10^4 a) reaches it."""
    base = PRESETS[preset]
    tolerance = max(base.tolerance, 1e-11 * softness / 1e3)
    return dataclasses.replace(base, extent=max(base.extent, 2.0 * softness),
                               tolerance=tolerance, **changes)


def solve(label, module_constants, changes, softness, preset):
    """The angles on :data:`CHORDS` of one variant."""
    start = time.perf_counter()
    with constants(**module_constants):
        problem = ElasticProblem.wedge(THETA_Y, GAMMA_SV, softness, math.inf,
                                       resolution_for(softness, preset, **changes),
                                       transmission="vectorial")
        solution = solve_with_continuation(problem, softness)
        row = {"variant": label, "converged": bool(solution.converged), "stop": solution.stop,
               "n_solid": problem.n_solid, "n_interface": problem.n_angles}
        if solution.converged:
            row["chords"] = {f"{ell:g}": contact_angles(problem, solution, ell)[:2]
                             for ell in CHORDS}
    row["wall_time_s"] = time.perf_counter() - start
    print(label, row["converged"], f"{row['wall_time_s']:.1f} s", flush=True)
    return row


def cells(row, baseline):
    """(theta_L, theta_S) on each chord and their change from ``baseline``."""
    if not row["converged"]:
        return [row["stop"]] * len(CHORDS)
    out = []
    for ell, (theta_L, theta_S) in row["chords"].items():
        text = f"{theta_L:.4f}, {theta_S:.4f}"
        if row is not baseline and baseline["converged"]:
            base_L, base_S = baseline["chords"][ell]
            text += f" ({theta_L - base_L:+.1e}, {theta_S - base_S:+.1e})"
        out.append(text)
    return out


def report(record):
    rows = record["rows"]
    s = record["settings"]
    lines = ["# Vectorial half-space: the angles under changed cut-offs", "",
             machine_line(record), "",
             f"theta_Y = {THETA_Y:g}, gamma_SV = {GAMMA_SV:g}, softness {s['softness']:g}, "
             f"'{s['preset']}' preset; (theta_L, theta_S) in rad on chords of length l from the "
             "line, in brackets their change from the pipeline's cut-offs.", ""]
    lines += markdown_table(["variant"] + [f"l = {c:g} a" for c in CHORDS] + ["wall (s)"],
                            [[r["variant"], *cells(r, rows[0]), f"{r['wall_time_s']:.0f}"]
                             for r in rows])
    return "\n".join(lines) + "\n"


def main(argv=None):
    args = parser(__doc__).parse_args(argv)
    softness, preset = (1.0, "fast") if args.quick else (1e3, "default")
    variants = [v for v in CUTOFFS if v[0] in QUICK] if args.quick else list(CUTOFFS)
    record = {"benchmark": "vectorial_soft_end", "timestamp": timestamp(),
              "load_average_at_start": list(os.getloadavg()),
              "settings": {"theta_Y": THETA_Y, "gamma_SV": GAMMA_SV, "softness": softness,
                           "preset": preset}}
    record["rows"] = [solve(*variant, softness, preset) for variant in [BASELINE, *variants]]
    record["machine"] = machine()
    text = report(record)
    print(text)
    write_record(args.output_dir, stem("vectorial_soft_end", args.quick), record, text)


if __name__ == "__main__":
    main()
