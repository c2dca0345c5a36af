"""Moved: what a change of the numerics moved each result by, against its error bar.

Compares the case files of two folders (for instance the ``results/cases`` of two full
runs of the default study, before and after a change of the discretisation): for every
case that converged in both, each result that carries an error estimate
(:data:`ESTIMATED`: ``theta_L``, ``theta_S``, ``ridge_height`` and the angles at the
corner), its change, both error estimates and the change over the first folder's
estimate; and the cases whose status changed or that are in one folder only.  Cases are
paired by their identity (the ``case`` attribute), leaving out a resolution key that only
one folder's cases know: a new key changes the ids that hash the resolution.  Writes
``moved.csv`` and ``.md`` (one row per result, the largest change over its error first)
and prints a summary.

Run from the repository root::

    python -m benchmarks.moved --compare /old/results/cases results/cases
"""

import json
import math
from pathlib import Path

import xarray as xr

from benchmarks.harness import parser, stem, write_table

#: Results with a Richardson estimate (variable ``<name>_error``) in a case file.
ESTIMATED = ("theta_L", "theta_S", "ridge_height", "theta_L_at_corner", "theta_S_at_corner")
COLUMNS = ["case_id", "result", "before", "after", "change", "error_before", "error_after",
           "change_over_error"]


def _scalar(dataset, name):
    return float(dataset[name].values.ravel()[0])


def compare_files(first, second):
    """``(status before, status after, rows)``: a row of :data:`COLUMNS` for each result
    of :data:`ESTIMATED` that both files hold, when both converged."""
    with xr.open_dataset(first) as a, xr.open_dataset(second) as b:
        statuses = a.attrs["status"], b.attrs["status"]
        rows = []
        if statuses != ("converged", "converged"):
            return (*statuses, rows)
        for name in ESTIMATED:
            if f"{name}_error" not in a or f"{name}_error" not in b:
                continue
            before, after = _scalar(a, name), _scalar(b, name)
            error = _scalar(a, f"{name}_error")
            change = after - before
            rows.append(dict(case_id=Path(second).stem, result=name, before=before, after=after,
                             change=change, error_before=error,
                             error_after=_scalar(b, f"{name}_error"),
                             change_over_error=abs(change) / error if error > 0 else math.inf))
        return (*statuses, rows)


def identities(folder):
    """``{stem: case identity}`` of the case files of a folder (their ``case`` attribute)."""
    out = {}
    for path in Path(folder).glob("*.nc"):
        with xr.open_dataset(path) as case:
            out[path.stem] = json.loads(case.attrs["case"])
    return out


def _resolution_keys(identities):
    return {key for identity in identities.values()
            if isinstance(identity.get("resolution"), dict) for key in identity["resolution"]}


def pairs(first, second, ignore=()):
    """``(pairs, unpaired, dropped)``: the ``(stem in first, stem in second)`` of the same
    case, the number of files left without a partner, and the resolution keys that only
    one folder's cases know (a key added by the change; a case id that hashes its
    resolution changes with it) or that ``ignore`` names (a default that the change
    moved), which the pairing leaves out."""
    a, b = identities(first), identities(second)
    dropped = (_resolution_keys(a) ^ _resolution_keys(b)) | set(ignore)

    def key(identity):
        identity = dict(identity)
        if isinstance(identity.get("resolution"), dict):
            identity["resolution"] = {k: v for k, v in identity["resolution"].items()
                                      if k not in dropped}
        return json.dumps(identity, sort_keys=True)

    by_key = {key(identity): stem for stem, identity in b.items()}
    matched = [(stem, by_key[key(identity)]) for stem, identity in sorted(a.items())
               if key(identity) in by_key]
    return matched, len(a) + len(b) - 2 * len(matched), sorted(dropped)


def compare_folders(first, second, ignore=()):
    """``(rows, status changes, cases in one folder only, dropped keys)`` of two folders of
    case files, the cases paired by :func:`pairs`; rows sorted by the change over the
    error, largest first."""
    matched, unpaired, dropped = pairs(first, second, ignore)
    rows, changed = [], []
    for stem_a, stem_b in matched:
        before, after, case_rows = compare_files(Path(first) / f"{stem_a}.nc",
                                                 Path(second) / f"{stem_b}.nc")
        rows += case_rows
        if before != after:
            changed.append((stem_b, before, after))
    rows.sort(key=lambda row: -row["change_over_error"])
    return rows, changed, unpaired, dropped


def main(argv=None):
    arguments = parser(__doc__)
    arguments.add_argument("--compare", nargs=2, metavar=("BEFORE", "AFTER"), type=Path,
                           required=True, help="two folders of case files")
    arguments.add_argument("--ignore", nargs="*", default=(), metavar="KEY",
                           help="resolution keys whose values the pairing leaves out")
    args = arguments.parse_args(argv)
    rows, changed, unmatched, dropped = compare_folders(*args.compare, args.ignore)
    write_table(args.output_dir, stem("moved", args.quick), (COLUMNS, rows))
    beyond = [row for row in rows if row["change_over_error"] > 1.0]
    cases = {row["case_id"] for row in rows}
    print(f"{len(rows)} results of {len(cases)} cases converged in both: {len(beyond)} moved "
          f"by more than their error estimate before")
    for row in rows[:10]:
        print(f"  {row['case_id']} {row['result']}: {row['before']:.7g} -> {row['after']:.7g} "
              f"(change {row['change']:.2g}, error {row['error_before']:.2g} before, "
              f"{row['error_after']:.2g} after)")
    for case_id, before, after in changed:
        print(f"  {case_id}: status {before} -> {after}")
    print(f"{unmatched} case files in one folder only; resolution keys of one folder only, "
          f"left out of the pairing: {', '.join(dropped) or 'none'}")


if __name__ == "__main__":
    main()
