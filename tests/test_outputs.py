"""The outputs' registry (wetsim.outputs): every module of the package that draws or
tabulates is an output with the whole interface of its kind, and the helpers are none; the
soft-end table's comparisons on a dataset whose corner is known."""

import math
import pkgutil

import numpy as np
import xarray as xr

from wetsim import outputs
from wetsim.outputs import vectorial_soft_end
from wetsim.physics import corner, wedge

#: The parts of an output module of each kind, beside the one that makes it of that kind.
PARTS = {"figure": ("figure_caption", "READS_CASE_FILES"), "table": ("table_caption",)}


def test_every_output_module_has_the_whole_interface_of_its_kind():
    for kind, parts in PARTS.items():
        for name in outputs.names(kind):
            module = outputs.output(name)
            assert all(hasattr(module, part) for part in parts), (kind, name)


def test_the_outputs_are_the_modules_that_draw_or_tabulate():
    modules = {module.name for module in pkgutil.iter_modules(outputs.__path__)}
    figures, tables = set(outputs.names("figure")), set(outputs.names("table"))
    assert figures & tables == {"double_transition", "vectorial_soft_end", "ridge_across_scales"}
    assert modules - figures - tables == {"common", "style", "accuracy_cost", "jobs"}
    assert {name for name in figures if outputs.output(name).READS_CASE_FILES} == {
        "fig1_profiles", "lens_profiles", "ridge_across_scales", "ridge_profiles"}
    # the registry reads the sources; importing the modules says the same
    for kind, function in outputs.KINDS.items():
        assert outputs.names(kind) == sorted(
            name for name in modules if hasattr(outputs.output(name), function)), kind
    for name in figures:
        assert outputs.reads_case_files(name) == outputs.output(name).READS_CASE_FILES


def soft_end_dataset(theta_Y, gamma_SV, corner_angles):
    """A study dataset of two vectorial half-space cases, softness 1e4 (its corner at the
    angles ``corner_angles`` = (theta_L, theta_S, theta_SL, theta_SV)) and 1e5 (not
    converged, its values NaN as in a case file of a failed solve)."""
    coords = dict(model=["dft"], transmission=["vectorial"], theta_Y=[theta_Y],
                  gamma_SV=[gamma_SV], softness=[1e4, 1e5], h_over_a=[np.inf],
                  substrate_angle=[np.nan], half_width=[np.inf])
    shape = tuple(len(v) for v in coords.values())

    def field(first, second=np.nan):
        values = np.full(shape, second)
        values[:, :, :, :, 0] = first
        return (tuple(coords), values)

    theta_L, theta_S, theta_SL, theta_SV = corner_angles
    data = dict(theta_L=field(theta_L - 0.05), theta_S=field(theta_S + 0.2),
                theta_L_at_corner=field(theta_L), theta_S_at_corner=field(theta_S),
                theta_SL_at_corner=field(theta_SL), theta_SV_at_corner=field(theta_SV),
                converged=field(1, 0), ridge_height=field(1e4), wall_time=field(30.0, 5.0),
                max_displacement_gradient=field(3e3))
    for name in ("theta_L_error", "theta_S_error", "theta_L_at_corner_error",
                 "theta_S_at_corner_error"):
        data[name] = field(1e-4)
    return xr.Dataset(data, coords=coords, attrs={"study": "soft"})


def test_the_soft_end_table_measures_the_corner_against_its_balance():
    """A corner exactly at (C4)-(C5) (of a liquid angle) is at distance 0 from it, eq. 8's
    column is the paper's limit, and a case that did not converge gets no comparison."""
    exact = corner.vectorial_soft_limit(1.2, 1.0, theta_L=1.43)
    columns, rows = vectorial_soft_end.table([soft_end_dataset(1.2, 1.0, exact)])
    assert [r["converged"] for r in rows] == [1, 0]
    assert abs(rows[0]["delta_theta_S_corner"]) < 1e-12
    assert rows[0]["delta_tilt_corner"] < 1e-12
    paper = wedge.solve(1.2, 1.0, math.inf, "vectorial")
    assert rows[0]["theta_S_eq8"] == paper.theta_S and rows[1]["theta_L_eq8"] == paper.theta_L
    assert math.isnan(rows[1]["delta_theta_S_corner"])
    assert all(set(columns) == set(r) for r in rows)
    caption = vectorial_soft_end.table_caption((columns, rows), ["soft"])
    assert "1 of 2 cases converged" in caption
