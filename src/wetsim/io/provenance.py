"""Where a result comes from: versions, the git state of the checkout, and hashes.

Every case file and study dataset records :func:`provenance` (the wetsim
version, the git commit and whether the tree was dirty when wetsim runs
from a checkout, the versions of the numerical libraries) and a case file
adds the hash of its case and the hash of the code of its solver.

:func:`code_hash` is what the pipeline gives the rule ``solve_case`` as a
parameter, so that Snakemake reruns exactly the cases whose solver's code
changed: the hash covers the source of the modules that solve that kind of
case (the ``sources`` of its entry in :data:`wetsim.cases.solver.SOLVERS` and
every ``wetsim`` module they import, found by reading their ``import``
statements) and of :data:`COMMON`, the modules every case goes through (the
dispatch and error estimates of ``wetsim.cases.solver``, the file contract of
``wetsim.io.netcdf``, the statuses), whose own imports are the other solvers'
sources.  ``wetsim.cases.case`` and ``wetsim.cases.validation`` (what a case is
and which values it may take) are not covered: every value a case's result
depends on is in its identity, which the rule has as a parameter too.

Modules are named by their dotted path (``wetsim.physics.wedge``) and read from
the package folder given (the installed one by default, a copy in the tests).
"""

import ast
import functools
import hashlib
import importlib.metadata
import json
import platform
import subprocess
from pathlib import Path

import wetsim
from wetsim.cases.solver import SOLVERS

PACKAGE = Path(wetsim.__file__).resolve().parent

#: Modules of every solve.
COMMON = ("wetsim.cases.solver", "wetsim.io.netcdf", "wetsim.cases.status",
          "wetsim.io.provenance", "wetsim.kernels.jit")
#: Libraries whose version is recorded with every result.
LIBRARIES = ("numpy", "scipy", "numba", "xarray", "netCDF4")


def module_path(name, package=PACKAGE):
    """The source file of the wetsim module or package ``name`` (dotted) under ``package``."""
    relative = Path(*name.split(".")[1:])
    module = package / relative.with_suffix(".py")
    return module if module.exists() else package / relative / "__init__.py"


def imported_modules(name, package=PACKAGE):
    """``name`` and every wetsim module it imports, directly or not (from the source)."""
    seen, todo = set(), [name]
    while todo:
        module = todo.pop()
        if module not in seen:
            seen.add(module)
            path = module_path(module, package)
            stat = path.stat()
            todo.extend(_direct_imports(str(path), stat.st_mtime_ns, stat.st_size,
                                        str(package)))
    return seen


@functools.cache
def _direct_imports(path, mtime_ns, size, package):
    """The wetsim modules the source file ``path`` imports (parsed once per version of the
    file: the pipeline asks for every solver and output, which import the same modules)."""
    found = []
    for node in ast.walk(ast.parse(Path(path).read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and (
                node.module == "wetsim" or node.module.startswith("wetsim.")):
            submodules = [f"{node.module}.{alias.name}" for alias in node.names]
            found.extend([sub for sub in submodules
                          if module_path(sub, Path(package)).exists()] or [node.module])
        elif isinstance(node, ast.Import):
            found.extend(alias.name for alias in node.names if alias.name.startswith("wetsim."))
    return tuple(found)


def solver_modules(solver, package=PACKAGE):
    """The sorted module names whose source :func:`code_hash` covers for ``solver``."""
    names = set(COMMON)
    for entry in SOLVERS[solver].sources:
        names |= imported_modules(entry, package)
    return sorted(names)


def _source_digest(names, package):
    """SHA-256 (16 hex digits) of the source of the modules ``names``, in order."""
    digest = hashlib.sha256()
    for name in names:
        digest.update(name.encode() + b"\0" + module_path(name, package).read_bytes() + b"\0")
    return digest.hexdigest()[:16]


@functools.cache
def code_hash(solver, package=PACKAGE):
    """SHA-256 (16 hex digits) of the source of :func:`solver_modules` of ``solver``."""
    return _source_digest(solver_modules(solver, package), package)


def source_hash(entries, package=PACKAGE):
    """SHA-256 (16 hex digits) of the source of the modules ``entries`` and of every wetsim
    module they import: the rerun trigger of a figure or a table (its output module), so
    that a change of how it is drawn redraws it."""
    names = set().union(*(imported_modules(entry, package) for entry in entries))
    return _source_digest(sorted(names), package)


def case_hash(identity):
    """SHA-256 (16 hex digits) of a case's identity (:meth:`wetsim.cases.case.Case.identity`)."""
    text = json.dumps(identity, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _git(*args):
    return subprocess.run(["git", "-C", str(PACKAGE), *args], capture_output=True, text=True,
                          timeout=30)


@functools.cache
def git_state():
    """``(commit, dirty)`` of the checkout wetsim runs from; ``("", "unknown")`` otherwise.

    wetsim runs from a checkout when its package folder is ``src/wetsim`` of a
    git work tree (an editable install); ``dirty`` is ``"true"`` when a
    tracked file differs from the commit or an untracked file is not ignored.
    """
    try:
        top = _git("rev-parse", "--show-toplevel")
        if top.returncode != 0 or Path(top.stdout.strip()) / "src" / "wetsim" != PACKAGE:
            return "", "unknown"
        commit = _git("rev-parse", "HEAD").stdout.strip()
        status = _git("status", "--porcelain")
    except (OSError, subprocess.SubprocessError):
        return "", "unknown"
    if not commit or status.returncode != 0:
        return "", "unknown"
    return commit, "true" if status.stdout.strip() else "false"


@functools.cache
def provenance():
    """Global attributes of every file: versions, git commit and dirtiness, the host's Python."""
    commit, dirty = git_state()
    record = {"wetsim_version": wetsim.__version__,
              "git_commit": commit or "none: not run from a git checkout",
              "git_dirty": dirty,
              "python_version": platform.python_version()}
    for library in LIBRARIES:
        record[f"{library}_version"] = importlib.metadata.version(library)
    return record
