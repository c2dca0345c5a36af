"""What accuracy costs in time (rule accuracy_cost; docs/theory.md section 7.4): the table
``accuracy_cost`` of every rung of the convergence ladders, the table
``accuracy_presets`` of the presets they propose, and the figure ``accuracy_cost``.

Each representative case of the ``convergence`` section is solved on a ladder of values
of one resolution knob, the others at the ``default`` preset
(:func:`wetsim.studies.grid.expand_convergence`); each knob's reference is the
Richardson extrapolation of its ladder (:func:`wetsim.studies.accuracy.extrapolate`).
The case's reference is the extrapolation of ``refinement``, which moves the four spacing
knobs at once, corrected by the other knobs' (``f_ref,refinement + sum_k (f_ref,k -
f_default)`` over extent, dft_extent and tolerance, whose errors add to first order): the
spacing knobs' errors do not add (the solid's spacing near the line is set by both its
spacing and its grading ratio, docs/theory.md (M6)), and their own ladders say what each
costs.  Without a refinement ladder the spacing knobs' extrapolations are summed instead.
On a flat rigid solid the reference of theta_L is exact: Young's angle.  Each
rung's ``error`` is its distance to that reference; its cost is the solve's wall time
(``seconds``, error-estimate solves included), beside the whole job's wall time and peak
memory recorded by Snakemake (``job_seconds``, ``max_rss_MB``: they add the seconds of
Python and numba start-up that no resolution changes).  The Pareto front and the
proposed presets use ``seconds``.

Reads the case files of the rungs and Snakemake's benchmark of each rung's job (not study
datasets, so it is no figure or table of the config); writes the two tables
(:func:`accuracy_table`, :func:`propose_presets`), the figure (:func:`draw_ladders`) and
the captions of all three.
"""

import itertools
import json
import math

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from wetsim.cases.resolution import KNOBS
from wetsim.outputs import style
from wetsim.outputs.common import caption_text, converged_sentence, count, number, sentence
from wetsim.studies.accuracy import (
    OTHER_KNOBS,
    SPACING_KNOBS,
    case_reference,
    extrapolate,
    ladder_step,
    pareto_front,
)

#: Quantities measured, and the case variable of each one's Richardson estimate.
ESTIMATES = {"theta_L": "theta_L_error", "theta_S": "theta_S_error",
             "ridge_height": "ridge_height_error"}

COLUMNS = ("label", "kind", "theta_Y", "substrate_angle", "softness", "h_over_a", "knob", "value",
           "status", "theta_L", "theta_S", "ridge_height",
           "reference_theta_L", "reference_theta_S", "reference_ridge_height",
           "error_theta_L", "error_theta_S", "error_ridge_height", "knob_error_theta_L",
           "order_theta_L", "order_theta_S", "order_ridge_height",
           "theta_L_error", "theta_S_error", "estimate_over_error_theta_L",
           "estimate_over_error_theta_S", "n_nodes", "seconds", "job_seconds", "max_rss_MB",
           "pareto", *KNOBS)

PRESET_COLUMNS = ("target_error", "reachable", "predicted_error", *SPACING_KNOBS, *OTHER_KNOBS,
                  "predicted_seconds_rigid", "predicted_seconds_normal",
                  "predicted_seconds_vectorial")

#: The colour of each knob's ladder in the figure.
KNOB_COLORS = {"refinement": "k", "spacing_at_line": "C0", "growth_ratio": "C1", "extent": "C2",
               "solid_growth_ratio": "C3", "dft_extent": "C4", "tolerance": "C5",
               "solid_spacing_at_line": "C6"}


def accuracy_table(rungs, cases, costs):
    """Rows of the accuracy-cost table.

    ``rungs``: dicts with label, kind, knob, value, case_id; ``cases``:
    case_id -> opened case dataset; ``costs``: case_id -> (job seconds, max_rss_MB).
    Rungs that did not converge stay in the table (with their status) but
    out of the extrapolations.
    """
    rows = []
    for label in dict.fromkeys(r["label"] for r in rungs):
        mine = [r for r in rungs if r["label"] == label]
        values = {r["case_id"]: {q: _scalar(cases[r["case_id"]], q) for q in ESTIMATES}
                  for r in mine}
        default = next(r["case_id"] for r in mine if r["knob"] == "preset"
                       and r["value"] == "default")
        knob_refs, knob_orders = {}, {}
        for knob in dict.fromkeys(r["knob"] for r in mine if r["knob"] != "preset"):
            ladder = [r for r in mine if r["knob"] == knob
                      and math.isfinite(values[r["case_id"]]["theta_L"])]
            steps = [ladder_step(knob, r["value"]) for r in ladder]
            limits = {q: extrapolate(steps, [values[r["case_id"]][q] for r in ladder])
                      for q in ESTIMATES}
            knob_refs[knob] = {q: limit for q, (limit, _) in limits.items()}
            knob_orders[knob] = {q: order for q, (_, order) in limits.items()}
        reference = {q: case_reference({k: refs[q] for k, refs in knob_refs.items()},
                                       values[default][q]) for q in ESTIMATES}
        first = cases[mine[0]["case_id"]]
        if _scalar(first, "softness") == 0 and _scalar(first, "substrate_angle") == math.pi:
            reference["theta_L"] = _scalar(first, "theta_Y")   # Young's law, exact when flat
        for r in mine:
            ds = cases[r["case_id"]]
            v = values[r["case_id"]]
            errors = {q: abs(v[q] - reference[q]) for q in ESTIMATES}
            job_seconds, rss = costs[r["case_id"]]
            estimates = {q: _scalar(ds, ESTIMATES[q]) for q in ("theta_L", "theta_S")}
            resolution = _resolution(ds)
            rows.append(dict(
                label=label, kind=r["kind"],
                **{name: float(ds[name].values[0]) for name in ("theta_Y", "substrate_angle",
                                                                 "softness", "h_over_a")},
                knob=r["knob"], value=r["value"],
                status=str(ds.attrs.get("status", "converged")), **v,
                **{f"reference_{q}": reference[q] for q in ESTIMATES},
                **{f"error_{q}": errors[q] for q in ESTIMATES},
                knob_error_theta_L=(abs(v["theta_L"] - knob_refs[r["knob"]]["theta_L"])
                                    if r["knob"] in knob_refs else math.nan),
                **{f"order_{q}": knob_orders.get(r["knob"], {}).get(q, math.nan)
                   for q in ESTIMATES},
                **{f"{q}_error": estimates[q] for q in estimates},
                **{f"estimate_over_error_{q}": _ratio(estimates[q], errors[q])
                   for q in estimates},
                n_nodes=_scalar(ds, "n_nodes"), seconds=_scalar(ds, "wall_time"),
                job_seconds=job_seconds, max_rss_MB=rss,
                **{k: resolution[k] for k in KNOBS}))
        mine_rows = rows[-len(mine):]
        front = pareto_front([row["seconds"] for row in mine_rows],
                             [row["error_theta_L"] for row in mine_rows])
        for row, on_front in zip(mine_rows, front):
            row["pareto"] = int(on_front)
    return COLUMNS, rows


def _scalar(ds, name):
    return float(ds[name].values.ravel()[0]) if name in ds else math.nan


def _ratio(estimate, error):
    return estimate / error if error > 0 and math.isfinite(estimate) else math.nan


def _resolution(ds):
    return json.loads(ds.attrs["case"])["resolution"]


def propose_presets(rows, targets):
    """The cheapest combination of ladder values whose predicted error meets each target.

    For every representative case the error of a combination is predicted
    as the sum of each knob's own error at its value (``knob_error`` in the
    ladders: errors add up to first order) and its cost as the default
    case's time times each knob's relative cost at its value.  The
    combination must meet the target on every case; among those, the one
    with the least total predicted time wins.  A target no combination of
    ladder values meets gets the most accurate one (``reachable = 0``).
    ``targets``: preset name -> error of theta_L (rad).
    """
    labels = list(dict.fromkeys(row["label"] for row in rows))
    default = {label: next(row for row in rows if row["label"] == label
                           and row["knob"] == "preset" and row["value"] == "default")
               for label in labels}
    knobs = [k for k in (*SPACING_KNOBS, *OTHER_KNOBS) if any(row["knob"] == k for row in rows)]
    ladders = {k: sorted({row["value"] for row in rows if row["knob"] == k}) for k in knobs}
    # per case and knob: value -> (own error, time relative to default)
    effect = {label: {k: {row["value"]: (row["knob_error_theta_L"],
                                         row["seconds"] / default[label]["seconds"])
                          for row in rows if row["label"] == label and row["knob"] == k}
                      for k in knobs} for label in labels}
    candidates = []
    for values in itertools.product(*(ladders[k] for k in knobs)):
        errors, seconds = [], {}
        for label in labels:
            error, cost = 0.0, default[label]["seconds"]
            for k, v in zip(knobs, values):
                if v in effect[label][k]:          # a knob the case has (rigid: no solid)
                    own, relative = effect[label][k][v]
                    error += own
                    cost *= relative
            errors.append(error)         # NaN where a rung failed: never a candidate
            kind = default[label]["kind"]
            seconds[kind] = seconds.get(kind, 0.0) + cost
        if all(math.isfinite(e) for e in errors):
            candidates.append((max(errors), sum(seconds.values()), values, seconds))
    proposals = []
    for name, target in targets.items():
        meeting = [c for c in candidates if c[0] <= target]
        error, _, values, seconds = (min(meeting, key=lambda c: c[1]) if meeting
                                     else min(candidates, key=lambda c: c[0]))
        cases = {kind: sum(1 for label in labels if default[label]["kind"] == kind)
                 for kind in seconds}
        proposals.append(dict(
            target_error=target, reachable=int(bool(meeting)), predicted_error=error,
            **{k: (dict(zip(knobs, values))[k] if k in knobs else math.nan)
               for k in (*SPACING_KNOBS, *OTHER_KNOBS)},
            **{f"predicted_seconds_{kind}": seconds.get(kind, math.nan) / cases.get(kind, 1)
               for kind in ("rigid", "normal", "vectorial")}))
    return PRESET_COLUMNS, proposals


def draw_ladders(table, paths):
    """Error of theta_L against the wall time of the case, one panel per representative case:
    one curve per resolution knob (its ladder), the presets labelled, the Pareto front grey.

    ``table``: the ``(columns, rows)`` of :func:`accuracy_table`.
    """
    rows = table[1]
    labels = list(dict.fromkeys(row["label"] for row in rows))
    ncols = min(4, len(labels))
    nrows = math.ceil(len(labels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 2.9 * nrows),
                             layout="constrained", squeeze=False)
    for ax, label in zip(axes.ravel(), labels):
        mine = [row for row in rows if row["label"] == label]
        for knob, color in KNOB_COLORS.items():
            ladder = [row for row in mine if row["knob"] == knob]
            if ladder:
                ax.plot([row["seconds"] for row in ladder],
                        [max(row["error_theta_L"], 1e-12) for row in ladder], "-o", ms=3,
                        color=color, lw=1, label=knob)
        front = sorted((row["seconds"], max(row["error_theta_L"], 1e-12)) for row in mine
                       if row["pareto"])
        if front:
            ax.step(*zip(*front), where="post", color="0.6", lw=3, alpha=0.5, zorder=0,
                    label="Pareto front")
        for row in mine:
            if row["knob"] == "preset":
                point = (row["seconds"], max(row["error_theta_L"], 1e-12))
                ax.plot(*point, "*", color="k", ms=9)
                ax.annotate(row["value"], point, xytext=(4, 4), textcoords="offset points",
                            fontsize=7)
            if row["status"] != "converged":
                ax.plot(row["seconds"], ax.get_ylim()[0], "x", color="0.5")
        refinement = next((row for row in mine if row["knob"] == "refinement"), None)
        if refinement is not None:
            ax.annotate(r"order of $\theta_L$ under refinement: "
                        + _order_text(refinement["order_theta_L"]),
                        (0.03, 0.03), xycoords="axes fraction", fontsize=6)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_title(label, fontsize=8)
        ax.set_xlabel("wall time of the solve (s)", fontsize=7)
        ax.set_ylabel(r"error of $\theta_L$ (rad)", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in axes.ravel()[len(labels):]:
        ax.set_visible(False)
    axes.ravel()[len(labels) - 1].legend(fontsize=5)   # the last case has every knob
    fig.suptitle("What accuracy costs in time: each resolution knob's ladder (others at default)",
                 fontsize=9)
    style.save(fig, paths)


def _order_text(order):
    """An observed order, or what a ladder whose changes differ in sign has instead."""
    return number(order) if math.isfinite(order) else "none (changes of either sign)"


def orders_sentence(rows):
    """The observed order of theta_L, theta_S and the ridge under refinement, per
    representative case of an elastic solid (rows of :func:`accuracy_table`)."""
    parts = []
    for label in dict.fromkeys(r["label"] for r in rows):
        row = next((r for r in rows if r["label"] == label and r["knob"] == "refinement"),
                   None)
        if row is not None and row["kind"] in ("normal", "vectorial"):
            parts.append(f"{label} " + ", ".join(_order_text(row[f"order_{q}"])
                                                  for q in ESTIMATES))
    if not parts:
        return ""
    return ("Observed order under refinement (the last three rungs) of theta_L, theta_S "
            "and the ridge height: " + sentence(parts))


def accuracy_sentence(rows):
    """The accuracy-cost ladders: how many rungs converged, the presets' worst errors, and
    how well the Richardson estimate predicts the error (rows of :func:`accuracy_table`)."""
    sentences = [converged_sentence([(f"{r['label']}, {r['knob']} = {r['value']}", r["status"])
                                     for r in rows], "rung")]
    labels = list(dict.fromkeys(r["label"] for r in rows))
    presets = []
    for preset in dict.fromkeys(r["value"] for r in rows if r["knob"] == "preset"):
        mine = [r for r in rows if r["knob"] == "preset" and r["value"] == preset
                and r["status"] == "converged"]
        if mine:
            worst = max(mine, key=lambda r: r["error_theta_L"])
            presets.append(f"{preset} {number(worst['error_theta_L'])} rad ({worst['label']}, "
                           f"{number(worst['seconds'])} s)")
    if presets:
        sentences.append(f"Error of theta_L of each preset, worst over the "
                         f"{count(len(labels), 'representative case')}: " + sentence(presets))
    within = []
    for name in ("theta_L", "theta_S"):
        ratios = [r[f"estimate_over_error_{name}"] for r in rows if r["status"] == "converged"
                  and np.isfinite(r[f"estimate_over_error_{name}"])]
        if ratios:
            within.append(f"{name}_error on {sum(1 / 3 <= q <= 3 for q in ratios)} of "
                          f"{len(ratios)} rungs")
    sentences.append("The error estimate is within a factor 3 of the error: "
                     + sentence(within))
    sentences.append(orders_sentence(rows))
    return " ".join(part for part in sentences if part)


def presets_sentence(rows):
    """What the proposed presets are predicted to reach (rows of :func:`propose_presets`)."""
    parts = []
    for r in rows:
        seconds = [f"{kind} {number(r[f'predicted_seconds_{kind}'])} s"
                   for kind in ("rigid", "normal", "vectorial")
                   if np.isfinite(r[f"predicted_seconds_{kind}"])]
        parts.append(f"target {number(r['target_error'])} rad: predicted error "
                     f"{number(r['predicted_error'])} rad, "
                     f"{'met' if r['reachable'] else 'not met by any combination'} "
                     f"({', '.join(seconds)} per case)")
    return sentence(parts)


def ladders_caption(rows):
    """Caption of the figure (rows of :func:`accuracy_table`)."""
    return caption_text([
        "What accuracy costs in time (no paper figure): for each representative case of the "
        "``convergence`` section, the error of theta_L against the wall time of the solve "
        "along each resolution knob's ladder (the other knobs at the default preset); stars: "
        "the presets; grey: the Pareto front. The reference is Young's angle on a flat solid, "
        "else the ladders' Richardson extrapolation (docs/theory.md section 7.4).",
        accuracy_sentence(rows)])


def accuracy_table_caption(table):
    """Caption of :func:`accuracy_table`."""
    return caption_text([
        "Every rung of the accuracy-cost ladders (``convergence`` section): its angles, their "
        "errors against the reference (Young's angle on a flat solid, else the ladders' "
        "extrapolation), the Richardson estimates, the solve's wall time (``seconds``) and the "
        "job's time and peak memory recorded by Snakemake.",
        accuracy_sentence(table[1])])


def presets_caption(table):
    """Caption of :func:`propose_presets`."""
    return caption_text([
        "The presets the ladders propose: for each target error of theta_L, the cheapest "
        "combination of ladder values predicted to meet it on every representative case "
        "(each knob's own error added, its relative cost multiplied).",
        presets_sentence(table[1])])
