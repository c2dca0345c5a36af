"""Study datasets (xarray) and the opening of case files.

A case file (its contract: :mod:`wetsim.io.case_file`, which writes it) opens as an
:class:`xarray.Dataset` (:func:`open_case`).  A study dataset is the explicit
``xarray.combine_by_coords`` of its case files: dimensions are the swept parameters and
the model; its provenance is that of the run that combined them, and
``case_git_commits`` lists the commits (``+dirty`` for a dirty tree) its cases were
solved at.
"""

import math
import os
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from wetsim.io import case_file
from wetsim.io.case_file import INTEGERS, PARAMETER_DIMS, SOURCE
from wetsim.io.provenance import provenance


def write_atomic(ds, path):
    """Write ``ds`` to ``path`` via a temporary file in the same folder, then rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(handle)
    # CF 2.5.1: a coordinate variable has no missing values, so no _FillValue
    encoding = {name: {"_FillValue": None} for name in ds.coords}
    try:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


#: The case writer (:mod:`wetsim.io.case_file`, without xarray), here beside the reader.
write_case = case_file.write_case


def open_case(path):
    """Open one case file (loaded into memory, file closed)."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def scalar_part(ds):
    """The variables of a case that live on the parameter dimensions only."""
    keep = [name for name, var in ds.data_vars.items() if set(var.dims) <= set(PARAMETER_DIMS)]
    # Text coordinates as objects: fixed-width numpy strings would be cut to
    # the width of the first case when cases are combined.
    text = {name: ds[name].astype(object) for name in ("model", "transmission")}
    return ds[keep].assign_coords(text)


def _kind(part):
    """The kind of case a variable may be undefined for, e.g. ``model dft, transmission none``."""
    transmission = str(part.transmission.values[0])
    kind = f"model {part.model.values[0]}, transmission {transmission}"
    if transmission != "none" and math.isinf(float(part.h_over_a.values[0])):
        kind += ", half-space"
    return kind


def combine_cases(paths, study):
    """Study dataset: the explicit combination of the scalar part of every case file.

    Raises ValueError if the cases do not tile the grid, so that no value of
    the dataset is a silent fill: each entry is a solved case.
    """
    cases = [open_case(p) for p in sorted(paths)]
    parts = [scalar_part(case) for case in cases]
    ds = xr.combine_by_coords(parts, compat="no_conflicts", join="outer",
                              combine_attrs="drop_conflicts", data_vars="all", coords="different")
    kinds = [_kind(p) for p in parts]
    solved = [bool(p.converged.values.ravel()[0]) for p in parts]
    for name, var in ds.data_vars.items():
        missing = sorted({kind for kind, p, ok in zip(kinds, parts, solved)
                          if ok and name not in p})
        failed = any(not ok and (name not in p or np.isnan(p[name].values).any())
                     for p, ok in zip(parts, solved))
        notes = ([f"not defined for {'; '.join(missing)}"] if missing else []) + (
            ["not solved where converged = 0 (see status)"] if failed else [])
        if notes:
            var.attrs["comment"] = f"NaN where {' or '.join(notes)}"
    for name in ds.variables:   # the case files' encodings (int32 for counts) no longer apply
        ds[name].encoding = {}
    for name in INTEGERS:   # the combination makes floats of them; every case has them
        if name in ds and np.isfinite(ds[name].values).all():
            ds[name] = ds[name].astype(np.int32)
    expected = math.prod(ds.sizes[d] for d in PARAMETER_DIMS)
    if expected != len(parts):
        raise ValueError(f"study {study!r}: {len(parts)} cases do not fill the "
                         f"{dict(ds.sizes)} grid; every combination must be a case")
    commits = sorted({case.attrs.get("git_commit", "unknown")
                      + ("+dirty" if case.attrs.get("git_dirty") == "true" else "")
                      for case in cases})
    ds.attrs.update(
        title=f"wetsim study {study}",
        history=f"{SOURCE}: combined {len(parts)} case files",
        study=study,
        **provenance(),
        case_git_commits=" ".join(commits),
    )
    return ds


def write_study(paths, study, path):
    write_atomic(combine_cases(paths, study), path)


def open_study(path):
    """Open a study dataset written by the pipeline."""
    return open_case(path)


def benchmark_number(text):
    """A number of a Snakemake benchmark record ('NA' when too short to measure: NaN)."""
    return math.nan if text.strip() == "NA" else float(text)
