"""Table ``vectorial_soft_end``: the vectorial model's soft end at its two scales, the nose
at a and the corner beyond, against the closures of the corner (docs/theory.md 4.4).

For every vectorial DFT case on the half-space:

* the angles at a (chords from the line, ``theta_L``, ``theta_S``) and at the corner
  (the faces' chords that skip the nose, ``theta_*_at_corner``), with their error
  estimates;
* the paper's closure, eq. 8 with eq. 3 and equal tilts (W7), ``*_eq8``;
* the corner balance (C4) with the split (C5) and eq. 3 at the corner,
  ``*_c45_eq3``;
* (C4)-(C5) with the DFT's own liquid angle at the corner, ``*_c45_dft``, and the
  distance of the DFT's corner from it, ``delta_theta_S_corner`` and
  ``delta_tilt_corner`` (the larger of the two faces).

Reads the datasets of elastic studies (their vectorial DFT cases on the half-space);
writes one row per case, and the figure of both angles at both scales against the
softness with the closures.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

from wetsim.cases.status import LINEAR_ELASTICITY_LIMIT
from wetsim.outputs import style
from wetsim.outputs.common import (
    caption_text,
    converged_sentence,
    count,
    elastic_series,
    from_studies,
    number,
    outcomes,
    row_label,
    sentence,
    study_names,
)
from wetsim.physics import corner, wedge

READS_CASE_FILES = False

COLUMNS = ("theta_Y", "gamma_SV", "softness", "converged",
           "theta_L", "theta_S", "theta_L_error", "theta_S_error",
           "theta_L_at_corner", "theta_S_at_corner", "theta_L_at_corner_error",
           "theta_S_at_corner_error", "theta_SL_at_corner", "theta_SV_at_corner",
           "theta_L_eq8", "theta_S_eq8", "theta_L_c45_eq3", "theta_S_c45_eq3",
           "theta_S_c45_dft", "theta_SL_c45_dft", "theta_SV_c45_dft",
           "delta_theta_S_corner", "delta_tilt_corner", "ridge_height",
           "max_displacement_gradient", "wall_time")
#: Values of a case read from its dataset.
CASE_VALUES = ("theta_L", "theta_S", "theta_L_error", "theta_S_error", "theta_L_at_corner",
               "theta_S_at_corner", "theta_L_at_corner_error", "theta_S_at_corner_error",
               "theta_SL_at_corner", "theta_SV_at_corner", "ridge_height",
               "max_displacement_gradient", "wall_time")


def closures(theta_Y, gamma_SV):
    """The soft limit of the paper (eq. 8, equal tilts) and of (C4)-(C5) with eq. 3 at the
    corner: ``{column: value}``."""
    paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
    theta_L, theta_S, _, _ = corner.vectorial_soft_limit(theta_Y, gamma_SV)
    return dict(theta_L_eq8=paper.theta_L, theta_S_eq8=paper.theta_S,
                theta_L_c45_eq3=theta_L, theta_S_c45_eq3=theta_S)


def corner_balance(theta_Y, gamma_SV, case):
    """(C4)-(C5) at the DFT's liquid angle at the corner, and the DFT's distance from it."""
    _, theta_S, theta_SL, theta_SV = corner.vectorial_soft_limit(
        theta_Y, gamma_SV, theta_L=case["theta_L_at_corner"])
    return dict(theta_S_c45_dft=theta_S, theta_SL_c45_dft=theta_SL, theta_SV_c45_dft=theta_SV,
                delta_theta_S_corner=case["theta_S_at_corner"] - theta_S,
                delta_tilt_corner=max(abs(case["theta_SL_at_corner"] - theta_SL),
                                      abs(case["theta_SV_at_corner"] - theta_SV)))


def table(datasets):
    """One row per vectorial DFT case on the half-space: its angles at both scales and the
    closures."""
    rows = []
    for ds in datasets:
        for selection, series in elastic_series(ds.sel(model=["dft"])):
            if selection["transmission"] != "vectorial" or math.isfinite(
                    float(selection["h_over_a"])):
                continue
            theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
            limits = closures(theta_Y, gamma_SV)
            for i, s in enumerate(series.softness.values):
                point = series.isel(softness=i)
                case = {name: float(point[name]) for name in CASE_VALUES}
                row = dict(theta_Y=theta_Y, gamma_SV=gamma_SV, softness=float(s),
                           converged=int(point.converged), **case, **limits)
                if row["converged"]:
                    row.update(corner_balance(theta_Y, gamma_SV, case))
                else:
                    row.update(dict.fromkeys(("theta_S_c45_dft", "theta_SL_c45_dft",
                                              "theta_SV_c45_dft", "delta_theta_S_corner",
                                              "delta_tilt_corner"), math.nan))
                rows.append(row)
    return COLUMNS, rows


def balance_sentence(rows):
    """How closely the DFT's corner follows (C4)-(C5), and the paper's eq. 8 the DFT, at
    each softness (rows of :func:`table`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No vectorial DFT case on the half-space converged."
    parts = []
    for s in sorted({r["softness"] for r in ok}):
        mine = [r for r in ok if r["softness"] == s]
        parts.append(
            f"at softness {number(s)} ({count(len(mine), 'case')}) the DFT's corner is "
            f"(C4)-(C5) at its own liquid angle within "
            f"{number(max(abs(r['delta_theta_S_corner']) for r in mine))} rad on theta_S and "
            f"{number(max(r['delta_tilt_corner'] for r in mine))} rad on the tilts (error "
            f"estimate up to {number(max(r['theta_S_at_corner_error'] for r in mine))}); "
            f"eq. 8 differs from the DFT by up to "
            f"{number(max(abs(r['theta_S_eq8'] - r['theta_S_at_corner']) for r in mine))} "
            f"rad on theta_S at the corner and "
            f"{number(max(abs(r['theta_L_eq8'] - r['theta_L']) for r in mine))} rad on "
            f"theta_L at a")
    text = sentence(parts)
    return text[0].upper() + text[1:]


def table_caption(table, studies):
    """What the two scales are, how the cases ended and how the closures compare."""
    rows = table[1]
    return caption_text([
        f"The vectorial model's soft end on the half-space at two scales (docs/theory.md 4.4), "
        f"from {study_names(studies)}: the angles at a (chords from the line) and at the "
        f"corner (the faces' chords that skip the nose), against the paper's eq. 8 "
        f"(``*_eq8``), the corner balance (C4) with the split of the tilts (C5) and eq. 3 at "
        f"the corner (``*_c45_eq3``), and (C4)-(C5) at the DFT's own liquid angle "
        f"(``*_c45_dft``).",
        converged_sentence([(row_label({**r, "model": "dft", "transmission": "vectorial",
                                        "h_over_a": math.inf}),
                             "converged" if r["converged"] else "not converged")
                            for r in rows]),
        balance_sentence(rows)])


def draw(datasets, cases, paths):
    """theta_L and theta_S at a and at the corner against the softness, one colour per
    (theta_Y, gamma_SV), with eq. 8 (dotted), (C4)-(C5) with eq. 3 (dash-dotted) and
    (C4)-(C5) at the DFT's liquid angle (plus signs, theta_S)."""
    rows = table(datasets)[1]
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 4.8), layout="constrained")
    pairs = sorted({(r["theta_Y"], r["gamma_SV"]) for r in rows})
    legend = []
    for index, pair in enumerate(pairs):
        color = f"C{index % 10}"
        mine = sorted((r for r in rows if (r["theta_Y"], r["gamma_SV"]) == pair),
                      key=lambda r: r["softness"])
        softness = np.array([r["softness"] for r in mine])
        converged = np.array([r["converged"] for r in mine])
        outside = np.array([r["max_displacement_gradient"] > LINEAR_ELASTICITY_LIMIT
                            for r in mine])
        for ax, angle in zip(axes, ("theta_L", "theta_S")):
            for suffix, marker in (("", "o"), ("_at_corner", "s")):
                values = np.array([r[angle + suffix] for r in mine])
                style.plot_series(ax, softness, values, converged,
                                  dict(color=color, ls="-", marker=marker), "_", outside)
            for column, ls in (("eq8", ":"), ("c45_eq3", "-.")):
                ax.axhline(mine[0][f"{angle}_{column}"], color=color, lw=0.8, ls=ls)
        balance = np.array([r["theta_S_c45_dft"] for r in mine])
        ok = np.isfinite(balance)
        axes[1].plot(softness[ok], balance[ok], "+", color=color, ms=9)
        legend.append(plt.Line2D([], [], color=color, lw=6,
                                 label=rf"$\theta_Y$ = {pair[0]:g}, $\gamma_{{SV}}$ = {pair[1]:g}"))
    legend += [plt.Line2D([], [], color="0.3", ls="none", marker=marker, label=label)
               for marker, label in (("o", "DFT at a"), ("s", "DFT at the corner"),
                                     ("+", "(C4)-(C5) at the DFT's liquid angle"))]
    legend += [plt.Line2D([], [], color="0.3", ls=ls, lw=0.8, label=label)
               for ls, label in ((":", "eq. 8 (paper)"), ("-.", "(C4)-(C5) with eq. 3"))]
    legend.append(plt.Line2D([], [], color="0.3", ls="none", marker="o", mfc="white",
                             label="hollow: |du/dx| > 1"))
    if not all(r["converged"] for r in rows):
        legend.append(plt.Line2D([], [], color="0.5", ls="none", marker="x",
                                 label="not converged (at the foot)"))
    for ax, label in zip(axes, (r"$\theta_L$ (rad)", r"$\theta_S$ (rad)")):
        ax.set_xscale("log")
        ax.set_xlabel(r"$\gamma/(E a)$")
        ax.set_ylabel(label)
    axes[0].set_title("liquid angle", fontsize=9)
    axes[1].set_title("solid angle", fontsize=9)
    fig.legend(handles=legend, fontsize=7, ncols=4, loc="outside lower center")
    style.save(fig, paths)


def figure_caption(datasets):
    """What the figure shows, how the cases ended and how the closures compare."""
    return caption_text([
        "The vectorial model's soft end on the half-space at two scales (docs/theory.md "
        "4.4): theta_L (left) and theta_S (right) at a (chords from the line, circles) and "
        "at the corner (the faces' chords that skip the nose, squares) against gamma/(E a), "
        "with the paper's eq. 8 (dotted), the corner balance (C4)-(C5) with eq. 3 at the "
        "corner (dash-dotted) and (C4)-(C5) at the DFT's own liquid angle at the corner "
        "(plus signs). Hollow symbols: outside linear elasticity (largest |du/dx| above 1). "
        + from_studies(datasets),
        converged_sentence(outcomes(datasets)),
        balance_sentence(table(datasets)[1])])
