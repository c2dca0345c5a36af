"""Figure ``fig1c_saturation``: paper Fig. 1c, the deformation saturates once gamma/E
reaches the layer thickness h.

Left: the solid angle at ``measure_distance`` (circles) and at the layer scale h
(squares) against gamma/(E h), one colour per h, with Neumann's solid angle; right: the
ridge height over h against gamma/(E h).  The caption measures theta_S at a against
theta_S at h (table ``saturation``).

Reads the datasets of elastic studies on layers, no case file; writes the figure.
"""

import matplotlib.pyplot as plt

from wetsim.outputs import saturation, style
from wetsim.outputs.common import (
    caption_text,
    converged_sentence,
    from_studies,
    has_dft,
    is_rigid,
    outcomes,
)
from wetsim.physics import wedge

READS_CASE_FILES = False


def draw(datasets, cases, paths):
    """theta_S at a and at h, and the ridge height over h, against gamma/(E h)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.8), layout="constrained")
    for ds in datasets:
        for selection, varying in style.series(ds, "softness"):
            sub = ds.sel(selection)
            h = float(selection["h_over_a"])
            color = f"C{list(ds.h_over_a.values).index(h) % 10}"
            label = rf"$h/a$ = {h:g}, {selection['transmission']}"
            line = dict(color=color, ls="-", marker="o")
            x = sub.softness.values / h
            outside = style.outside_linear_elasticity(sub)
            style.plot_series(left, x, sub.theta_S.values, sub.converged.values, line,
                              label + r", $\ell$ = a", outside)
            style.plot_series(left, x, sub.theta_S_at_h.values, sub.converged.values,
                              dict(line, marker="s"), label + r", $\ell$ = h", outside)
            style.plot_series(right, x, sub.ridge_height.values / h, sub.converged.values,
                              line, label, outside)
            try:
                neumann = wedge.neumann_angles(float(selection["theta_Y"]),
                                               float(selection["gamma_SV"]))[1]
                left.axhline(neumann, color="0.6", lw=0.8, ls=":")
            except ValueError:
                pass
    left.set_xscale("log")
    left.set_xlabel(r"$\gamma/(E h)$")
    left.set_ylabel(r"$\theta_S$ at $\ell$ (rad)")
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel(r"$\gamma/(E h)$")
    right.set_ylabel("ridge height / h")
    right.axvline(1.0, color="0.6", lw=0.8, ls=":")
    left.axvline(1.0, color="0.6", lw=0.8, ls=":")
    left.legend(fontsize=6)
    fig.suptitle("Saturation of the elastic deformation when gamma/E reaches h", fontsize=10)
    style.save(fig, paths)


def figure_caption(datasets):
    """What the figure shows, how the cases ended, and theta_S at a against at h."""
    elastic = [ds for ds in datasets if has_dft(ds) and not is_rigid(ds)]
    paragraphs = [
        "Reproduces paper Fig. 1c: the deformation saturates once gamma/E reaches the layer "
        "thickness h. Left: the solid angle at ``measure_distance`` (circles) and at the scale "
        "h (squares) against gamma/(E h); right: the ridge height over h. "
        + from_studies(datasets),
        converged_sentence(outcomes(datasets))]
    if elastic:
        paragraphs.append(saturation.saturation_sentence(saturation.table(elastic)[1]))
    return caption_text(paragraphs)
