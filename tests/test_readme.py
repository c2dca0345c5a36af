"""The README's two commands are the ones CI and newcomers run."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_ci_runs_the_readme_test_command():
    readme = ROOT.joinpath("README.md").read_text().splitlines()
    commands = [line.strip() for line in readme[:20] if line.startswith("    python3 -m venv")]
    assert len(commands) == 2 and "snakemake --cores 2" in commands[0]
    assert commands[1] in ROOT.joinpath(".ci", "run").read_text().splitlines()


def test_both_commands_install_the_tested_versions():
    """The README's two commands install with constraints.txt, which pins every package the
    test extras bring (the versions CI tested), each exactly."""
    readme = ROOT.joinpath("README.md").read_text().splitlines()
    commands = [line for line in readme[:20] if line.startswith("    python3 -m venv")]
    assert all("pip install -c constraints.txt " in command for command in commands)
    pins = [line for line in ROOT.joinpath("constraints.txt").read_text().splitlines()
            if line and not line.startswith("#")]
    names = {line.split("==")[0].lower().replace("_", "-") for line in pins}
    assert all("==" in line for line in pins)
    assert {"numpy", "scipy", "numba", "xarray", "netcdf4", "snakemake", "pytest",
            "mkdocs-material", "import-linter"} <= names
    assert "wetsim" not in names


def test_the_readme_python_example_runs():
    """The README's example solves its case and prints a converged angle with its error."""
    import contextlib
    import io
    import re

    code = re.search(r"```python\n(.*?)```", ROOT.joinpath("README.md").read_text(), re.S)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(code.group(1), {})
    status, theta_L, _, error = printed.getvalue().split()
    assert status == "converged" and 0.96 < float(theta_L) < 3.0 and float(error) > 0
