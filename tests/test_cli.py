"""The ``wetsim`` command line against the paper's limits."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from wetsim.cli.main import main
from wetsim.io.netcdf import open_case
from wetsim.physics import wedge

KEYS = {"model", "theta_L", "theta_S", "theta_SL", "theta_SV", "f_z", "f_t", "f_n"}


def run_json(capsys, *args):
    assert main(["angles", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_json_has_exactly_the_contract_keys(capsys):
    out = run_json(capsys, "--theta-y", "0.96", "--gamma-sv", "1.0", "--softness", "1.0",
                   "--transmission", "normal")
    assert set(out) == KEYS


def test_rigid_limit_is_young(capsys):
    out = run_json(capsys, "--theta-y", "0.96", "--softness", "0")
    assert out["theta_L"] == pytest.approx(0.96, abs=1e-12)
    assert out["theta_S"] == pytest.approx(math.pi, abs=1e-12)
    assert out["f_n"] == pytest.approx(math.sin(0.96), abs=1e-12)
    assert out["f_t"] == pytest.approx(1 + math.cos(0.96), abs=1e-12)


def test_soft_limit_is_neumann(capsys):
    out = run_json(capsys, "--theta-y", "0.96", "--gamma-sv", "1.0", "--softness", "inf",
                   "--transmission", "normal")
    theta_L, theta_S = wedge.neumann_angles(0.96, 1.0)
    assert out["theta_L"] == pytest.approx(theta_L, abs=1e-10)
    assert out["theta_S"] == pytest.approx(theta_S, abs=1e-10)
    assert abs(out["f_z"]) < 1e-12


def test_vectorial_soft_limit_has_no_vertical_force(capsys):
    out = run_json(capsys, "--theta-y", "0.96", "--softness", "inf", "--transmission", "vectorial")
    assert abs(out["f_z"]) < 1e-12


def test_corner_limit_says_what_it_prints_and_balances_the_corner(capsys):
    """--limit corner: (C4)-(C5) of docs/theory.md section 4.4, named in the output."""
    paper = run_json(capsys, "--theta-y", "0.96", "--softness", "inf",
                     "--transmission", "vectorial")
    out = run_json(capsys, "--theta-y", "0.96", "--softness", "inf", "--transmission",
                   "vectorial", "--limit", "corner")
    assert "eq. 4" in paper["model"] and "sqrt(Gamma_wet/Gamma_dry)" in out["model"]
    assert abs(out["f_z"]) < 1e-12
    assert math.tan(out["theta_SV"]) / math.tan(out["theta_SL"]) == pytest.approx(math.sqrt(2))
    assert out["theta_S"] < paper["theta_S"]   # the split tilts close the corner further
    normal = run_json(capsys, "--theta-y", "0.96", "--softness", "inf", "--limit", "corner")
    assert normal["theta_S"] == pytest.approx(wedge.neumann_angles(0.96, 1.0)[1], abs=1e-10)
    assert main(["angles", "--theta-y", "0.96", "--softness", "inf"]) == 0
    assert capsys.readouterr().out.startswith("# paper eqs. 3-8")


def test_corner_limit_needs_the_soft_limit(capsys):
    assert main(["angles", "--theta-y", "0.96", "--softness", "3", "--limit", "corner"]) == 2
    assert "--softness inf" in capsys.readouterr().err


def test_k_enters_as_k_times_softness(capsys):
    a = run_json(capsys, "--theta-y", "1.2", "--softness", "2", "--k", "0.25")
    b = run_json(capsys, "--theta-y", "1.2", "--softness", "1", "--k", "0.5")
    assert a["theta_S"] == pytest.approx(b["theta_S"], abs=1e-12)


@pytest.mark.parametrize("args, words", [
    (["--theta-y", "3.2", "--softness", "1"], ["--theta-y", "(0, pi)"]),
    (["--theta-y", "0", "--softness", "1"], ["--theta-y", "(0, pi)"]),
    (["--theta-y", "1", "--softness", "-2"], ["--softness", "[0, inf]"]),
    (["--theta-y", "1", "--softness", "1", "--gamma-sv", "-1"], ["--gamma-sv", "(0, inf)"]),
    (["--theta-y", "0.5", "--softness", "1", "--gamma-sv", "0.5"], ["gamma_SL", "gamma_SV"]),
    (["--theta-y", "1", "--softness", "1", "--k", "0"], ["--k", "(0, inf)"]),
])
def test_out_of_range_input_exits_non_zero_naming_the_parameter(args, words):
    proc = subprocess.run([sys.executable, "-m", "wetsim.cli.main", "angles", *args],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    for word in words:
        assert word in proc.stderr


def test_console_script_is_installed():
    script = Path(sys.executable).parent / "wetsim"  # installed beside this interpreter
    proc = subprocess.run([str(script), "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and "wetsim" in proc.stdout


def write_case(tmp_path, text):
    path = tmp_path / "case.yaml"
    path.write_text(text)
    return path


def test_solve_reproduces_young_from_the_numerics(tmp_path):
    case = write_case(tmp_path, "model: dft\ntheta_Y: 0.96\ngamma_SV: 1.0\n"
                                "substrate: {kind: rigid}\nresolution: default\n")
    out = tmp_path / "case.nc"
    assert main(["solve", str(case), "-o", str(out)]) == 0
    ds = open_case(out).squeeze()
    assert int(ds.converged) == 1 and float(ds.residual) < 1e-10
    assert float(ds.theta_L) == pytest.approx(0.96, abs=1e-3)
    assert float(ds.theta_S) == pytest.approx(math.pi, abs=1e-12)
    assert float(ds.f_z) == pytest.approx(math.sin(0.96), abs=1e-4)
    for name in ("lv", "wet", "dry"):
        x, z = ds[f"{name}_x"].values, ds[f"{name}_z"].values
        assert x[0] == 0.0 and z[0] == 0.0 and len(x) >= 2  # polylines start at the line
        assert ds[f"{name}_x"].attrs["long_name"].endswith("/ a")
    assert ds.lv_z.values[-1] > 0 and ds.wet_x.values[-1] < 0 < ds.dry_x.values[-1]
    for name in ("theta_micro", "residual", "iterations", "wall_time", "theta_L_error"):
        assert np.isfinite(float(ds[name]))
    assert "nodes" in ds.attrs["resolution"]


@pytest.mark.parametrize("text, words", [
    ("model: dft\ntheta_Y: 0.96\ngamma_SV: 1.0\nsubstrate: {kind: rigid, theta_S: 4}\n",
     ["substrate.theta_S", "(0, pi]"]),
    ("model: dft\ntheta_Y: 0.96\ngamma_SV: 1.0\nsubstrate: {kind: rigid}\nresolution: ultra\n",
     ["resolution", "fast, default, accurate"]),
    ("model: dft\ntheta_Y: 0.96\ngamma_SV: 1.0\nsubstrate: {kind: rigid}\n"
     "resolution: {growth_ratio: 5}\n", ["resolution.growth_ratio", "[1, 2]"]),
    ("model: dft\ntheta_Y: 0.96\nsubstrate: {kind: rigid}\n", ["gamma_SV", "required"]),
    ("model: dft\ntheta_Y: 0.96\ngamma_SV: 1\nsubstrat: {kind: rigid}\n", ["substrat"]),
    ("theta_Y: [unclosed\n", ["cannot read"]),
])
def test_bad_case_files_name_the_key(tmp_path, capsys, text, words):
    out = tmp_path / "case.nc"
    assert main(["solve", str(write_case(tmp_path, text)), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    for word in words:
        assert word in err
    assert not out.exists()


def test_solve_an_elastic_substrate_at_zero_softness_is_the_rigid_solid(tmp_path):
    case = write_case(tmp_path, "model: dft\ntheta_Y: 0.96\ngamma_SV: 1.0\n"
                                "substrate: {kind: elastic, softness: 0, h_over_a: 100}\n"
                                "resolution: coarse\n")
    out = tmp_path / "case.nc"
    assert main(["solve", str(case), "-o", str(out)]) == 0
    ds = open_case(out).squeeze()
    assert int(ds.converged) == 1
    assert float(ds.theta_L) == pytest.approx(0.96, abs=3e-3)
    assert float(ds.theta_S) == pytest.approx(math.pi, abs=1e-12)
