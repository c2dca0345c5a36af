"""What every benchmark shares: its command line, the machine, the load, timing and writing.

* :func:`parser`: ``--quick`` (a smoke-test size: seconds, the numbers mean nothing) and
  ``--output-dir`` (default :data:`OUTPUT_DIR`); :func:`stem` names a run's files;
* :func:`machine`: :func:`wetsim.io.provenance.provenance` (versions, git commit and
  dirtiness) with the CPU, the numba threads and the load average;
  :func:`machine_line` says it in one sentence;
* :func:`cpu_busy_fraction` and :func:`busy_lines`: the share of the cores other jobs
  keep busy, sampled while the benchmark idles, and the warning above
  :data:`BUSY_WARNING`;
* :func:`summary`, :func:`batch_size`, :func:`sample`, :func:`alternate`,
  :func:`alternate_threads`: repeated timings, the sides of a comparison alternated so
  that a slow spell of the machine hits both;
* :func:`write_record` (JSON and the Markdown report), :func:`write_table` (a
  ``(columns, rows)`` table as CSV and Markdown by :func:`wetsim.outputs.common.write`)
  and :func:`markdown_table` (the lines of a table inside a report).
"""

import argparse
import datetime
import json
import os
import platform
import statistics
import time
from pathlib import Path

import numba

from wetsim.io.provenance import provenance
from wetsim.outputs.common import write

ROOT = Path(__file__).resolve().parents[1]
OUTPUT_DIR = ROOT / "results" / "benchmarks"
#: Other jobs above this busy fraction of the cores make the timings unreliable.
BUSY_WARNING = 0.2


# -- command line and files ------------------------------------------------------------


def parser(doc):
    """The argument parser of a benchmark whose module docstring is ``doc``."""
    result = argparse.ArgumentParser(description=doc.splitlines()[0])
    result.add_argument("--quick", action="store_true",
                        help="smoke-test size (seconds; the numbers mean nothing)")
    result.add_argument("--output-dir", type=Path, default=OUTPUT_DIR,
                        help=f"where the results go (default {OUTPUT_DIR.relative_to(ROOT)})")
    return result


def stem(name, quick, blas_default=None):
    """The files' name of a run: ``name``, ``_quick`` for a smoke run, ``_openblas<n>`` when
    ``OPENBLAS_NUM_THREADS`` is not ``blas_default`` (``None``: unset)."""
    blas = os.environ.get("OPENBLAS_NUM_THREADS")
    return name + ("_quick" if quick else "") + (f"_openblas{blas}" if blas != blas_default else "")


def timestamp():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def write_record(out_dir, name, record, report):
    """``<name>.json`` (every number of ``record``) and ``<name>.md`` (``report``)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / f"{name}.json").write_text(json.dumps(record, indent=2, default=str) + "\n")
    (out_dir / f"{name}.md").write_text(report)
    print(f"wrote {out_dir / name}.json and .md", flush=True)


def write_table(out_dir, name, table):
    """``<name>.csv`` and ``<name>.md`` of a ``(columns, rows)`` table (rows: dicts)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write(table, out_dir / f"{name}.csv", out_dir / f"{name}.md")
    print(f"wrote {out_dir / name}.csv and .md", flush=True)


def markdown_table(header, rows):
    """Markdown lines of a table: the header cells, then one list of cells per row."""
    return (["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
            + ["| " + " | ".join(row) + " |" for row in rows])


def fmt(seconds):
    return f"{seconds * 1e3:.1f} ms" if seconds < 1 else f"{seconds:.2f} s"


# -- the machine and its load ----------------------------------------------------------


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def threading_layer():
    """numba's threading layer, once a parallel kernel has run in this process."""
    try:
        return numba.threading_layer()
    except ValueError:
        return "not initialised"


def machine():
    """Versions and git state (:func:`wetsim.io.provenance.provenance`), CPU, numba threads,
    load average now."""
    return {**provenance(),
            "nproc": len(os.sched_getaffinity(0)),
            "cpu_count": os.cpu_count(),
            "cpu_model": cpu_model(),
            "platform": platform.platform(),
            "numba_threads": int(numba.get_num_threads()),
            "numba_config_threads": int(numba.config.NUMBA_NUM_THREADS),
            "numba_threading_layer": threading_layer(),
            "openblas_num_threads_env": os.environ.get("OPENBLAS_NUM_THREADS"),
            "load_average_1_5_15": list(os.getloadavg())}


def machine_line(record):
    """One sentence: when, the machine and the load at start and end of ``record``."""
    m = record["machine"]
    return (f"{record['timestamp']}; {m['cpu_model']}, nproc {m['nproc']}, numba "
            f"{m['numba_version']} ({m['numba_threads']} threads, {m['numba_threading_layer']}), "
            f"numpy {m['numpy_version']}, OPENBLAS_NUM_THREADS "
            f"{m['openblas_num_threads_env'] or 'unset'}; wetsim {m['wetsim_version']}, commit "
            f"{m['git_commit'][:12]} (dirty: {m['git_dirty']}); load average "
            f"{record['load_average_at_start'][0]:.2f} at start, "
            f"{m['load_average_1_5_15'][0]:.2f} at end (1 min).")


def cpu_busy_fraction(interval=1.0):
    """Fraction of all cores busy over ``interval`` s (from /proc/stat), while the caller idles."""
    def ticks():
        fields = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
        return sum(fields[:8]), fields[3] + fields[4]   # total, idle + iowait
    try:
        total0, idle0 = ticks()
        time.sleep(interval)
        total1, idle1 = ticks()
    except (OSError, ValueError, IndexError):
        return None
    return 1.0 - (idle1 - idle0) / max(total1 - total0, 1)


def busy_lines(busy_before, busy_after):
    """Markdown warning when other jobs kept the cores busy around a run (empty when idle)."""
    if max(busy_before or 0, busy_after or 0) <= BUSY_WARNING:
        return []
    return [f"**Warning: other jobs kept the cores busy ({busy_before:.0%} before, "
            f"{busy_after:.0%} after): timings unreliable.**", ""]


# -- timing ----------------------------------------------------------------------------


def summary(samples):
    """Median, min, max and the samples themselves (seconds or ratios)."""
    return {"median": statistics.median(samples), "min": min(samples), "max": max(samples),
            "n": len(samples), "samples": samples}


def batch_size(call, budget=0.05):
    """Calls per timing sample so that one sample takes about ``budget`` seconds."""
    start = time.perf_counter()
    call()
    return max(1, int(budget / max(time.perf_counter() - start, 1e-9)))


def sample(call, batch):
    """Wall and CPU seconds (all threads of the process) per call, over one batch."""
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(batch):
        call()
    return (time.perf_counter() - wall) / batch, (time.process_time() - cpu) / batch


def alternate(calls, repeats, setup=None):
    """Wall and CPU seconds per call of ``calls`` (name -> (callable, batch)), ``repeats``
    samples of each, alternated; ``setup(name)`` runs before each sample."""
    wall = {name: [] for name in calls}
    cpu = {name: [] for name in calls}
    for _ in range(repeats):
        for name, (call, batch) in calls.items():
            if setup is not None:
                setup(name)
            w, c = sample(call, batch)
            wall[name].append(w)
            cpu[name].append(c)
    return wall, cpu


def alternate_threads(call, repeats):
    """``call`` on 1 and on 2 numba threads (as many as there are), alternated: the thread
    counts and the wall and CPU seconds per call (``"<n>_threads"`` -> samples)."""
    original = numba.get_num_threads()
    counts = [n for n in (1, 2) if n <= numba.config.NUMBA_NUM_THREADS]
    numba.set_num_threads(max(counts))
    batch = batch_size(call)
    calls = {f"{n}_threads": (call, batch) for n in counts}
    try:
        wall, cpu = alternate(calls, repeats,
                              setup=lambda name: numba.set_num_threads(int(name[0])))
    finally:
        numba.set_num_threads(original)
    return counts, wall, cpu
