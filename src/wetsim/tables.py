"""Comparison tables drawn from study datasets, written as CSV and Markdown.

Every table function takes the list of study datasets it is drawn from and
returns ``(columns, rows)``.
"""

import csv
import itertools
import math

import numpy as np
from scipy.optimize import minimize_scalar

from wetsim import wedge
from wetsim.io import status_name
from wetsim.status import LINEAR_ELASTICITY_LIMIT

LIMIT_COLUMNS = ("model", "transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "limit",
                 "converged", "theta_L", "theta_S", "theta_L_limit", "theta_S_limit",
                 "delta_theta_L", "delta_theta_S")


def _elastic_series(ds):
    """Yield ``(labels, selection)`` for every softness series of an elastic study."""
    for values in itertools.product(ds.model.values, ds.transmission.values, ds.theta_Y.values,
                                    ds.gamma_SV.values, ds.h_over_a.values):
        selection = dict(zip(("model", "transmission", "theta_Y", "gamma_SV", "h_over_a"), values))
        series = ds.sel(selection).squeeze(("substrate_angle", "half_width"))
        if np.isfinite(series.theta_L.values).any():
            yield selection, series


def softest_corner_cases(datasets):
    """``(selection, case)``: the softest converged case of every coupled DFT softness series
    that records the angles at the corner scale (docs/theory.md section 4.4)."""
    for ds in datasets:
        if "theta_L_at_corner" not in ds:
            continue
        for selection, series in _elastic_series(ds):
            converged = np.flatnonzero(series.converged.values == 1)
            if selection["model"] == "dft" and len(converged):
                yield selection, series.isel(softness=converged[-1])


def limits(datasets):
    """Each model against the exact limits at both ends of its softness grid.

    Smallest softness: Young (theta_L = theta_Y, theta_S = pi).  Largest
    softness: Neumann's angles (supplement eq. explicitneumann) for normal
    transmission; for vectorial transmission the root of f_z = 0 of eq. 8,
    the soft limit of that model.
    """
    rows = []
    for ds in datasets:
        for selection, series in _elastic_series(ds):
            theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
            softness = series.softness.values[np.isfinite(series.theta_L.values)]
            ends = [("Young", softness.min(), (theta_Y, math.pi))]
            if selection["transmission"] == "normal":
                try:
                    ends.append(("Neumann", softness.max(), wedge.neumann_angles(theta_Y, gamma_SV)))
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
    return LIMIT_COLUMNS, rows


FIG2_COLUMNS = ("theta_Y", "gamma_SV", "theta_S", "converged", "theta_L_dft", "theta_L_error",
                "theta_L_eq3", "delta_theta_L", "theta_micro", "residual", "iterations",
                "wall_time")


def fig2_dft_vs_eq3(datasets):
    """DFT liquid angle on rigid wedges against eq. 3 (paper Fig. 2).

    ``theta_L_error`` is the solver's estimated discretisation error, so a
    difference ``delta_theta_L`` well above it is physics, not numerics.
    """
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
    return FIG2_COLUMNS, rows


FIG4_COLUMNS = ("transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "converged",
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


def fig4_dft_vs_analytic(datasets):
    """Coupled DFT-elasticity angles against the analytic model, with the best-fit closure k.

    Only converged cases enter the fit; ``k_fit`` is the same on every row
    of a series (one transmission, theta_Y, gamma_SV, h_over_a).
    """
    rows = []
    for ds in datasets:
        for selection, series in _elastic_series(ds.sel(model=["dft"])):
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
    return FIG4_COLUMNS, rows


SATURATION_COLUMNS = ("transmission", "theta_Y", "gamma_SV", "h_over_a", "softness",
                      "softness_over_h", "converged", "theta_S", "theta_S_at_h",
                      "theta_S_difference", "ridge_height_over_h")


def saturation(datasets):
    """Paper Fig. 1c: the solid angle at the scale h of the layer against the one at a.

    When gamma/E reaches h (``softness_over_h`` of order 1 and above) the
    deformation saturates and the paper states that the solid angle
    measured at h becomes the microscopic one: ``theta_S_difference`` =
    theta_S (at ``measure_distance``) - theta_S at h shows how closely.
    """
    rows = []
    for ds in datasets:
        for selection, series in _elastic_series(ds.sel(model=["dft"])):
            h = float(selection["h_over_a"])
            for i, s in enumerate(series.softness.values):
                case = series.isel(softness=i)
                theta_S, theta_S_at_h = float(case.theta_S), float(case.theta_S_at_h)
                rows.append(dict(
                    transmission=str(selection["transmission"]),
                    theta_Y=float(selection["theta_Y"]), gamma_SV=float(selection["gamma_SV"]),
                    h_over_a=h, softness=float(s), softness_over_h=float(s) / h,
                    converged=int(case.converged), theta_S=theta_S, theta_S_at_h=theta_S_at_h,
                    theta_S_difference=theta_S - theta_S_at_h,
                    ridge_height_over_h=float(case.ridge_height) / h))
    return SATURATION_COLUMNS, rows


OUTCOME_COLUMNS = ("model", "transmission", "theta_Y", "gamma_SV", "softness", "h_over_a",
                  "status", "converged", "residual", "iterations", "continuation_steps",
                  "continuation_folds", "wall_time", "theta_L", "theta_S", "limit",
                  "delta_theta_L", "delta_theta_S", "max_displacement_gradient",
                  "outside_linear_elasticity")


def case_outcomes(datasets):
    """One row per case (the hard cases' corners, a scene's cases): how each solve ended, its
    cost, its angles, and their distance to the exact limit where one applies.

    Limits: Young (theta_L = theta_Y, theta_S = pi) at softness <= 1e-3;
    Neumann (supplement eq. explicitneumann) for normal transmission on a
    half-space at softness >= 1e3 (the analytic model there at any h, as it
    knows no layer).  Elsewhere (a thin layer, vectorial transmission)
    ``limit`` is empty.
    """
    rows = []
    for ds in datasets:
        status = status_name(ds)
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            coords = {d: case[d].values.item() for d in ("model", "transmission", "theta_Y",
                                                         "gamma_SV", "softness", "h_over_a")}
            theta_L, theta_S = float(case.theta_L), float(case.theta_S)
            limit, expected = "", (math.nan, math.nan)
            half_space = math.isinf(coords["h_over_a"]) or coords["model"] == "analytic"
            if coords["softness"] <= 1e-3:
                limit, expected = "Young", (coords["theta_Y"], math.pi)
            elif coords["softness"] >= 1e3 and coords["transmission"] == "normal" and half_space:
                limit = "Neumann"
                expected = wedge.neumann_angles(coords["theta_Y"], coords["gamma_SV"])
            gradient = (float(case.max_displacement_gradient)
                        if "max_displacement_gradient" in case else math.nan)
            rows.append(dict(
                **coords, status=str(status[index]), converged=int(case.converged),
                residual=float(case.residual), iterations=int(case.iterations),
                **{key: (float(case[key]) if key in case else math.nan)
                   for key in ("continuation_steps", "continuation_folds")},
                wall_time=float(case.wall_time), theta_L=theta_L, theta_S=theta_S, limit=limit,
                delta_theta_L=theta_L - expected[0], delta_theta_S=theta_S - expected[1],
                max_displacement_gradient=gradient,
                outside_linear_elasticity=int(gradient > LINEAR_ELASTICITY_LIMIT)))
    return OUTCOME_COLUMNS, rows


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


LENS_COLUMNS = ("theta_Y", "gamma_SV", "gamma_SL", "converged", "theta_L_neumann",
                "theta_S_neumann", "theta_L_far", "theta_S_far", "delta_theta_L_far",
                "delta_theta_S_far", "theta_L_far_error", "theta_S_far_error", "theta_L",
                "theta_S", "theta_micro", "theta_micro_substrate", "theta_micro_vapour",
                "lv_curved_length", "wet_curved_length", "dry_curved_length", "wall_time",
                "coupled_softness", "coupled_h_over_a", "coupled_theta_L", "coupled_theta_S",
                "coupled_delta_theta_L", "coupled_delta_theta_S", "coupled_distances")


def is_lens(ds):
    """A study of liquid substrates (softness inf, no transmission)."""
    return bool(np.isinf(ds.softness.values).all()) and list(ds.transmission.values) == ["none"]


def lens_cases(datasets):
    """``(theta_Y, gamma_SV, case)`` of every DFT liquid-lens case of ``datasets``."""
    for ds in datasets:
        if not (is_lens(ds) and "dft" in ds.model.values):
            continue
        lenses = ds.sel(model="dft").squeeze(("transmission", "softness", "h_over_a",
                                              "substrate_angle", "half_width"))
        for theta_Y in lenses.theta_Y.values:
            for gamma_SV in lenses.gamma_SV.values:
                case = lenses.sel(theta_Y=theta_Y, gamma_SV=gamma_SV)
                if np.isfinite(case.converged.values):
                    yield float(theta_Y), float(gamma_SV), case


def _coupled_normal_series(datasets, theta_Y, gamma_SV):
    """The coupled normal-transmission DFT cases at ``theta_Y``, ``gamma_SV``: ``(h, series)``."""
    for ds in datasets:
        if is_lens(ds) or bool((ds.softness == 0).all()) or "dft" not in ds.model.values:
            continue
        if "normal" not in ds.transmission.values or theta_Y not in ds.theta_Y.values \
                or gamma_SV not in ds.gamma_SV.values:
            continue
        for h in ds.h_over_a.values:
            yield float(h), ds.sel(model="dft", transmission="normal", theta_Y=theta_Y,
                                   gamma_SV=gamma_SV, h_over_a=h).squeeze(("substrate_angle",
                                                                           "half_width"))


def lens_vs_neumann(datasets):
    """The DFT liquid lens against Neumann's triangle (W11), and the coupled normal solver's
    soft end against the lens (docs/theory.md section 4.5).

    ``delta_theta_*_far``: the far-field angles minus Neumann's.  ``coupled_*``: the
    coupled normal-transmission case at the largest converged softness of the other
    studies, its angles at a and their distance to the lens's; ``coupled_distances``
    lists ``softness: max(|delta theta_L|, |delta theta_S|)`` over the converged
    softnesses of that series.
    """
    rows = []
    for theta_Y, gamma_SV, case in lens_cases(datasets):
        neumann = wedge.neumann_angles(theta_Y, gamma_SV)
        lens = {name: float(case[name]) for name in LENS_COLUMNS if name in case.data_vars
                and name != "converged"}
        row = dict(theta_Y=theta_Y, gamma_SV=gamma_SV, gamma_SL=gamma_SV - math.cos(theta_Y),
                   converged=int(case.converged), theta_L_neumann=neumann[0],
                   theta_S_neumann=neumann[1], **lens,
                   delta_theta_L_far=lens["theta_L_far"] - neumann[0],
                   delta_theta_S_far=lens["theta_S_far"] - neumann[1],
                   **dict.fromkeys(LENS_COLUMNS[-7:], math.nan))
        row["coupled_distances"] = ""
        for h, series in _coupled_normal_series(datasets, theta_Y, gamma_SV):
            converged = np.flatnonzero((series.converged.values == 1)
                                       & np.isfinite(series.softness.values))
            if not len(converged):
                continue
            distances = []
            for index in converged:
                point = series.isel(softness=index)
                distance = max(abs(float(point.theta_L) - lens["theta_L"]),
                               abs(float(point.theta_S) - lens["theta_S"]))
                distances.append(f"{float(point.softness):g}: {distance:.2g}")
            softest = series.isel(softness=converged[-1])
            row.update(coupled_softness=float(softest.softness), coupled_h_over_a=h,
                       coupled_theta_L=float(softest.theta_L),
                       coupled_theta_S=float(softest.theta_S),
                       coupled_delta_theta_L=float(softest.theta_L) - lens["theta_L"],
                       coupled_delta_theta_S=float(softest.theta_S) - lens["theta_S"],
                       coupled_distances="; ".join(distances))
        rows.append(row)
    return LENS_COLUMNS, rows


DROP_COLUMNS = ("theta_Y", "gamma_SV", "half_width", "converged", "theta_macro",
                "delta_theta_macro", "theta_macro_error", "laplace_pressure", "macro_radius",
                "laplace_law", "laplace_pressure_error", "f_z", "theta_L", "theta_micro",
                "apex_height", "drop_area", "n_nodes", "wall_time")


def drops(datasets):
    """Finite drops on a rigid flat solid against Young's and Laplace's laws (docs/theory.md
    section 4.6): ``delta_theta_macro`` = theta_macro - theta_Y, ``laplace_law`` =
    laplace_pressure * macro_radius - 1, ``f_z`` the net force on the solid (zero)."""
    rows = []
    for ds in datasets:
        if "theta_macro" not in ds:
            continue
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            if not np.isfinite(float(case.half_width)) or not np.isfinite(
                    float(case.converged)):
                continue
            values = {name: float(case[name]) for name in DROP_COLUMNS
                      if name in case.data_vars and name != "converged"}
            rows.append(dict(
                theta_Y=float(case.theta_Y), gamma_SV=float(case.gamma_SV),
                half_width=float(case.half_width), converged=int(case.converged), **values,
                delta_theta_macro=values["theta_macro"] - float(case.theta_Y),
                laplace_law=values["laplace_pressure"] * values["macro_radius"] - 1.0))
    return DROP_COLUMNS, rows


TRANSITION_COLUMNS = ("theta_Y", "gamma_SV", "h_over_a", "half_width", "cases",
                      "converged", "theta_L_stiffest", "theta_L_softest", "theta_L_limit",
                      "micro_half_softness", "theta_macro_softest", "theta_macro_limit",
                      "macro_half_softness", "macro_half_softness_over_R", "max_abs_f_z",
                      "mean_wall_time")


def drop_series(datasets):
    """``(selection, series)``: every softness series of elastic drops (one R, one layer)."""
    for ds in datasets:
        if "theta_macro" not in ds or bool((ds.softness == 0).all()):
            continue
        for values in itertools.product(ds.theta_Y.values, ds.gamma_SV.values,
                                        ds.h_over_a.values, ds.half_width.values):
            selection = dict(zip(("theta_Y", "gamma_SV", "h_over_a", "half_width"), values))
            series = ds.sel(model="dft", transmission="normal", **selection).squeeze(
                "substrate_angle")
            if np.isfinite(series.converged.values).any():
                yield selection, series


def half_way(softness, angle, target):
    """The softness where ``angle`` crosses ``target`` (log-linear interpolation between the
    two cases that bracket it); NaN if no two do."""
    for k in range(len(angle) - 1):
        a, b = angle[k] - target, angle[k + 1] - target
        if a == 0.0:
            return float(softness[k])
        if a * b < 0.0:
            weight = a / (a - b)
            return float(10 ** ((1 - weight) * math.log10(softness[k])
                                + weight * math.log10(softness[k + 1])))
    return math.nan


def drop_soft_limits(theta_Y, gamma_SV):
    """``(theta_L, theta_macro)`` of a drop on an infinitely soft solid: Neumann's liquid
    angle at the line (W11), and the angle of the cap with the far, level substrate of a
    liquid lens, ``theta_L + theta_S - pi`` with Neumann's angles (section 4.5)."""
    theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
    return theta_L, theta_L + theta_S - math.pi


def double_transition(datasets):
    """Where each angle of the drops moves (docs/theory.md section 4.6): per half-width R, the
    softness at which the angle at a (``theta_L``, the microscopic one) has moved half-way
    from its stiffest converged value to Neumann's, and the apparent angle
    (``theta_macro``) half-way from Young's to the lens's (:func:`drop_soft_limits`); the
    latter also in units of R (gamma/(E R)); the largest net force on the solid over the
    converged cases (zero in equilibrium: the lines' pull against the Laplace pressure)."""
    rows = []
    for selection, series in drop_series(datasets):
        ok = (series.converged.values == 1) & np.isfinite(series.theta_macro.values)
        softness = series.softness.values[ok]
        micro, macro = series.theta_L.values[ok], series.theta_macro.values[ok]
        theta_Y, R = float(selection["theta_Y"]), float(selection["half_width"])
        micro_limit, macro_limit = drop_soft_limits(theta_Y, float(selection["gamma_SV"]))
        first = lambda values: float(values[0]) if len(values) else math.nan   # noqa: E731
        last = lambda values: float(values[-1]) if len(values) else math.nan    # noqa: E731
        micro_half = (half_way(softness, micro, 0.5 * (micro[0] + micro_limit))
                      if len(micro) else math.nan)
        macro_half = half_way(softness, macro, 0.5 * (theta_Y + macro_limit))
        rows.append(dict(
            theta_Y=theta_Y, gamma_SV=float(selection["gamma_SV"]),
            h_over_a=float(selection["h_over_a"]), half_width=R,
            cases=len(series.softness), converged=int(ok.sum()),
            theta_L_stiffest=first(micro), theta_L_softest=last(micro),
            theta_L_limit=micro_limit, micro_half_softness=micro_half,
            theta_macro_softest=last(macro), theta_macro_limit=macro_limit,
            macro_half_softness=macro_half, macro_half_softness_over_R=macro_half / R,
            max_abs_f_z=float(np.max(np.abs(series.f_z.values[ok]))) if ok.any() else math.nan,
            mean_wall_time=float(np.nanmean(series.wall_time.values))))
    return TRANSITION_COLUMNS, rows


TABLES = {"stress": case_outcomes, "cases": case_outcomes, "limits": limits, "fig2_dft_vs_eq3": fig2_dft_vs_eq3,
          "fig4_dft_vs_analytic": fig4_dft_vs_analytic, "saturation": saturation,
          "lens_vs_neumann": lens_vs_neumann, "drops": drops,
          "double_transition": double_transition}
