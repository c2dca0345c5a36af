"""What the figures share: the style of each model, the series of a study, the markers of
a case's outcome, and the files a figure is saved to.

Only converged cases are drawn as results; a case that did not converge is shown as a
grey cross at the foot of the axes, labelled so, never as a result.  Markers are filled
where linear elasticity holds and hollow where it does not (largest |du/dx| on the
surface above 1, the case file's ``warning``).  Figures are drawn off screen (Agg).
"""

import itertools

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from wetsim.cases.status import LINEAR_ELASTICITY_LIMIT  # noqa: E402

STYLE = {  # (model, transmission) -> line / marker style
    ("analytic", "none"): dict(color="k", ls="-", marker=None),
    ("analytic", "normal"): dict(color="C0", ls="-", marker=None),
    ("analytic", "vectorial"): dict(color="C3", ls="--", marker=None),
    ("dft", "none"): dict(color="C1", ls="none", marker="D"),
    ("dft", "normal"): dict(color="C0", ls="none", marker="s"),
    ("dft", "vectorial"): dict(color="C3", ls="none", marker="o"),
}
LABELS = {("analytic", "none"): "eq. 3", ("dft", "none"): "DFT, rigid wedge",
          ("dft", "normal"): "DFT + elasticity", ("dft", "vectorial"): "DFT + elasticity"}


def series(ds, x):
    """Yield (selection, varying) for every combination of the dims other than ``x``
    that holds at least one case."""
    others = [d for d in ds.dims if d != x]
    for values in itertools.product(*(ds[d].values for d in others)):
        selection = dict(zip(others, values))
        if not np.isfinite(ds.theta_L.sel(selection).values).any():
            continue
        varying = {d: v for d, v in selection.items() if ds.sizes[d] > 1}
        yield selection, varying


def series_label(selection, varying):
    """The legend of a series: its model, its transmission and the values that vary."""
    model = (selection["model"], selection["transmission"])
    parts = [LABELS.get(model, selection["model"])]
    if selection["transmission"] != "none":
        parts.append(selection["transmission"])
    parts += [f"{d}={v:.3g}" for d, v in varying.items() if d not in ("model", "transmission")]
    return ", ".join(parts)


def model_style(selection):
    """The line or marker style of the model and transmission of ``selection``."""
    return STYLE[(selection["model"], selection["transmission"])]


def outside_linear_elasticity(sub):
    """Cases whose largest surface displacement gradient exceeds the solver's limit."""
    if "max_displacement_gradient" not in sub:
        return np.zeros(sub.converged.shape, bool)
    return np.nan_to_num(sub.max_displacement_gradient.values) > LINEAR_ELASTICITY_LIMIT


def plot_series(ax, x, y, converged, style, label, outside=None):
    """A converged series (filled markers, hollow ``outside`` linear elasticity) and its
    failed cases as grey crosses at the foot of the axes."""
    ok = (converged == 1) & np.isfinite(x) & np.isfinite(y)
    outside = np.zeros(ok.shape, bool) if outside is None else outside
    kwargs = dict(color=style["color"], ls=style["ls"] if style["marker"] is None else "none",
                  marker=style["marker"], ms=5)
    ax.plot(x[ok], y[ok], label=label, **kwargs)
    if style["marker"] is not None and (ok & outside).any():
        ax.plot(x[ok & outside], y[ok & outside], ls="none", marker=style["marker"], ms=5,
                color=style["color"], mfc="white",
                label=f"{label}, |du/dx| > 1")
    bad = (converged == 0) & np.isfinite(x)
    if bad.any():
        ax.plot(x[bad], np.full(bad.sum(), 0.02), "x", color="0.5",
                transform=ax.get_xaxis_transform(),
                label=f"{label}: not converged ({bad.sum()})")


def save(fig, paths):
    """Write ``fig`` to every path (PDF, PNG at 150 dpi) and close it."""
    for path in paths:
        fig.savefig(path, dpi=150)
    plt.close(fig)
