"""Table ``fig4_dft_vs_analytic``: the coupled DFT-elasticity angles against the analytic
model (paper Fig. 4, eqs. 3-8; docs/theory.md sections 1.1-1.4), with the best-fit closure
k of eq. 4.

Only converged cases enter the fit; ``k_fit`` is the same on every row of a series (one
transmission, theta_Y, gamma_SV, h_over_a).

Reads the datasets of elastic studies (their DFT cases); writes one row per case.
:func:`analytic_sentence` is also quoted by the captions of figures ``fig1_profiles`` and
``fig4_angles_vs_softness``.
"""

import numpy as np
from scipy.optimize import minimize_scalar

from wetsim.outputs.common import (
    caption_text,
    converged_sentence,
    count,
    elastic_series,
    number,
    row_label,
    study_names,
)
from wetsim.physics import wedge

COLUMNS = ("transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "converged",
           "theta_L_dft", "theta_S_dft", "theta_L_error", "theta_L_analytic",
           "theta_S_analytic", "k_fit", "theta_L_fit", "theta_S_fit", "ridge_height",
           "wall_time")


def best_closure_k(theta_Y, gamma_SV, transmission, softness, theta_L, theta_S):
    """The k of eq. 4 that best fits (least squares on theta_L and theta_S) the numerics."""
    def misfit(log_k):
        k = 10.0 ** log_k
        fit = [wedge.solve(theta_Y, gamma_SV, s, transmission, k) for s in softness]
        return sum((f.theta_L - L) ** 2 + (f.theta_S - S) ** 2
                   for f, L, S in zip(fit, theta_L, theta_S))

    return 10.0 ** minimize_scalar(misfit, bounds=(-4.0, 2.0), method="bounded",
                                   options={"xatol": 1e-6}).x


def table(datasets):
    """One row per coupled DFT case: its angles, the analytic model's and the best fit's."""
    rows = []
    for ds in datasets:
        for selection, series in elastic_series(ds.sel(model=["dft"])):
            theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
            transmission = str(selection["transmission"])
            ok = (series.converged.values == 1) & np.isfinite(series.theta_L.values)
            softness = series.softness.values
            k_fit = best_closure_k(theta_Y, gamma_SV, transmission, softness[ok],
                                   series.theta_L.values[ok], series.theta_S.values[ok])
            for i, s in enumerate(softness):
                case = series.isel(softness=i)
                analytic = wedge.solve(theta_Y, gamma_SV, s, transmission)
                fit = wedge.solve(theta_Y, gamma_SV, s, transmission, k_fit)
                rows.append(dict(
                    transmission=transmission, theta_Y=theta_Y, gamma_SV=gamma_SV,
                    h_over_a=float(selection["h_over_a"]), softness=float(s),
                    converged=int(case.converged), theta_L_dft=float(case.theta_L),
                    theta_S_dft=float(case.theta_S), theta_L_error=float(case.theta_L_error),
                    theta_L_analytic=analytic.theta_L, theta_S_analytic=analytic.theta_S,
                    k_fit=k_fit, theta_L_fit=fit.theta_L, theta_S_fit=fit.theta_S,
                    ridge_height=float(case.ridge_height), wall_time=float(case.wall_time)))
    return COLUMNS, rows


def analytic_sentence(rows):
    """The coupled DFT against the analytic model, with the default and the best-fit
    closure k (rows of :func:`table`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No coupled DFT case converged to compare with the analytic model."

    def worst(model, angle):
        return number(max(abs(r[f"{angle}_dft"] - r[f"{angle}_{model}"]) for r in ok))

    k_fit = sorted({r["k_fit"] for r in ok})
    return (f"The coupled DFT differs from the analytic model (eqs. 3-8, closure k = 3/(2 pi) "
            f"= {number(wedge.FLAMANT_K)}) by at most {worst('analytic', 'theta_L')} rad on "
            f"theta_L and {worst('analytic', 'theta_S')} rad on theta_S over the "
            f"{count(len(ok), 'converged case')}; with the best-fit k of eq. 4 "
            f"({', '.join(number(k) for k in k_fit)}) by at most {worst('fit', 'theta_L')} "
            f"and {worst('fit', 'theta_S')} rad.")


def table_caption(table, studies):
    """The comparison, how many cases converged, and the distances to the model."""
    rows = table[1]
    return caption_text([
        f"The coupled DFT-elasticity angles against the analytic model (paper Fig. 4), from "
        f"{study_names(studies)}, with the closure k of eq. 4 that best fits the converged "
        f"cases of each series (``k_fit``, ``theta_L_fit``, ``theta_S_fit``).",
        converged_sentence([(row_label({**r, "model": "dft"}),
                             "converged" if r["converged"] else "not converged")
                            for r in rows]),
        analytic_sentence(rows)])
