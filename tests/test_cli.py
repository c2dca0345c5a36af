"""The ``wetsim`` command line against the paper's limits."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from wetsim import wedge
from wetsim.cli import main

KEYS = {"theta_L", "theta_S", "theta_SL", "theta_SV", "f_z", "f_t", "f_n"}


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
    proc = subprocess.run([sys.executable, "-m", "wetsim.cli", "angles", *args],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    for word in words:
        assert word in proc.stderr


def test_console_script_is_installed():
    script = Path(sys.executable).parent / "wetsim"  # installed beside this interpreter
    proc = subprocess.run([str(script), "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and "wetsim" in proc.stdout
