"""Expand a study config into its cases: the grid of the parameter study.

A study sweeps the Cartesian product of its lists.  A list is either
written out or generated::

    theta_S: [2.0, 2.5, 3.0]
    softness: {logspace: [-2, 3, 31]}   # 10^-2 .. 10^3, 31 values
    theta_S: {linspace: [1.6, 3.1, 16]}

Every case is validated by :func:`wetsim.cases.case.case_from_mapping`, with the
config key path in the message.  A case id names one file for every study:
studies that would map two different cases to one id are refused
(:func:`merge_cases`).

The ``convergence`` section is the accuracy-cost study: for each of its
representative cases, a ladder of values of each resolution knob (the
others at the ``default`` preset), and the presets themselves
(:func:`expand_convergence`).

The ``targets`` section names groups of studies that Snakemake builds on request
(``snakemake --cores 2 NAME``): a target's datasets and every figure and table that
reads one of its studies.  A target with ``default: false`` stays out of the default run
(:func:`expand_targets`, :func:`default_studies`).
"""

import itertools
from dataclasses import dataclass, replace

import numpy as np

from wetsim.cases.case import Case, ParameterError, case_from_mapping, refuse_solid_keys
from wetsim.cases.resolution import PRESETS, Resolution
from wetsim.cases.validation import check_number

STUDY_KEYS = {"description", "models", "theta_Y", "gamma_SV", "substrate", "measure_distance",
              "resolution", "time_limit", "drop", "membrane"}
#: Wall-time limit of one case (s) unless the config or a study sets one.
DEFAULT_TIME_LIMIT = 1800
SWEPT_SUBSTRATE_KEYS = {"rigid": ("theta_S",),
                        "elastic": ("softness", "h_over_a", "transmission"),
                        "liquid": ()}
FIXED_SUBSTRATE_KEYS = {"rigid": (), "elastic": ("horizontal_displacement", "elasticity"),
                        "liquid": ()}


def grid_values(spec, where):
    """The list of values of one swept key (a list, or a linspace/logspace mapping)."""
    if isinstance(spec, dict):
        if len(spec) != 1 or next(iter(spec)) not in ("linspace", "logspace"):
            raise ParameterError(f"{where}: expected a list or "
                                 f"{{linspace|logspace: [start, stop, num]}}")
        kind, args = next(iter(spec.items()))
        if (not isinstance(args, list) or len(args) != 3 or not isinstance(args[2], int)
                or args[2] < 1 or not all(isinstance(v, (int, float)) for v in args[:2])):
            raise ParameterError(f"{where}.{kind}: expected [start, stop, num] with integer "
                                 f"num >= 1")
        return [float(v) for v in getattr(np, kind)(args[0], args[1], args[2])]
    if isinstance(spec, list) and spec:
        return list(spec)
    if isinstance(spec, (int, float, str)) and not isinstance(spec, bool):
        return [spec]
    raise ParameterError(f"{where}: expected a non-empty list of values, got {spec!r}")


def expand_study(name, study, closure_k=None):
    """Cases of one study as ``{case_id: Case}``, in a stable order."""
    where = f"studies.{name}"
    if not isinstance(study, dict):
        raise ParameterError(f"{where}: expected a mapping")
    unknown = sorted(set(study) - STUDY_KEYS)
    if unknown:
        raise ParameterError(f"{where}: unknown key {unknown[0]!r} "
                             f"(allowed: {', '.join(sorted(STUDY_KEYS))})")
    substrate = study.get("substrate")
    if not isinstance(substrate, dict) or substrate.get("kind") not in SWEPT_SUBSTRATE_KEYS:
        raise ParameterError(f"{where}.substrate.kind must be one of "
                             f"{', '.join(SWEPT_SUBSTRATE_KEYS)}")
    kind = substrate["kind"]
    if kind == "liquid":
        refuse_solid_keys(substrate, f"{where}.substrate")
    axes = {
        "model": grid_values(study.get("models", ["analytic"]), f"{where}.models"),
        "theta_Y": grid_values(study.get("theta_Y"), f"{where}.theta_Y"),
        "gamma_SV": grid_values(study.get("gamma_SV"), f"{where}.gamma_SV"),
    }
    for key in SWEPT_SUBSTRATE_KEYS[kind]:
        if key in substrate:
            axes[key] = grid_values(substrate[key], f"{where}.substrate.{key}")
    drop = study.get("drop")
    if drop is not None:                 # a finite drop: its half-widths are swept too
        if not isinstance(drop, dict) or set(drop) != {"half_width"}:
            raise ParameterError(f"{where}.drop: expected {{half_width: <list or grid>}}, "
                                 f"got {drop!r}")
        axes["half_width"] = grid_values(drop["half_width"], f"{where}.drop.half_width")
    extra = sorted(set(substrate) - {"kind", *SWEPT_SUBSTRATE_KEYS[kind],
                                     *FIXED_SUBSTRATE_KEYS[kind]})
    if extra:
        raise ParameterError(f"{where}.substrate: unknown key {extra[0]!r} for a {kind} substrate")
    cases = {}
    for values in itertools.product(*axes.values()):
        point = dict(zip(axes, values))
        mapping = {
            "model": point.pop("model"),
            "theta_Y": point.pop("theta_Y"),
            "gamma_SV": point.pop("gamma_SV"),
            **({"drop": {"half_width": point.pop("half_width")}} if "half_width" in point
               else {}),
            "substrate": {"kind": kind, **point,
                          **{k: substrate[k] for k in FIXED_SUBSTRATE_KEYS[kind]
                             if k in substrate}},
        }
        for key in ("measure_distance", "resolution", "membrane"):
            if key in study:
                mapping[key] = study[key]
        if closure_k is not None:
            mapping["closure_k"] = closure_k
        label = ", ".join(f"{k}={v}" for k, v in zip(axes, values))
        cases[(label,)] = case_from_mapping(mapping, where=f"{where} ({label})")
    return merge_cases({where: cases})


def merge_cases(groups):
    """``{case_id: Case}`` of ``{group: {label: Case}}``, refusing two cases on one id.

    Equal identities (:meth:`Case.identity`) share their file; different
    ones that map to one id (a hash collision) are refused, naming both.
    """
    merged, origin = {}, {}
    for group, cases in groups.items():
        for label, case in cases.items():
            case_id = case.case_id()
            here = f"{group} ({', '.join(map(str, label))})"
            if case_id in merged and merged[case_id].identity() != case.identity():
                raise ParameterError(f"{origin[case_id]} and {here} are different cases with "
                                     f"one case id {case_id}; change one of them")
            merged.setdefault(case_id, case)
            origin.setdefault(case_id, here)
    return merged


def expand_config(config):
    """``({study: {case_id: Case}}, [Rung, ...])``: every study and accuracy-cost rung of a
    validated pipeline config, with no two different cases on one id across them."""
    closure_k = config.get("closure_k")
    studies = {name: expand_study(name, study, closure_k)
               for name, study in config["studies"].items()}
    rungs = expand_convergence(config.get("convergence"))
    merge_cases({**{f"studies.{name}": {(case_id,): case for case_id, case in cases.items()}
                    for name, cases in studies.items()},
                 "convergence": {(r.label, r.knob, r.value): r.case for r in rungs}})
    return studies, rungs


def _time_limit(value, where):
    """A time limit: whole seconds, at least 1."""
    seconds = check_number("time_limit", value, where)
    if seconds != int(seconds):
        raise ParameterError(f"{where} = {value!r}: expected whole seconds")
    return int(seconds)


def time_limits(config, studies, rungs):
    """``{case_id: seconds}``: the largest time limit of the studies that hold each case
    (``studies``, ``rungs``: :func:`expand_config` of ``config``; the rungs take
    the config's time limit)."""
    default = _time_limit(config.get("time_limit", DEFAULT_TIME_LIMIT), "time_limit")
    limits = {}
    for name, cases in studies.items():
        limit = _time_limit(config["studies"].get(name, {}).get("time_limit", default),
                            f"studies.{name}.time_limit")
        for case_id in cases:
            limits[case_id] = max(limit, limits.get(case_id, 0))
    for rung in rungs:
        limits[rung.case_id] = max(default, limits.get(rung.case_id, 0))
    return limits


#: Rules of the workflow: no target may take one of their names.
RULE_NAMES = ("all", "numba_cache", "solve_case", "solve_quick_case", "accuracy_cost",
              "study_dataset", "figure", "scene_figure", "table", "scene_cases")


@dataclass(frozen=True)
class Target:
    """A named target: studies built together on request, in the default run or not (its
    ``description`` in the config is for the reader)."""

    name: str
    studies: tuple
    default: bool


def expand_targets(config):
    """``{name: Target}`` of the config's ``targets`` section, its studies checked."""
    targets = {}
    for name, entry in (config.get("targets") or {}).items():
        where = f"targets.{name}"
        if name in RULE_NAMES:
            raise ParameterError(f"{where}: {name!r} is the name of a rule of the workflow "
                                 f"({', '.join(RULE_NAMES)}); choose another")
        unknown = [study for study in entry["studies"] if study not in config["studies"]]
        if unknown:
            raise ParameterError(f"{where}.studies: {unknown[0]!r} is not one of the studies "
                                 f"({', '.join(config['studies'])})")
        targets[name] = Target(name, tuple(entry["studies"]), bool(entry.get("default", True)))
    return targets


def default_studies(config, targets):
    """The studies of the default run: all but those only in targets with ``default: false``
    (``targets``: :func:`expand_targets` of ``config``)."""
    kept = {study for target in targets.values() if target.default for study in target.studies}
    apart = {study for target in targets.values() if not target.default
             for study in target.studies} - kept
    return [study for study in config["studies"] if study not in apart]


def drawn_from(outputs, studies):
    """The names of ``outputs`` (``{name: [study, ...]}``) drawn from ``studies`` alone."""
    return [name for name, mine in outputs.items() if set(mine) <= set(studies)]


def reading(outputs, studies):
    """The names of ``outputs`` (``{name: [study, ...]}``) that read one of ``studies``."""
    return [name for name, mine in outputs.items() if set(mine) & set(studies)]


@dataclass(frozen=True)
class Rung:
    """One point of the accuracy-cost study: a representative case at one setting."""

    label: str          # the representative case, e.g. ``normal_s10``
    knob: str           # a Resolution field, ``refinement``, or ``preset``
    value: object       # the knob's value (a factor for refinement, a name for a preset)
    case: Case

    @property
    def kind(self):
        return self.case.kind

    @property
    def case_id(self):
        return self.case.case_id()


#: Knobs that act only on an elastic solid.
ELASTIC_KNOBS = ("solid_growth_ratio", "solid_spacing_at_line", "dft_extent")


def rung_resolution(knob, value):
    """The resolution of one rung: ``default`` with one knob changed, refined, or a preset."""
    base = PRESETS["default"]
    if knob == "preset":
        return PRESETS[value]
    if knob == "refinement":
        return base.refined(value)
    return Resolution(**{**base.as_dict(), knob: value})


def expand_convergence(spec):
    """The rungs of the ``convergence`` section (none without it).

    ``cases``: label -> case mapping (dft); ``ladders``: knob -> values
    (``refinement``: factors of :meth:`Resolution.refined`); every case
    also runs every preset.  The default preset's rung is shared by every
    ladder (one file).
    """
    if not spec:
        return []
    where = "convergence"
    rungs = []
    for label, mapping in spec["cases"].items():
        base = case_from_mapping({**mapping, "model": "dft"}, where=f"{where}.cases.{label}")
        ladders = [(knob, value) for knob, values in spec["ladders"].items()
                   if base.kind != "rigid" or knob not in ELASTIC_KNOBS
                   for value in values]
        for knob, value in ladders + [("preset", name) for name in PRESETS]:
            try:
                resolution = rung_resolution(knob, value)
            except (ParameterError, TypeError) as error:
                raise ParameterError(f"{where}.ladders.{knob}: {value!r}: {error}") from None
            rungs.append(Rung(label, knob, value, replace(base, resolution=resolution)))
    return rungs

