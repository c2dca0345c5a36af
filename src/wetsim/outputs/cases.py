"""Table ``cases``: one row per case of its studies (a scene's cases, rule scene_cases):
how each solve ended, its cost, its angles, and their distance to the exact limit where
one applies (docs/theory.md section 1.5), and the ridge's height where the model has one.

Limits: Young (theta_L = theta_Y, theta_S = pi) at softness <= 1e-3; Neumann (supplement
eq. explicitneumann) for normal transmission on a half-space at softness >= 1e3 (the
analytic model there at any h, as it knows no layer).  Elsewhere (a thin layer, vectorial
transmission) ``limit`` is empty.

Reads the datasets of any studies; writes one row per case.  Table ``hard_cases`` is this
table of the hard corners' studies.
"""

import math

import numpy as np

from wetsim.cases.status import LINEAR_ELASTICITY_LIMIT
from wetsim.io.flags import status_names
from wetsim.outputs.common import (
    caption_text,
    config_value,
    converged_sentence,
    count,
    number,
    row_label,
    study_names,
    value_range,
)
from wetsim.physics import wedge

COLUMNS = ("model", "transmission", "theta_Y", "gamma_SV", "softness", "h_over_a", "half_width",
           "status", "converged", "residual", "iterations", "continuation_steps",
           "continuation_folds", "wall_time", "theta_L", "theta_S", "limit", "delta_theta_L",
           "delta_theta_S", "theta_L_at_corner", "theta_S_at_corner", "ridge_height",
           "ridge_height_error", "theta_macro", "theta_macro_error",
           "max_displacement_gradient", "outside_linear_elasticity")
#: Values a case may lack (its model or geometry has none): NaN in its row.
OPTIONAL = ("continuation_steps", "continuation_folds", "theta_L_at_corner", "theta_S_at_corner",
            "ridge_height", "ridge_height_error", "theta_macro", "theta_macro_error")


def table(datasets):
    """One row per case: its status, cost, angles and their distance to the limit."""
    rows = []
    for ds in datasets:
        status = status_names(ds)
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            coords = {d: case[d].values.item() for d in ("model", "transmission", "theta_Y",
                                                         "gamma_SV", "softness", "h_over_a")}
            coords["half_width"] = (float(case.half_width) if "half_width" in case.coords
                                    else math.inf)   # inf: a single contact line
            theta_L, theta_S = float(case.theta_L), float(case.theta_S)
            limit, expected = "", (math.nan, math.nan)
            half_space = math.isinf(coords["h_over_a"]) or coords["model"] == "analytic"
            line = math.isinf(coords["half_width"])     # a drop's angles have no limit here
            if line and coords["softness"] <= 1e-3:
                limit, expected = "Young", (coords["theta_Y"], math.pi)
            elif (line and coords["softness"] >= 1e3 and coords["transmission"] == "normal"
                  and half_space):
                limit = "Neumann"
                expected = wedge.neumann_angles(coords["theta_Y"], coords["gamma_SV"])
            gradient = (float(case.max_displacement_gradient)
                        if "max_displacement_gradient" in case else math.nan)
            rows.append(dict(
                **coords, status=str(status[index]), converged=int(case.converged),
                residual=float(case.residual), iterations=int(case.iterations),
                **{key: (float(case[key]) if key in case else math.nan) for key in OPTIONAL},
                wall_time=float(case.wall_time), theta_L=theta_L, theta_S=theta_S, limit=limit,
                delta_theta_L=theta_L - expected[0], delta_theta_S=theta_S - expected[1],
                max_displacement_gradient=gradient,
                outside_linear_elasticity=int(gradient > LINEAR_ELASTICITY_LIMIT)))
    return COLUMNS, rows


def outcomes_sentence(rows):
    """How the cases ended, and the converged ones against their exact limits (rows of
    :func:`table`)."""
    sentences = [converged_sentence([(row_label(r), r["status"]) for r in rows])]
    limited = [r for r in rows if r["converged"] == 1 and r["limit"]]
    if limited:
        worst = max(limited, key=lambda r: max(abs(r["delta_theta_L"]), abs(r["delta_theta_S"])))
        sentences.append(
            f"Of the {count(len(limited), 'converged case')} with an exact limit, the "
            f"farthest from it is {row_label(worst)} ({worst['limit']}: theta_L off by "
            f"{number(worst['delta_theta_L'])} rad, theta_S by "
            f"{number(worst['delta_theta_S'])} rad).")
    outside = sum(r["outside_linear_elasticity"] for r in rows if r["converged"] == 1)
    times = [r["wall_time"] for r in rows if math.isfinite(r["wall_time"])]
    sentences.append(f"Converged cases outside linear elasticity (largest surface displacement "
                     f"gradient above {config_value(LINEAR_ELASTICITY_LIMIT)}): {outside}; wall "
                     f"times {value_range(times)} s.")
    return " ".join(sentences)


def table_caption(table, studies):
    """What the columns are, how the cases ended and the worst distance to a limit."""
    return caption_text([
        f"One row per case of {study_names(studies)}: how its solve ended (``status``), its "
        f"cost, its angles and their distance to the exact limit where one applies (Young at "
        f"softness up to 1e-3; Neumann for normal transmission on a half-space from softness "
        f"1e3), the angles at the corner scale (the faces' chords 5-10 a from the line) and "
        f"the ridge's height (a) with its error estimate, and a drop's apparent angle "
        f"(``theta_macro``, rad; ``half_width`` R/a, inf for a single line) with its error "
        f"estimate, where the model has them.",
        outcomes_sentence(table[1])])
