"""Outputs: the figures and tables of the paper and of the studies, with their captions.

One module per output, named as the output is in ``config/config.yaml`` (``figures:``,
``tables:``): it holds the output's computation, its drawing and its caption, so adding
an output is one module here plus its config entry.  The package is the registry:
:func:`output` imports ``wetsim.outputs.<name>``, :func:`names` lists the modules of a
kind and :func:`reads_case_files` says whether a figure reads case files (both from the
sources).  A module is

* a table when it defines ``table(datasets) -> (columns, rows)`` (written as CSV,
  Markdown and HTML by :mod:`wetsim.outputs.common`) and
  ``table_caption(table, studies) -> str``;
* a figure when it defines ``draw(datasets, cases, paths)`` (``cases``: the opened case
  files of the figure's studies, empty unless ``READS_CASE_FILES``; ``paths``: the PDF
  and PNG), ``figure_caption(datasets) -> str`` and ``READS_CASE_FILES``;

or both (``double_transition``).  ``datasets`` are the opened study datasets the config
names; a caption is reStructuredText, one paragraph a line.  A figure's caption may quote
a table's comparison by importing that table's module (its rerun trigger, the source
hash of the module and of what it imports, then covers both).

Helpers, no outputs: ``common`` (the selection of cases, the files of a table, the words
of the captions), ``style`` (the figures' markers and saving) and ``jobs`` (what the
pipeline's drawing rules run: an output from its input files).  ``accuracy_cost`` holds
the two tables and the figure of the rule of that name, drawn from the rungs of the
``convergence`` section rather than from study datasets.

May import: :mod:`wetsim.io` and the layers below, matplotlib.
"""

import ast
import functools
import importlib
import pkgutil
from pathlib import Path

#: What makes a module an output of each kind.
KINDS = {"figure": "draw", "table": "table"}


def output(name):
    """The module of the output ``name``: ``wetsim.outputs.<name>``."""
    return importlib.import_module(f"{__name__}.{name}")


def names(kind):
    """The names of the outputs of ``kind`` (``figure`` or ``table``), sorted: the modules
    that bind its function at their top level.  Read from the sources, so that the
    workflow, which asks at every start, imports no output (nor matplotlib)."""
    return sorted(module.name for module in pkgutil.iter_modules(__path__)
                  if KINDS[kind] in _top_level(module.name)[0])


def reads_case_files(name):
    """The figure ``name``'s ``READS_CASE_FILES`` (a literal ``True`` or ``False`` at its
    top level), read from its source."""
    flags = _top_level(name)[1]
    if "READS_CASE_FILES" not in flags:
        raise ValueError(f"wetsim.outputs.{name} sets no READS_CASE_FILES = True or False")
    return flags["READS_CASE_FILES"]


@functools.cache
def _top_level(name):
    """The names a module of the package binds at its top level (by ``def``, an assignment
    or an import), and those of them bound to a literal True or False."""
    tree = ast.parse(Path(__path__[0], f"{name}.py").read_text())
    bound, flags = set(), {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            bound.add(node.name)
        elif isinstance(node, ast.ImportFrom):
            bound.update(alias.asname or alias.name for alias in node.names)
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    bound.add(target.id)
                    if isinstance(node.value, ast.Constant) and isinstance(node.value.value,
                                                                           bool):
                        flags[target.id] = node.value.value
    return bound, flags
