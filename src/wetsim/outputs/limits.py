"""Table ``limits``: each model against the exact limits at both ends of its softness grid
(paper Fig. 4; docs/theory.md section 1.5).

Smallest softness: Young (theta_L = theta_Y, theta_S = pi).  Largest softness: Neumann's
angles (supplement eq. explicitneumann) for normal transmission; for vectorial
transmission the root of f_z = 0 of eq. 8, the soft limit of that model.

Reads the datasets of elastic studies (every model and transmission); writes one row per
end of every softness series.  :func:`limits_sentence` is also quoted by the caption of
figure ``fig4_angles_vs_softness``.
"""

import math

import numpy as np

from wetsim.outputs.common import (
    caption_text,
    config_value,
    count,
    elastic_series,
    number,
    sentence,
    study_names,
)
from wetsim.physics import wedge

COLUMNS = ("model", "transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "limit",
           "converged", "theta_L", "theta_S", "theta_L_limit", "theta_S_limit",
           "delta_theta_L", "delta_theta_S")


def table(datasets):
    """One row per end of every softness series: its angles, the limit's and the distance."""
    rows = []
    for ds in datasets:
        for selection, series in elastic_series(ds):
            theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
            softness = series.softness.values[np.isfinite(series.theta_L.values)]
            ends = [("Young", softness.min(), (theta_Y, math.pi))]
            if selection["transmission"] == "normal":
                try:
                    ends.append(("Neumann", softness.max(),
                                 wedge.neumann_angles(theta_Y, gamma_SV)))
                except ValueError:
                    pass
            else:
                soft = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
                ends.append(("vectorial soft limit (f_z = 0, eq. 8)", softness.max(),
                             (soft.theta_L, soft.theta_S)))
            for limit, s, (theta_L_limit, theta_S_limit) in ends:
                case = series.sel(softness=s)
                theta_L, theta_S = float(case.theta_L), float(case.theta_S)
                rows.append(dict(
                    model=str(selection["model"]), transmission=str(selection["transmission"]),
                    theta_Y=theta_Y, gamma_SV=gamma_SV, h_over_a=float(selection["h_over_a"]),
                    softness=float(s), limit=limit, converged=int(case.converged),
                    theta_L=theta_L, theta_S=theta_S, theta_L_limit=theta_L_limit,
                    theta_S_limit=theta_S_limit, delta_theta_L=theta_L - theta_L_limit,
                    delta_theta_S=theta_S - theta_S_limit))
    return COLUMNS, rows


def limits_sentence(rows):
    """Distance of the ends of the softness series to the exact limits, the worst series of
    each limit named (rows of :func:`table`)."""
    parts = []
    for limit in dict.fromkeys(r["limit"] for r in rows):
        mine = [r for r in rows if r["limit"] == limit and r["converged"] == 1]
        if mine:
            worst = max(mine, key=lambda r: max(abs(r["delta_theta_L"]), abs(r["delta_theta_S"])))
            parts.append(
                f"{limit}: theta_L within {number(max(abs(r['delta_theta_L']) for r in mine))} "
                f"rad, theta_S within {number(max(abs(r['delta_theta_S']) for r in mine))} rad "
                f"over {count(len(mine), 'series')} (worst: {worst['model']}, "
                f"{worst['transmission']}, h/a = {config_value(worst['h_over_a'])}, at softness "
                f"{config_value(worst['softness'])})")
    if not parts:
        return "No converged end of a softness series to compare with the exact limits."
    return "At the ends of the softness grids: " + sentence(parts)


def table_caption(table, studies):
    """The limits compared and the distance to them."""
    return caption_text([
        f"Each model against the exact limits at both ends of its softness grid (paper "
        f"Fig. 4), from {study_names(studies)}: Young's law (theta_L = theta_Y, theta_S = pi) at "
        f"the smallest softness; Neumann's angles (normal transmission) or the vectorial soft "
        f"limit (f_z = 0 of eq. 8) at the largest.",
        limits_sentence(table[1])])
