"""``snakemake --report`` on a tiny study, in a temporary folder.

The report must be one self-contained HTML file holding every figure and table of the
config, each with the caption its job wrote from the data; the measured numbers of the
captions are checked here against the datasets and case files by another route (eq. 3 in
the paper's own form, Young's angle, the dataset's own variables).
"""

import base64
import html
import json
import math
import re

import numpy as np
import pytest
from pipeline import copy_pipeline, snakemake

from wetsim.io import netcdf
from wetsim.io.flags import status_names
from wetsim.physics import wedge

THETA_Y = 0.96

TINY = {
    "studies": {
        "fig2": {"description": "rigid wedges", "models": ["dft"], "theta_Y": [THETA_Y],
                 "gamma_SV": [1.0], "resolution": "fast",
                 "substrate": {"kind": "rigid", "theta_S": [2.2, math.pi]}},
        "fig4": {"models": ["analytic"], "theta_Y": [THETA_Y], "gamma_SV": [1.0],
                 "substrate": {"kind": "elastic", "softness": [0.01, 1000.0],
                               "h_over_a": [1000], "transmission": ["normal", "vectorial"]}},
        "fig4_dft": {"models": ["dft"], "theta_Y": [THETA_Y], "gamma_SV": [1.0],
                     "resolution": "fast",
                     "substrate": {"kind": "elastic", "softness": [0.1], "h_over_a": [100],
                                   "transmission": ["normal"]}},
        # a rigid case that cannot converge in one Newton iteration
        "hard": {"models": ["dft"], "theta_Y": [THETA_Y], "gamma_SV": [1.0],
                 "resolution": {"preset": "fast", "max_iterations": 1},
                 "substrate": {"kind": "rigid", "theta_S": [2.5]}},
    },
    # the flat case at extent 1000 and at every preset (extent 2000 is the default)
    "convergence": {
        "cases": {"flat": {"theta_Y": THETA_Y, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}}},
        "ladders": {"extent": [1000, 2000]},
    },
    "figures": {"fig1_profiles": {"studies": ["fig4_dft"]},
                "fig1c_saturation": {"studies": ["fig4_dft"]},
                "fig2_liquid_vs_solid_angle": {"studies": ["fig2", "fig4_dft"]},
                "fig4_angles_vs_softness": {"studies": ["fig4", "fig4_dft"]}},
    "tables": {"hard_cases": {"studies": ["hard", "fig4_dft"]},
               "limits": {"studies": ["fig4", "fig4_dft"]},
               "fig2_dft_vs_eq3": {"studies": ["fig2"]},
               "fig4_dft_vs_analytic": {"studies": ["fig4_dft"]},
               "saturation": {"studies": ["fig4_dft"]}},
}
FIGURES = [*TINY["figures"], "accuracy_cost"]
TABLES = [*TINY["tables"], "accuracy_cost", "accuracy_presets"]
NUMBER = r"(-?[0-9.]+(?:e-?[0-9]+)?)"


def script_variable(page, script_id):
    """The JSON value a ``<script id=...>var name = ...;</script>`` block of the report holds."""
    match = re.search(rf'<script id="{script_id}">\s*var \w+ = (.*?);\s*</script>', page, re.S)
    return json.loads(match.group(1))


def text_of(markup):
    """Plain text of rendered HTML, whitespace collapsed."""
    return " ".join(html.unescape(re.sub(r"<[^>]+>", "", markup)).split())


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """(workdir, page, results, categories) of the tiny study's report."""
    work = copy_pipeline(tmp_path_factory.mktemp("report"), TINY)
    proc = snakemake(work, "--cores", "2")
    assert proc.returncode == 0, proc.stderr[-3000:]
    proc = snakemake(work, "--report", "report.html")
    assert proc.returncode == 0, proc.stderr[-3000:]
    page = (work / "report.html").read_text()
    return work, page, script_variable(page, "results"), script_variable(page, "categories")


def caption(report, path):
    """Plain text of the report's caption of the result ``path``."""
    return text_of(report[2][path]["caption"])


def measured(pattern, text):
    """The numbers ``pattern`` (with NUMBER groups) finds in ``text``."""
    match = re.search(pattern, text)
    assert match, f"{pattern!r} not in {text!r}"
    return [float(group) for group in match.groups()]


def study(report, name):
    return netcdf.open_study(report[0] / "results" / "datasets" / f"{name}.nc")


def eq3(theta_S, theta_Y):
    """Paper eq. 3 as printed (the package uses half angles)."""
    c, cos_S, sin_S = math.cos(theta_Y), math.cos(theta_S), math.sin(theta_S)
    return math.acos((c * (1 - cos_S) - sin_S * math.sqrt(2 / (1 - cos_S) - c * c)) / 2)


def test_the_report_is_one_self_contained_html_file(report):
    work, page, results, _ = report
    assert page.lstrip().lower().startswith("<!doctype html>")
    assert not re.search(r'<script[^>]+src=|<link[^>]+href=|<img[^>]+src="(?!data:)', page)
    for path, result in results.items():
        prefix, data = result["data_uri"].split(";base64,")
        assert prefix.startswith("data:")
        assert base64.b64decode(data) == (work / path).read_bytes()
    assert [p.name for p in work.iterdir() if p.name.startswith("report")] == ["report.html"]


def test_every_figure_and_table_is_in_the_report_with_the_caption_its_job_wrote(report):
    work, _, results, categories = report
    figures = [f"results/figures/{name}.png" for name in FIGURES]
    tables = [f"results/tables/{name}.html" for name in TABLES]
    assert sorted(results) == sorted(figures + tables)
    assert sorted(p for paths in categories["Figures"].values() for p in paths) == sorted(figures)
    assert sorted(p for paths in categories["Tables"].values() for p in paths) == sorted(tables)
    for path in figures + tables:
        written = (work / path).with_suffix(".caption.rst").read_text()
        assert " ".join(written.replace("``", "").split()) in caption(report, path)
    for name, paper in (("fig1_profiles", "Fig. 1"), ("fig1c_saturation", "Fig. 1c"),
                        ("fig2_liquid_vs_solid_angle", "Fig. 2"),
                        ("fig4_angles_vs_softness", "Fig. 4")):
        text = caption(report, f"results/figures/{name}.png")
        assert f"Reproduces paper {paper}:" in text
        assert all(f"study {s} (" in text for s in TINY["figures"][name]["studies"])
    table = (work / "results" / "tables" / "limits.html").read_text()
    assert table.count("<tr>") == len((work / "results" / "tables" / "limits.csv")
                                      .read_text().splitlines())


def test_the_front_page_shows_the_studies_the_rule_graph_and_the_runtimes(report):
    page = report[1]
    front = text_of(script_variable(page, "workflow-desc"))
    assert "from Young's law to Neumann's law" in front
    for name in TINY["studies"]:
        assert f"{name}:" in front
    assert "fig2: rigid wedges (dft, resolution fast)" in front
    assert "'max_iterations': 1" in front                    # the configuration of the run
    for name in TABLES:
        assert f"{name}.html" in front
    rulegraph = script_variable(page, "rulegraph")
    rules = {node["rule"] for node in rulegraph["data"][0]["values"]}
    assert {"solve_case", "study_dataset", "figure", "table", "accuracy_cost"} <= rules
    runtimes = script_variable(page, "runtimes")["data"]["values"]
    assert {"figure", "table", "solve_case"} <= {r["rule"] for r in runtimes}


def test_fig2_captions_measure_the_dft_against_eq3(report):
    dft = study(report, "fig2").sel(model="dft").squeeze()
    ok = dft.converged.values == 1
    delta = [float(L) - eq3(float(S), THETA_Y)
             for L, S in zip(dft.theta_L.values[ok], dft.substrate_angle.values[ok])]
    for path in ("results/figures/fig2_liquid_vs_solid_angle.png",
                 "results/tables/fig2_dft_vs_eq3.html"):
        worst, count = measured(rf"differs from eq\. 3 by at most {NUMBER} rad over the "
                                rf"(\d+) converged wedge angles", caption(report, path))
        assert count == ok.sum() == 2
        assert worst == pytest.approx(max(abs(d) for d in delta), rel=5e-3)
    # the liquid angle on a wedge of 2.2 rad lies clearly off eq. 3, beyond the numerics
    error = measured(rf"error of theta_L is at most {NUMBER} rad",
                     caption(report, "results/tables/fig2_dft_vs_eq3.html"))[0]
    assert error == pytest.approx(np.nanmax(dft.theta_L_error.values), rel=5e-3)
    assert max(abs(d) for d in delta) > 10 * error


def test_fig4_captions_measure_the_coupled_dft_against_the_analytic_model(report):
    case = study(report, "fig4_dft").squeeze()
    analytic = wedge.solve(THETA_Y, 1.0, float(case.softness), "normal")
    for path in ("results/figures/fig4_angles_vs_softness.png",
                 "results/figures/fig1_profiles.png",
                 "results/tables/fig4_dft_vs_analytic.html"):
        d_L, d_S = measured(rf"analytic model \(eqs\. 3-8, closure k = 3/\(2 pi\) = 0\.477\) by "
                            rf"at most {NUMBER} rad on theta_L and {NUMBER} rad on theta_S",
                            caption(report, path))
        assert d_L == pytest.approx(abs(float(case.theta_L) - analytic.theta_L), rel=5e-3)
        assert d_S == pytest.approx(abs(float(case.theta_S) - analytic.theta_S), rel=5e-3)


def test_fig4_and_limits_captions_measure_the_distance_to_the_limits(report):
    fig4, dft = study(report, "fig4"), study(report, "fig4_dft")
    soft = fig4.sel(transmission="vectorial", softness=1000.0).squeeze()
    limit = wedge.solve(THETA_Y, 1.0, math.inf, "vectorial")
    stiff = [float(fig4.sel(transmission=t, softness=0.01).squeeze().theta_L)
             for t in ("normal", "vectorial")] + [float(dft.squeeze().theta_L)]
    for path in ("results/figures/fig4_angles_vs_softness.png", "results/tables/limits.html"):
        text = caption(report, path)
        young_L, young_S = measured(rf"Young: theta_L within {NUMBER} rad, theta_S within "
                                    rf"{NUMBER} rad over 3 series", text)
        assert young_L == pytest.approx(max(abs(L - THETA_Y) for L in stiff), rel=5e-3)
        vectorial_L, _ = measured(rf"vectorial soft limit \(f_z = 0, eq\. 8\): theta_L within "
                                  rf"{NUMBER} rad, theta_S within {NUMBER} rad", text)
        assert vectorial_L == pytest.approx(abs(float(soft.theta_L) - limit.theta_L), rel=5e-3)


def test_fig1_captions_give_each_panel_and_the_saturation(report):
    work = report[0]
    case = netcdf.open_case(next((work / "results" / "cases").glob("dft*elastic*_s0.1_*.nc")))
    theta_L, theta_S, ridge = measured(
        rf"theta_L = {NUMBER} rad, theta_S = {NUMBER} rad, ridge height {NUMBER} a",
        caption(report, "results/figures/fig1_profiles.png"))
    assert theta_L == pytest.approx(float(case.theta_L.squeeze()), rel=5e-3)
    assert theta_S == pytest.approx(float(case.theta_S.squeeze()), rel=5e-3)
    assert ridge == pytest.approx(float(case.ridge_height.squeeze()), rel=5e-3)
    difference = abs(float(case.theta_S.squeeze()) - float(case.theta_S_at_h.squeeze()))
    for path in ("results/figures/fig1c_saturation.png", "results/tables/saturation.html"):
        text = caption(report, path)
        assert "No converged case at gamma/(E h) >= 1" in text        # gamma/(E h) = 1e-3
        assert measured(rf"theta_S at a and at h differ by at most {NUMBER} rad",
                        text)[0] == pytest.approx(difference, rel=5e-3)


def test_hard_cases_caption_counts_the_cases_and_names_the_failed_one(report):
    statuses = [s for name in TINY["tables"]["hard_cases"]["studies"]
                for s in status_names(study(report, name)).ravel()]
    text = caption(report, "results/tables/hard_cases.html")
    converged, total = measured(r"(\d+) of (\d+) cases converged", text)
    assert (converged, total) == (statuses.count("converged"), len(statuses)) == (1, 2)
    assert "failed: dft, none, theta_Y = 0.96, gamma_SV = 1, softness = 0, h/a = inf " \
           "(max_iterations)" in text


def test_accuracy_cost_captions_give_the_presets_errors_against_young(report):
    rows = [line.split(",") for line in
            (report[0] / "results" / "tables" / "accuracy_cost.csv").read_text().splitlines()]
    presets = {row[rows[0].index("value")]: float(row[rows[0].index("theta_L")])
               for row in rows[1:] if row[rows[0].index("knob")] == "preset"}
    for path in ("results/figures/accuracy_cost.png", "results/tables/accuracy_cost.html"):
        text = caption(report, path)
        assert measured(r"(\d+) of (\d+) rungs converged", text) == [5, 5]
        for preset, theta_L in presets.items():
            error = measured(rf"{preset} {NUMBER} rad \(flat", text)[0]
            assert error == pytest.approx(abs(theta_L - THETA_Y), rel=5e-3)
    text = caption(report, "results/tables/accuracy_presets.html")
    assert text.count("met (rigid") == 3
