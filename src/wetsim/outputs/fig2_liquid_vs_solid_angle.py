"""Figure ``fig2_liquid_vs_solid_angle``: paper Fig. 2, the liquid angle theta_L selected by
the solid angle theta_S (eq. 3; docs/theory.md section 1.1).

Rigid wedges (eq. 3, the DFT) and the coupled numerics, theta_L against the theta_S
measured at ``measure_distance``; thin lines at Young's angles.  The caption measures the
DFT on rigid wedges against eq. 3 (table ``fig2_dft_vs_eq3``) and the coupled cases
against eq. 3 at the solid angle they reach.

Reads the datasets of rigid-wedge and of coupled studies, no case file; writes the figure.
"""

import matplotlib.pyplot as plt
import numpy as np

from wetsim.outputs import fig2_dft_vs_eq3, style
from wetsim.outputs.common import (
    caption_text,
    converged_sentence,
    from_studies,
    has_dft,
    is_rigid,
    number,
    outcomes,
    value_range,
)
from wetsim.physics import wedge

READS_CASE_FILES = False


def draw(datasets, cases, paths):
    """theta_L against theta_S: every series of the rigid wedges and the coupled DFT."""
    fig, ax = plt.subplots(figsize=(5.2, 4.2), layout="constrained")
    for ds in datasets:
        x_dim = "substrate_angle" if is_rigid(ds) else "softness"
        for selection, varying in style.series(ds, x_dim):
            sub = ds.sel(selection)
            label = style.series_label(selection, varying if is_rigid(ds) else
                                       {k: v for k, v in varying.items() if k != "softness"})
            if not is_rigid(ds):
                if selection["model"] != "dft":
                    continue
                label += r", $\theta_S$ at $\ell$"
            style.plot_series(ax, sub.theta_S.values, sub.theta_L.values, sub.converged.values,
                              style.model_style(selection), label,
                              style.outside_linear_elasticity(sub))
    theta_Y = sorted({float(v) for ds in datasets for v in ds.theta_Y.values})
    left = ax.get_xlim()[0]
    for value in theta_Y:
        ax.axhline(value, color="0.6", lw=0.8, ls=":")
        ax.annotate(rf"Young, $\theta_Y$ = {value:.3g}", (left, value), xytext=(3, 3),
                    textcoords="offset points", fontsize=7, color="0.4")
    ax.set_xlabel(r"solid angle $\theta_S$ (rad)")
    ax.set_ylabel(r"liquid angle $\theta_L$ (rad)")
    ax.set_title("Liquid angle selected by the solid angle", fontsize=10)
    ax.legend(fontsize=7)
    style.save(fig, paths)


def coupled_eq3_sentence(datasets):
    """How far the coupled DFT cases lie from eq. 3 at the solid angle they reach."""
    theta_L, theta_S, theta_Y = [], [], []
    for ds in datasets:
        dft = ds.sel(model=["dft"])
        ok = dft.converged.values == 1
        theta_L += list(dft.theta_L.values[ok])
        theta_S += list(dft.theta_S.values[ok])
        theta_Y += list(dft.theta_Y.broadcast_like(dft.theta_L)
                        .transpose(*dft.theta_L.dims).values[ok])
    if not theta_L:
        return "No coupled DFT case converged."
    delta = np.asarray(theta_L) - wedge.liquid_angle(np.asarray(theta_S), np.asarray(theta_Y))
    return (f"The coupled DFT cases ({len(theta_L)} converged) lie within "
            f"{number(np.abs(delta).max())} rad of eq. 3 at the solid angle they reach "
            f"(theta_S {value_range(theta_S)} rad).")


def figure_caption(datasets):
    """What the figure shows, how the cases ended, and the distances to eq. 3."""
    rigid = [ds for ds in datasets if has_dft(ds) and is_rigid(ds)]
    coupled = [ds for ds in datasets if has_dft(ds) and not is_rigid(ds)]
    line = any(is_rigid(ds) and "analytic" in ds.model.values for ds in datasets)
    paragraphs = [
        "Reproduces paper Fig. 2: the liquid angle theta_L selected by the solid angle theta_S: "
        + ("eq. 3 (line), " if line else "")
        + "the DFT on rigid wedges (diamonds) and the coupled DFT-elasticity cases at the solid "
        "angle they reach, measured at ``measure_distance`` (squares, circles). "
        + from_studies(datasets),
        converged_sentence(outcomes(datasets))]
    if rigid:
        paragraphs.append(fig2_dft_vs_eq3.eq3_sentence(fig2_dft_vs_eq3.table(rigid)[1]))
    if coupled:
        paragraphs.append(coupled_eq3_sentence(coupled))
    return caption_text(paragraphs)
