"""The study on a real SLURM cluster (profiles/slurm) gives the case files of a local run.

Runs a small study (analytic cases, which the submitting Snakemake solves itself, two
rigid DFT cases and one coupled DFT case at the ``fast`` resolution, which are SLURM
jobs) through the Snakemake SLURM executor with
``--profile profiles/slurm``, and the same study locally (``--cores 2``), each in
its own temporary folder, and checks that every case file holds the same values.
Prints the wall time of both runs (``pytest -s`` shows it).

Needs a SLURM cluster that shares the filesystem with this machine (CI starts a
one-node cluster on localhost with ``.ci/start_slurm``). Skipped when ``sbatch``
is not on PATH or no node has idle CPUs, unless ``WETSIM_REQUIRE_SLURM=1``: then
it fails. The test stops no daemon.
"""

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from pipeline import SNAKEMAKE, copy_pipeline

TIMEOUT = 1500  # s for one run; CI has 90 minutes for everything

STUDY = {
    "studies": {
        "analytic": {"models": ["analytic"], "theta_Y": [0.96], "gamma_SV": [1.0],
                     "substrate": {"kind": "elastic", "softness": [0.01, 1.0, 100.0],
                                   "h_over_a": [1000], "transmission": ["normal", "vectorial"]}},
        "rigid": {"models": ["analytic", "dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                  "resolution": "fast",
                  "substrate": {"kind": "rigid", "theta_S": [2.5, 3.141592653589793]}},
        "coupled": {"models": ["dft"], "theta_Y": [0.96], "gamma_SV": [1.0],
                    "resolution": "fast",
                    "substrate": {"kind": "elastic", "softness": [0.1], "h_over_a": [100],
                                  "transmission": ["normal"]}},
    },
    "figures": {},
    "tables": {"limits": {"studies": ["analytic", "coupled"]},
               "fig2_dft_vs_eq3": {"studies": ["rigid"]}},
}
N_CASES = 6 + 4 + 1
N_DFT_CASES = 2 + 1

#: Case-file contents that record the run, not the result: not compared.
RUN_SPECIFIC_VARIABLES = {
    "wall_time": "the solve's own wall time (s); differs from run to run",
}
RUN_SPECIFIC_ATTRIBUTES = {}  # none: case files carry no timestamp or host name


def slurm_missing():
    """Why this machine cannot run the test on SLURM, or None."""
    if shutil.which("sbatch") is None or shutil.which("sinfo") is None:
        return "sbatch/sinfo are not on PATH (no SLURM client)"
    try:
        import snakemake_executor_plugin_slurm  # noqa: F401
    except ImportError:
        return "snakemake-executor-plugin-slurm is not installed (pip install -e '.[test]')"
    proc = subprocess.run(["sinfo", "--noheader", "--Node", "--format", "%N %T"],
                          capture_output=True, text=True, timeout=60)
    if proc.returncode != 0:
        return f"sinfo failed: {(proc.stderr or proc.stdout).strip()}"
    states = dict(line.split()[:2] for line in proc.stdout.splitlines() if line.strip())
    # idle, or mixed (some CPUs taken, others idle); "idle~", "idle*" etc. are not usable
    if not any(state in ("idle", "mixed") for state in states.values()):
        return f"sinfo shows no idle node ({states or 'no nodes'})"
    return None


@pytest.fixture(scope="module")
def cluster():
    reason = slurm_missing()
    if reason is not None:
        if os.environ.get("WETSIM_REQUIRE_SLURM") == "1":
            pytest.fail(f"WETSIM_REQUIRE_SLURM=1 but no usable SLURM cluster: {reason}. "
                        "Start one with .ci/start_slurm (as root).", pytrace=False)
        pytest.skip(reason)


def run(workdir, *args):
    """Snakemake in ``workdir``: (returncode, output, wall time in s). On a timeout it
    interrupts Snakemake, which cancels its own SLURM jobs."""
    start = time.monotonic()
    proc = subprocess.Popen([*SNAKEMAKE, *args], cwd=workdir, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        output, _ = proc.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGINT)
        try:
            output, _ = proc.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            proc.kill()
            output, _ = proc.communicate()
        pytest.fail(f"snakemake {' '.join(args)} took more than {TIMEOUT} s:\n{output[-3000:]}")
    return proc.returncode, output, time.monotonic() - start


@pytest.fixture(scope="module")
def runs(cluster, tmp_path_factory):
    """The study run locally and on the cluster: {"local": workdir, "slurm": workdir}."""
    local = copy_pipeline(tmp_path_factory.mktemp("local"), STUDY, profiles=True)
    code, output, local_time = run(local, "--cores", "2")
    assert code == 0, output[-3000:]

    slurm = copy_pipeline(tmp_path_factory.mktemp("slurm"), STUDY, profiles=True)
    # the profile as users get it, but the queue looked at 2 s after a job ends rather
    # than 10 (the plugin adds 10 s each round in which none ended): its jobs take seconds
    code, output, slurm_time = run(slurm, "--profile", "profiles/slurm",
                                   "--slurm-keep-successful-logs",
                                   "--slurm-init-seconds-before-status-checks", "2")
    assert code == 0, output[-3000:]
    (slurm / "snakemake.out").write_text(output)
    n_jobs = len(list((slurm / ".snakemake" / "slurm_logs").rglob("*.log")))
    print(f"\n[test_slurm {time.strftime('%Y-%m-%d %H:%M %Z')}] study of {N_CASES} cases: "
          f"SLURM (profiles/slurm, {n_jobs} SLURM jobs) {slurm_time:.0f} s, "
          f"local (--cores 2) {local_time:.0f} s")
    return {"local": local, "slurm": slurm}


def slurm_logs(workdir):
    logs = {path: path.read_text() for path in
            (workdir / ".snakemake" / "slurm_logs").rglob("*.log")}
    assert logs, "no SLURM job logs: did the jobs run through SLURM?"
    return logs


def test_the_jobs_ran_in_slurm_from_the_workdir_with_this_python(runs):
    work = runs["slurm"]
    output = (work / "snakemake.out").read_text()
    assert "submitted with SLURM jobid" in output
    logs = slurm_logs(work)
    import snakemake
    installation = str(Path(snakemake.__file__).resolve().parent)
    for path, text in logs.items():
        assert f"Working directory: {work}" in text, f"{path} ran elsewhere:\n{text[:2000]}"
        assert installation in text, f"{path} ran another Snakemake than {installation}"
    every_log = "\n".join(logs.values())
    for case in (work / "results" / "cases").glob("*.nc"):
        # a DFT case is a SLURM job; an analytic one (a local rule) is solved by the
        # Snakemake that submits them
        made_in_slurm = f"output: results/cases/{case.name}" in every_log
        assert made_in_slurm == case.name.startswith("dft_"), case.name


def test_the_slurm_jobs_are_the_kernels_and_the_dft_cases(runs):
    """numba_cache and each DFT case a SLURM job; the analytic cases, the datasets and the
    tables made by the submitting Snakemake (local rules)."""
    logs = slurm_logs(runs["slurm"])
    assert len(logs) == 1 + N_DFT_CASES
    folders = {next(part for part in path.relative_to(runs["slurm"]).parts
                    if part.startswith(("rule_", "group_"))) for path in logs}
    assert folders == {"rule_numba_cache", "rule_solve_case"}


def same(a, b):
    """Exact equality, NaN equal to NaN (numbers), or plain equality (strings)."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return False
    if a.dtype.kind in "fc" and b.dtype.kind in "fc":
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def differences(local, cluster):
    """What differs between two case files, run-specific records left out."""
    found = []
    for name in sorted(set(local.attrs) | set(cluster.attrs)):
        if name in RUN_SPECIFIC_ATTRIBUTES:
            continue
        if name not in local.attrs or name not in cluster.attrs:
            found.append(f"attribute {name} only in one file")
        elif not same(local.attrs[name], cluster.attrs[name]):
            found.append(f"attribute {name}: {local.attrs[name]!r} != {cluster.attrs[name]!r}")
    for name in sorted(set(local.variables) | set(cluster.variables)):
        if name not in local.variables or name not in cluster.variables:
            found.append(f"variable {name} only in one file")
            continue
        a, b = local[name], cluster[name]
        if a.dims != b.dims or a.dtype != b.dtype:
            found.append(f"{name}: {a.dims} {a.dtype} != {b.dims} {b.dtype}")
            continue
        if name not in RUN_SPECIFIC_VARIABLES and not same(a.values, b.values):
            found.append(f"{name}: {a.values.ravel()[:5]} != {b.values.ravel()[:5]}")
        for attr in sorted(set(a.attrs) | set(b.attrs)):
            if not same(a.attrs.get(attr, "<missing>"), b.attrs.get(attr, "<missing>")):
                found.append(f"{name}.{attr}: {a.attrs.get(attr)!r} != {b.attrs.get(attr)!r}")
    return found


def test_cluster_and_local_runs_write_the_same_case_files(runs):
    local_cases = sorted(p.name for p in (runs["local"] / "results" / "cases").glob("*.nc"))
    slurm_cases = sorted(p.name for p in (runs["slurm"] / "results" / "cases").glob("*.nc"))
    assert len(local_cases) == N_CASES
    assert slurm_cases == local_cases
    problems = {}
    for name in local_cases:
        with xr.open_dataset(runs["local"] / "results" / "cases" / name) as local, \
                xr.open_dataset(runs["slurm"] / "results" / "cases" / name) as cluster:
            assert int(local.converged.squeeze()) == 1, name
            found = differences(local, cluster)
        if found:
            problems[name] = found
    assert not problems, "\n".join(f"{name}:\n  " + "\n  ".join(found)
                                   for name, found in problems.items())


def test_cluster_run_writes_the_datasets_and_tables(runs):
    for kind, names in (("datasets", ["analytic.nc", "rigid.nc", "coupled.nc"]),
                        ("tables", ["limits.csv", "fig2_dft_vs_eq3.csv"])):
        for name in names:
            assert (runs["slurm"] / "results" / kind / name).stat().st_size > 0
