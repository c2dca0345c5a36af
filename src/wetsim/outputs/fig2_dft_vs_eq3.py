"""Table ``fig2_dft_vs_eq3``: the DFT liquid angle on rigid wedges against eq. 3 (paper
Fig. 2; docs/theory.md section 1.1).

``theta_L_error`` is the solver's estimated discretisation error, so a difference
``delta_theta_L`` well above it is physics, not numerics.

Reads the datasets of rigid-wedge studies (their DFT cases); writes one row per wedge
angle.  :func:`eq3_sentence` is also quoted by the caption of figure
``fig2_liquid_vs_solid_angle``.
"""

import itertools
import math

import numpy as np

from wetsim.outputs.common import (
    caption_text,
    config_value,
    converged_sentence,
    count,
    number,
    study_names,
)
from wetsim.physics import wedge

COLUMNS = ("theta_Y", "gamma_SV", "theta_S", "converged", "theta_L_dft", "theta_L_error",
           "theta_L_eq3", "delta_theta_L", "theta_micro", "residual", "iterations",
           "wall_time")


def table(datasets):
    """One row per DFT case on a rigid wedge: its liquid angle, eq. 3's and the difference."""
    rows = []
    for ds in datasets:
        dft = ds.sel(model="dft", transmission="none")
        for theta_Y, gamma_SV, theta_S in itertools.product(
                dft.theta_Y.values, dft.gamma_SV.values, dft.substrate_angle.values):
            case = dft.sel(theta_Y=theta_Y, gamma_SV=gamma_SV, substrate_angle=theta_S).squeeze()
            eq3 = float(wedge.liquid_angle(theta_S, theta_Y))
            theta_L = float(case.theta_L)
            rows.append(dict(
                theta_Y=float(theta_Y), gamma_SV=float(gamma_SV), theta_S=float(theta_S),
                converged=int(case.converged), theta_L_dft=theta_L,
                theta_L_error=float(case.theta_L_error), theta_L_eq3=eq3,
                delta_theta_L=theta_L - eq3, theta_micro=float(case.theta_micro),
                residual=float(case.residual), iterations=int(case.iterations),
                wall_time=float(case.wall_time)))
    return COLUMNS, rows


def eq3_sentence(rows):
    """How far the DFT liquid angle on rigid wedges lies from eq. 3 (rows of :func:`table`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No DFT case on a rigid wedge converged."
    worst = max(ok, key=lambda r: abs(r["delta_theta_L"]))
    deltas = [r["delta_theta_L"] for r in ok]
    error = np.nanmax([r["theta_L_error"] for r in ok]) if any(
        np.isfinite(r["theta_L_error"]) for r in ok) else math.nan
    return (f"The DFT liquid angle differs from eq. 3 by at most "
            f"{number(abs(worst['delta_theta_L']))} rad over the "
            f"{count(len(ok), 'converged wedge angle')} (at theta_S = "
            f"{config_value(worst['theta_S'])} rad; DFT minus eq. 3 from {number(min(deltas))} "
            f"to {number(max(deltas))} rad); the solver's estimated "
            f"discretisation error of theta_L is at most {number(error)} rad.")


def table_caption(table, studies):
    """The wedges compared, how many converged, and the distance to eq. 3."""
    rows = table[1]
    return caption_text([
        f"The DFT liquid angle on rigid wedges against eq. 3, paper Fig. 2, from "
        f"{study_names(studies)}: one row per wedge angle; ``delta_theta_L`` is the DFT minus "
        f"eq. 3, ``theta_L_error`` the solver's estimate of its discretisation error.",
        converged_sentence([(f"theta_S = {config_value(r['theta_S'])}",
                             "converged" if r["converged"] else "not converged") for r in rows],
                           "wedge angle"),
        eq3_sentence(rows)])
