"""Physical quantities of a scene, read with pint: '64 mN/m', '3 kPa', '50 um', '75 deg'.

A dimensioned input of a scene (:mod:`wetsim.studies.scenes`) is a string, a number
followed by a unit that pint knows; a scene may mix units (mN/m, kPa, MPa,
GPa, nm, um, deg, rad).  :func:`quantity` reads one and checks that it is
of the kind the key expects, with a message naming the key:

    scene gel.solid.h = '3 kPa': expected a length (e.g. '50 um'), got a modulus (a pressure)

The solvers never see a unit: :func:`ratio` turns quotients of quantities
into the plain numbers of :mod:`wetsim.cases.case` (lengths in a, tensions in gamma).
"""

import re

import pint

from wetsim.cases.validation import ParameterError

UNITS = pint.UnitRegistry()

#: kind -> (a unit of that kind, an example for messages, the kind in words).
KINDS = {
    "length": ("m", "50 um", "a length"),
    "tension": ("N/m", "64 mN/m", "a tension (force per length)"),
    "modulus": ("Pa", "3 kPa", "a modulus (a pressure)"),
    "angle": ("rad", "75 deg", "an angle"),
}

#: A quantity starts with its number ('3 kPa', '.5 nm', 'inf GPa'), so a bare unit is refused.
STARTS_WITH_NUMBER = re.compile(r"\s*[-+]?(\d|\.\d|inf)", re.IGNORECASE)


def quantity(value, kind, where):
    """``value`` (a string such as '3 kPa') as a pint Quantity of ``kind``, or ParameterError."""
    unit, example, words = KINDS[kind]
    if not isinstance(value, str) or not STARTS_WITH_NUMBER.match(value):
        raise ParameterError(f"{where}: expected {words} with its unit (e.g. '{example}'), "
                             f"got {value!r}")
    try:
        parsed = UNITS.Quantity(value)
    except Exception as error:  # pint's parser raises assorted types (tokenize, assertion, ...)
        raise ParameterError(f"{where} = {value!r}: not a quantity with a known unit "
                             f"({type(error).__name__}: {error})") from None
    if not parsed.is_compatible_with(unit):
        raise ParameterError(f"{where} = {value!r}: expected {words} (e.g. '{example}'), "
                             f"got {kind_of(parsed)}")
    return parsed


def kind_of(value):
    """The kind of a quantity in words, for messages ('a length', 'a plain number')."""
    if value.dimensionless:
        return "a plain number or an angle"
    for unit, _, words in KINDS.values():
        if value.is_compatible_with(unit):
            return words
    return f"a quantity of dimension {value.dimensionality}"


def ratio(numerator, denominator):
    """The plain number ``numerator / denominator`` (a dimensionless quotient of quantities)."""
    return float((numerator / denominator).to("dimensionless").magnitude)


def radians(value):
    """An angle quantity in radians."""
    return float(value.to("radian").magnitude)


def show(value):
    """Short text of a quantity in its own unit, e.g. '64 mN/m', '50 µm'."""
    return f"{value.magnitude:.4g} {value.units:~P}"


def show_length(value):
    """A length in the unit that suits its size, e.g. '21.3 µm'."""
    return f"{value.to('m').to_compact():.3g~P}"
