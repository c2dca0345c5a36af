"""Table ``lens_vs_neumann``: the DFT liquid lens against Neumann's triangle (W11), and the
coupled normal solver's soft end against the lens (docs/theory.md section 4.5).

``delta_theta_*_far``: the far-field angles minus Neumann's.  ``coupled_*``: the coupled
normal-transmission case at the largest converged softness of the other studies, its
angles at a and their distance to the lens's; ``coupled_distances`` lists ``softness:
max(|delta theta_L|, |delta theta_S|)`` over the converged softnesses of that series.

Reads the datasets of lens studies (liquid substrate, DFT) and of coupled
normal-transmission studies at the same theta_Y and gamma_SV; writes one row per tension
set of the lens.  :func:`lens_sentence` is also quoted by the caption of figure
``lens_profiles``.
"""

import math

import numpy as np

from wetsim.outputs.common import (
    caption_text,
    config_value,
    is_lens,
    is_rigid,
    number,
    sentence,
    study_names,
)
from wetsim.physics import wedge

COLUMNS = ("theta_Y", "gamma_SV", "gamma_SL", "converged", "theta_L_neumann",
           "theta_S_neumann", "theta_L_far", "theta_S_far", "delta_theta_L_far",
           "delta_theta_S_far", "theta_L_far_error", "theta_S_far_error", "theta_L",
           "theta_S", "theta_micro", "theta_micro_substrate", "theta_micro_vapour",
           "lv_curved_length", "wet_curved_length", "dry_curved_length", "wall_time",
           "coupled_softness", "coupled_h_over_a", "coupled_theta_L", "coupled_theta_S",
           "coupled_delta_theta_L", "coupled_delta_theta_S", "coupled_distances")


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
        if is_lens(ds) or is_rigid(ds) or "dft" not in ds.model.values:
            continue
        if "normal" not in ds.transmission.values or theta_Y not in ds.theta_Y.values \
                or gamma_SV not in ds.gamma_SV.values:
            continue
        for h in ds.h_over_a.values:
            yield float(h), ds.sel(model="dft", transmission="normal", theta_Y=theta_Y,
                                   gamma_SV=gamma_SV, h_over_a=h).squeeze(("substrate_angle",
                                                                           "half_width"))


def table(datasets):
    """One row per lens case: its angles against Neumann's, and the coupled soft end's."""
    rows = []
    for theta_Y, gamma_SV, case in lens_cases(datasets):
        neumann = wedge.neumann_angles(theta_Y, gamma_SV)
        lens = {name: float(case[name]) for name in COLUMNS if name in case.data_vars
                and name != "converged"}
        row = dict(theta_Y=theta_Y, gamma_SV=gamma_SV, gamma_SL=gamma_SV - math.cos(theta_Y),
                   converged=int(case.converged), theta_L_neumann=neumann[0],
                   theta_S_neumann=neumann[1], **lens,
                   delta_theta_L_far=lens["theta_L_far"] - neumann[0],
                   delta_theta_S_far=lens["theta_S_far"] - neumann[1],
                   **dict.fromkeys(COLUMNS[-7:], math.nan))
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
    return COLUMNS, rows


def lens_sentence(rows):
    """The lens's far angles against Neumann's, its microscopic angles and curved lengths,
    and how close the coupled normal solver's soft end comes (rows of :func:`table`)."""
    parts, soft_end = [], []
    for row in rows:
        label = f"gamma_SV = {config_value(row['gamma_SV'])}"
        if not row["converged"]:
            parts.append(f"{label}: not converged")
            continue
        parts.append(
            f"{label}: far (theta_L, theta_S) = ({row['theta_L_far']:.5f}, "
            f"{row['theta_S_far']:.5f}) against Neumann's ({row['theta_L_neumann']:.5f}, "
            f"{row['theta_S_neumann']:.5f}), differences {number(row['delta_theta_L_far'])} "
            f"and {number(row['delta_theta_S_far'])} rad (estimated errors "
            f"{number(row['theta_L_far_error'])}, {number(row['theta_S_far_error'])}); at the "
            f"line the liquid, substrate and vapour angles are {number(row['theta_micro'])}, "
            f"{number(row['theta_micro_substrate'])}, {number(row['theta_micro_vapour'])}; the "
            f"interfaces are curved over {number(row['lv_curved_length'])} a (LV), "
            f"{number(row['wet_curved_length'])} a (SL), {number(row['dry_curved_length'])} a "
            f"(SV)")
        if row["coupled_distances"]:
            soft_end.append(f"{label} (h/a = {config_value(row['coupled_h_over_a'])}): "
                            f"{row['coupled_distances']}")
    text = "The lens: " + sentence(parts) if parts else "No lens case."
    if soft_end:
        text += (" The coupled normal solver's angles at a against the lens's, largest "
                 "difference by softness: " + sentence(soft_end))
    return text


def table_caption(table, studies):
    """What the columns are, and the lens against Neumann's and the coupled soft end."""
    return caption_text([
        f"The DFT liquid lens against Neumann's triangle, from {study_names(studies)}: one row "
        f"per tension set; ``delta_theta_*_far`` are the far-field angles minus Neumann's, "
        f"``theta_L``, ``theta_S`` the angles on chords of a, ``theta_micro*`` the angles of "
        f"the liquid, the substrate and the vapour at the line, ``*_curved_length`` the "
        f"arclength beyond which each interface turns less than 1e-3 rad from its far ray. "
        f"``coupled_*``: the coupled normal-transmission solver at its largest converged "
        f"softness, against the lens at a.",
        lens_sentence(table[1])])
