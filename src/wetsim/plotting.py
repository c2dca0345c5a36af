"""The paper's figures, drawn from study datasets.

Each figure function takes the study dataset and the output paths.  Only
converged cases are drawn as results; a case that did not converge is shown
as a grey cross labelled so, never as a result.
"""

import itertools
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from wetsim import wedge  # noqa: E402

STYLE = {  # (model, transmission) -> line / marker style
    ("analytic", "none"): dict(color="k", ls="-", marker=None),
    ("analytic", "normal"): dict(color="C0", ls="-", marker=None),
    ("analytic", "vectorial"): dict(color="C3", ls="--", marker=None),
    ("dft", "none"): dict(color="C1", ls="none", marker="D"),
}
LABELS = {("analytic", "none"): "eq. 3", ("dft", "none"): "DFT, rigid wedge"}


def _series(ds, x):
    """Yield (label parts, selection) for every combination of the dims other than ``x``."""
    others = [d for d in ds.dims if d != x]
    for values in itertools.product(*(ds[d].values for d in others)):
        selection = dict(zip(others, values))
        varying = {d: v for d, v in selection.items() if ds.sizes[d] > 1}
        yield selection, varying


def _label(selection, varying):
    model = (selection["model"], selection["transmission"])
    parts = [LABELS.get(model, selection["model"])]
    if selection["transmission"] != "none":
        parts.append(selection["transmission"])
    parts += [f"{d}={v:.3g}" for d, v in varying.items() if d not in ("model", "transmission")]
    return ", ".join(parts)


def _plot_series(ax, x, y, converged, style, label):
    ok = converged.astype(bool) & np.isfinite(x) & np.isfinite(y)
    kwargs = dict(color=style["color"], ls=style["ls"] if style["marker"] is None else "none",
                  marker=style["marker"], mfc="white")
    ax.plot(x[ok], y[ok], label=label, **kwargs)
    bad = ~converged.astype(bool) & np.isfinite(x)
    if bad.any():
        ax.plot(x[bad], np.where(np.isfinite(y[bad]), y[bad], np.nan), "x", color="0.5",
                label=f"{label}: not converged ({bad.sum()})")


def _save(fig, paths):
    for path in paths:
        fig.savefig(path, dpi=150)
    plt.close(fig)


def fig2_liquid_vs_solid_angle(ds, paths):
    """Paper Fig. 2: liquid angle theta_L against the solid angle theta_S (rigid wedges)."""
    fig, ax = plt.subplots(figsize=(5.0, 4.0), layout="constrained")
    for selection, varying in _series(ds, "substrate_angle"):
        sub = ds.sel(selection)
        style = STYLE.get((selection["model"], selection["transmission"]),
                          dict(color="C2", ls="none", marker="s"))
        _plot_series(ax, sub.theta_S.values, sub.theta_L.values, sub.converged.values, style,
                     _label(selection, varying))
    for theta_Y in ds.theta_Y.values:
        ax.axhline(theta_Y, color="0.6", lw=0.8, ls=":")
        ax.annotate(f"Young, theta_Y = {theta_Y:.3g}", (ds.theta_S.min(), theta_Y),
                    xytext=(2, 2), textcoords="offset points", fontsize=7, color="0.4")
    ax.set_xlabel(r"solid angle $\theta_S$ (rad)")
    ax.set_ylabel(r"liquid angle $\theta_L$ (rad)")
    ax.set_title("Liquid angle selected by a solid wedge", fontsize=10)
    ax.legend(fontsize=7)
    _save(fig, paths)


def fig4_angles_vs_softness(ds, paths):
    """Paper Fig. 4: theta_L and theta_S against softness gamma/(E a)."""
    fig, ax = plt.subplots(figsize=(6.0, 4.2), layout="constrained")
    finite = ds.sel(softness=ds.softness[np.isfinite(ds.softness) & (ds.softness > 0)])
    for selection, varying in _series(finite, "softness"):
        sub = finite.sel(selection)
        style = STYLE.get((selection["model"], selection["transmission"]),
                          dict(color="C2", ls="none", marker="o"))
        label = _label(selection, varying)
        x = sub.softness.values
        _plot_series(ax, x, sub.theta_L.values, sub.converged.values, style,
                     r"$\theta_L$ " + label)
        _plot_series(ax, x, sub.theta_S.values, sub.converged.values,
                     {**style, "color": _darker(style["color"])}, r"$\theta_S$ " + label)
    for theta_Y, gamma_SV in itertools.product(ds.theta_Y.values, ds.gamma_SV.values):
        ax.axhline(theta_Y, color="0.6", lw=0.8, ls=":")
        ax.axhline(math.pi, color="0.6", lw=0.8, ls=":")
        try:
            theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
        except ValueError:
            continue
        ax.axhline(theta_L, color="C0", lw=0.8, ls=":")
        ax.axhline(theta_S, color="C0", lw=0.8, ls=":")
        ax.annotate("Neumann", (finite.softness.max(), theta_L), ha="right", va="bottom",
                    fontsize=7, color="C0")
        ax.annotate("Young", (finite.softness.min(), theta_Y), va="bottom", fontsize=7, color="0.4")
    ax.set_xscale("log")
    ax.set_xlabel(r"softness $\gamma/(E a)$")
    ax.set_ylabel("angle (rad)")
    ax.set_title(r"Contact angles from Young ($\gamma/Ea \to 0$) to Neumann ($\gamma/Ea \to \infty$)",
                 fontsize=10)
    ax.legend(fontsize=6, ncols=2)
    _save(fig, paths)


def _darker(color):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (0.55 * r, 0.55 * g, 0.55 * b)


FIGURES = {
    "fig2_liquid_vs_solid_angle": fig2_liquid_vs_solid_angle,
    "fig4_angles_vs_softness": fig4_angles_vs_softness,
}
