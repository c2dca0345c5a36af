"""The Snakemake pipeline end to end on a tiny study, in a temporary folder.

Checks what the dataset, the figures and the table contain, that a second
run does nothing, that one new grid value reruns only its case and what
depends on it, and that a bad config stops the run naming the key.
"""

import math
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from pipeline import copy_pipeline
from pipeline import snakemake as run_snakemake

from wetsim.io import netcdf
from wetsim.physics import wedge

ROOT = Path(__file__).resolve().parents[1]

TINY = {
    "studies": {
        "fig2": {"models": ["analytic", "dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                 "resolution": "coarse",
                 "substrate": {"kind": "rigid", "theta_S": [2.0, 2.5, math.pi]}},
        "fig4": {"models": ["analytic"], "theta_Y": [0.96], "gamma_SV": [1.0],
                 "substrate": {"kind": "elastic", "softness": {"logspace": [-2, 3, 3]},
                               "h_over_a": [1000], "transmission": ["normal", "vectorial"]}},
        "fig4_dft": {"models": ["dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                     "resolution": "fast",
                     "substrate": {"kind": "elastic", "softness": [0.1, 3.0], "h_over_a": [100],
                                   "transmission": ["normal"]}},
        # a case that fails beside one that cannot: one Newton iteration does not solve the
        # coupled problem at its first softness, on any machine (a budget of work, where a
        # time limit would be a race with the machine's speed); its time limit reaches the
        # job (its log says it)
        "hard": {"models": ["analytic", "dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                 "resolution": {"max_iterations": 1}, "time_limit": 7,
                 "substrate": {"kind": "elastic", "softness": [10000.0], "h_over_a": [1000],
                               "transmission": ["vectorial"]}},
    },
    "convergence": {
        "cases": {"flat": {"theta_Y": 0.96, "gamma_SV": 1.0, "substrate": {"kind": "rigid"}}},
        "ladders": {"refinement": [0.5, 1, 2], "extent": [500, 1000, 2000]},
    },
    "figures": {"fig1_profiles": {"studies": ["fig4_dft"]},
                "fig1c_saturation": {"studies": ["fig4_dft"]},
                "fig2_liquid_vs_solid_angle": {"studies": ["fig2", "fig4_dft"]},
                "fig4_angles_vs_softness": {"studies": ["fig4", "fig4_dft"]},
                "ridge_across_scales": {"studies": ["fig4_dft"]}},
    "tables": {"limits": {"studies": ["fig4", "fig4_dft"]},
               "fig2_dft_vs_eq3": {"studies": ["fig2"]},
               "fig4_dft_vs_analytic": {"studies": ["fig4_dft"]},
               "saturation": {"studies": ["fig4_dft"]},
               "hard_cases": {"studies": ["hard"]},
               "ridge_across_scales": {"studies": ["fig4_dft"]}},
}


def snakemake(workdir, *args, env=None):
    return run_snakemake(workdir, "--cores", "2", *args, env=env)


def planned_jobs(workdir, env=None):
    """Rule -> number of jobs a dry run plans ({} when it has nothing to do)."""
    proc = snakemake(workdir, "--dry-run", "--quiet", "rules", env=env)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text[-3000:]
    if "Nothing to be done" in text:
        return {}
    stats = text.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"^(\w+)\s+(\d+)$", stats, re.MULTILINE) if m.group(1) != "all"}


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = copy_pipeline(tmp_path_factory.mktemp("study"), TINY)
    proc = snakemake(work)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work


def test_dataset_holds_every_case_on_the_swept_dimensions(workdir):
    ds = netcdf.open_study(workdir / "results" / "datasets" / "fig4.nc")
    assert ds.sizes["softness"] == 3 and ds.sizes["transmission"] == 2
    assert list(ds.softness.values) == pytest.approx([1e-2, 10 ** 0.5, 1e3])
    assert set(ds.transmission.values) == {"normal", "vectorial"}
    assert (ds.converged == 1).all()
    for name in ("theta_L", "theta_S", "theta_SL", "theta_SV", "converged", "wall_time"):
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs
    assert ds.attrs["source"].startswith("wetsim ")
    soft = ds.sel(transmission="normal", softness=1e3).squeeze()
    expected = wedge.solve(0.96, 1.0, 1e3, "normal")
    assert float(soft.theta_L) == pytest.approx(expected.theta_L, abs=1e-12)


def test_study_with_two_models_marks_what_a_model_does_not_define(workdir):
    ds = netcdf.open_study(workdir / "results" / "datasets" / "fig2.nc")
    assert set(ds.model.values) == {"analytic", "dft"}
    assert "not defined for model analytic" in ds.theta_micro.attrs["comment"]
    assert np.isfinite(ds.theta_micro.sel(model="dft")).all()
    assert (ds.converged == 1).all()


def test_coupled_cases_carry_the_solid_and_the_fitted_closure(workdir):
    case = netcdf.open_case(next((workdir / "results" / "cases").glob("dft*elastic*_s3_*.nc")))
    assert int(case.converged.squeeze()) == 1
    for name in ("u_x", "u_z", "t_x", "t_z", "x_solid"):
        assert case[name].dims == ("solid",) and "units" in case[name].attrs
    assert float(case.ridge_height.squeeze()) > 0.5
    assert 0.0 < float(case.max_displacement_gradient.squeeze()) < math.inf
    assert int(case.continuation_folds.squeeze()) == 0
    assert float(case.theta_S.squeeze()) < math.pi - 0.2
    rows = (workdir / "results" / "tables" / "fig4_dft_vs_analytic.csv").read_text().splitlines()
    header = rows[0].split(",")
    k_fit = {float(dict(zip(header, r.split(",")))["k_fit"]) for r in rows[1:]}
    assert len(k_fit) == 1 and 0.01 < k_fit.pop() < 10


def test_saturation_table_compares_the_solid_angle_at_a_and_at_h(workdir):
    table = (workdir / "results" / "tables" / "saturation.csv").read_text().splitlines()
    header = table[0].split(",")
    rows = [dict(zip(header, line.split(","))) for line in table[1:]]
    assert [float(r["softness"]) for r in rows] == [0.1, 3.0]
    for row in rows:
        # gamma/(E h) << 1: the ridge is narrower than h, so the solid is flatter at h than at a
        assert float(row["softness_over_h"]) < 0.1
        assert float(row["theta_S"]) < float(row["theta_S_at_h"]) < math.pi
        assert float(row["theta_S_difference"]) == pytest.approx(
            float(row["theta_S"]) - float(row["theta_S_at_h"]), abs=1e-12)


def test_case_file_follows_the_contract(workdir):
    case = netcdf.open_case(next((workdir / "results" / "cases").glob("analytic*rigid_tS2.5.nc")))
    for coord in ("theta_Y", "gamma_SV", "softness", "h_over_a", "transmission", "model"):
        assert case.sizes[coord] == 1
    assert float(case.theta_L.squeeze()) == pytest.approx(float(wedge.liquid_angle(2.5, 0.96)),
                                                         abs=1e-12)
    for attr in ("Conventions", "source", "history"):
        assert attr in case.attrs


def test_figures_and_table_are_written(workdir):
    for name in ("fig1_profiles", "fig1c_saturation", "fig2_liquid_vs_solid_angle",
                 "fig4_angles_vs_softness", "ridge_across_scales"):
        for suffix in (".pdf", ".png"):
            path = workdir / "results" / "figures" / f"{name}{suffix}"
            assert path.stat().st_size > 10_000
    table = (workdir / "results" / "tables" / "limits.csv").read_text().splitlines()
    header = table[0].split(",")
    rows = [dict(zip(header, line.split(","))) for line in table[1:]]
    limits = {(r["transmission"], r["limit"]) for r in rows}
    assert ("normal", "Young") in limits and ("normal", "Neumann") in limits
    assert ("vectorial", "Young") in limits
    neumann = next(r for r in rows if r["limit"] == "Neumann")
    # Neumann's triangle of gamma_SV = 1 (paper supplement, eqs. neumann1-2 with equal
    # solid tensions): cos theta_L = -(1 - cos theta_Y) / 2
    assert float(neumann["theta_L_limit"]) == pytest.approx(math.acos(-(1 - math.cos(0.96)) / 2),
                                                            abs=1e-6)
    assert abs(float(neumann["delta_theta_L"])) < 1e-2
    assert (workdir / "results" / "tables" / "limits.md").read_text().startswith("| model")
    fig2 = (workdir / "results" / "tables" / "fig2_dft_vs_eq3.csv").read_text().splitlines()
    header = fig2[0].split(",")
    rows = [dict(zip(header, line.split(","))) for line in fig2[1:]]
    assert len(rows) == 3 and all(r["converged"] == "1" for r in rows)
    flat = next(r for r in rows if float(r["theta_S"]) == pytest.approx(math.pi))
    assert float(flat["theta_L_dft"]) == pytest.approx(0.96, abs=5e-3)  # Young, coarse nodes
    wedge_row = next(r for r in rows if float(r["theta_S"]) == 2.5)
    assert float(wedge_row["delta_theta_L"]) < -0.03  # the DFT lies below eq. 3
    ridges = read_csv(workdir / "results" / "tables" / "ridge_across_scales.csv")
    assert [float(r["softness"]) for r in ridges] == [0.1, 3.0]
    for row in ridges:   # beyond 50 a the DFT's stress is the continuum's (docs/theory.md 4.7)
        assert 0 < float(row["continuum_mismatch_50a"]) <= float(row["continuum_mismatch_10a"])
        assert float(row["continuum_mismatch_50a_over_height"]) < 1e-2


def read_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    return [dict(zip(header, line.split(","))) for line in lines[1:]]


def test_accuracy_cost_table_and_figure(workdir):
    """Every rung with its error against the extrapolated reference, its time and memory."""
    rows = read_csv(workdir / "results" / "tables" / "accuracy_cost.csv")
    assert {r["knob"] for r in rows} == {"refinement", "extent", "preset"}
    presets = {r["value"]: r for r in rows if r["knob"] == "preset"}
    assert set(presets) == {"fast", "default", "accurate"}
    errors = [float(presets[p]["error_theta_L"]) for p in ("fast", "default", "accurate")]
    assert errors[0] > errors[1] > errors[2] > 0        # refinement converges
    # on a flat solid the extrapolated reference is Young's angle, to the accurate preset's error
    assert abs(abs(float(presets["default"]["theta_L"]) - 0.96) - errors[1]) < errors[2]
    for row in rows:
        assert float(row["seconds"]) > 0 and row["status"] == "converged"
        assert row["max_rss_MB"] == "nan" or float(row["max_rss_MB"]) > 0
    assert any(r["pareto"] == "1" for r in rows)
    for suffix in (".pdf", ".png"):
        assert (workdir / "results" / "figures" / f"accuracy_cost{suffix}").stat().st_size > 10_000


def test_every_case_job_records_its_time_and_memory(workdir):
    cases = sorted((workdir / "results" / "cases").glob("*.nc"))
    for case in cases:
        record = workdir / "results" / "benchmarks" / "cases" / f"{case.stem}.tsv"
        header = record.read_text().splitlines()[0].split("\t")
        assert "s" in header and "max_rss" in header


def test_a_failed_case_is_a_file_and_a_row_not_a_stopped_study(workdir):
    rows = read_csv(workdir / "results" / "tables" / "hard_cases.csv")
    status = {r["model"]: r["status"] for r in rows}
    assert status == {"analytic": "converged", "dft": "max_iterations"}
    (log,) = (workdir / "results" / "logs" / "cases").glob("dft_*_s10000_*.log")
    assert log.read_text().startswith("time limit: 7 s\n")   # the study's, not the default
    ds = netcdf.open_study(workdir / "results" / "datasets" / "hard.nc")
    assert "not solved where converged = 0" in ds.theta_L.attrs["comment"]
    assert np.isnan(ds.theta_L.sel(model="dft")).all()
    assert np.isfinite(ds.theta_L.sel(model="analytic")).all()


def test_second_run_does_nothing(workdir):
    assert planned_jobs(workdir) == {}


def test_a_case_file_deleted_by_hand_is_solved_again_with_what_reads_it(workdir, tmp_path):
    """Every case file is a product of the default run: with one of fig4_dft's deleted, a
    dry run plans that case, its dataset, and the figures and tables that read it."""
    case = sorted((workdir / "results" / "cases").glob("dft_*_elastic-normal_s3_h100_*.nc"))
    assert len(case) == 1
    kept = shutil.copy2(case[0], tmp_path / case[0].name)
    case[0].unlink()
    try:
        jobs = planned_jobs(workdir)
    finally:
        shutil.copy2(kept, case[0])          # the same file and time: nothing else to redo
    readers = {kind: sum("fig4_dft" in entry["studies"] for entry in TINY[kind].values())
               for kind in ("figures", "tables")}
    assert jobs == {"solve_case": 1, "study_dataset": 1, "figure": readers["figures"],
                    "table": readers["tables"]}
    assert planned_jobs(workdir) == {}


def test_a_change_of_solver_code_reruns_only_the_cases_of_that_solver(workdir, tmp_path):
    """With the layer's kernels changed (a copy of the package first on the path), only the
    elastic cases."""
    shutil.copytree(ROOT / "src" / "wetsim", tmp_path / "wetsim",
                    ignore=shutil.ignore_patterns("__pycache__"))
    with open(tmp_path / "wetsim" / "kernels" / "layer.py", "a") as handle:
        handle.write("\n# a change of the elastic layer's code\n")
    jobs = planned_jobs(workdir, env={**os.environ, "PYTHONPATH": str(tmp_path)})
    cases = [netcdf.open_case(path) for path in (workdir / "results" / "cases").glob("*.nc")]
    coupled = [case.attrs["case_id"] for case in cases
               if case.transmission.values[0] != "none" and case.model.values[0] == "dft"]
    assert len(coupled) == 3 and jobs.get("solve_case") == 3
    assert jobs.get("study_dataset") == 2          # fig4_dft and hard, not fig2 nor fig4
    assert "numba_cache" not in jobs


def test_new_grid_value_reruns_only_what_depends_on_it(workdir):
    config = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
    config["studies"]["fig2"]["substrate"]["theta_S"].append(1.8)
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    jobs = planned_jobs(workdir)
    # the new wedge angle, for each of the two models
    assert jobs.get("solve_case") == 1 and jobs.get("solve_quick_case") == 1
    assert jobs.get("study_dataset") == 1
    assert jobs.get("figure") == 1 and jobs.get("table") == 1  # fig2 and its table only
    assert "numba_cache" not in jobs


def test_bad_config_stops_the_run_naming_the_key(tmp_path):
    bad = yaml.safe_load(yaml.safe_dump(TINY))
    bad["studies"]["fig4"]["substrate"]["softness"] = [-1.0]
    copy_pipeline(tmp_path, bad)
    proc = snakemake(tmp_path, "--dry-run")
    assert proc.returncode != 0
    assert "studies.fig4" in proc.stderr + proc.stdout
    assert "softness" in proc.stderr + proc.stdout
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("kind, name", [
    ("figures", "fig5_no_such_figure"),
    ("tables", "fig1_profiles"),        # a figure is no table
    ("figures", "common"),              # a helper of the outputs is no output
])
def test_an_unknown_output_stops_the_run_naming_the_key_and_the_outputs(tmp_path, kind, name):
    bad = yaml.safe_load(yaml.safe_dump(TINY))
    bad[kind][name] = {"studies": ["fig4"]}
    copy_pipeline(tmp_path, bad)
    proc = snakemake(tmp_path, "--dry-run")
    text = proc.stderr + proc.stdout
    assert proc.returncode != 0
    assert f"invalid config: {kind}.{name}: {name!r} is not a {kind[:-1]}" in text
    known = "fig4_angles_vs_softness" if kind == "figures" else "fig4_dft_vs_analytic"
    assert known in text.split(f"invalid config: {kind}.{name}")[1]
    assert not (tmp_path / "results").exists()


#: An output added to the package: a table and a figure of the same name, from any studies.
NEW_OUTPUT = '''"""Figure and table ``case_count``: the number of cases of each study (a test's output).

Reads the datasets of any studies, no case file; writes one row per study and a bar chart.
"""

import matplotlib.pyplot as plt

from wetsim.outputs import style
from wetsim.outputs.common import caption_text, study_names

READS_CASE_FILES = False


def table(datasets):
    return ("study", "cases"), [dict(study=ds.attrs["study"], cases=int(ds.converged.size))
                                for ds in datasets]


def table_caption(table, studies):
    return caption_text([f"The number of cases of {study_names(studies)}."])


def draw(datasets, cases, paths):
    fig, ax = plt.subplots()
    ax.bar([ds.attrs["study"] for ds in datasets], [ds.converged.size for ds in datasets])
    style.save(fig, paths)


def figure_caption(datasets):
    return caption_text(["The number of cases of each study."])
'''


def test_an_output_is_one_module_plus_its_config_entry(tmp_path):
    """The two files the test writes, a module of wetsim.outputs (in a copy of the package,
    first on the path) and a config that names it under figures: and tables:, are all the
    pipeline needs: its dry run plans the figure and the table, and a run writes them."""
    package = tmp_path / "package"
    shutil.copytree(ROOT / "src" / "wetsim", package / "wetsim",
                    ignore=shutil.ignore_patterns("__pycache__"))
    (package / "wetsim" / "outputs" / "case_count.py").write_text(NEW_OUTPUT)
    config = {"studies": {"young": {"models": ["analytic"], "theta_Y": [0.5, 0.96],
                                    "gamma_SV": [1.0], "substrate": {"kind": "rigid"}}},
              "figures": {"case_count": {"studies": ["young"]}},
              "tables": {"case_count": {"studies": ["young"]}}}
    (tmp_path / "work").mkdir()
    work = copy_pipeline(tmp_path / "work", config)
    env = {**os.environ, "PYTHONPATH": str(package)}
    assert planned_jobs(work, env=env) == {"solve_quick_case": 2, "study_dataset": 1,
                                           "figure": 1, "table": 1}
    proc = snakemake(work, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert read_csv(work / "results" / "tables" / "case_count.csv") == [
        {"study": "young", "cases": "2"}]
    caption = (work / "results" / "tables" / "case_count.caption.rst").read_text()
    assert caption == "The number of cases of ``young``.\n"
    for suffix in (".pdf", ".png"):
        assert (work / "results" / "figures" / f"case_count{suffix}").stat().st_size > 1000


def test_a_target_apart_from_the_default_run_is_built_on_request(tmp_path):
    """A study of a target with ``default: false`` and every output that reads it stay out
    of the default run; ``snakemake NAME`` plans them and the study they read besides."""
    young = {"models": ["analytic"], "gamma_SV": [1.0], "substrate": {"kind": "rigid"}}
    config = {"studies": {"near": {**young, "theta_Y": [0.5]},
                          "apart": {**young, "theta_Y": [0.96, 1.2]}},
              "figures": {"fig2_liquid_vs_solid_angle": {"studies": ["near", "apart"]}},
              "tables": {"fig2_dft_vs_eq3": {"studies": ["apart"]}},
              "targets": {"extra": {"studies": ["apart"], "default": False}}}
    work = copy_pipeline(tmp_path, config)
    assert planned_jobs(work) == {"solve_quick_case": 1, "study_dataset": 1}
    proc = snakemake(work, "extra", "--dry-run", "--quiet", "rules")
    assert proc.returncode == 0, proc.stderr[-3000:]
    stats = proc.stdout.split("Job stats:")[1]
    for rule, jobs in (("solve_quick_case", 3), ("study_dataset", 2), ("figure", 1),
                       ("table", 1)):
        assert re.search(rf"^{rule}\s+{jobs}$", stats, re.MULTILINE), stats


def test_a_scene_runs_alone_with_its_results_under_its_name(tmp_path):
    """Water on glass: no elasticity at its accuracy, the closed form, Young's law."""
    work = copy_pipeline(tmp_path)
    proc = snakemake(work, "--config", "scene=config/scenes/water_on_glass.yaml")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = read_csv(work / "results" / "scenes" / "water_on_glass" / "cases.csv")
    assert len(rows) == 1 and rows[0]["status"] == "converged"
    assert rows[0]["model"] == "analytic" and rows[0]["limit"] == "Young"
    assert float(rows[0]["theta_L"]) == pytest.approx(math.radians(25), abs=1e-6)
    assert float(rows[0]["softness"]) == 0.0
    assert not (work / "results" / "figures").exists()       # the default studies did not run


def test_a_scene_wanting_the_gels_ridge_draws_it_in_micrometres(tmp_path):
    """The gel's ridge on two films: the continuum cases (no dft, for only the ridge is
    wanted) run in Snakemake's own process, and the ridge figure draws them in um."""
    work = copy_pipeline(tmp_path)
    scene = yaml.safe_load(
        (work / "config" / "scenes" / "glycerol_on_silicone_gel.yaml").read_text())
    scene["solid"]["h"] = ["10 um", "50 um"]
    scene["wants"]["outputs"] = ["ridge"]
    (work / "config" / "scenes" / "ridge.yaml").write_text(yaml.safe_dump(scene))
    proc = snakemake(work, "--config", "scene=config/scenes/ridge.yaml")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert re.search(r"^solve_quick_case\s+2$", proc.stdout + proc.stderr, re.MULTILINE)
    folder = work / "results" / "scenes" / "ridge"
    rows = read_csv(folder / "cases.csv")
    assert [row["model"] for row in rows] == ["continuum"] * 2
    assert all(row["status"] == "converged" for row in rows)
    caption = (folder / "ridge.caption.rst").read_text()
    heights = [float(h) for h in re.findall(r"continuum ([0-9.]+) \+- [0-9.e-]+ µm", caption)]
    assert len(heights) == 2 and heights[0] < heights[1]     # a thicker film, a higher ridge
    assert (folder / "ridge.png").stat().st_size > 0


def test_a_scene_wanting_a_wide_drops_apparent_angle_draws_it(tmp_path):
    """Drops 0.4 mm wide on the gel at two moduli: beyond the dft drop's measured half-widths
    the continuum drop (in Snakemake's process), its apparent angle in the scene's table
    with its error, drawn against the softness; stiffer, nearer Young's (75 deg)."""
    work = copy_pipeline(tmp_path)
    scene = yaml.safe_load(
        (work / "config" / "scenes" / "glycerol_on_silicone_gel.yaml").read_text())
    scene["solid"].update(E=["3 kPa", "30 kPa"], h="10 um")
    scene["liquid"]["half_width"] = "0.2 mm"
    scene["wants"]["outputs"] = ["apparent_angle"]
    (work / "config" / "scenes" / "drop.yaml").write_text(yaml.safe_dump(scene))
    proc = snakemake(work, "--config", "scene=config/scenes/drop.yaml")
    assert proc.returncode == 0, proc.stderr[-3000:]
    folder = work / "results" / "scenes" / "drop"
    rows = read_csv(folder / "cases.csv")
    assert [row["model"] for row in rows] == ["continuum"] * 2
    assert all(row["status"] == "converged" and float(row["half_width"]) == 4e5 for row in rows)
    soft, stiff = sorted(rows, key=lambda row: -float(row["softness"]))
    young = math.radians(75)
    assert abs(float(stiff["theta_macro"]) - young) < abs(float(soft["theta_macro"]) - young)
    assert all(0 < float(row["theta_macro_error"]) < 1e-3 for row in rows)
    assert (folder / "apparent_angle.png").stat().st_size > 0


def test_an_unphysical_scene_stops_the_run_naming_the_key(tmp_path):
    work = copy_pipeline(tmp_path)
    scene = yaml.safe_load((work / "config" / "scenes" / "water_on_glass.yaml").read_text())
    scene["solid"]["E"] = "-3 kPa"
    (work / "config" / "scenes" / "bad.yaml").write_text(yaml.safe_dump(scene))
    proc = snakemake(work, "--dry-run", "--config", "scene=config/scenes/bad.yaml")
    assert proc.returncode != 0
    assert "scene bad.solid.E" in proc.stderr + proc.stdout
    assert not (work / "results").exists()


def test_the_default_profile_is_applied(tmp_path):
    """Snakemake reads profiles/default next to the Snakefile (keep-going, rerun-incomplete)."""
    work = copy_pipeline(tmp_path, profiles=True)
    proc = snakemake(work, "--dry-run", "--config", "scene=config/scenes/water_on_glass.yaml")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "Using workflow specific profile profiles/default" in proc.stdout + proc.stderr
    profile = yaml.safe_load((ROOT / "profiles" / "default" / "config.yaml").read_text())
    assert profile["keep-going"] and profile["rerun-incomplete"]
