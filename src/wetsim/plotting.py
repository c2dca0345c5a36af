"""The paper's figures, drawn from study datasets (and case files for the profiles).

Each figure function takes the list of study datasets, the list of case
files (opened) and the output paths.  Only converged cases are drawn as
results; a case that did not converge is shown as a grey cross at the foot
of the axes, labelled so, never as a result.  Markers are filled where
linear elasticity holds and hollow where it does not (largest |du/dx| on
the surface above 1, the case file's ``warning``).
"""

import itertools
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from wetsim import corner, tables, wedge  # noqa: E402
from wetsim.status import LINEAR_ELASTICITY_LIMIT  # noqa: E402

STYLE = {  # (model, transmission) -> line / marker style
    ("analytic", "none"): dict(color="k", ls="-", marker=None),
    ("analytic", "normal"): dict(color="C0", ls="-", marker=None),
    ("analytic", "vectorial"): dict(color="C3", ls="--", marker=None),
    ("dft", "none"): dict(color="C1", ls="none", marker="D"),
    ("dft", "normal"): dict(color="C0", ls="none", marker="s"),
    ("dft", "vectorial"): dict(color="C3", ls="none", marker="o"),
}
LABELS = {("analytic", "none"): "eq. 3", ("dft", "none"): "DFT, rigid wedge",
          ("dft", "normal"): "DFT + elasticity", ("dft", "vectorial"): "DFT + elasticity"}


def _series(ds, x):
    """Yield (selection, varying) for every combination of the dims other than ``x``
    that holds at least one case."""
    others = [d for d in ds.dims if d != x]
    for values in itertools.product(*(ds[d].values for d in others)):
        selection = dict(zip(others, values))
        if not np.isfinite(ds.theta_L.sel(selection).values).any():
            continue
        varying = {d: v for d, v in selection.items() if ds.sizes[d] > 1}
        yield selection, varying


def _label(selection, varying):
    model = (selection["model"], selection["transmission"])
    parts = [LABELS.get(model, selection["model"])]
    if selection["transmission"] != "none":
        parts.append(selection["transmission"])
    parts += [f"{d}={v:.3g}" for d, v in varying.items() if d not in ("model", "transmission")]
    return ", ".join(parts)


def _outside_linear_elasticity(sub):
    """Cases whose largest surface displacement gradient exceeds the solver's limit."""
    if "max_displacement_gradient" not in sub:
        return np.zeros(sub.converged.shape, bool)
    return np.nan_to_num(sub.max_displacement_gradient.values) > LINEAR_ELASTICITY_LIMIT


def _plot_series(ax, x, y, converged, style, label, outside=None):
    """A converged series (filled markers, hollow ``outside`` linear elasticity) and its
    failed cases as grey crosses at the foot of the axes."""
    ok = (converged == 1) & np.isfinite(x) & np.isfinite(y)
    outside = np.zeros(ok.shape, bool) if outside is None else outside
    kwargs = dict(color=style["color"], ls=style["ls"] if style["marker"] is None else "none",
                  marker=style["marker"], ms=5)
    ax.plot(x[ok], y[ok], label=label, **kwargs)
    if style["marker"] is not None and (ok & outside).any():
        ax.plot(x[ok & outside], y[ok & outside], ls="none", marker=style["marker"], ms=5,
                color=style["color"], mfc="white",
                label=f"{label}, |du/dx| > 1")
    bad = (converged == 0) & np.isfinite(x)
    if bad.any():
        ax.plot(x[bad], np.full(bad.sum(), 0.02), "x", color="0.5",
                transform=ax.get_xaxis_transform(),
                label=f"{label}: not converged ({bad.sum()})")


def _style(selection):
    return STYLE[(selection["model"], selection["transmission"])]


def _save(fig, paths):
    for path in paths:
        fig.savefig(path, dpi=150)
    plt.close(fig)


def _is_rigid(ds):
    return bool((ds.softness == 0).all())


def fig2_liquid_vs_solid_angle(datasets, cases, paths):
    """Paper Fig. 2: theta_L against theta_S: rigid wedges (eq. 3, DFT) and the coupled
    numerics, theta_L against the theta_S measured at ``measure_distance``."""
    fig, ax = plt.subplots(figsize=(5.2, 4.2), layout="constrained")
    for ds in datasets:
        x_dim = "substrate_angle" if _is_rigid(ds) else "softness"
        for selection, varying in _series(ds, x_dim):
            sub = ds.sel(selection)
            label = _label(selection, varying if _is_rigid(ds) else
                           {k: v for k, v in varying.items() if k != "softness"})
            if not _is_rigid(ds):
                if selection["model"] != "dft":
                    continue
                label += r", $\theta_S$ at $\ell$"
            _plot_series(ax, sub.theta_S.values, sub.theta_L.values, sub.converged.values,
                         _style(selection), label, _outside_linear_elasticity(sub))
    theta_Y = sorted({float(v) for ds in datasets for v in ds.theta_Y.values})
    left = ax.get_xlim()[0]
    for value in theta_Y:
        ax.axhline(value, color="0.6", lw=0.8, ls=":")
        ax.annotate(rf"Young, $\theta_Y$ = {value:.3g}", (left, value), xytext=(3, 3),
                    textcoords="offset points", fontsize=7, color="0.4")
    ax.set_xlabel(r"solid angle $\theta_S$ (rad)")
    ax.set_ylabel(r"liquid angle $\theta_L$ (rad)")
    ax.set_title("Liquid angle selected by the solid angle", fontsize=10)
    ax.legend(fontsize=7)
    _save(fig, paths)


def fig4_angles_vs_softness(datasets, cases, paths):
    """Paper Fig. 4: theta_L and theta_S against softness gamma/(E a), at two scales.

    Left: on chords of ``measure_distance`` (the paper's a); right: the coupled
    DFT on the faces' chords from ``corner_distance``/2 to ``corner_distance``
    (the corner beyond the vectorial model's nose, docs/theory.md section 4.4).
    Both panels carry the analytic model and the soft limits: Neumann's angles
    (normal transmission), the paper's eq. 8 and the corner balance (C4) with
    the tilts split by (C5) (vectorial); the right panel also the theta_S that
    (C4)-(C5) give with the DFT's own liquid angle at the corner, of the softest
    converged vectorial case.  A half-space series (h/a = inf) among finite
    layers is drawn with triangles.
    """
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 6.2), sharey=True, layout="constrained")
    lows, highs = [], []
    thicknesses = {float(h) for ds in datasets for h in ds.h_over_a.values}
    for ds in datasets:
        finite = ds.sel(softness=ds.softness[np.isfinite(ds.softness) & (ds.softness > 0)])
        lows.append(float(finite.softness.min()))
        highs.append(float(finite.softness.max()))
        for selection, varying in _series(finite, "softness"):
            sub = finite.sel(selection)
            style = _style(selection)
            label = _label(selection, varying)
            if len(thicknesses) > 1 and "h_over_a" not in varying:
                label += f", h/a={float(selection['h_over_a']):.3g}"
            if math.isinf(float(selection["h_over_a"])) and style["marker"] is not None:
                style = {**style, "marker": "^"}
            x = sub.softness.values
            outside = _outside_linear_elasticity(sub)
            suffixes = {"dft": ("", "_at_corner"), "analytic": ("", "")}.get(
                selection["model"], ("",))
            for ax, suffix in zip(axes, suffixes):
                if "theta_L" + suffix not in sub:
                    continue
                _plot_series(ax, x, sub["theta_L" + suffix].values, sub.converged.values,
                             style, r"$\theta_L$ " + label, outside)
                _plot_series(ax, x, sub["theta_S" + suffix].values, sub.converged.values,
                             {**style, "color": _darker(style["color"])},
                             r"$\theta_S$ " + label, outside)
    pairs = {(float(t), float(g)) for ds in datasets
             for t, g in itertools.product(ds.theta_Y.values, ds.gamma_SV.values)}
    for ax in axes:
        for theta_Y, gamma_SV in sorted(pairs):
            _soft_limit_lines(ax, theta_Y, gamma_SV, min(lows), max(highs))
        ax.set_xscale("log")
        ax.set_xlabel(r"softness $\gamma/(E a)$")
    for theta_Y, gamma_SV, theta_L in _softest_corner_liquid_angles(datasets):
        theta_S = corner.vectorial_soft_limit(theta_Y, gamma_SV, theta_L=theta_L)[1]
        axes[1].axhline(theta_S, color="C3", lw=0.8, ls="--")
        axes[1].annotate(r"(C4, C5) with the DFT's $\theta_L$", (max(highs), theta_S),
                         ha="right", va="bottom", fontsize=7, color="C3")
    axes[0].set_ylabel("angle (rad)")
    axes[0].set_title(r"at the scale $a$ (chords of measure_distance)", fontsize=9)
    corner_distance = sorted({float(v) for ds in datasets if "corner_distance" in ds
                              for v in np.ravel(ds.corner_distance.values) if np.isfinite(v)})
    distance = ", ".join(f"{d / 2:g} to {d:g}" for d in corner_distance) or "-"
    axes[1].set_title(rf"at the corner scale (DFT: chords from {distance} $a$)", fontsize=9)
    fig.suptitle(r"Contact angles from Young ($\gamma/Ea \to 0$) to the soft limit "
                 r"($\gamma/Ea \to \infty$)", fontsize=10)
    handles, labels = axes[0].get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    for handle, label in zip(*axes[1].get_legend_handles_labels()):
        seen.setdefault(label, handle)
    fig.legend(seen.values(), seen.keys(), fontsize=6, ncols=3, loc="outside lower center")
    _save(fig, paths)


def _softest_corner_liquid_angles(datasets):
    """``(theta_Y, gamma_SV, theta_L_at_corner)`` of the softest converged vectorial DFT case
    of each (theta_Y, gamma_SV), preferring the half-space (no layer saturation)."""
    best = {}
    for selection, case in tables.softest_corner_cases(datasets):
        if selection["transmission"] != "vectorial":
            continue
        key = (float(selection["theta_Y"]), float(selection["gamma_SV"]))
        rank = (math.isinf(float(selection["h_over_a"])), float(case.softness))
        if key not in best or rank > best[key][0]:
            best[key] = (rank, float(case.theta_L_at_corner))
    return [(*key, value[1]) for key, value in sorted(best.items())]


def _soft_limit_lines(ax, theta_Y, gamma_SV, low, high):
    """Young's angles, and the soft limits: Neumann (normal), eq. 8 and the corner balance
    with the split tilts and eq. 3 at the corner (vectorial), as thin horizontal lines."""
    ax.axhline(theta_Y, color="0.6", lw=0.8, ls=":")
    ax.axhline(math.pi, color="0.6", lw=0.8, ls=":")
    ax.annotate("Young", (low, theta_Y), va="bottom", fontsize=7, color="0.4")
    lines = []
    try:
        lines.append(("Neumann", wedge.neumann_angles(theta_Y, gamma_SV), "C0", ":", "bottom"))
    except ValueError:
        pass
    paper = wedge.solve(theta_Y, gamma_SV, math.inf, "vectorial")
    lines.append(("eq. 8", (paper.theta_L, paper.theta_S), "C3", ":", "top"))
    lines.append(("(C4, C5), eq. 3", corner.vectorial_soft_limit(theta_Y, gamma_SV)[:2],
                  "C3", "-.", "bottom"))
    for name, angles, color, ls, va in lines:
        for value in angles:
            ax.axhline(value, color=color, lw=0.8, ls=ls)
        ax.annotate(name, (high, angles[0]), ha="right", va=va, fontsize=7, color=color)


def fig1_profiles(datasets, cases, paths):
    """Paper Fig. 1: the interfaces near the contact line, from rigid to very soft.

    One panel per converged elastic DFT case (by softness): liquid-vapour
    interface, wet and dry solid; the window scales with the ridge height.
    """
    shown = sorted((c for c in cases if float(c.softness.values[0]) > 0
                    and int(c.converged.squeeze()) == 1),
                   key=lambda c: float(c.softness.values[0]))
    fig, axes = plt.subplots(1, max(1, len(shown)), figsize=(3.3 * max(1, len(shown)), 3.4),
                             layout="constrained", squeeze=False)
    for ax, case in zip(axes[0], shown):
        ridge = float(case.ridge_height.squeeze())
        width = max(6.0, 3.0 * ridge)
        ax.fill_between(case.dry_x, case.dry_z, -width, color="0.85", lw=0)
        ax.fill_between(case.wet_x[::-1], case.wet_z[::-1], -width, color="0.85", lw=0)
        ax.fill(np.concatenate([case.lv_x, case.wet_x[::-1]]),
                np.concatenate([case.lv_z, case.wet_z[::-1]]), color="#cfe3f6", lw=0)
        ax.plot(case.lv_x, case.lv_z, color="C0", lw=1.2, label="liquid-vapour")
        ax.plot(case.wet_x, case.wet_z, color="k", lw=1.2, label="wet solid")
        ax.plot(case.dry_x, case.dry_z, color="0.4", lw=1.2, label="dry solid")
        ax.set_xlim(-width, width)
        ax.set_ylim(-0.6 * width + ridge / 2, 0.6 * width + ridge / 2)
        ax.set_aspect("equal")
        s, h = float(case.softness.values[0]), float(case.h_over_a.values[0])
        ax.set_title(rf"$\gamma/Ea$ = {s:g}, $h/a$ = {h:g}, $\gamma/Eh$ = {s / h:.2g}",
                     fontsize=8)
        ax.annotate(rf"$\theta_L$ = {float(case.theta_L.squeeze()):.3f}, "
                    rf"$\theta_S$ = {float(case.theta_S.squeeze()):.3f}"
                    + ("\noutside linear elasticity" if case.attrs.get("warning") else ""),
                    (0.03, 0.04), xycoords="axes fraction", fontsize=7)
        ax.set_xlabel("x / a")
    axes[0, 0].set_ylabel("z / a")
    axes[0, 0].legend(fontsize=6, loc="upper right")
    _save(fig, paths)


def lens_profiles(datasets, cases, paths):
    """The liquid lens near its contact line (docs/theory.md section 4.5): one panel per DFT
    lens case (by gamma_SV), the three interfaces and, thin, Neumann's directions (W11)
    from the line, the substrate's far dry ray level; a case that did not converge is a
    panel that says so."""
    lenses = sorted((c for c in cases if str(c.model.values[0]) == "dft"
                     and np.isinf(float(c.softness.values[0]))
                     and str(c.transmission.values[0]) == "none"),
                    key=lambda c: float(c.gamma_SV.values[0]))
    fig, axes = plt.subplots(1, max(1, len(lenses)), figsize=(3.1 * max(1, len(lenses)), 3.4),
                             layout="constrained", squeeze=False)
    width = 5.0
    for ax, case in zip(axes[0], lenses):
        theta_Y, gamma_SV = float(case.theta_Y.values[0]), float(case.gamma_SV.values[0])
        ax.set_title(rf"$\gamma_{{SV}}$ = {gamma_SV:g}, $\gamma_{{SL}}$ = "
                     rf"{gamma_SV - math.cos(theta_Y):.3g}, $\theta_Y$ = {theta_Y:g}", fontsize=8)
        ax.set_xlim(-width, width)
        ax.set_ylim(-width, width)
        ax.set_aspect("equal")
        ax.set_xlabel("x / a")
        if int(case.converged.squeeze()) != 1:
            ax.text(0.5, 0.5, f"not converged:\n{case.attrs.get('status', '')}",
                    transform=ax.transAxes, ha="center", va="center", color="0.4")
            continue
        far = 10 * width
        ax.fill(np.concatenate([case.wet_x[::-1], case.dry_x, [far, far]]),
                np.concatenate([case.wet_z[::-1], case.dry_z, [case.dry_z[-1], -far]]),
                color="0.85", lw=0)
        ax.fill(np.concatenate([case.lv_x, case.wet_x[::-1]]),
                np.concatenate([case.lv_z, case.wet_z[::-1]]), color="#cfe3f6", lw=0)
        neumann_L, neumann_S = wedge.neumann_angles(theta_Y, gamma_SV)
        for angle in (0.0, -neumann_S, -neumann_S - neumann_L):
            ax.plot([0, far * math.cos(angle)], [0, far * math.sin(angle)], color="0.3",
                    lw=0.6, ls="--")
        ax.plot(case.lv_x, case.lv_z, color="C0", lw=1.3, label="liquid-vapour")
        ax.plot(case.wet_x, case.wet_z, color="k", lw=1.3, label="substrate-liquid")
        ax.plot(case.dry_x, case.dry_z, color="0.45", lw=1.3, label="substrate-vapour")
        ax.annotate(rf"far: $\theta_L$ = {float(case.theta_L_far.squeeze()):.4f}, "
                    rf"$\theta_S$ = {float(case.theta_S_far.squeeze()):.4f}"
                    "\n" rf"Neumann: {neumann_L:.4f}, {neumann_S:.4f}"
                    "\n" rf"at the line: {float(case.theta_micro.squeeze()):.3f}, "
                    rf"{float(case.theta_micro_substrate.squeeze()):.3f}",
                    (0.03, 0.03), xycoords="axes fraction", fontsize=6.5)
    axes[0, 0].set_ylabel("z / a")
    axes[0, 0].plot([], [], color="0.3", lw=0.6, ls="--", label="Neumann's directions")
    axes[0, 0].legend(fontsize=6, loc="upper right")
    _save(fig, paths)


def double_transition(datasets, cases, paths):
    """The double transition of a drop's angles (docs/theory.md section 4.6; Lubbers et al.
    2014): the angle at a (``theta_L``, open symbols) and the apparent angle
    (``theta_macro``, filled) of each half-width R against gamma/(E a) (left) and against
    gamma/(E R) (right), where the apparent angles of all R fall on one curve."""
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 4.6), sharey=True, layout="constrained")
    for index, (selection, series) in enumerate(tables.drop_series(datasets)):
        R = float(selection["half_width"])
        color = f"C{index % 10}"
        softness = series.softness.values
        outside = _outside_linear_elasticity(series)
        for ax, x in zip(axes, (softness, softness / R)):
            _plot_series(ax, x, series.theta_macro.values, series.converged.values,
                         dict(color=color, ls="-", marker="o"),
                         rf"$\theta_{{macro}}$, R = {R:g} a", outside)
            _plot_series(ax, x, series.theta_L.values, series.converged.values,
                         dict(color=color, ls="--", marker="s"),
                         rf"$\theta_L$ at a, R = {R:g} a", outside)
    pairs = sorted({(float(t), float(g)) for ds in datasets
                    for t, g in itertools.product(ds.theta_Y.values, ds.gamma_SV.values)})
    for ax, label in zip(axes, (r"$\gamma/(E a)$", r"$\gamma/(E R)$")):
        ax.set_xscale("log")
        ax.set_xlabel(label)
        for theta_Y, gamma_SV in pairs:
            micro, macro = tables.drop_soft_limits(theta_Y, gamma_SV)
            for value, text in ((theta_Y, "Young"), (micro, "Neumann's liquid angle"),
                                (macro, "a lens on a level bath")):
                ax.axhline(value, color="0.6", lw=0.8, ls=":")
                ax.annotate(text, (0.01, value), xycoords=("axes fraction", "data"),
                            xytext=(0, 2), textcoords="offset points", fontsize=6,
                            color="0.4")
    axes[0].set_ylabel("angle (rad)")
    axes[0].set_title("against the softness at the molecular scale a", fontsize=9)
    axes[1].set_title("against the softness at the drop's scale R", fontsize=9)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=6, ncols=3, loc="outside lower center")
    _save(fig, paths)


def fig1c_saturation(datasets, cases, paths):
    """Paper Fig. 1c: the deformation saturates once gamma/E reaches the layer thickness h.

    Left: the solid angle at ``measure_distance`` (circles) and at the
    layer scale h (squares) against gamma/(E h), one colour per h;
    right: the ridge height over h against gamma/(E h).
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(9.0, 3.8), layout="constrained")
    for ds in datasets:
        for selection, varying in _series(ds, "softness"):
            sub = ds.sel(selection)
            h = float(selection["h_over_a"])
            color = f"C{list(ds.h_over_a.values).index(h) % 10}"
            label = rf"$h/a$ = {h:g}, {selection['transmission']}"
            style = dict(color=color, ls="-", marker="o")
            x = sub.softness.values / h
            outside = _outside_linear_elasticity(sub)
            _plot_series(left, x, sub.theta_S.values, sub.converged.values, style,
                         label + r", $\ell$ = a", outside)
            _plot_series(left, x, sub.theta_S_at_h.values, sub.converged.values,
                         dict(style, marker="s"), label + r", $\ell$ = h", outside)
            _plot_series(right, x, sub.ridge_height.values / h, sub.converged.values, style,
                         label, outside)
            try:
                neumann = wedge.neumann_angles(float(selection["theta_Y"]),
                                               float(selection["gamma_SV"]))[1]
                left.axhline(neumann, color="0.6", lw=0.8, ls=":")
            except ValueError:
                pass
    left.set_xscale("log")
    left.set_xlabel(r"$\gamma/(E h)$")
    left.set_ylabel(r"$\theta_S$ at $\ell$ (rad)")
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel(r"$\gamma/(E h)$")
    right.set_ylabel("ridge height / h")
    right.axvline(1.0, color="0.6", lw=0.8, ls=":")
    left.axvline(1.0, color="0.6", lw=0.8, ls=":")
    left.legend(fontsize=6)
    fig.suptitle("Saturation of the elastic deformation when gamma/E reaches h", fontsize=10)
    _save(fig, paths)


KNOB_COLORS = {"refinement": "k", "spacing_at_line": "C0", "growth_ratio": "C1", "extent": "C2",
               "solid_growth_ratio": "C3", "dft_extent": "C4", "tolerance": "C5"}


def accuracy_cost(table, paths):
    """Error of theta_L against the wall time of the case, one panel per representative case:
    one curve per resolution knob (its ladder), the presets labelled, the Pareto front grey.

    ``table``: the ``(columns, rows)`` of :func:`wetsim.accuracy.accuracy_table`.
    """
    rows = table[1]
    labels = list(dict.fromkeys(row["label"] for row in rows))
    ncols = min(4, len(labels))
    nrows = math.ceil(len(labels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 2.9 * nrows),
                             layout="constrained", squeeze=False)
    for ax, label in zip(axes.ravel(), labels):
        mine = [row for row in rows if row["label"] == label]
        for knob, color in KNOB_COLORS.items():
            ladder = [row for row in mine if row["knob"] == knob]
            if ladder:
                ax.plot([row["seconds"] for row in ladder],
                        [max(row["error_theta_L"], 1e-12) for row in ladder], "-o", ms=3,
                        color=color, lw=1, label=knob)
        front = sorted((row["seconds"], max(row["error_theta_L"], 1e-12)) for row in mine
                       if row["pareto"])
        if front:
            ax.step(*zip(*front), where="post", color="0.6", lw=3, alpha=0.5, zorder=0,
                    label="Pareto front")
        for row in mine:
            if row["knob"] == "preset":
                point = (row["seconds"], max(row["error_theta_L"], 1e-12))
                ax.plot(*point, "*", color="k", ms=9)
                ax.annotate(row["value"], point, xytext=(4, 4), textcoords="offset points",
                            fontsize=7)
            if row["status"] != "converged":
                ax.plot(row["seconds"], ax.get_ylim()[0], "x", color="0.5")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_title(label, fontsize=8)
        ax.set_xlabel("wall time of the solve (s)", fontsize=7)
        ax.set_ylabel(r"error of $\theta_L$ (rad)", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in axes.ravel()[len(labels):]:
        ax.set_visible(False)
    axes.ravel()[len(labels) - 1].legend(fontsize=5)   # the last case has every knob
    fig.suptitle("What accuracy costs in time: each resolution knob's ladder (others at default)",
                 fontsize=9)
    _save(fig, paths)


def _darker(color):
    r, g, b = matplotlib.colors.to_rgb(color)
    return (0.55 * r, 0.55 * g, 0.55 * b)


FIGURES = {
    "fig1_profiles": fig1_profiles,
    "fig1c_saturation": fig1c_saturation,
    "fig2_liquid_vs_solid_angle": fig2_liquid_vs_solid_angle,
    "fig4_angles_vs_softness": fig4_angles_vs_softness,
    "lens_profiles": lens_profiles,
    "double_transition": double_transition,
}
