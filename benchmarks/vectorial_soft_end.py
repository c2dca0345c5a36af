"""The vectorial model's soft end at two scales: the nose at a and the corner beyond (issue 12).

    .venv/bin/python benchmarks/vectorial_soft_end.py [--quick]

On the incompressible half-space (no thickness saturation), vectorial
transmission, for several (theta_Y, gamma_SV) and softness 1e2 to 1e5:

* theta_L, theta_S and the two face tilts on chords of a, 3 a, 10 a, 30 a
  and 100 a from the line, and the local tilts of the faces at those
  distances;
* the nose: the distance beyond which the dry face's local tilt stays
  within 10 % of its value at 30 a (where a corner scale exists);
* the angles on the faces' chords between 5 a and 10 a, and 10 a and 30 a,
  which skip the nose, against the corner balance (C4)-(C5) with the
  measured liquid angle;
* the vertical traction within |x| < X, split into the DFT normal part,
  the depth-integral (vectorial) part and their sum, which is the load
  the elastic half-space carries; against the corner budget (C2) from the
  local tilts at X and the far liquid direction;
* the same at the 'fast' and 'accurate' presets, with every cut-off that
  vectorial cases use changed (DFT extent, depth extent, near-field
  extent, depth rule), and with ``horizontal_displacement``.

The interface extent is max(2000 a, 2 softness a), so that the solid
(10 times longer on the half-space) reaches past 5 elastic lengths
gamma_wet/E (:func:`resolution_for`).  Writes ``results/benchmarks/vectorial_soft_end.json`` and
``vectorial_soft_end.md``.
"""

import argparse
import contextlib
import dataclasses
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_interface import machine, markdown_table  # noqa: E402

from wetsim import corner, coupled, wedge  # noqa: E402
from wetsim.continuation import solve_with_continuation  # noqa: E402
from wetsim.coupled import CoupledProblem, contact_angles  # noqa: E402
from wetsim.resolution import PRESETS  # noqa: E402
from wetsim.transmission import depth_rule  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "results" / "benchmarks"
CHORDS = (1.0, 3.0, 10.0, 30.0, 100.0)
#: Chords of the faces that skip the nose: (from, to) arclengths, a.
SECANTS = ((5.0, 10.0), (10.0, 30.0))
WINDOWS = (3.0, 10.0, 30.0, 100.0)
PAIRS = ((0.96, 1.0), (1.2, 1.0), (0.96, 3.0), (2.0, 1.0))
SOFTNESS = (1e2, 1e3, 1e4, 1e5)
#: Cut-off variants: (label, module constants of wetsim.coupled, resolution changes).
CUTOFFS = (
    ("dft_extent 3 a", {}, {"dft_extent": 3.0}),
    ("dft_extent 12 a", {}, {"dft_extent": 12.0}),
    ("depth extent 24 a", {"DEPTH_EXTENT": 24.0}, {}),
    ("depth extent 48 a", {"DEPTH_EXTENT": 48.0}, {}),
    ("near field 100 a", {"NEAR_FIELD_EXTENT": 100.0}, {}),
    ("depth rule 81 nodes", {"DEPTH_RULE": depth_rule(order=4, near_panels=8,
                                                       cut_doublings=6)}, {}),
)


@contextlib.contextmanager
def constants(**values):
    """Set module constants of wetsim.coupled for the block (a sensitivity study only)."""
    saved = {name: getattr(coupled, name) for name in values}
    for name, value in values.items():
        setattr(coupled, name, value)
    try:
        yield
    finally:
        for name, value in saved.items():
            setattr(coupled, name, value)


def resolution_for(softness, preset="default", **changes):
    """The preset with the interface extent max(2000 a, 2 softness a), so that the solid
    (10 times longer) reaches past 5 elastic lengths, and the tolerance 1e-11 raised in
    proportion above softness 1e3, where the residual's round-off floor (displacements of
    10^4 a) reaches it (a softness-1e4 solve at extent 2e5 a stalled at 1-2e-11)."""
    base = PRESETS[preset]
    tolerance = max(base.tolerance, 1e-11 * softness / 1e3)
    return dataclasses.replace(base, extent=max(base.extent, 2.0 * softness),
                               tolerance=tolerance, **changes)


def measure(problem, solution):
    """Every number of the module docstring for one solved state."""
    z = problem.join(solution.angles, solution.u)
    fields = problem.fields(z)
    P = fields.P
    psi = float(solution.angles[-1])
    normal_part = -fields.sigma[:, None] * problem.normals(P)
    depth_part = problem.vectorial_part(P, fields.F) if fields.F is not None else 0 * P
    gamma_wet, gamma_dry = corner.effective_tensions(problem.theta_Y, problem.gamma_SV,
                                                     problem.transmission)
    row = {"psi": psi, "ridge_height": float(P[problem.c, 1]),
           "max_displacement_gradient": problem.displacement_gradient(solution.u)}
    for ell in CHORDS:
        theta_L, theta_S, theta_SL, theta_SV = contact_angles(problem, solution, ell)
        local_SL, local_SV = corner.face_tilts(problem.x, P, ell)
        row[f"chord_{ell:g}"] = {"theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL,
                                 "theta_SV": theta_SV, "local_SL": local_SL,
                                 "local_SV": local_SV}
    for start, ell in SECANTS:
        theta_L, theta_S, theta_SL, theta_SV = contact_angles(problem, solution, ell, start)
        limit = corner.vectorial_soft_limit(problem.theta_Y, problem.gamma_SV, theta_L=theta_L)
        row[f"secant_{start:g}_{ell:g}"] = {
            "theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL, "theta_SV": theta_SV,
            "limit_theta_S": limit[1], "limit_theta_SL": limit[2], "limit_theta_SV": limit[3]}
    for X in WINDOWS:
        local_SL, local_SV = corner.face_tilts(problem.x, P, X)
        budget = corner.corner_force(psi, local_SL, local_SV, gamma_wet, gamma_dry)
        normal_z = float(corner.window_sum(problem.x, normal_part, X)[1])
        depth_z = float(corner.window_sum(problem.x, depth_part, X)[1])
        row[f"window_{X:g}"] = {"normal_z": normal_z, "depth_z": depth_z,
                                "elastic_z": -(normal_z + depth_z),
                                "budget_z": float(budget[1]), "budget_x": float(budget[0])}
    reference = row["chord_30"]["local_SV"]
    far = problem.x[(problem.x > 0.05) & (problem.x <= 30.0)]
    tilts = np.array([corner.face_tilts(problem.x, P, d)[1] for d in far])
    outside = np.abs(tilts - reference) > 0.1 * abs(reference)
    row["nose_width"] = float(far[np.flatnonzero(outside)[-1] + 1]) if outside.any() else 0.0
    return row


def solve(theta_Y, gamma_SV, softness, resolution, horizontal=False, **module_constants):
    start = time.perf_counter()
    with constants(**module_constants):
        problem = CoupledProblem(theta_Y, gamma_SV, softness, math.inf, resolution,
                                 transmission="vectorial",
                                 horizontal_displacement=horizontal)
        solution = solve_with_continuation(problem, softness)
        row = {"theta_Y": theta_Y, "gamma_SV": gamma_SV, "softness": softness,
               "horizontal_displacement": horizontal, "converged": bool(solution.converged),
               "stop": solution.stop, "softness_reached": solution.softness_reached,
               "n_solid": problem.n_solid, "n_interface": problem.n_angles}
        if solution.converged:
            row.update(measure(problem, solution))
    row["wall_time_s"] = time.perf_counter() - start
    print(json.dumps({k: v for k, v in row.items() if not isinstance(v, dict)}), flush=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one pair, softness 1e3 only")
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    pairs, softness = (PAIRS[:1], (1e3,)) if args.quick else (PAIRS, SOFTNESS)
    started = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    rows = {"soft": [], "presets": [], "cutoffs": [], "horizontal": []}
    for theta_Y, gamma_SV in pairs:
        for s in softness:
            rows["soft"].append(solve(theta_Y, gamma_SV, s, resolution_for(s)))
    if not args.quick:
        for s in (1e3, 1e4):
            for preset in ("fast", "accurate"):
                rows["presets"].append({"preset": preset, **solve(1.2, 1.0, s,
                                                                   resolution_for(s, preset))})
        for label, module_constants, changes in CUTOFFS:
            rows["cutoffs"].append({"variant": label, **solve(
                1.2, 1.0, 1e3, resolution_for(1e3, **changes), **module_constants)})
        for s in (1.0, 3.0, 10.0):
            rows["horizontal"].append(solve(1.2, 1.0, s, resolution_for(s), horizontal=True))
    result = {"started": started,
              "finished": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
              "machine": machine(), "rows": rows}
    (OUT / "vectorial_soft_end.json").write_text(json.dumps(result, indent=1))
    (OUT / "vectorial_soft_end.md").write_text(report(result))


def _nose(row):
    """The nose width, where a corner scale exists: the elastic load within 10 a below
    0.03 gamma (else the faces bend elastically at 10 a and there is no corner)."""
    if not row["converged"]:
        return ""
    if abs(row["window_10"]["elastic_z"]) > 0.03:
        return "no corner"
    return f"{row['nose_width']:.2f}"


def _window(row, X):
    if not row["converged"]:
        return ""
    w = row[f"window_{X:g}"]
    return f"{w['normal_z']:+.3f} / {w['depth_z']:+.3f} / {w['elastic_z']:+.3f}"


def _angles(row, key):
    return "" if key not in row else f"{row[key]['theta_L']:.4f}, {row[key]['theta_S']:.4f}"


def report(result):
    """The markdown summary of ``result``."""
    lines = ["# The vectorial soft end at two scales", "",
             f"Run {result['started']} to {result['finished']}; half-space, default preset "
             "unless said; (theta_L, theta_S) in rad on chords of length l from the line.", ""]
    soft = result["rows"]["soft"]
    header = ["theta_Y", "gamma_SV", "softness"] + [f"l = {c:g} a" for c in CHORDS] + [
        "nose (a)", "wall (s)"]
    lines += markdown_table(header, [
        [f"{r['theta_Y']:g}", f"{r['gamma_SV']:g}", f"{r['softness']:g}"]
        + [_angles(r, f"chord_{c:g}") if r["converged"] else r["stop"] for c in CHORDS]
        + [_nose(r), f"{r['wall_time_s']:.0f}"] for r in soft])
    lines += ["", "## The corner on chords that skip the nose", "",
              "(theta_L, theta_S) on the faces' chords between arclengths 5 a and 10 a, and "
              "10 a and 30 a; against theta_S and the tilts of the corner balance (C4)-(C5) "
              "with that theta_L, and the paper's eq. 8.", ""]
    table = []
    for r in soft:
        if not r["converged"]:
            continue
        paper = wedge.solve(r["theta_Y"], r["gamma_SV"], math.inf, "vectorial")
        cells = [f"{r['theta_Y']:g}", f"{r['gamma_SV']:g}", f"{r['softness']:g}"]
        for start, ell in SECANTS:
            c = r[f"secant_{start:g}_{ell:g}"]
            cells += [f"{c['theta_L']:.4f}, {c['theta_S']:.4f}",
                      f"{c['theta_SL']:.3f}, {c['theta_SV']:.3f}",
                      f"{c['limit_theta_S']:.4f} ({c['limit_theta_SL']:.3f}, "
                      f"{c['limit_theta_SV']:.3f})"]
        table.append(cells + [f"{paper.theta_L:.4f}, {paper.theta_S:.4f}"])
    lines += markdown_table(["theta_Y", "gamma_SV", "softness", "5-10 a", "tilts",
                             "(C4)-(C5): theta_S (tilts)", "10-30 a", "tilts",
                             "(C4)-(C5): theta_S (tilts)", "eq. 8"], table)
    lines += ["", "## Tilts and the corner budget", "",
              "Local tilts (theta_SL, theta_SV) of the faces at X, their ratio against "
              "sqrt(Gamma_wet/Gamma_dry), the corner budget V_z (C2) from those tilts and the "
              "far liquid direction, and the vertical traction within |x| < X: DFT normal "
              "part, depth-integral part, elastic (the bulk's reaction).", ""]
    header = ["theta_Y", "gamma_SV", "softness", "X (a)", "tilts", "ratio / sqrt",
              "V_z budget", "normal", "depth", "elastic"]
    table = []
    for r in soft:
        if not r["converged"]:
            continue
        wet, dry = corner.effective_tensions(r["theta_Y"], r["gamma_SV"], "vectorial")
        for X in WINDOWS:
            c, w = r[f"chord_{X:g}"], r[f"window_{X:g}"]
            local = (c["local_SL"], c["local_SV"])
            ratio = math.tan(local[1]) / math.tan(local[0]) / corner.tilt_ratio(wet, dry)
            table.append([f"{r['theta_Y']:g}", f"{r['gamma_SV']:g}", f"{r['softness']:g}", f"{X:g}",
                          f"{local[0]:.4f}, {local[1]:.4f}", f"{ratio:.3f}",
                          f"{w['budget_z']:+.4f}", f"{w['normal_z']:+.4f}",
                          f"{w['depth_z']:+.4f}", f"{w['elastic_z']:+.4f}"])
    lines += markdown_table(header, table)
    for name, key in (("Presets", "preset"), ("Cut-offs", "variant")):
        lines += ["", f"## {name} (theta_Y = 1.2, gamma_SV = 1)", ""]
        lines += markdown_table([key, "softness"] + [f"l = {c:g} a" for c in CHORDS], [
            [r[key], f"{r['softness']:g}"] + [_angles(r, f"chord_{c:g}") if r["converged"]
                                              else r["stop"] for c in CHORDS]
            for r in result["rows"][key + "s" if key == "preset" else "cutoffs"]])
    lines += ["", "## horizontal_displacement: true (theta_Y = 1.2, gamma_SV = 1)", "",
              "Chords from the line, and the vertical traction within |x| < 3 a and 10 a: "
              "normal / depth-integral / elastic parts.", ""]
    lines += markdown_table(["softness", "max |du/dx|"] + [f"l = {c:g} a" for c in CHORDS]
                            + ["3 a", "10 a"], [
        [f"{r['softness']:g}", f"{r.get('max_displacement_gradient', math.nan):.3g}"]
        + [_angles(r, f"chord_{c:g}") if r["converged"] else r["stop"] for c in CHORDS]
        + [_window(r, X) for X in (3.0, 10.0)]
        for r in result["rows"]["horizontal"]])
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
