"""Validation of input values: one place for the allowed ranges and the messages.

Every error names the key (with its path in the case or config) and the
allowed range, so that bad input is refused before anything is computed.
"""

import math
from dataclasses import dataclass


class ParameterError(ValueError):
    """A case or config value outside its allowed range, or an unknown key."""


@dataclass(frozen=True)
class Range:
    """An interval of allowed values, printed as in mathematics."""

    low: float
    high: float
    low_open: bool
    high_open: bool
    meaning: str

    def __contains__(self, value):
        above = value > self.low if self.low_open else value >= self.low
        below = value < self.high if self.high_open else value <= self.high
        return above and below

    def __str__(self):
        def show(v):
            if v == math.pi:
                return "pi"
            return "inf" if math.isinf(v) else f"{v:g}"

        return (("(" if self.low_open else "[") + f"{show(self.low)}, {show(self.high)}"
                + (")" if self.high_open else "]"))


RANGES = {
    "theta_Y": Range(0.0, math.pi, True, True, "Young's angle, rad"),
    "gamma_SV": Range(0.0, math.inf, True, True, "solid-vapour tension / gamma"),
    "softness": Range(0.0, math.inf, False, False, "elasto-capillary number gamma/(E a)"),
    "h_over_a": Range(1.0, math.inf, True, False, "elastic layer thickness / a (inf = half-space)"),
    "theta_S": Range(0.0, math.pi, True, False, "opening angle of the rigid solid wedge, rad"),
    "measure_distance": Range(0.0, math.inf, True, True,
                              "chord arclength for the angles, units of a"),
    "closure_k": Range(0.0, math.inf, True, True, "prefactor k of the closure eq. 4"),
    "time_limit": Range(1.0, math.inf, False, True, "wall time allowed per case, whole s"),
    "half_width": Range(5.0, 1e6, False, False, "half-width of a drop, units of a"),
    "liquid_angle": Range(0.0, math.pi, True, True,
                          "angle of the liquid's pull to the undeformed surface, rad"),
    "spread": Range(0.0, 1e6, False, False,
                    "half-width of the line force's Lorentzian, units of a (0: concentrated)"),
}


#: Infinity as text: Python's and YAML's spellings (YAML reads ``.inf`` as a float, but a
#: quoted ``'.inf'`` or a JSON file gives text).
INFINITY = {"inf", "+inf", "infinity", "+infinity", ".inf", "+.inf"}


def parse_number(value):
    """``value`` as a float: a number, or a number written as text (``'inf'``, ``'1e3'``,
    as the documents and YAML write them); None if it is neither (a bool is not a number)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        text = value.strip().lower()
        if text in INFINITY:
            return math.inf
        try:
            return float(text)
        except ValueError:
            return None
    return None


def check_number(name, value, where):
    """Return ``value`` as a float (a number, or one written as text, :func:`parse_number`),
    or raise ParameterError naming ``where`` and the allowed range."""
    number = parse_number(value)
    if number is None:
        raise ParameterError(f"{where}: expected a number, got {value!r}")
    value = number
    allowed = RANGES[name]
    if math.isnan(value) or value not in allowed:
        raise ParameterError(
            f"{where} = {value:g} is outside the allowed range {allowed} ({allowed.meaning})"
        )
    return value


def check_choice(value, choices, where):
    if value not in choices:
        raise ParameterError(f"{where} = {value!r} is not one of {', '.join(choices)}")
    return value


def check_keys(mapping, allowed, where):
    if not isinstance(mapping, dict):
        raise ParameterError(f"{where}: expected a mapping, got {mapping!r}")
    unknown = sorted(set(mapping) - set(allowed))
    if unknown:
        raise ParameterError(
            f"{where}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(allowed))})"
        )
