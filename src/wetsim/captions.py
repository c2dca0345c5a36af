"""The report's captions: what each figure and table shows, from which studies, which
paper figure it reproduces, and how the numerics compare, with the measured numbers.

Figure captions take the study datasets the figure is drawn from; table captions take
the table ``(columns, rows)`` (:mod:`wetsim.tables`) and the names of its studies; the
accuracy-cost captions take the rows of :func:`wetsim.accuracy.accuracy_table` or of
:func:`wetsim.accuracy.propose_presets`.  Each returns reStructuredText, one paragraph
a line, that the workflow writes next to the figure or table and that the report's
caption template includes.  :func:`html_table` is the report's view of a table.

The comparisons are those of the tables (eq. 3, the analytic model, the exact limits;
docs/theory.md sections 1.1-1.5); a figure's caption computes them with the table
functions from the figure's datasets.
"""

import html
import math

import numpy as np

from wetsim import corner, tables, wedge
from wetsim.io import status_name
from wetsim.status import LINEAR_ELASTICITY_LIMIT

#: Failed cases named in a caption; the others are counted.
MAX_LISTED = 6
#: Coordinates that name a case, and how a caption writes them.
CASE_DIMS = {"transmission": "", "theta_Y": "theta_Y", "gamma_SV": "gamma_SV",
             "softness": "softness", "h_over_a": "h/a", "substrate_angle": "theta_S",
             "half_width": "R/a"}


def number(value):
    """A measured number, 3 significant digits: ``0.96``, ``2.14e-3``, ``1.2e4``, ``1e-3``."""
    value = float(value)
    text = f"{value:.3g}"
    if math.isfinite(value) and ("e" in text or 0 < abs(value) < 1e-2):
        mantissa, exponent = f"{value:.2e}".split("e")
        text = f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"
    return text


def _count(n, noun):
    """``1 case``, ``2 cases``, ``3 series``."""
    return f"{n} {noun}" if n == 1 or noun.endswith("series") else f"{n} {noun}s"


def _range(values):
    """``0.96`` for one value, else ``from 0.5 to 0.96``."""
    low, high = number(min(values)), number(max(values))
    return low if low == high else f"from {low} to {high}"


def _value(value):
    """A parameter value as written in the config: ``0.96``, ``1000``, ``inf``, ``normal``."""
    return f"{value:g}" if isinstance(value, (float, np.floating, int, np.integer)) else str(value)


def _grid(values):
    """A swept parameter's values: ``0.96``, ``0.01, 3, 100``, ``21 values from 1.6 to 3.14``."""
    values = sorted(float(v) for v in values)
    if len(values) <= 4:
        return ", ".join(_value(v) for v in values)
    return f"{len(values)} values from {_value(values[0])} to {_value(values[-1])}"


def _sentence(parts):
    """Clauses joined into one sentence."""
    return "; ".join(parts) + "."


def _text(paragraphs):
    """Paragraphs as reStructuredText."""
    return "\n\n".join(paragraphs) + "\n"


def _is_rigid(ds):
    """A study on a rigid solid (every softness 0)."""
    return bool((ds.softness == 0).all())


def _has_dft(ds):
    """A study with DFT cases."""
    return "dft" in ds.model.values


def _studies(names):
    """Study names as literals."""
    return ", ".join(f"``{name}``" for name in names)


def study_text(ds):
    """The study of a dataset and its swept parameters."""
    parts = [f"models {', '.join(map(str, ds.model.values))}",
             f"theta_Y {_grid(ds.theta_Y.values)} rad", f"gamma_SV {_grid(ds.gamma_SV.values)}"]
    if _is_rigid(ds):
        parts.append(f"rigid solid, theta_S {_grid(ds.substrate_angle.values)} rad")
    elif tables.is_lens(ds):
        parts.append("liquid substrate (the lens)")
    else:
        parts += [f"elastic solid, softness gamma/(E a) {_grid(ds.softness.values)}",
                  f"h/a {_grid(ds.h_over_a.values)}",
                  f"transmission {', '.join(map(str, ds.transmission.values))}"]
    return f"study ``{ds.attrs['study']}`` ({'; '.join(parts)})"


def _from(datasets):
    """``From study ... and study ....``"""
    return "From " + " and ".join(study_text(ds) for ds in datasets) + "."


def outcomes(datasets):
    """``(label, status)`` of every case of ``datasets``; the label names the study, the
    model and the coordinates the study sweeps."""
    result = []
    for ds in datasets:
        status = status_name(ds)
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            words = [str(case.model.values.item())]
            words += [(f"{name} = " if name else "") + _value(case[dim].values.item())
                      for dim, name in CASE_DIMS.items() if ds.sizes[dim] > 1]
            result.append((f"{ds.attrs['study']}: {', '.join(words)}", str(status[index])))
    return result


def converged_sentence(cases, noun="case"):
    """``N of M cases converged; failed: ...`` from ``(label, status)`` pairs."""
    failed = [f"{label} ({status})" for label, status in cases if status != "converged"]
    text = f"{len(cases) - len(failed)} of {_count(len(cases), noun)} converged"
    if failed:
        text += "; failed: " + "; ".join(failed[:MAX_LISTED])
        if len(failed) > MAX_LISTED:
            text += f"; and {len(failed) - MAX_LISTED} more"
    return text + "."


def _row_label(row):
    """A table row's case: model, transmission and its coordinates."""
    words = [row["model"], row["transmission"]] + [
        f"{name} = {_value(row[dim])}" for dim, name in CASE_DIMS.items()
        if name and dim in row]
    return ", ".join(words)


# --- comparisons, from the rows of the tables ------------------------------------------


def eq3_sentence(rows):
    """How far the DFT liquid angle on rigid wedges lies from eq. 3 (rows of
    :func:`wetsim.tables.fig2_dft_vs_eq3`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No DFT case on a rigid wedge converged."
    worst = max(ok, key=lambda r: abs(r["delta_theta_L"]))
    deltas = [r["delta_theta_L"] for r in ok]
    error = np.nanmax([r["theta_L_error"] for r in ok]) if any(
        np.isfinite(r["theta_L_error"]) for r in ok) else math.nan
    return (f"The DFT liquid angle differs from eq. 3 by at most "
            f"{number(abs(worst['delta_theta_L']))} rad over the "
            f"{_count(len(ok), 'converged wedge angle')} (at theta_S = "
            f"{_value(worst['theta_S'])} rad; DFT minus eq. 3 from {number(min(deltas))} to "
            f"{number(max(deltas))} rad); the solver's estimated "
            f"discretisation error of theta_L is at most {number(error)} rad.")


def coupled_eq3_sentence(datasets):
    """How far the coupled DFT cases lie from eq. 3 at the solid angle they reach."""
    theta_L, theta_S, theta_Y = [], [], []
    for ds in datasets:
        dft = ds.sel(model=["dft"])
        ok = dft.converged.values == 1
        theta_L += list(dft.theta_L.values[ok])
        theta_S += list(dft.theta_S.values[ok])
        theta_Y += list(dft.theta_Y.broadcast_like(dft.theta_L)
                        .transpose(*dft.theta_L.dims).values[ok])
    if not theta_L:
        return "No coupled DFT case converged."
    delta = np.asarray(theta_L) - wedge.liquid_angle(np.asarray(theta_S), np.asarray(theta_Y))
    return (f"The coupled DFT cases ({len(theta_L)} converged) lie within "
            f"{number(np.abs(delta).max())} rad of eq. 3 at the solid angle they reach "
            f"(theta_S {_range(theta_S)} rad).")


def limits_sentence(rows):
    """Distance of the ends of the softness series to the exact limits, the worst series of
    each limit named (rows of :func:`wetsim.tables.limits`)."""
    parts = []
    for limit in dict.fromkeys(r["limit"] for r in rows):
        mine = [r for r in rows if r["limit"] == limit and r["converged"] == 1]
        if mine:
            worst = max(mine, key=lambda r: max(abs(r["delta_theta_L"]), abs(r["delta_theta_S"])))
            parts.append(
                f"{limit}: theta_L within {number(max(abs(r['delta_theta_L']) for r in mine))} "
                f"rad, theta_S within {number(max(abs(r['delta_theta_S']) for r in mine))} rad "
                f"over {_count(len(mine), 'series')} (worst: {worst['model']}, "
                f"{worst['transmission']}, h/a = {_value(worst['h_over_a'])}, at softness "
                f"{_value(worst['softness'])})")
    if not parts:
        return "No converged end of a softness series to compare with the exact limits."
    return "At the ends of the softness grids: " + _sentence(parts)


def analytic_sentence(rows):
    """The coupled DFT against the analytic model, with the default and the best-fit
    closure k (rows of :func:`wetsim.tables.fig4_dft_vs_analytic`)."""
    ok = [r for r in rows if r["converged"] == 1]
    if not ok:
        return "No coupled DFT case converged to compare with the analytic model."

    def worst(model, angle):
        return number(max(abs(r[f"{angle}_dft"] - r[f"{angle}_{model}"]) for r in ok))

    k_fit = sorted({r["k_fit"] for r in ok})
    return (f"The coupled DFT differs from the analytic model (eqs. 3-8, closure k = 3/(2 pi) "
            f"= {number(wedge.FLAMANT_K)}) by at most {worst('analytic', 'theta_L')} rad on "
            f"theta_L and {worst('analytic', 'theta_S')} rad on theta_S over the "
            f"{_count(len(ok), 'converged case')}; with the best-fit k of eq. 4 "
            f"({', '.join(number(k) for k in k_fit)}) by at most {worst('fit', 'theta_L')} "
            f"and {worst('fit', 'theta_S')} rad.")


def saturation_sentence(rows):
    """theta_S at a against theta_S at h, above and below gamma/(E h) = 1 (rows of
    :func:`wetsim.tables.saturation`)."""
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
                f"{name} ({_count(len(mine), 'case')}, gamma/(E h) {_range(ratio)}) theta_S "
                f"at a and at h differ by at most {number(difference)} rad, the ridge height "
                f"is at most {number(ridge)} h")
        else:
            parts.append(f"no converged case {name}")
    text = _sentence(parts)
    return text[0].upper() + text[1:]


def outcomes_sentence(rows):
    """How the cases ended, and the converged ones against their exact limits (rows of
    :func:`wetsim.tables.case_outcomes`)."""
    sentences = [converged_sentence([(_row_label(r), r["status"]) for r in rows])]
    limited = [r for r in rows if r["converged"] == 1 and r["limit"]]
    if limited:
        worst = max(limited, key=lambda r: max(abs(r["delta_theta_L"]), abs(r["delta_theta_S"])))
        sentences.append(
            f"Of the {_count(len(limited), 'converged case')} with an exact limit, the "
            f"farthest from it is {_row_label(worst)} ({worst['limit']}: theta_L off by "
            f"{number(worst['delta_theta_L'])} rad, theta_S by "
            f"{number(worst['delta_theta_S'])} rad).")
    outside = sum(r["outside_linear_elasticity"] for r in rows if r["converged"] == 1)
    times = [r["wall_time"] for r in rows if math.isfinite(r["wall_time"])]
    sentences.append(f"Converged cases outside linear elasticity (largest surface displacement "
                     f"gradient above {_value(LINEAR_ELASTICITY_LIMIT)}): {outside}; wall times "
                     f"{_range(times)} s.")
    return " ".join(sentences)


def accuracy_sentence(rows):
    """The accuracy-cost ladders: how many rungs converged, the presets' worst errors, and
    how well the Richardson estimate predicts the error (rows of
    :func:`wetsim.accuracy.accuracy_table`)."""
    sentences = [converged_sentence([(f"{r['label']}, {r['knob']} = {r['value']}", r["status"])
                                     for r in rows], "rung")]
    labels = list(dict.fromkeys(r["label"] for r in rows))
    presets = []
    for preset in dict.fromkeys(r["value"] for r in rows if r["knob"] == "preset"):
        mine = [r for r in rows if r["knob"] == "preset" and r["value"] == preset
                and r["status"] == "converged"]
        if mine:
            worst = max(mine, key=lambda r: r["error_theta_L"])
            presets.append(f"{preset} {number(worst['error_theta_L'])} rad ({worst['label']}, "
                           f"{number(worst['seconds'])} s)")
    if presets:
        sentences.append(f"Error of theta_L of each preset, worst over the "
                         f"{_count(len(labels), 'representative case')}: " + _sentence(presets))
    ratios = [r["estimate_over_error_theta_L"] for r in rows
              if r["status"] == "converged" and np.isfinite(r["estimate_over_error_theta_L"])]
    within = sum(1 / 3 <= ratio <= 3 for ratio in ratios)
    sentences.append(f"The Richardson estimate theta_L_error is within a factor 3 of the error "
                     f"on {within} of {len(ratios)} rungs.")
    return " ".join(sentences)


def presets_sentence(rows):
    """What the proposed presets are predicted to reach (rows of
    :func:`wetsim.accuracy.propose_presets`)."""
    parts = []
    for r in rows:
        seconds = [f"{kind} {number(r[f'predicted_seconds_{kind}'])} s"
                   for kind in ("rigid", "normal", "vectorial")
                   if np.isfinite(r[f"predicted_seconds_{kind}"])]
        parts.append(f"target {number(r['target_error'])} rad: predicted error "
                     f"{number(r['predicted_error'])} rad, "
                     f"{'met' if r['reachable'] else 'not met by any combination'} "
                     f"({', '.join(seconds)} per case)")
    return _sentence(parts)


# --- the figures' captions, from their datasets ----------------------------------------


def fig1_profiles(datasets):
    """Paper Fig. 1: the interfaces of every converged elastic DFT case."""
    elastic = [ds.sel(model=["dft"]) for ds in datasets if _has_dft(ds) and not _is_rigid(ds)]
    paragraphs = [
        "Reproduces paper Fig. 1: the liquid-vapour interface (blue), the wet (black) and the "
        "dry (grey) solid near the contact line, one panel per converged elastic DFT case, "
        "from a rigid solid (a) through a soft one (b) to a very soft one, gamma/(E h) above "
        "1 (c). " + _from(datasets),
        converged_sentence(outcomes(elastic), "elastic DFT case")]
    panels = []
    for ds in elastic:
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            if int(case.converged) == 1:
                s, h = float(case.softness), float(case.h_over_a)
                panels.append(
                    f"gamma/(E a) = {_value(s)}, h/a = {_value(h)} (gamma/(E h) = "
                    f"{number(s / h)}): theta_L = {number(case.theta_L)} rad, theta_S = "
                    f"{number(case.theta_S)} rad, ridge height {number(case.ridge_height)} a"
                    + (f", largest displacement gradient "
                       f"{number(case.max_displacement_gradient)}"
                       if "max_displacement_gradient" in case else ""))
    if panels:
        paragraphs.append("Panels: " + _sentence(panels))
        paragraphs.append(analytic_sentence(tables.fig4_dft_vs_analytic(elastic)[1]))
    return _text(paragraphs)


def fig1c_saturation(datasets):
    """Paper Fig. 1c: the solid angle at a and at h as the deformation saturates."""
    elastic = [ds for ds in datasets if _has_dft(ds) and not _is_rigid(ds)]
    paragraphs = [
        "Reproduces paper Fig. 1c: the deformation saturates once gamma/E reaches the layer "
        "thickness h. Left: the solid angle at ``measure_distance`` (circles) and at the scale "
        "h (squares) against gamma/(E h); right: the ridge height over h. " + _from(datasets),
        converged_sentence(outcomes(datasets))]
    if elastic:
        paragraphs.append(saturation_sentence(tables.saturation(elastic)[1]))
    return _text(paragraphs)


def fig2_liquid_vs_solid_angle(datasets):
    """Paper Fig. 2: the DFT on rigid wedges and the coupled cases against eq. 3."""
    rigid = [ds for ds in datasets if _has_dft(ds) and _is_rigid(ds)]
    coupled = [ds for ds in datasets if _has_dft(ds) and not _is_rigid(ds)]
    line = any(_is_rigid(ds) and "analytic" in ds.model.values for ds in datasets)
    paragraphs = [
        "Reproduces paper Fig. 2: the liquid angle theta_L selected by the solid angle theta_S: "
        + ("eq. 3 (line), " if line else "")
        + "the DFT on rigid wedges (diamonds) and the coupled DFT-elasticity cases at the solid "
        "angle they reach, measured at ``measure_distance`` (squares, circles). "
        + _from(datasets),
        converged_sentence(outcomes(datasets))]
    if rigid:
        paragraphs.append(eq3_sentence(tables.fig2_dft_vs_eq3(rigid)[1]))
    if coupled:
        paragraphs.append(coupled_eq3_sentence(coupled))
    return _text(paragraphs)


def fig4_angles_vs_softness(datasets):
    """Paper Fig. 4: the angles against softness, against the limits and the analytic model."""
    elastic = [ds for ds in datasets if not _is_rigid(ds)]
    coupled = [ds for ds in elastic if _has_dft(ds)]
    paragraphs = [
        "Reproduces paper Fig. 4: theta_L and theta_S (darker) against the softness "
        "gamma/(E a), from Young's law (stiff) to the soft limit; lines: the analytic model "
        "(eqs. 3-8 closed by eq. 4), symbols: the coupled DFT-elasticity numerics. Left: "
        "the angles on chords of ``measure_distance`` (the paper's a); right: the DFT "
        "angles on the faces' chords from ``corner_distance``/2 to ``corner_distance``, "
        "the corner beyond the solid's nose "
        "(docs/theory.md section 4.4). Thin lines: Young's angles, Neumann's (the normal "
        "model's soft limit), the paper's eq. 8 and the corner balance (C4) with the tilts "
        "split as (C5) and eq. 3 at the corner (the vectorial model's). The corner scale "
        "exists where the nose (about a) is small against the elastic length gamma/E, that "
        "is at softness well above 10. " + _from(datasets),
        converged_sentence(outcomes(datasets)),
        limits_sentence(tables.limits(elastic)[1])]
    if coupled:
        paragraphs.append(analytic_sentence(tables.fig4_dft_vs_analytic(coupled)[1]))
        paragraphs.append(scales_sentence(coupled))
    return _text(paragraphs)


def scales_sentence(datasets):
    """The DFT angles at a and at the corner at the softest converged case of each series,
    against the soft limits of docs/theory.md section 4.4."""
    parts = []
    for selection, case in tables.softest_corner_cases(datasets):
        transmission = str(selection["transmission"])
        theta_Y, gamma_SV = float(selection["theta_Y"]), float(selection["gamma_SV"])
        if transmission == "vectorial":
            paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
            limit = corner.vectorial_soft_limit(theta_Y, gamma_SV)
            against = (f"eq. 8 gives ({number(paper.theta_L)}, {number(paper.theta_S)}), "
                       f"the corner balance ({number(limit[0])}, {number(limit[1])})")
        else:
            neumann = wedge.neumann_angles(theta_Y, gamma_SV)
            against = f"Neumann ({number(neumann[0])}, {number(neumann[1])})"
        distance = float(case.corner_distance)
        parts.append(
            f"{transmission}, theta_Y = {_value(theta_Y)}, h/a = "
            f"{_value(float(selection['h_over_a']))}, softness {_value(float(case.softness))}: "
            f"(theta_L, theta_S) = ({number(float(case.theta_L))}, "
            f"{number(float(case.theta_S))}) at a, ({number(float(case.theta_L_at_corner))}, "
            f"{number(float(case.theta_S_at_corner))}) at the corner ({_value(distance / 2)}-"
            f"{_value(distance)} a); {against}")
    if not parts:
        return "No converged coupled case to compare the two scales."
    return "At the softest converged case of each series: " + _sentence(parts)


def lens_sentence(rows):
    """The lens's far angles against Neumann's, its microscopic angles and curved lengths,
    and how close the coupled normal solver's soft end comes (rows of
    :func:`wetsim.tables.lens_vs_neumann`)."""
    parts, soft_end = [], []
    for row in rows:
        label = f"gamma_SV = {_value(row['gamma_SV'])}"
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
            soft_end.append(f"{label} (h/a = {_value(row['coupled_h_over_a'])}): "
                            f"{row['coupled_distances']}")
    text = "The lens: " + _sentence(parts) if parts else "No lens case."
    if soft_end:
        text += (" The coupled normal solver's angles at a against the lens's, largest "
                 "difference by softness: " + _sentence(soft_end))
    return text


def lens_profiles(datasets):
    """The liquid lens's interfaces near the line, against Neumann's directions."""
    paragraphs = [
        "The liquid lens (docs/theory.md section 4.5): phase S is a liquid with the solid's "
        "interactions, and the three interfaces are free; one panel per DFT case, the "
        "liquid (blue) on the substrate (grey), the substrate's far dry ray level. Thin "
        "dashed lines: Neumann's directions (supplement eq. explicitneumann) from the line. "
        + _from(datasets),
        converged_sentence(outcomes(datasets)),
        lens_sentence(tables.lens_vs_neumann(datasets)[1])]
    return _text(paragraphs)


def transition_sentence(rows):
    """Where the two transitions sit, per half-width (rows of
    :func:`wetsim.tables.double_transition`)."""
    parts = [f"R = {_value(r['half_width'])} a ({r['converged']} of {r['cases']} converged): "
             f"theta_L at a from {number(r['theta_L_stiffest'])} to "
             f"{number(r['theta_L_softest'])} (Neumann {number(r['theta_L_limit'])}), half-way "
             f"at gamma/(E a) = {number(r['micro_half_softness'])}; theta_macro to "
             f"{number(r['theta_macro_softest'])} (the lens {number(r['theta_macro_limit'])}), "
             f"half-way at gamma/(E a) = {number(r['macro_half_softness'])}, gamma/(E R) = "
             f"{number(r['macro_half_softness_over_R'])}; net force on the solid at most "
             f"{number(r['max_abs_f_z'])}; {number(r['mean_wall_time'])} s per case"
             for r in rows]
    return ("The transitions (NaN: not reached on the grid): " + _sentence(parts)) if parts \
        else "No drop series."


def double_transition(datasets):
    """The double transition of a drop's angles."""
    return _text([
        "The double transition of a drop's contact angles (Lubbers et al., J. Fluid Mech. "
        "747, R1, 2014; docs/theory.md section 4.6): for each half-width R, the angle at the "
        "scale a (theta_L on chords of ``measure_distance``, dashed) and the apparent angle "
        "of the circle fitted to the cap (theta_macro, solid) against gamma/(E a) (left) "
        "and gamma/(E R) (right). The first leaves Young's law when gamma/(E a) reaches 1 "
        "whatever R; the second only when gamma/(E R) does. Hollow symbols: outside linear "
        "elasticity (largest |du/dx| above 1). " + _from(datasets),
        converged_sentence(outcomes(datasets)),
        transition_sentence(tables.double_transition(datasets)[1])])


FIGURES = {
    "double_transition": double_transition,
    "lens_profiles": lens_profiles,
    "fig1_profiles": fig1_profiles,
    "fig1c_saturation": fig1c_saturation,
    "fig2_liquid_vs_solid_angle": fig2_liquid_vs_solid_angle,
    "fig4_angles_vs_softness": fig4_angles_vs_softness,
}


def accuracy_cost_figure(rows):
    """The accuracy-cost figure (rows of :func:`wetsim.accuracy.accuracy_table`)."""
    return _text([
        "What accuracy costs in time (no paper figure): for each representative case of the "
        "``convergence`` section, the error of theta_L against the wall time of the solve "
        "along each resolution knob's ladder (the other knobs at the default preset); stars: "
        "the presets; grey: the Pareto front. The reference is Young's angle on a flat solid, "
        "else the ladders' Richardson extrapolation (docs/theory.md section 7.4).",
        accuracy_sentence(rows)])


# --- the tables' captions, from their rows ---------------------------------------------


def fig2_dft_vs_eq3_table(table, studies):
    """Caption of :func:`wetsim.tables.fig2_dft_vs_eq3`."""
    rows = table[1]
    return _text([
        f"The DFT liquid angle on rigid wedges against eq. 3, paper Fig. 2, from "
        f"{_studies(studies)}: one row per wedge angle; ``delta_theta_L`` is the DFT minus "
        f"eq. 3, ``theta_L_error`` the solver's estimate of its discretisation error.",
        converged_sentence([(f"theta_S = {_value(r['theta_S'])}",
                             "converged" if r["converged"] else "not converged") for r in rows],
                           "wedge angle"),
        eq3_sentence(rows)])


def limits_table(table, studies):
    """Caption of :func:`wetsim.tables.limits`."""
    return _text([
        f"Each model against the exact limits at both ends of its softness grid (paper "
        f"Fig. 4), from {_studies(studies)}: Young's law (theta_L = theta_Y, theta_S = pi) at "
        f"the smallest softness; Neumann's angles (normal transmission) or the vectorial soft "
        f"limit (f_z = 0 of eq. 8) at the largest.",
        limits_sentence(table[1])])


def fig4_dft_vs_analytic_table(table, studies):
    """Caption of :func:`wetsim.tables.fig4_dft_vs_analytic`."""
    rows = table[1]
    return _text([
        f"The coupled DFT-elasticity angles against the analytic model (paper Fig. 4), from "
        f"{_studies(studies)}, with the closure k of eq. 4 that best fits the converged cases "
        f"of each series (``k_fit``, ``theta_L_fit``, ``theta_S_fit``).",
        converged_sentence([(_row_label({**r, "model": "dft"}),
                             "converged" if r["converged"] else "not converged")
                            for r in rows]),
        analytic_sentence(rows)])


def saturation_table(table, studies):
    """Caption of :func:`wetsim.tables.saturation`."""
    return _text([
        f"The solid angle at ``measure_distance`` against the one at the layer scale h, paper "
        f"Fig. 1c, from {_studies(studies)}: the paper states that once gamma/E reaches h the "
        f"solid angle at h becomes the microscopic one (``theta_S_difference`` = theta_S - "
        f"``theta_S_at_h``).",
        saturation_sentence(table[1])])


def outcomes_table(table, studies):
    """Caption of :func:`wetsim.tables.case_outcomes`."""
    return _text([
        f"One row per case of {_studies(studies)}: how its solve ended (``status``), its "
        f"cost, its angles and their distance to the exact limit where one applies (Young at "
        f"softness up to 1e-3; Neumann for normal transmission on a half-space from softness "
        f"1e3).",
        outcomes_sentence(table[1])])


def lens_vs_neumann_table(table, studies):
    """Caption of :func:`wetsim.tables.lens_vs_neumann`."""
    return _text([
        f"The DFT liquid lens against Neumann's triangle, from {_studies(studies)}: one row "
        f"per tension set; ``delta_theta_*_far`` are the far-field angles minus Neumann's, "
        f"``theta_L``, ``theta_S`` the angles on chords of a, ``theta_micro*`` the angles of "
        f"the liquid, the substrate and the vapour at the line, ``*_curved_length`` the "
        f"arclength beyond which each interface turns less than 1e-3 rad from its far ray. "
        f"``coupled_*``: the coupled normal-transmission solver at its largest converged "
        f"softness, against the lens at a.",
        lens_sentence(table[1])])


def drops_table(table, studies):
    """Caption of :func:`wetsim.tables.drops`."""
    rows = table[1]
    parts = [f"R = {_value(r['half_width'])} a: theta_macro - theta_Y = "
             f"{number(r['delta_theta_macro'])} (estimated error "
             f"{number(r['theta_macro_error'])}), p R_c - 1 = {number(r['laplace_law'])}, "
             f"f_z = {number(r['f_z'])}, {number(r['wall_time'])} s" for r in rows
             if r["converged"]]
    return _text([
        f"Finite two-dimensional drops on a rigid flat solid (docs/theory.md section 4.6), "
        f"from {_studies(studies)}: the apparent angle of the circle fitted to the cap "
        f"beyond 10 a and 10 % of R from the lines against Young's (``delta_theta_macro``), "
        f"Laplace's law (``laplace_law`` = p R_c - 1), the net force on the solid (``f_z``, "
        f"zero in equilibrium), the angles at a and at the line, the cost.",
        converged_sentence([(f"R = {_value(r['half_width'])}",
                             "converged" if r["converged"] else "not converged")
                            for r in rows], "drop"),
        ("The drops: " + _sentence(parts)) if parts else "No converged drop."])


def double_transition_table(table, studies):
    """Caption of :func:`wetsim.tables.double_transition`."""
    return _text([
        f"Where the two transitions of a drop's angles sit, from {_studies(studies)}: per "
        f"half-width R, the softness gamma/(E a) at which the angle at a has moved half-way "
        f"from its stiffest converged value to Neumann's liquid angle, and the apparent "
        f"angle half-way from Young's to that of a liquid lens on a level bath "
        f"(theta_L + theta_S - pi with Neumann's angles), by log-linear interpolation, the "
        f"latter also as gamma/(E R); the largest |f_z| over the converged cases (the net "
        f"force on the solid, zero in equilibrium); the mean cost per case.",
        transition_sentence(table[1])])


TABLES = {
    "double_transition": double_transition_table,
    "drops": drops_table,
    "lens_vs_neumann": lens_vs_neumann_table,
    "fig2_dft_vs_eq3": fig2_dft_vs_eq3_table,
    "limits": limits_table,
    "fig4_dft_vs_analytic": fig4_dft_vs_analytic_table,
    "saturation": saturation_table,
    "stress": outcomes_table,
    "cases": outcomes_table,
}


def accuracy_cost_table(table):
    """Caption of :func:`wetsim.accuracy.accuracy_table`."""
    return _text([
        "Every rung of the accuracy-cost ladders (``convergence`` section): its angles, their "
        "errors against the reference (Young's angle on a flat solid, else the ladders' "
        "extrapolation), the Richardson estimates, the solve's wall time (``seconds``) and the "
        "job's time and peak memory recorded by Snakemake.",
        accuracy_sentence(table[1])])


def accuracy_presets_table(table):
    """Caption of :func:`wetsim.accuracy.propose_presets`."""
    return _text([
        "The presets the ladders propose: for each target error of theta_L, the cheapest "
        "combination of ladder values predicted to meet it on every representative case "
        "(each knob's own error added, its relative cost multiplied).",
        presets_sentence(table[1])])


def html_table(title, table):
    """A table as a standalone HTML page (the report shows HTML, not CSV or Markdown)."""
    columns, rows = table

    def cell(value):
        return html.escape(f"{value:.6g}" if isinstance(value, float) else str(value))

    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = "\n".join("<tr>" + "".join(f"<td>{cell(row[c])}</td>" for c in columns) + "</tr>"
                     for row in rows)
    return (f"<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
            "</title><style>body{font-family:sans-serif;font-size:13px}"
            "table{border-collapse:collapse}th,td{border:1px solid #bbb;padding:2px 6px;"
            "text-align:right;white-space:nowrap}th{background:#eee;position:sticky;top:0}"
            "</style></head><body>"
            f"<h3>{html.escape(title)}</h3>\n<table>\n<tr>{head}</tr>\n{body}\n</table>"
            "</body></html>\n")
