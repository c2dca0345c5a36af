"""Expand a study config into its cases: the grid of the parameter study.

A study sweeps the Cartesian product of its lists.  A list is either
written out or generated::

    theta_S: [2.0, 2.5, 3.0]
    softness: {logspace: [-2, 3, 31]}   # 10^-2 .. 10^3, 31 values
    theta_S: {linspace: [1.6, 3.1, 16]}

Every case is validated by :func:`wetsim.scene.case_from_mapping`, with the
config key path in the message.
"""

import itertools

import numpy as np

from wetsim.scene import ParameterError, case_from_mapping

STUDY_KEYS = {"description", "models", "theta_Y", "gamma_SV", "substrate", "measure_distance",
              "resolution"}
SWEPT_SUBSTRATE_KEYS = {"rigid": ("theta_S",),
                        "elastic": ("softness", "h_over_a", "transmission")}
FIXED_SUBSTRATE_KEYS = {"rigid": (), "elastic": ("horizontal_displacement",)}


def grid_values(spec, where):
    """The list of values of one swept key (a list, or a linspace/logspace mapping)."""
    if isinstance(spec, dict):
        if len(spec) != 1 or next(iter(spec)) not in ("linspace", "logspace"):
            raise ParameterError(f"{where}: expected a list or {{linspace|logspace: [start, stop, num]}}")
        kind, args = next(iter(spec.items()))
        if (not isinstance(args, list) or len(args) != 3 or not isinstance(args[2], int)
                or args[2] < 1 or not all(isinstance(v, (int, float)) for v in args[:2])):
            raise ParameterError(f"{where}.{kind}: expected [start, stop, num] with integer num >= 1")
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
        raise ParameterError(f"{where}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(STUDY_KEYS))})")
    substrate = study.get("substrate")
    if not isinstance(substrate, dict) or substrate.get("kind") not in SWEPT_SUBSTRATE_KEYS:
        raise ParameterError(f"{where}.substrate.kind must be one of rigid, elastic")
    kind = substrate["kind"]
    axes = {
        "model": grid_values(study.get("models", ["analytic"]), f"{where}.models"),
        "theta_Y": grid_values(study.get("theta_Y"), f"{where}.theta_Y"),
        "gamma_SV": grid_values(study.get("gamma_SV"), f"{where}.gamma_SV"),
    }
    for key in SWEPT_SUBSTRATE_KEYS[kind]:
        if key in substrate:
            axes[key] = grid_values(substrate[key], f"{where}.substrate.{key}")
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
            "substrate": {"kind": kind, **point,
                          **{k: substrate[k] for k in FIXED_SUBSTRATE_KEYS[kind] if k in substrate}},
        }
        for key in ("measure_distance", "resolution"):
            if key in study:
                mapping[key] = study[key]
        if closure_k is not None:
            mapping["closure_k"] = closure_k
        label = ", ".join(f"{k}={v}" for k, v in zip(axes, values))
        case = case_from_mapping(mapping, where=f"{where} ({label})")
        case_id = case.case_id()
        if case_id in cases and cases[case_id] != case:
            raise ParameterError(f"{where}: two grid values agree to 6 digits ({case_id}); "
                                 "space them further apart")
        cases[case_id] = case
    return cases


def expand_config(config):
    """``{study: {case_id: Case}}`` for every study of a validated pipeline config."""
    closure_k = config.get("closure_k")
    return {name: expand_study(name, study, closure_k)
            for name, study in config["studies"].items()}

