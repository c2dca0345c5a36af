"""Figure ``fig1_profiles``: paper Fig. 1, the interfaces near the contact line, from rigid
to very soft.

One panel per converged elastic DFT case (by softness): the liquid-vapour interface, the
wet and the dry solid; the window scales with the ridge height.  The caption gives each
panel's angles and ridge, and the coupled DFT against the analytic model (table
``fig4_dft_vs_analytic``).

Reads the case files of its studies (the interfaces' profiles) for the figure and their
datasets for the caption; writes the figure.
"""

import matplotlib.pyplot as plt
import numpy as np

from wetsim.outputs import fig4_dft_vs_analytic, style
from wetsim.outputs.common import (
    caption_text,
    config_value,
    converged_sentence,
    from_studies,
    has_dft,
    is_rigid,
    number,
    outcomes,
    sentence,
)

READS_CASE_FILES = True


def draw(datasets, cases, paths):
    """One panel per converged elastic case: the three interfaces, the angles."""
    shown = sorted((c for c in cases if float(c.softness.values[0]) > 0
                    and int(c.converged.squeeze()) == 1),
                   key=lambda c: float(c.softness.values[0]))
    fig, axes = plt.subplots(1, max(1, len(shown)), figsize=(3.3 * max(1, len(shown)), 3.4),
                             layout="constrained", squeeze=False)
    for ax, case in zip(axes[0], shown):
        ridge = float(case.ridge_height.squeeze())
        width = max(6.0, 3.0 * ridge)
        ax.fill_between(case.dry_x, case.dry_z, -width, color="0.85", lw=0)
        ax.fill_between(case.wet_x[::-1], case.wet_z[::-1], -width, color="0.85", lw=0)
        ax.fill(np.concatenate([case.lv_x, case.wet_x[::-1]]),
                np.concatenate([case.lv_z, case.wet_z[::-1]]), color="#cfe3f6", lw=0)
        ax.plot(case.lv_x, case.lv_z, color="C0", lw=1.2, label="liquid-vapour")
        ax.plot(case.wet_x, case.wet_z, color="k", lw=1.2, label="wet solid")
        ax.plot(case.dry_x, case.dry_z, color="0.4", lw=1.2, label="dry solid")
        ax.set_xlim(-width, width)
        ax.set_ylim(-0.6 * width + ridge / 2, 0.6 * width + ridge / 2)
        ax.set_aspect("equal")
        s, h = float(case.softness.values[0]), float(case.h_over_a.values[0])
        ax.set_title(rf"$\gamma/Ea$ = {s:g}, $h/a$ = {h:g}, $\gamma/Eh$ = {s / h:.2g}",
                     fontsize=8)
        ax.annotate(rf"$\theta_L$ = {float(case.theta_L.squeeze()):.3f}, "
                    rf"$\theta_S$ = {float(case.theta_S.squeeze()):.3f}"
                    + ("\noutside linear elasticity"
                       if "outside linear elasticity" in case.attrs.get("warning", "") else ""),
                    (0.03, 0.04), xycoords="axes fraction", fontsize=7)
        ax.set_xlabel("x / a")
    axes[0, 0].set_ylabel("z / a")
    axes[0, 0].legend(fontsize=6, loc="upper right")
    style.save(fig, paths)


def figure_caption(datasets):
    """What the figure shows, how the cases ended, each panel, and the analytic model."""
    elastic = [ds.sel(model=["dft"]) for ds in datasets if has_dft(ds) and not is_rigid(ds)]
    paragraphs = [
        "Reproduces paper Fig. 1: the liquid-vapour interface (blue), the wet (black) and the "
        "dry (grey) solid near the contact line, one panel per converged elastic DFT case, "
        "from a rigid solid (a) through a soft one (b) to a very soft one, gamma/(E h) above "
        "1 (c). " + from_studies(datasets),
        converged_sentence(outcomes(elastic), "elastic DFT case")]
    panels = []
    for ds in elastic:
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            if int(case.converged) == 1:
                s, h = float(case.softness), float(case.h_over_a)
                panels.append(
                    f"gamma/(E a) = {config_value(s)}, h/a = {config_value(h)} (gamma/(E h) = "
                    f"{number(s / h)}): theta_L = {number(case.theta_L)} rad, theta_S = "
                    f"{number(case.theta_S)} rad, ridge height {number(case.ridge_height)} a"
                    + (f", largest displacement gradient "
                       f"{number(case.max_displacement_gradient)}"
                       if "max_displacement_gradient" in case else ""))
    if panels:
        paragraphs.append("Panels: " + sentence(panels))
        paragraphs.append(fig4_dft_vs_analytic.analytic_sentence(
            fig4_dft_vs_analytic.table(elastic)[1]))
    return caption_text(paragraphs)
