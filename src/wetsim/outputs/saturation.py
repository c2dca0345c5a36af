"""Table ``saturation``: paper Fig. 1c, the solid angle at the scale h of the layer against
the one at a.

When gamma/E reaches h (``softness_over_h`` of order 1 and above) the deformation
saturates and the paper states that the solid angle measured at h becomes the
microscopic one: ``theta_S_difference`` = theta_S (at ``measure_distance``) - theta_S at h
shows how closely.

Reads the datasets of elastic studies on layers (their DFT cases); writes one row per
case.  :func:`saturation_sentence` is also quoted by the caption of figure
``fig1c_saturation``.
"""

from wetsim.outputs.common import (
    caption_text,
    count,
    elastic_series,
    number,
    sentence,
    study_names,
    value_range,
)

COLUMNS = ("transmission", "theta_Y", "gamma_SV", "h_over_a", "softness", "softness_over_h",
           "converged", "theta_S", "theta_S_at_h", "theta_S_difference", "ridge_height_over_h")


def table(datasets):
    """One row per DFT case: theta_S at a and at h, and the ridge height over h."""
    rows = []
    for ds in datasets:
        for selection, series in elastic_series(ds.sel(model=["dft"])):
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
    return COLUMNS, rows


def saturation_sentence(rows):
    """theta_S at a against theta_S at h, above and below gamma/(E h) = 1 (rows of
    :func:`table`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No elastic DFT case converged."
    parts = []
    for name, mine in (("at gamma/(E h) >= 1", [r for r in ok if r["softness_over_h"] >= 1]),
                       ("below", [r for r in ok if r["softness_over_h"] < 1])):
        if mine:
            ratio = [r["softness_over_h"] for r in mine]
            difference = max(abs(r["theta_S_difference"]) for r in mine)
            ridge = max(r["ridge_height_over_h"] for r in mine)
            parts.append(
                f"{name} ({count(len(mine), 'case')}, gamma/(E h) {value_range(ratio)}) "
                f"theta_S at a and at h differ by at most {number(difference)} rad, the ridge "
                f"height is at most {number(ridge)} h")
        else:
            parts.append(f"no converged case {name}")
    text = sentence(parts)
    return text[0].upper() + text[1:]


def table_caption(table, studies):
    """What the saturation means and how closely the two solid angles agree."""
    return caption_text([
        f"The solid angle at ``measure_distance`` against the one at the layer scale h, paper "
        f"Fig. 1c, from {study_names(studies)}: the paper states that once gamma/E reaches h "
        f"the solid angle at h becomes the microscopic one (``theta_S_difference`` = theta_S "
        f"- ``theta_S_at_h``).",
        saturation_sentence(table[1])])
