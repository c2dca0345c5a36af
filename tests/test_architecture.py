"""The house: layers as packages, their import contract, and the style of the code.

The contract (pyproject.toml, docs/architecture.md) is checked by import-linter, which
reads the imports of the package; a test first breaks it on a copy of the package, so
that a checker that checks nothing fails here.
"""

import importlib
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import wetsim

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
LAYERS = ("kernels", "numerics", "physics", "cases", "studies", "io", "outputs", "cli")


def lint_imports(pythonpath=None):
    """import-linter on the package found first on ``pythonpath`` (the installed one by
    default), with the contracts of pyproject.toml."""
    env = None if pythonpath is None else {"PYTHONPATH": str(pythonpath), "PATH": str(BIN)}
    return subprocess.run([str(BIN / "lint-imports"), "--no-cache"], cwd=ROOT, env=env,
                          capture_output=True, text=True)


def test_the_import_contract_is_kept():
    result = lint_imports()
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert "2 kept, 0 broken" in result.stdout


@pytest.mark.parametrize("module, line, contract", [
    ("physics/wedge.py", "from wetsim.io import netcdf", "Layers"),
    ("kernels/potentials.py", "from wetsim.numerics import geometry", "Layers"),
    ("physics/elastic.py", "import matplotlib", "know no files"),
])
def test_an_import_against_the_contract_fails_the_build(tmp_path, module, line, contract):
    """A physics module that imports a file writer (or a kernel that imports numerics, or
    physics that draws) breaks the contract."""
    copy = tmp_path / "wetsim"
    shutil.copytree(ROOT / "src" / "wetsim", copy, ignore=shutil.ignore_patterns("__pycache__"))
    with open(copy / module, "a") as handle:
        handle.write(f"\n{line}  # against the contract\n")
    result = lint_imports(tmp_path)
    assert result.returncode != 0
    assert "BROKEN" in result.stdout and contract in result.stdout.split("BROKEN")[0]


def test_every_layer_is_a_package_that_says_what_it_may_import():
    for layer in LAYERS:
        package = importlib.import_module(f"wetsim.{layer}")
        assert "May import:" in package.__doc__, layer
    flat = [path.name for path in (ROOT / "src" / "wetsim").glob("*.py")]
    assert flat == ["__init__.py"]


def test_every_module_has_a_docstring():
    for module in pkgutil.walk_packages(wetsim.__path__, "wetsim."):
        if module.name.endswith("__main__"):        # runs the command when imported
            continue
        assert importlib.import_module(module.name).__doc__, module.name


def test_ruff_passes_on_the_package_the_workflow_and_the_tests():
    result = subprocess.run([str(BIN / "ruff"), "check", "src", "workflow/scripts", "tests",
                             "benchmarks"], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[-3000:]


def test_snakefmt_passes_on_the_workflow():
    result = subprocess.run([str(BIN / "snakefmt"), "--check", "Snakefile", "workflow/rules"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-3000:]


def test_a_dft_case_job_imports_no_library_it_does_not_use():
    """A DFT case's job (workflow/scripts/solve_case.py) pays for every import at its start:
    the datasets' xarray and pandas, the figures' matplotlib, the analytic model's
    root finders (scipy.optimize) and special functions (scipy.special: the layer's tables
    take math's erf) are not among them."""
    script = (ROOT / "workflow" / "scripts" / "solve_case.py").read_text()
    imports = "\n".join(line for line in script.splitlines()
                        if line.startswith(("import ", "from ")))
    probe = imports + ("\nimport sys\nprint(' '.join(m for m in ('xarray', 'pandas', "
                       "'matplotlib', 'scipy.optimize', 'scipy.special') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                            check=True)
    assert result.stdout.split() == []
