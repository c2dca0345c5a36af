# Config loading and validation, the case grid, and helpers shared by the rules.
# With --config scene=PATH only that scene runs (its studies, figures and table under
# results/scenes/NAME/); otherwise the studies of config/config.yaml.
import contextlib
import threading

import yaml

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate
import wetsim.outputs
from wetsim.cases.solver import solve_case, solver_name
from wetsim.io.case_file import write_case
from wetsim.io.provenance import code_hash, source_hash
from wetsim.cases.case import ParameterError, case_from_mapping
from wetsim.studies.scenes import load_scene
from wetsim.studies.grid import (
    default_studies,
    drawn_from,
    expand_config,
    expand_targets,
    reading,
    time_limits,
)

validate(config, "../schemas/config.schema.yaml")

try:
    if "scene" in config:
        SCENE = load_scene(config["scene"])
        validate(yaml.safe_load(open(config["scene"])), "../schemas/scene.schema.yaml")
        _plan = SCENE.plan()
        CASES, RUNGS = _plan.studies(), []
        FIGURES, TABLES = {}, {}
        SCENE_FIGURES = _plan.figures()
        SCENE_MICROMETRES_PER_A = _plan.micrometres_per_a()
        TARGETS = {}
        DEFAULT_STUDIES = list(CASES)
    else:
        SCENE = None
        CASES, RUNGS = expand_config(config)
        FIGURES = {name: entry["studies"] for name, entry in config["figures"].items()}
        TABLES = {name: entry["studies"] for name, entry in config["tables"].items()}
        SCENE_FIGURES, SCENE_MICROMETRES_PER_A = {}, None
        TARGETS = expand_targets(config)
        DEFAULT_STUDIES = default_studies(config, TARGETS)
except ParameterError as error:
    raise WorkflowError(f"invalid {'scene' if 'scene' in config else 'config'}: {error}") from None

# One file per case, shared by every study (and accuracy-cost rung) that contains it.
ALL_CASES = {case_id: case for cases in CASES.values() for case_id, case in cases.items()}
ALL_CASES.update((rung.case_id, rung.case) for rung in RUNGS)
TIME_LIMITS = time_limits(config, CASES, RUNGS)

# A figure or table of the config is a module of wetsim.outputs of that kind (one that
# draws, or one that tabulates), drawn from studies of the config.
for _kind, _entries in (("figure", FIGURES), ("table", TABLES)):
    _known = wetsim.outputs.names(_kind) if _entries else []
    for _name, _studies in _entries.items():
        if _name not in _known:
            raise WorkflowError(
                f"invalid config: {_kind}s.{_name}: {_name!r} is not a {_kind} of "
                f"wetsim.outputs (the {_kind}s: {', '.join(_known)})"
            )
        for _study in _studies:
            if _study not in CASES:
                raise WorkflowError(
                    f"invalid config: {_kind}s.{_name}.studies: {_study!r} is not one of "
                    f"the studies ({', '.join(CASES)})"
                )


# An analytic or continuum case (rule solve_quick_case), a dataset, figure or table is made
# in this process, one at a time: the netCDF library (HDF5) and matplotlib's pyplot are not
# thread-safe.
_IN_PROCESS = threading.Lock()


def solve_in_process(identity, path, log):
    with _IN_PROCESS:
        result = solve_case(case_from_mapping(identity))
        write_case(result, path)
    with open(log, "w") as handle:
        print(result.summary(), file=handle)


def in_process(log, job, *args):
    """``wetsim.outputs.jobs.<job>(*args)`` in this process, its printed output and warnings
    to ``log``; imported at the first such job, so that a dry run imports no xarray or
    matplotlib."""
    with _IN_PROCESS, open(log, "w") as handle:
        with contextlib.redirect_stdout(handle), contextlib.redirect_stderr(handle):
            from wetsim.outputs import jobs

            getattr(jobs, job)(*args)


# A case depends on the source of its solver (wetsim.io.provenance.code_hash): a change of
# that code reruns the cases of that solver, and only those.
def solver_code(case_id):
    return code_hash(solver_name(ALL_CASES[case_id]))


# A figure or a table depends on the source of its own output module and of what that
# imports (wetsim.io.provenance.source_hash): a change of that code redraws that output
# only, and reruns no case.
def drawing_code(name):
    return source_hash((f"wetsim.outputs.{name}",))


# A figure is drawn from the case files of its studies too (interface profiles) when its
# output module says so.
def reads_case_files(name):
    return wetsim.outputs.reads_case_files(name)


wildcard_constraints:
    case=r"[A-Za-z0-9_.+-]+",
    study=r"[A-Za-z0-9_-]+",


def case_files(study):
    return [f"results/cases/{case_id}.nc" for case_id in CASES[study]]


# The files of rule accuracy_cost, by output name: the figure, the ladders' table and the
# proposed presets, each with its report view and caption.
ACCURACY_COST = {
    "figure_pdf": "results/figures/accuracy_cost.pdf",
    "figure_png": "results/figures/accuracy_cost.png",
    "figure_caption": "results/figures/accuracy_cost.caption.rst",
    **{
        f"{key}_{ext}": f"results/tables/{name}.{ext}"
        for key, name in (("table", "accuracy_cost"), ("presets", "accuracy_presets"))
        for ext in ("csv", "md", "html")
    },
    "table_caption": "results/tables/accuracy_cost.caption.rst",
    "presets_caption": "results/tables/accuracy_presets.caption.rst",
}


def job_benchmark(case_id):
    """Snakemake's record of one case job: wall time (s) and peak memory (max_rss, MB)."""
    return f"results/benchmarks/cases/{case_id}.tsv"


def study_datasets(studies):
    """Dataset files of ``studies``."""
    return [f"results/datasets/{study}.nc" for study in studies]


def study_cases(studies):
    """Case files of ``studies`` (for profiles)."""
    return [path for study in studies for path in case_files(study)]


# The scene figures and the paper figures' output modules that draw them.
SCENE_FIGURE_OUTPUTS = {
    "angles_vs_softness": "fig4_angles_vs_softness",
    "profiles": "fig1_profiles",
    "ridge": "ridge_profiles",
    "apparent_angle": "double_transition",
}


def scene_figure_options(figure):
    """Keyword arguments of a scene figure's draw and caption: the ridge in micrometres
    when the scene gives the molecular size a in units (one value of it)."""
    if figure == "ridge" and SCENE_MICROMETRES_PER_A:
        return {"micrometres_per_a": SCENE_MICROMETRES_PER_A}
    return {}


def scene_outputs():
    """Figures and the table of cases of the scene, under results/scenes/NAME/."""
    folder = f"results/scenes/{SCENE.name}"
    outputs = [f"{folder}/{name}.{ext}" for name in SCENE_FIGURES for ext in ("pdf", "png")]
    return outputs + [f"{folder}/cases.csv", f"{folder}/cases.md"]


def output_files(figures, tables):
    """The files of the ``figures`` and ``tables`` named."""
    return [f"results/figures/{name}.{ext}" for name in figures for ext in ("pdf", "png")] + [
        f"results/tables/{name}.{ext}" for name in tables for ext in ("csv", "md")
    ]


def target_outputs(target):
    """A named target: the case files and datasets of its studies and every figure and
    table that reads one of them (Snakemake builds the other studies those read)."""
    return (
        unique(study_cases(target.studies))
        + study_datasets(target.studies)
        + output_files(reading(FIGURES, target.studies), reading(TABLES, target.studies))
    )


def unique(paths):
    """``paths`` without repeats, in their order (a case shared by studies is one file)."""
    return list(dict.fromkeys(paths))


def all_outputs():
    """The default run: every study but those of targets with ``default: false``, what is
    drawn from them, the accuracy-cost study and the scene's outputs.  Every case file is
    a product of its own, so that one deleted by hand is solved again (and what reads it
    redone), though its dataset is newer than the files that remain."""
    cases = study_cases(DEFAULT_STUDIES) + [f"results/cases/{r.case_id}.nc" for r in RUNGS]
    outputs = (
        unique(cases)
        + study_datasets(DEFAULT_STUDIES)
        + output_files(drawn_from(FIGURES, DEFAULT_STUDIES), drawn_from(TABLES, DEFAULT_STUDIES))
    )
    if RUNGS:
        outputs += list(ACCURACY_COST.values())
    if SCENE:
        outputs += scene_outputs()
    return outputs
