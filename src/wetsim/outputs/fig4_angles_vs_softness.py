"""Figure ``fig4_angles_vs_softness``: paper Fig. 4, theta_L and theta_S against softness
gamma/(E a), at two scales.

Left: on chords of ``measure_distance`` (the paper's a); right: the coupled DFT on the
faces' chords from ``corner_distance``/2 to ``corner_distance`` (the corner beyond the
vectorial model's nose, docs/theory.md section 4.4).  Both panels carry the analytic
model and the soft limits: Neumann's angles (normal transmission), the paper's eq. 8 and
the corner balance (C4) with the tilts split by (C5) (vectorial); the right panel also
the theta_S that (C4)-(C5) give with the DFT's own liquid angle at the corner, of the
softest converged vectorial case.  A half-space series (h/a = inf) among finite layers is
drawn with triangles.  The caption measures the ends of the series against the exact
limits (table ``limits``), the coupled DFT against the analytic model (table
``fig4_dft_vs_analytic``) and the two scales against the soft limits.

Reads the datasets of elastic studies (analytic and coupled DFT), no case file; writes
the figure.
"""

import itertools
import math

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from wetsim.outputs import fig4_dft_vs_analytic, limits, style
from wetsim.outputs.common import (
    caption_text,
    config_value,
    converged_sentence,
    elastic_series,
    from_studies,
    has_dft,
    is_rigid,
    number,
    outcomes,
    sentence,
)
from wetsim.physics import corner, wedge

READS_CASE_FILES = False


def softest_corner_cases(datasets):
    """``(selection, case)``: the softest converged case of every coupled DFT softness series
    that records the angles at the corner scale (docs/theory.md section 4.4)."""
    for ds in datasets:
        if "theta_L_at_corner" not in ds:
            continue
        for selection, series in elastic_series(ds):
            converged = np.flatnonzero(series.converged.values == 1)
            if selection["model"] == "dft" and len(converged):
                yield selection, series.isel(softness=converged[-1])


def _darker(color):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (0.55 * r, 0.55 * g, 0.55 * b)


def draw(datasets, cases, paths):
    """The angles of every series against softness, at a (left) and at the corner (right),
    with Young's angles and the soft limits."""
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 6.2), sharey=True, layout="constrained")
    lows, highs = [], []
    thicknesses = {float(h) for ds in datasets for h in ds.h_over_a.values}
    for ds in datasets:
        finite = ds.sel(softness=ds.softness[np.isfinite(ds.softness) & (ds.softness > 0)])
        lows.append(float(finite.softness.min()))
        highs.append(float(finite.softness.max()))
        for selection, varying in style.series(finite, "softness"):
            sub = finite.sel(selection)
            line = style.model_style(selection)
            label = style.series_label(selection, varying)
            if len(thicknesses) > 1 and "h_over_a" not in varying:
                label += f", h/a={float(selection['h_over_a']):.3g}"
            if math.isinf(float(selection["h_over_a"])) and line["marker"] is not None:
                line = {**line, "marker": "^"}
            x = sub.softness.values
            outside = style.outside_linear_elasticity(sub)
            suffixes = {"dft": ("", "_at_corner"), "analytic": ("", "")}.get(
                selection["model"], ("",))
            for ax, suffix in zip(axes, suffixes):
                if "theta_L" + suffix not in sub:
                    continue
                style.plot_series(ax, x, sub["theta_L" + suffix].values, sub.converged.values,
                                  line, r"$\theta_L$ " + label, outside)
                style.plot_series(ax, x, sub["theta_S" + suffix].values, sub.converged.values,
                                  {**line, "color": _darker(line["color"])},
                                  r"$\theta_S$ " + label, outside)
    pairs = {(float(t), float(g)) for ds in datasets
             for t, g in itertools.product(ds.theta_Y.values, ds.gamma_SV.values)}
    for ax in axes:
        for theta_Y, gamma_SV in sorted(pairs):
            _soft_limit_lines(ax, theta_Y, gamma_SV, min(lows), max(highs))
        ax.set_xscale("log")
        ax.set_xlabel(r"softness $\gamma/(E a)$")
    for theta_Y, gamma_SV, theta_L in _softest_corner_liquid_angles(datasets):
        theta_S = corner.vectorial_soft_limit(theta_Y, gamma_SV, theta_L=theta_L)[1]
        axes[1].axhline(theta_S, color="C3", lw=0.8, ls="--")
        axes[1].annotate(r"(C4, C5) with the DFT's $\theta_L$", (max(highs), theta_S),
                         ha="right", va="bottom", fontsize=7, color="C3")
    axes[0].set_ylabel("angle (rad)")
    axes[0].set_title(r"at the scale $a$ (chords of measure_distance)", fontsize=9)
    corner_distance = sorted({float(v) for ds in datasets if "corner_distance" in ds
                              for v in np.ravel(ds.corner_distance.values) if np.isfinite(v)})
    distance = ", ".join(f"{d / 2:g} to {d:g}" for d in corner_distance) or "-"
    axes[1].set_title(rf"at the corner scale (DFT: chords from {distance} $a$)", fontsize=9)
    fig.suptitle(r"Contact angles from Young ($\gamma/Ea \to 0$) to the soft limit "
                 r"($\gamma/Ea \to \infty$)", fontsize=10)
    handles, labels = axes[0].get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    for handle, label in zip(*axes[1].get_legend_handles_labels()):
        seen.setdefault(label, handle)
    fig.legend(seen.values(), seen.keys(), fontsize=6, ncols=3, loc="outside lower center")
    style.save(fig, paths)


def _softest_corner_liquid_angles(datasets):
    """``(theta_Y, gamma_SV, theta_L_at_corner)`` of the softest converged vectorial DFT case
    of each (theta_Y, gamma_SV), preferring the half-space (no layer saturation)."""
    best = {}
    for selection, case in softest_corner_cases(datasets):
        if selection["transmission"] != "vectorial":
            continue
        key = (float(selection["theta_Y"]), float(selection["gamma_SV"]))
        rank = (math.isinf(float(selection["h_over_a"])), float(case.softness))
        if key not in best or rank > best[key][0]:
            best[key] = (rank, float(case.theta_L_at_corner))
    return [(*key, value[1]) for key, value in sorted(best.items())]


def _soft_limit_lines(ax, theta_Y, gamma_SV, low, high):
    """Young's angles, and the soft limits: Neumann (normal), eq. 8 and the corner balance
    with the split tilts and eq. 3 at the corner (vectorial), as thin horizontal lines."""
    ax.axhline(theta_Y, color="0.6", lw=0.8, ls=":")
    ax.axhline(math.pi, color="0.6", lw=0.8, ls=":")
    ax.annotate("Young", (low, theta_Y), va="bottom", fontsize=7, color="0.4")
    lines = []
    try:
        lines.append(("Neumann", wedge.neumann_angles(theta_Y, gamma_SV), "C0", ":", "bottom"))
    except ValueError:
        pass
    paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
    lines.append(("eq. 8", (paper.theta_L, paper.theta_S), "C3", ":", "top"))
    lines.append(("(C4, C5), eq. 3", corner.vectorial_soft_limit(theta_Y, gamma_SV)[:2],
                  "C3", "-.", "bottom"))
    for name, angles, color, ls, va in lines:
        for value in angles:
            ax.axhline(value, color=color, lw=0.8, ls=ls)
        ax.annotate(name, (high, angles[0]), ha="right", va=va, fontsize=7, color=color)


def scales_sentence(datasets):
    """The DFT angles at a and at the corner at the softest converged case of each series,
    against the soft limits of docs/theory.md section 4.4."""
    parts = []
    for selection, case in softest_corner_cases(datasets):
        transmission = str(selection["transmission"])
        theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
        if transmission == "vectorial":
            paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
            limit = corner.vectorial_soft_limit(theta_Y, gamma_SV)
            against = (f"eq. 8 gives ({number(paper.theta_L)}, {number(paper.theta_S)}), "
                       f"the corner balance ({number(limit[0])}, {number(limit[1])})")
        else:
            neumann = wedge.neumann_angles(theta_Y, gamma_SV)
            against = f"Neumann ({number(neumann[0])}, {number(neumann[1])})"
        distance = float(case.corner_distance)
        parts.append(
            f"{transmission}, theta_Y = {config_value(theta_Y)}, h/a = "
            f"{config_value(float(selection['h_over_a']))}, softness "
            f"{config_value(float(case.softness))}: (theta_L, theta_S) = "
            f"({number(float(case.theta_L))}, {number(float(case.theta_S))}) at a, "
            f"({number(float(case.theta_L_at_corner))}, "
            f"{number(float(case.theta_S_at_corner))}) at the corner "
            f"({config_value(distance / 2)}-{config_value(distance)} a); {against}")
    if not parts:
        return "No converged coupled case to compare the two scales."
    return "At the softest converged case of each series: " + sentence(parts)


def figure_caption(datasets):
    """What the figure shows, how the cases ended, the limits, the model and the scales."""
    elastic = [ds for ds in datasets if not is_rigid(ds)]
    coupled = [ds for ds in elastic if has_dft(ds)]
    paragraphs = [
        "Reproduces paper Fig. 4: theta_L and theta_S (darker) against the softness "
        "gamma/(E a), from Young's law (stiff) to the soft limit; lines: the analytic model "
        "(eqs. 3-8 closed by eq. 4), symbols: the coupled DFT-elasticity numerics. Left: "
        "the angles on chords of ``measure_distance`` (the paper's a); right: the DFT "
        "angles on the faces' chords from ``corner_distance``/2 to ``corner_distance``, "
        "the corner beyond the solid's nose "
        "(docs/theory.md section 4.4). Thin lines: Young's angles, Neumann's (the normal "
        "model's soft limit), the paper's eq. 8 and the corner balance (C4) with the tilts "
        "split as (C5) and eq. 3 at the corner (the vectorial model's). The corner scale "
        "exists where the nose (about a) is small against the elastic length gamma/E, that "
        "is at softness well above 10. " + from_studies(datasets),
        converged_sentence(outcomes(datasets)),
        limits.limits_sentence(limits.table(elastic)[1])]
    if coupled:
        paragraphs.append(fig4_dft_vs_analytic.analytic_sentence(
            fig4_dft_vs_analytic.table(coupled)[1]))
        paragraphs.append(scales_sentence(coupled))
    return caption_text(paragraphs)
