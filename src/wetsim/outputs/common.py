"""What the outputs share: the selection of the cases they read, the files a table is
written to, and the words of the captions.

Selection: the kind of a study (:func:`is_rigid`, :func:`is_lens`, :func:`has_dft`), its
softness series (:func:`elastic_series`) and the statuses of its cases
(:func:`wetsim.io.flags.status_names`).  Tables: :func:`write` (CSV and Markdown) and
:func:`html_table` (the report's view).  Captions: measured numbers
(:func:`number`), the studies a caption is drawn from (:func:`from_studies`), how the
cases ended (:func:`outcomes`, :func:`converged_sentence`), and the joining of clauses
and paragraphs into reStructuredText (:func:`sentence`, :func:`caption_text`).

The comparisons the captions quote are those of the tables (eq. 3, the analytic model,
the exact limits; docs/theory.md sections 1.1-1.5): a figure's caption computes them
with the table modules from the figure's datasets.
"""

import csv
import html
import itertools
import math

import numpy as np

from wetsim.io.flags import status_names

#: Failed cases named in a caption; the others are counted.
MAX_LISTED = 6
#: Coordinates that name a case, and how a caption writes them.
CASE_DIMS = {"transmission": "", "theta_Y": "theta_Y", "gamma_SV": "gamma_SV",
             "softness": "softness", "h_over_a": "h/a", "substrate_angle": "theta_S",
             "half_width": "R/a"}


# --- the studies and their series ------------------------------------------------------


def is_rigid(ds):
    """A study on a rigid solid (every softness 0)."""
    return bool((ds.softness == 0).all())


def is_lens(ds):
    """A study of liquid substrates (softness inf, no transmission)."""
    return bool(np.isinf(ds.softness.values).all()) and list(ds.transmission.values) == ["none"]


def has_dft(ds):
    """A study with DFT cases."""
    return "dft" in ds.model.values


def elastic_series(ds):
    """Yield ``(selection, series)`` for every softness series of an elastic study."""
    for values in itertools.product(ds.model.values, ds.transmission.values, ds.theta_Y.values,
                                    ds.gamma_SV.values, ds.h_over_a.values):
        selection = dict(zip(("model", "transmission", "theta_Y", "gamma_SV", "h_over_a"), values))
        series = ds.sel(selection).squeeze(("substrate_angle", "half_width"))
        if np.isfinite(series.theta_L.values).any():
            yield selection, series


# --- the files of a table --------------------------------------------------------------


def _markdown_cell(value):
    if isinstance(value, float):
        return "inf" if math.isinf(value) else f"{value:.6g}"
    return str(value)


def write(table, csv_path, md_path):
    """Write ``(columns, rows)`` as CSV and as a Markdown table."""
    columns, rows = table
    with open(csv_path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    with open(md_path, "w") as handle:
        handle.write("| " + " | ".join(columns) + " |\n")
        handle.write("|" + "---|" * len(columns) + "\n")
        for row in rows:
            handle.write("| " + " | ".join(_markdown_cell(row[c]) for c in columns) + " |\n")


def html_table(title, table):
    """A table as a standalone HTML page (the report shows HTML, not CSV or Markdown)."""
    columns, rows = table

    def cell(value):
        return html.escape(f"{value:.6g}" if isinstance(value, float) else str(value))

    head = "".join(f"<th>{html.escape(c)}</th>" for c in columns)
    body = "\n".join("<tr>" + "".join(f"<td>{cell(row[c])}</td>" for c in columns) + "</tr>"
                     for row in rows)
    return (f"<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
            "</title><style>body{font-family:sans-serif;font-size:13px}"
            "table{border-collapse:collapse}th,td{border:1px solid #bbb;padding:2px 6px;"
            "text-align:right;white-space:nowrap}th{background:#eee;position:sticky;top:0}"
            "</style></head><body>"
            f"<h3>{html.escape(title)}</h3>\n<table>\n<tr>{head}</tr>\n{body}\n</table>"
            "</body></html>\n")


# --- the words of the captions ---------------------------------------------------------


def number(value):
    """A measured number, 3 significant digits: ``0.96``, ``2.14e-3``, ``1.2e4``, ``1e-3``."""
    value = float(value)
    text = f"{value:.3g}"
    if math.isfinite(value) and ("e" in text or 0 < abs(value) < 1e-2):
        mantissa, exponent = f"{value:.2e}".split("e")
        text = f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"
    return text


def count(n, noun):
    """``1 case``, ``2 cases``, ``3 series``."""
    return f"{n} {noun}" if n == 1 or noun.endswith("series") else f"{n} {noun}s"


def value_range(values):
    """``0.96`` for one value, else ``from 0.5 to 0.96``."""
    low, high = number(min(values)), number(max(values))
    return low if low == high else f"from {low} to {high}"


def config_value(value):
    """A parameter value as written in the config: ``0.96``, ``1000``, ``inf``, ``normal``."""
    return f"{value:g}" if isinstance(value, (float, np.floating, int, np.integer)) else str(value)


def _grid(values):
    """A swept parameter's values: ``0.96``, ``0.01, 3, 100``, ``21 values from 1.6 to 3.14``."""
    values = sorted(float(v) for v in values)
    if len(values) <= 4:
        return ", ".join(config_value(v) for v in values)
    return f"{len(values)} values from {config_value(values[0])} to {config_value(values[-1])}"


def sentence(parts):
    """Clauses joined into one sentence."""
    return "; ".join(parts) + "."


def caption_text(paragraphs):
    """Paragraphs as reStructuredText."""
    return "\n\n".join(paragraphs) + "\n"


def study_names(names):
    """Study names as literals."""
    return ", ".join(f"``{name}``" for name in names)


def study_text(ds):
    """The study of a dataset and its swept parameters."""
    parts = [f"models {', '.join(map(str, ds.model.values))}",
             f"theta_Y {_grid(ds.theta_Y.values)} rad", f"gamma_SV {_grid(ds.gamma_SV.values)}"]
    if is_rigid(ds):
        parts.append(f"rigid solid, theta_S {_grid(ds.substrate_angle.values)} rad")
    elif is_lens(ds):
        parts.append("liquid substrate (the lens)")
    else:
        parts += [f"elastic solid, softness gamma/(E a) {_grid(ds.softness.values)}",
                  f"h/a {_grid(ds.h_over_a.values)}",
                  f"transmission {', '.join(map(str, ds.transmission.values))}"]
    return f"study ``{ds.attrs['study']}`` ({'; '.join(parts)})"


def from_studies(datasets):
    """``From study ... and study ....``"""
    return "From " + " and ".join(study_text(ds) for ds in datasets) + "."


def outcomes(datasets):
    """``(label, status)`` of every case of ``datasets``; the label names the study, the
    model and the coordinates the study sweeps."""
    result = []
    for ds in datasets:
        status = status_names(ds)
        for index in np.ndindex(ds.converged.shape):
            case = ds.isel(dict(zip(ds.converged.dims, index)))
            words = [str(case.model.values.item())]
            words += [(f"{name} = " if name else "") + config_value(case[dim].values.item())
                      for dim, name in CASE_DIMS.items() if ds.sizes[dim] > 1]
            result.append((f"{ds.attrs['study']}: {', '.join(words)}", str(status[index])))
    return result


def converged_sentence(cases, noun="case"):
    """``N of M cases converged; no state of the model: ...; failed: ...`` from
    ``(label, status)`` pairs (``interfaces_cross`` is physics, not a failure of the
    numerics: docs/theory.md section 7.5)."""
    ended = {"no state of the model (the liquid's interface crosses the solid)":
             [label for label, status in cases if status == "interfaces_cross"],
             "failed": [f"{label} ({status})" for label, status in cases
                        if status not in ("converged", "interfaces_cross")]}
    converged = len(cases) - sum(len(labels) for labels in ended.values())
    text = f"{converged} of {count(len(cases), noun)} converged"
    for words, labels in ended.items():
        if labels:
            text += f"; {words}: " + "; ".join(labels[:MAX_LISTED])
            if len(labels) > MAX_LISTED:
                text += f"; and {len(labels) - MAX_LISTED} more"
    return text + "."


def row_label(row):
    """A table row's case: model, transmission and its coordinates (a half-width only for a
    drop: inf is a single line)."""
    words = [row["model"], row["transmission"]] + [
        f"{name} = {config_value(row[dim])}" for dim, name in CASE_DIMS.items()
        if name and dim in row and not (dim == "half_width" and math.isinf(row[dim]))]
    return ", ".join(words)
