"""Figure ``lens_profiles``: the liquid lens near its contact line (docs/theory.md section
4.5).

One panel per DFT lens case (by gamma_SV): the three interfaces and, thin, Neumann's
directions (W11) from the line, the substrate's far dry ray level; a case that did not
converge is a panel that says so.  The caption gives the lens against Neumann's triangle
and the coupled normal solver's soft end (table ``lens_vs_neumann``).

Reads the case files of its lens studies (the interfaces' profiles) for the figure and
their datasets for the caption; writes the figure.
"""

import math

import matplotlib.pyplot as plt
import numpy as np

from wetsim.outputs import lens_vs_neumann, style
from wetsim.outputs.common import caption_text, converged_sentence, from_studies, outcomes
from wetsim.physics import wedge

READS_CASE_FILES = True


def draw(datasets, cases, paths):
    """One panel per lens case: the interfaces, Neumann's directions, the angles."""
    lenses = sorted((c for c in cases if str(c.model.values[0]) == "dft"
                     and np.isinf(float(c.softness.values[0]))
                     and str(c.transmission.values[0]) == "none"),
                    key=lambda c: float(c.gamma_SV.values[0]))
    fig, axes = plt.subplots(1, max(1, len(lenses)), figsize=(3.1 * max(1, len(lenses)), 3.4),
                             layout="constrained", squeeze=False)
    width = 5.0
    for ax, case in zip(axes[0], lenses):
        theta_Y, gamma_SV = float(case.theta_Y.values[0]), float(case.gamma_SV.values[0])
        ax.set_title(rf"$\gamma_{{SV}}$ = {gamma_SV:g}, $\gamma_{{SL}}$ = "
                     rf"{gamma_SV - math.cos(theta_Y):.3g}, $\theta_Y$ = {theta_Y:g}", fontsize=8)
        ax.set_xlim(-width, width)
        ax.set_ylim(-width, width)
        ax.set_aspect("equal")
        ax.set_xlabel("x / a")
        if int(case.converged.squeeze()) != 1:
            ax.text(0.5, 0.5, f"not converged:\n{case.attrs.get('status', '')}",
                    transform=ax.transAxes, ha="center", va="center", color="0.4")
            continue
        far = 10 * width
        ax.fill(np.concatenate([case.wet_x[::-1], case.dry_x, [far, far]]),
                np.concatenate([case.wet_z[::-1], case.dry_z, [case.dry_z[-1], -far]]),
                color="0.85", lw=0)
        ax.fill(np.concatenate([case.lv_x, case.wet_x[::-1]]),
                np.concatenate([case.lv_z, case.wet_z[::-1]]), color="#cfe3f6", lw=0)
        neumann_L, neumann_S = wedge.neumann_angles(theta_Y, gamma_SV)
        for angle in (0.0, -neumann_S, -neumann_S - neumann_L):
            ax.plot([0, far * math.cos(angle)], [0, far * math.sin(angle)], color="0.3",
                    lw=0.6, ls="--")
        ax.plot(case.lv_x, case.lv_z, color="C0", lw=1.3, label="liquid-vapour")
        ax.plot(case.wet_x, case.wet_z, color="k", lw=1.3, label="substrate-liquid")
        ax.plot(case.dry_x, case.dry_z, color="0.45", lw=1.3, label="substrate-vapour")
        ax.annotate(rf"far: $\theta_L$ = {float(case.theta_L_far.squeeze()):.4f}, "
                    rf"$\theta_S$ = {float(case.theta_S_far.squeeze()):.4f}"
                    "\n" rf"Neumann: {neumann_L:.4f}, {neumann_S:.4f}"
                    "\n" rf"at the line: {float(case.theta_micro.squeeze()):.3f}, "
                    rf"{float(case.theta_micro_substrate.squeeze()):.3f}",
                    (0.03, 0.03), xycoords="axes fraction", fontsize=6.5)
    axes[0, 0].set_ylabel("z / a")
    axes[0, 0].plot([], [], color="0.3", lw=0.6, ls="--", label="Neumann's directions")
    axes[0, 0].legend(fontsize=6, loc="upper right")
    style.save(fig, paths)


def figure_caption(datasets):
    """What the figure shows, how the cases ended, and the lens against Neumann's."""
    paragraphs = [
        "The liquid lens (docs/theory.md section 4.5): phase S is a liquid with the solid's "
        "interactions, and the three interfaces are free; one panel per DFT case, the "
        "liquid (blue) on the substrate (grey), the substrate's far dry ray level. Thin "
        "dashed lines: Neumann's directions (supplement eq. explicitneumann) from the line. "
        + from_studies(datasets),
        converged_sentence(outcomes(datasets)),
        lens_vs_neumann.lens_sentence(lens_vs_neumann.table(datasets)[1])]
    return caption_text(paragraphs)
