"""Table ``drops``: finite drops on a rigid flat solid against Young's and Laplace's laws
(docs/theory.md section 4.6): ``delta_theta_macro`` = theta_macro - theta_Y,
``laplace_law`` = laplace_pressure * macro_radius - 1, ``f_z`` the net force on the solid
(zero).

Reads the datasets of drop studies (DFT, rigid flat solid, swept half-width R); writes
one row per drop.
"""

import numpy as np

from wetsim.outputs.common import (
    caption_text,
    config_value,
    converged_sentence,
    number,
    sentence,
    study_names,
)

COLUMNS = ("theta_Y", "gamma_SV", "half_width", "converged", "theta_macro",
           "delta_theta_macro", "theta_macro_error", "laplace_pressure", "macro_radius",
           "laplace_law", "laplace_pressure_error", "f_z", "theta_L", "theta_micro",
           "apex_height", "drop_area", "n_nodes", "wall_time")


def table(datasets):
    """One row per drop: its apparent angle against Young's, Laplace's law, the net force."""
    rows = []
    for ds in datasets:
        if "theta_macro" not in ds:
            continue
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            if not np.isfinite(float(case.half_width)) or not np.isfinite(
                    float(case.converged)):
                continue
            values = {name: float(case[name]) for name in COLUMNS
                      if name in case.data_vars and name != "converged"}
            rows.append(dict(
                theta_Y=float(case.theta_Y), gamma_SV=float(case.gamma_SV),
                half_width=float(case.half_width), converged=int(case.converged), **values,
                delta_theta_macro=values["theta_macro"] - float(case.theta_Y),
                laplace_law=values["laplace_pressure"] * values["macro_radius"] - 1.0))
    return COLUMNS, rows


def table_caption(table, studies):
    """What the columns are, how many drops converged, and each drop's distances."""
    rows = table[1]
    parts = [f"R = {config_value(r['half_width'])} a: theta_macro - theta_Y = "
             f"{number(r['delta_theta_macro'])} (estimated error "
             f"{number(r['theta_macro_error'])}), p R_c - 1 = {number(r['laplace_law'])}, "
             f"f_z = {number(r['f_z'])}, {number(r['wall_time'])} s" for r in rows
             if r["converged"]]
    return caption_text([
        f"Finite two-dimensional drops on a rigid flat solid (docs/theory.md section 4.6), "
        f"from {study_names(studies)}: the apparent angle of the circle fitted to the cap "
        f"beyond 10 a and 10 % of R from the lines against Young's (``delta_theta_macro``), "
        f"Laplace's law (``laplace_law`` = p R_c - 1), the net force on the solid (``f_z``, "
        f"zero in equilibrium), the angles at a and at the line, the cost.",
        converged_sentence([(f"R = {config_value(r['half_width'])}",
                             "converged" if r["converged"] else "not converged")
                            for r in rows], "drop"),
        ("The drops: " + sentence(parts)) if parts else "No converged drop."])
