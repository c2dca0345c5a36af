"""Figure and table ``ridge_across_scales``: the coupled DFT's ridge against the continuum
ridge of the same tensions and net force (docs/theory.md section 4.7), from the molecular
scale a to 1e4 a.

Every coupled wedge case records the continuum ridge on its own nodes (``u_z_continuum``)
and the largest distance between the two beyond 10 a and 50 a (``continuum_mismatch_10a``,
``_50a``; within 50 a the DFT's stress differs from the continuum's by construction,
(H3)).  The figure draws, for each transmission, the DFT case of the largest softness
that converged: both ridges against the distance from the line on a log axis (wet and dry
faces), and their difference over the ridge's height.  The table has one row per coupled
wedge case of its studies.

Reads the case files of its studies for the figure (the profiles) and their datasets for
the table and both captions.
"""

import re

import matplotlib.pyplot as plt
import numpy as np

from wetsim.outputs import style
from wetsim.outputs.common import (
    caption_text,
    converged_sentence,
    elastic_series,
    from_studies,
    number,
    outcomes,
    sentence,
    study_names,
)

READS_CASE_FILES = True
#: The figure's distances from the line, a.
WINDOW = (1.0, 1e4)
#: A case's distance to the continuum ridge beyond ``d`` a (wetsim.cases.solver's
#: MISMATCH_DISTANCES, read from the variables' names so that no solver code is imported).
MISMATCH = re.compile(r"continuum_mismatch_([0-9.]+)a")


def mismatches(datasets):
    """``[(distance, variable), ...]``, nearest first: the distances to the continuum ridge
    that the datasets hold."""
    found = {(float(match.group(1)), name) for ds in datasets for name in ds.data_vars
             if (match := MISMATCH.fullmatch(name))}
    return sorted(found)


def near_field_edge(datasets):
    """The farthest distance of :func:`mismatches` (a), NaN if none is recorded."""
    found = mismatches(datasets)
    return found[-1][0] if found else np.nan


def _drawn_cases(cases):
    """Per transmission, the converged coupled wedge case of the largest softness."""
    chosen = {}
    for case in cases:
        if "u_z_continuum" not in case or int(case.converged.squeeze()) != 1:
            continue
        transmission = str(case.transmission.values[0])
        softness = float(case.softness.values[0])
        if softness > chosen.get(transmission, (-1.0, None))[0]:
            chosen[transmission] = (softness, case)
    return [chosen[t][1] for t in sorted(chosen)]


def draw(datasets, cases, paths):
    """Two rows per transmission's case: the ridges, and their difference over the height."""
    shown = _drawn_cases(cases)
    fig, axes = plt.subplots(2, max(1, len(shown)), figsize=(4.2 * max(1, len(shown)), 5.6),
                             layout="constrained", squeeze=False, sharex=True)
    for column, case in zip(axes.T, shown):
        x, dft, continuum = (np.asarray(case[name].values)
                             for name in ("x_solid", "u_z", "u_z_continuum"))
        height = float(case.ridge_height.squeeze())
        for side, sign, shade in (("wet", -1.0, "k"), ("dry", 1.0, "0.5")):
            on = (sign * x >= WINDOW[0]) & (sign * x <= WINDOW[1])
            distance = sign * x[on]
            column[0].plot(distance, dft[on], color=shade, lw=1.4, label=f"DFT, {side} face")
            column[0].plot(distance, continuum[on], color="C1" if side == "wet" else "C2",
                           ls="--", lw=1.1, label=f"continuum, {side} face")
            column[1].plot(distance, np.abs(dft[on] - continuum[on]) / abs(height),
                           color=shade, lw=1.2, label=f"{side} face")
        for ax in column:
            ax.set_xscale("log")
            ax.axvline(near_field_edge(datasets), color="0.7", lw=0.8, ls=":")
        column[1].set_yscale("log")
        s, h = float(case.softness.values[0]), float(case.h_over_a.values[0])
        column[0].set_title(f"{case.transmission.values[0]} transmission, "
                            rf"$\gamma/Ea$ = {s:g}, $h/a$ = {h:g}", fontsize=8)
        column[0].set_ylabel("u_z / a")
        column[1].set_ylabel("|DFT - continuum| / ridge height")
        column[1].set_xlabel("distance from the line / a")
        column[0].legend(fontsize=6)
        column[1].legend(fontsize=6)
    style.save(fig, paths)


def table(datasets):
    """One row per coupled wedge case: its ridge and its distances to the continuum's."""
    names = [name for _, name in mismatches(datasets)]
    columns = ("transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "converged",
               "ridge_height", *names, *(f"{name}_over_height" for name in names),
               "max_displacement_gradient")
    rows = []
    for ds in datasets:
        for selection, series in elastic_series(ds.sel(model=["dft"])):
            for i, softness in enumerate(series.softness.values):
                case = series.isel(softness=i)
                height = float(case.ridge_height)
                mismatch = {name: float(case[name]) if name in case else np.nan
                            for name in names}
                rows.append(dict(
                    transmission=str(selection["transmission"]),
                    theta_Y=float(selection["theta_Y"]), gamma_SV=float(selection["gamma_SV"]),
                    h_over_a=float(selection["h_over_a"]), softness=float(softness),
                    converged=int(case.converged), ridge_height=height, **mismatch,
                    **{f"{name}_over_height": value / abs(height)
                       for name, value in mismatch.items()},
                    max_displacement_gradient=float(case.max_displacement_gradient)))
    return columns, rows


def mismatch_sentence(table):
    """The largest distance beyond the farthest window over the ridge's height, per
    transmission."""
    columns, rows = table
    far = next((c for c in reversed(columns) if c.endswith("_over_height")), None)
    if far is None:
        return "No distance to the continuum ridge is recorded."
    distance = MISMATCH.fullmatch(far.removesuffix("_over_height")).group(1)
    parts = []
    for transmission in sorted({row["transmission"] for row in rows}):
        mine = [row for row in rows if row["transmission"] == transmission
                and row["converged"] == 1 and np.isfinite(row[far])]
        if mine:
            worst = max(mine, key=lambda row: row[far])
            parts.append(f"with {transmission} transmission the DFT ridge lies within "
                         f"{number(worst[far])} of its height from the continuum ridge beyond "
                         f"{distance} a (the worst case, softness "
                         f"{number(worst['softness'])}, h/a {number(worst['h_over_a'])}; "
                         f"largest |du/dx| {number(worst['max_displacement_gradient'])})")
    if not parts:
        return "No converged coupled wedge case."
    text = sentence(parts)
    return text[0].upper() + text[1:]


def figure_caption(datasets):
    """What the figure shows and how far the two ridges are apart."""
    dft = [ds.sel(model=["dft"]) for ds in datasets if "dft" in ds.model.values]
    return caption_text([
        "The ridge across scales: the coupled DFT's solid surface (grey and black) against the "
        "continuum ridge (dashed; docs/theory.md section 4.7), a membrane of the faces' "
        "tensions (T8) on the same layer under the same net force, concentrated at the line, "
        "on the same nodes; for each transmission the converged case of the largest softness, "
        "from a to 1e4 a on both faces, and below their difference over the ridge's height. "
        f"The dotted line is {near_field_edge(datasets):g} a, the edge of the DFT's exact near "
        "field, inside which the two stresses differ by construction. "
        + from_studies(datasets),
        converged_sentence(outcomes(dft), "coupled DFT case"),
        mismatch_sentence(table(datasets))])


def table_caption(table, studies):
    """What each row holds."""
    return caption_text([
        "One row per coupled DFT wedge case of " + study_names(studies) + ": its ridge "
        "height and the largest distance between its surface and the continuum ridge of the "
        "same tensions and net force (docs/theory.md section 4.7) beyond "
        + " and ".join(f"{d:g} a" for d, _ in mismatches_of(table))
        + " of the line, in a and over the ridge's height, beside the largest |du/dx|.",
        mismatch_sentence(table)])


def mismatches_of(table):
    """The ``(distance, variable)`` pairs of a table's columns."""
    return [(float(match.group(1)), column) for column in table[0]
            if (match := MISMATCH.fullmatch(column))]
