"""Comparison tables drawn from study datasets, written as CSV and Markdown."""

import csv
import itertools
import math

from wetsim import wedge

LIMIT_COLUMNS = ("model", "transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "limit",
                 "converged", "theta_L", "theta_S", "theta_L_limit", "theta_S_limit",
                 "delta_theta_L", "delta_theta_S")


def limits(ds):
    """Model against the exact limits at both ends of the softness grid.

    Smallest softness: Young (theta_L = theta_Y, theta_S = pi).  Largest
    softness: Neumann's angles (supplement eq. explicitneumann) for normal
    transmission; for vectorial transmission the root of f_z = 0 of eq. 8,
    the soft limit of that model.
    """
    rows = []
    softness = ds.softness.values
    for model, transmission, theta_Y, gamma_SV, h_over_a, substrate_angle in itertools.product(
            ds.model.values, ds.transmission.values, ds.theta_Y.values, ds.gamma_SV.values,
            ds.h_over_a.values, ds.substrate_angle.values):
        sel = ds.sel(model=model, transmission=transmission, theta_Y=theta_Y, gamma_SV=gamma_SV,
                     h_over_a=h_over_a, substrate_angle=substrate_angle)
        ends = [("Young", softness.min(), (theta_Y, math.pi))]
        if transmission == "normal":
            try:
                ends.append(("Neumann", softness.max(), wedge.neumann_angles(theta_Y, gamma_SV)))
            except ValueError:
                pass
        elif transmission == "vectorial":
            soft = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
            ends.append(("vectorial soft limit (f_z = 0, eq. 8)", softness.max(),
                         (soft.theta_L, soft.theta_S)))
        for limit, s, (theta_L_limit, theta_S_limit) in ends:
            case = sel.sel(softness=s)
            theta_L, theta_S = float(case.theta_L), float(case.theta_S)
            rows.append(dict(
                model=str(model), transmission=str(transmission), theta_Y=float(theta_Y),
                gamma_SV=float(gamma_SV), h_over_a=float(h_over_a), softness=float(s),
                limit=limit, converged=int(case.converged), theta_L=theta_L, theta_S=theta_S,
                theta_L_limit=theta_L_limit, theta_S_limit=theta_S_limit,
                delta_theta_L=theta_L - theta_L_limit, delta_theta_S=theta_S - theta_S_limit))
    return LIMIT_COLUMNS, rows


def _text(value):
    if isinstance(value, float):
        return "inf" if math.isinf(value) else f"{value:.6g}"
    return str(value)


def write(table, csv_path, md_path):
    """Write ``(columns, rows)`` as CSV and as a Markdown table."""
    columns, rows = table
    with open(csv_path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    with open(md_path, "w") as handle:
        handle.write("| " + " | ".join(columns) + " |\n")
        handle.write("|" + "---|" * len(columns) + "\n")
        for row in rows:
            handle.write("| " + " | ".join(_text(row[c]) for c in columns) + " |\n")


FIG2_COLUMNS = ("theta_Y", "gamma_SV", "theta_S", "converged", "theta_L_dft", "theta_L_error",
                "theta_L_eq3", "delta_theta_L", "theta_micro", "residual", "iterations",
                "wall_time")


def fig2_dft_vs_eq3(ds):
    """DFT liquid angle on rigid wedges against eq. 3 (paper Fig. 2).

    ``theta_L_error`` is the solver's estimated discretisation error, so a
    difference ``delta_theta_L`` well above it is physics, not numerics.
    """
    rows = []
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
    return FIG2_COLUMNS, rows


TABLES = {"limits": limits, "fig2_dft_vs_eq3": fig2_dft_vs_eq3}
