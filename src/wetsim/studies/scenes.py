"""Scenes: an experiment in its own units, turned into the cases and effects it needs.

A scene (``config/scenes/*.yaml``, schema ``workflow/schemas/scene.schema.yaml``)
describes a liquid on a solid in the experimentalist's terms, with pint
units (:mod:`wetsim.cases.units`) or as the paper's plain numbers, and what it
wants::

    description: glycerol on a soft silicone gel
    liquid:
      gamma: 64 mN/m            # liquid-vapour tension (the unit of tensions)
      theta_Y: 75 deg           # Young's angle (a plain number: rad)
      # half_width: 50 um       # a 2-D drop's half-width R (or half_width_over_a), for
                                # the output apparent_angle
    solid:
      gamma_SV: 45 mN/m         # or gamma_SL; a plain number is in units of gamma
      E: 3 kPa                  # Young's modulus, inf = rigid; or softness: gamma/(E a)
      h: [10 um, 30 um, 50 um]  # layer thickness, inf = half-space; or h_over_a
      transmission: normal      # normal (default) | vectorial
      # theta_S: 150 deg        # a rigid wedge (E: inf only); default flat
      # horizontal_displacement: true   # dft: move the surface by u_x too
    a: 0.5 nm                   # the molecular cut-off of the interactions
    wants:
      outputs: [angles, ridge]  # angles | corner_angles | profiles (the tip, scales a to 10 a)
                                # | ridge (the elastic scale gamma/E)
                                # | apparent_angle (a drop's, on its scale R)
      figures: [profiles]       # angles_vs_softness | profiles | ridge | apparent_angle
                                # (default: from outputs)
      model: auto               # auto | analytic | dft | continuum | a list of them
      accuracy: default         # fast | default | accurate: target error 3e-3, 1e-3, 3e-4 rad

Any of gamma, theta_Y, gamma_SV/gamma_SL, E/softness, h/h_over_a, theta_S,
transmission and a may be a list (the scene sweeps their Cartesian product)
or a grid ``{logspace: [start_exp, stop_exp, num], unit: kPa}`` (``unit``
omitted for a plain number).  A plain number is refused where a unit is due
(gamma, E, h, a).  Each point of the sweep becomes dimensionless:

    softness = gamma/(E a),  h/a,  gamma_SV/gamma,  gamma_SL/gamma = gamma_SV/gamma - cos theta_Y,

and values read from units are rounded to the 6 significant digits that
case ids show (a relative change of at most 5e-6: 3e-6 rad on 75 deg, ten
times below the finest target), so a physical scene and a dimensionless one
that name the same case build equal :class:`wetsim.cases.case.Case` objects (one
id, computed once).  Every case is built by :func:`wetsim.cases.case.case_from_mapping`.

Decisions, per point (each is printed with its reason by ``wetsim plan``):

* **elasticity** off for E = inf (softness 0), and when the analytic model
  (:func:`wetsim.physics.wedge.solve`, half-space: an incompressible layer on a
  rigid base deforms less) changes the angles, max(|theta_L - theta_Y|,
  |theta_S - pi|), by less than the accuracy's target error
  (``resolution.PRESET_TARGETS``); the case is then a rigid solid.
* **half-space** (h/a = inf) when h > HALF_SPACE_FACTOR = 10 times both
  gamma/E and the solid extent of the coupled solver's half-space
  (``HALF_SPACE_EXTENT`` x the interface extent, 2e4 a at every preset).
  Why 10: a layer's kernel departs from the half-space's at distances of
  order h (beyond, its response decays like exp(-0.74 |x|/h),
  ``wetsim.cases.resolution.SOLID_EXTENT_IN_H``), so with h > 10 L the whole computed solid
  |x| <= L lies within h/10 of the line; and h > 10 gamma/E means
  gamma/(E h) < 0.1, far below the saturation gamma/(E h) ~ 1 of the
  paper's Fig. 1c.  Otherwise the finite layer's kernel, with solid nodes
  to max(extent, 12 h).  The analytic model does not depend on
  h (Flamant closure); the decision still sets the case's h so that the two
  models of one point share coordinates.
* **tangential traction** only for vectorial transmission (eq. 8); normal
  transmission (the default, eq. 7) computes none.
* **horizontal displacement** (dft, elastic) only when the scene asks.
* **the scale of each output** (``OUTPUT_SCALES``): the angles and the profiles are the
  tip's, on the scale a; the ridge is the solid's on the elastic scale gamma/E (in
  micrometres on a real gel).  A requested model is used as given.  With ``model: auto``
  each output gets the cheapest model that is right on its scale, and a point runs the
  union (a scene that wants the tip and the ridge runs both; the ridge figure joins them):
* **dft** for the tip: profiles are wanted -> dft (the closed form has no profile);
  only angles, on a rigid solid -> the closed form, exact there; only angles on an
  elastic solid -> dft: in between the limits the closed form rests on the closure eq. 4
  (k = 3/(2 pi)), an approximation that no resolution refines, and near the soft limit
  its angles (Neumann's law; eq. 8 for vectorial transmission, which is not even the
  vectorial model's, docs/theory.md 4.4) hold beyond the tip but not at a, where the
  dft's angles stay 0.01-0.3 rad from Neumann's at softness 1e4-4e4.  Beyond the dft model's
  softness (``DFT_MAX_SOFTNESS``) the closed form gives the angles and no
  profile is computed (a warning).
* **continuum** for the ridge (docs/theory.md section 4.7): with normal transmission and
  gamma/E at least ``RIDGE_CONTINUUM_SOFTNESS`` a, the exact membrane (R1a) of the faces'
  tensions pulled at Young's angle, whose ridge is the coupled DFT's beyond the tip
  (measured, docs/findings.md); with vectorial transmission the liquid's pull is set at
  the tip's nose (theory 4.4), so the ridge is the dft's (the continuum beyond the dft's
  range, with a warning); a rigid solid has no ridge (a warning; its angles are computed).
* **dft drop** for the apparent angle of a drop of half-width R (``liquid.half_width``,
  docs/theory.md 4.6): the cap's angle to the undeformed surface moves from Young's once
  gamma/(E R) nears 1, and the continuum drop (R8), whose pull comes from the tips'
  balance (R7), lies 5e-4 to 3.3e-2 rad from the dft drop's at R = 1e2-1e5 a (study
  double_transition), beyond every target; so the dft drop computes it up to
  ``DROP_DFT_HALF_WIDTH`` (the largest measured), on a rigid solid at any R (Young's
  angle to O(a/R), no elasticity), and beyond that the continuum drop with a warning.
  A drop takes normal transmission on a flat solid; other scenes are refused.

Warnings say where a case is outside what the model can claim, and what is
done: strains above 1 at the line (measured max |du/dx| ~ 0.25 softness up
to softness 1, 1 near softness 5 for normal and 1.5 for vectorial
transmission): the linear model is still solved, its angles follow the
tensions, its ridge is no claim about the material; dft cases beyond the
benchmarked corners (softness 1e4, h/a 1e4): convergence not guaranteed,
a failed case is stored as not converged; the closed form on a layer with
gamma/(E h) > 0.1: it ignores the saturation by h; no Neumann triangle
(normal transmission): the soft limit is a cusp.

Real gels are soft and thick: glycerol (64 mN/m) on a 3 kPa gel with
a = 0.5 nm has softness ~ 4e4 and h/a ~ 1e5.  They are planned as any scene
(within the dft range), with the strain and benchmark warnings above.

Expected times come from :func:`wetsim.studies.costs.expected_seconds`.

API: :func:`load_scene` (a path or a mapping) -> :class:`Scene`;
:meth:`Scene.plan` -> :class:`Plan` (per point and model a
:class:`PlannedCase`: the Case, its :class:`Decision` list, warnings,
expected seconds; ``cases()``, ``studies()``, ``figures()``, ``text()``);
:func:`scene_studies` and :func:`scene_figures` for the pipeline;
:func:`merge_plans` for cases shared by several scenes.  Only
:func:`load_scene` reads a file.
"""

import itertools
import math
import re
import textwrap
from dataclasses import dataclass
from pathlib import Path

import yaml

from wetsim.cases.case import (
    DFT_MAX_SOFTNESS,
    Case,
    case_from_mapping,
    format_value,
)
from wetsim.cases.resolution import HALF_SPACE_EXTENT, PRESET_TARGETS, PRESETS, SOLID_EXTENT_IN_H
from wetsim.cases.units import KINDS, quantity, radians, ratio, show, show_length
from wetsim.cases.validation import (
    RANGES,
    ParameterError,
    check_choice,
    check_keys,
    check_number,
)
from wetsim.physics import wedge
from wetsim.studies.costs import expected_seconds
from wetsim.studies.grid import grid_values, merge_cases

__all__ = ["Decision", "Plan", "PlannedCase", "Point", "Scene", "combined_text", "load_scene",
           "merge_plans", "scene_figures", "scene_from_mapping", "scene_studies"]

SCENE_KEYS = {"description", "reference", "liquid", "solid", "a", "wants"}
LIQUID_KEYS = {"name", "gamma", "theta_Y", "half_width", "half_width_over_a"}
SOLID_KEYS = {"name", "gamma_SV", "gamma_SL", "E", "softness", "h", "h_over_a", "theta_S",
              "transmission", "horizontal_displacement"}
WANTS_KEYS = {"outputs", "figures", "model", "accuracy"}
#: What a scene may want, and the scale each refers to.
OUTPUT_SCALES = {
    "angles": "the tip: theta_L and theta_S on chords of length a from the line",
    "corner_angles": "the corner: theta_L and theta_S on the faces' chords 5-10 a from the "
                     "line, beyond the tip's nose (docs/theory.md 4.4), what an optical "
                     "measurement resolves",
    "profiles": "the tip: the liquid-vapour interface and the solid near the line, in a",
    "ridge": "the elastic scale gamma/E: the solid's ridge, in micrometres on a real gel",
    "apparent_angle": "the drop's scale R: the apparent angle of its cap (the arc through "
                      "both contact lines, to the undeformed surface), which leaves Young's "
                      "as gamma/(E R) nears 1 (docs/theory.md 4.6)",
}
OUTPUTS = tuple(OUTPUT_SCALES)
#: The outputs of the tip's scales, a and the corner's few a.
TIP_OUTPUTS = ("angles", "corner_angles", "profiles")
#: The models a scene plans with.
SCENE_MODELS = ("analytic", "dft", "continuum")
FIGURES = ("angles_vs_softness", "profiles", "ridge", "apparent_angle")
#: The continuum gives the ridge (normal transmission) from this softness gamma/(E a) on:
#: the ridge is then wider than 100 a, and its DFT ridge lies within a few 1e-3 of its
#: height from the exact membrane pulled at Young's angle (docs/findings.md).
RIDGE_CONTINUUM_SOFTNESS = 100.0
#: The continuum case: the membrane that matches the coupled solver's continuum stress, the
#: liquid's pull at Young's angle (normal transmission passes no horizontal force).
RIDGE_CONTINUUM = {"line_force": {"liquid_angle": "young"}, "membrane": "exact"}
#: The dft drop gives the apparent angle up to this half-width (a), the largest of the
#: measured study double_transition (5-225 s a drop at the default preset, softness <= 1e4);
#: on a rigid solid at any half-width.
DROP_DFT_HALF_WIDTH = 1e5
#: A scene's name names its studies (Snakemake wildcards): letters, digits, _ and -.
NAME = re.compile(r"[A-Za-z0-9_-]+")

#: h beyond this many times both gamma/E and the half-space solid extent: half-space kernel.
HALF_SPACE_FACTOR = 10.0
#: Largest |du/dx| on the surface, measured (Case files, max_displacement_gradient):
#: about SMALL_STRAIN_SLOPE x softness up to softness 1, and 1 near these softnesses.
SMALL_STRAIN_SLOPE = 0.25
UNIT_STRAIN_SOFTNESS = {"normal": 5.0, "vectorial": 1.5}
#: Corners of the coupled solver's range whose convergence is benchmarked (the hard-case
#: studies of config/config.yaml, table hard_cases).
BENCHMARKED_SOFTNESS = 1e4
BENCHMARKED_H_OVER_A = 1e4
#: Key abbreviations of study names (as in case ids).
STUDY_LABELS = {"model": "", "transmission": "", "theta_Y": "tY", "gamma_SV": "gSV",
                "softness": "s", "h_over_a": "h", "substrate_angle": "tS", "half_width": "R"}


def rounded(value):
    """``value`` to the 6 significant digits of case ids (values read from units)."""
    return float(f"{value:.6g}")


def is_infinite(value):
    """True for inf written as a YAML float (.inf) or as the text 'inf'."""
    if isinstance(value, str):
        return value.strip().lower() in ("inf", "+inf", ".inf")
    return isinstance(value, float) and value == math.inf


def written(spec):
    """A scene value as the user wrote it, for the plan's inputs."""
    if isinstance(spec, list):
        return "[" + ", ".join(written(v) for v in spec) + "]"
    if isinstance(spec, dict):
        return ", ".join(f"{k}: {v}" for k, v in spec.items())
    return f"{spec:g}" if isinstance(spec, float) else str(spec)


# -- reading the inputs -----------------------------------------------------

@dataclass(frozen=True)
class Value:
    """One value of a scene key: where it is, as written, as read."""

    key: str
    where: str
    text: str
    value: object   # a float (plain number, rad) or a pint Quantity; inf where allowed


def swept_values(section, key, where, read):
    """The values of a key that may be swept, each read by ``read(value, where)``.

    A key holds one value, a list, or ``{linspace|logspace: [start, stop, num], unit: U}``.
    """
    spec, path = section[key], f"{where}.{key}"
    if isinstance(spec, dict):
        grid = dict(spec)
        unit = grid.pop("unit", None)
        if unit is not None and not isinstance(unit, str):
            raise ParameterError(f"{path}.unit: expected a unit such as 'kPa', got {unit!r}")
        numbers = grid_values(grid, path)
        items = [(f"{n!r} {unit}", f"{path}[{i}]", f"{n:.4g} {unit}") if unit else
                 (n, f"{path}[{i}]", f"{n:.4g}") for i, n in enumerate(numbers)]
    elif isinstance(spec, list):
        if not spec:
            raise ParameterError(f"{path}: expected a value or a non-empty list")
        items = [(v, f"{path}[{i}]", written(v)) for i, v in enumerate(spec)]
    else:
        items = [(spec, path, written(spec))]
    return [Value(key, at, text, read(v, at)) for v, at, text in items]


def read_positive(kind, meaning, infinite=False):
    """Reader of a physical quantity of ``kind`` that must be > 0 (or inf if allowed)."""
    def read(value, where):
        if infinite and is_infinite(value):
            return math.inf
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            hint = " (or inf)" if infinite else ""
            raise ParameterError(f"{where} = {value!r}: {meaning} needs its unit, e.g. "
                                 f"'{KINDS[kind][1]}'{hint}")
        parsed = quantity(value, kind, where)
        if not (parsed.magnitude > 0 and (infinite or parsed.magnitude < math.inf)):
            raise ParameterError(f"{where} = {value!r}: {meaning} must be > 0"
                                 + (" (or inf)" if infinite else " and finite"))
        return math.inf if math.isinf(parsed.magnitude) else parsed
    return read


def read_angle(name):
    """Reader of an angle: a plain number (rad) or a quantity ('75 deg'), range-checked.

    An angle read from units that rounds to pi is pi (180 deg: a flat solid).
    """
    def read(value, where):
        if isinstance(value, str):
            angle = rounded(radians(quantity(value, "angle", where)))
            angle = math.pi if angle == rounded(math.pi) else angle   # 180 deg: flat
            return check_number(name, angle, f"{where} ({value})")
        return check_number(name, value, where)
    return read


def read_tension(value, where):
    """A solid tension: a quantity ('45 mN/m') or a plain number in units of gamma, > 0."""
    if isinstance(value, str):
        parsed = quantity(value, "tension", where)
        if not parsed.magnitude > 0:
            raise ParameterError(f"{where} = {value!r}: a tension must be > 0")
        return parsed
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
        raise ParameterError(f"{where} = {value!r}: expected a tension > 0 ('45 mN/m', or a "
                             "number in units of gamma)")
    return float(value)


def read_dimensionless(name):
    """Reader of a plain number of :mod:`wetsim.cases.validation` (softness, h_over_a);
    'inf' allowed."""
    def read(value, where):
        if isinstance(value, str) and not is_infinite(value):
            raise ParameterError(f"{where} = {value!r}: {name} is a plain number "
                                 "(give E or h to use units)")
        return check_number(name, math.inf if is_infinite(value) else value, where)
    return read


def read_transmission(value, where):
    return check_choice(value, wedge.TRANSMISSIONS, where)


def exactly_one(section, keys, where, required=True):
    """The one key of ``keys`` the section gives (None if neither and not required);
    refuses both."""
    given = [key for key in keys if key in section]
    if len(given) > 1:
        raise ParameterError(f"{where}: give {keys[0]} or {keys[1]}, not both")
    if not given and required:
        raise ParameterError(f"{where}.{keys[0]} (or {keys[1]}) is required")
    return given[0] if given else None


def text_of(mapping, key, where):
    value = mapping.get(key, "")
    if not isinstance(value, str):
        raise ParameterError(f"{where}.{key}: expected a text, got {value!r}")
    return value


# -- the scene --------------------------------------------------------------

@dataclass(frozen=True)
class Point:
    """One point of a scene's sweep, in the dimensionless numbers of :mod:`wetsim.cases.case`."""

    label: str              # the swept inputs of this point as written, e.g. 'h = 10 um'
    theta_Y: float          # rad
    gamma_SV: float         # / gamma
    softness: float         # gamma/(E a); 0 = rigid
    h_over_a: float         # inf = half-space
    theta_S: float          # rigid wedge angle (pi = flat)
    transmission: str
    elastocapillary_length: object = None   # gamma/E as a pint length, when the scene has units
    half_width: float = math.inf            # a drop's half-width R/a; inf: one contact line

    @property
    def gamma_SL(self):
        return self.gamma_SV - math.cos(self.theta_Y)

    @property
    def gamma_over_Eh(self):
        """gamma/(E h) = softness/(h/a) (0 for a half-space)."""
        return 0.0 if math.isinf(self.h_over_a) else self.softness / self.h_over_a

    def numbers(self):
        """The derived dimensionless numbers."""
        numbers = {"softness": self.softness, "h_over_a": self.h_over_a,
                   "gamma_SV": self.gamma_SV, "gamma_SL": self.gamma_SL,
                   "gamma_over_Eh": self.gamma_over_Eh}
        if math.isfinite(self.half_width):
            numbers.update(half_width=self.half_width,
                           gamma_over_ER=self.softness / self.half_width)
        return numbers

    def where(self, scene_where):
        return f"{scene_where} ({self.label})" if self.label else scene_where


@dataclass(frozen=True)
class Scene:
    """A validated scene: its inputs as written, its points, and what it wants."""

    name: str
    description: str
    reference: str
    inputs: tuple           # ((key path, value as written), ...)
    points: tuple           # Point, ...
    outputs: tuple          # of OUTPUTS
    figures: tuple          # requested figures; () = from the outputs and the sweeps
    models: tuple           # requested models; () = auto
    accuracy: str           # a resolution preset: fast, default, accurate
    horizontal_displacement: bool = False

    @property
    def where(self):
        return f"scene {self.name}"

    @property
    def target_error(self):
        """Target error of the angles (rad) at the scene's accuracy."""
        return PRESET_TARGETS[self.accuracy]

    @property
    def wants_profiles(self):
        return profiles_wanted(self.outputs, self.figures)

    def plan(self):
        """The :class:`Plan`: every point's cases, effects, warnings and expected time."""
        entries = [entry for point in self.points for entry in plan_point(self, point)]
        return Plan(self, tuple(entries))


def load_scene(source, name=None):
    """A :class:`Scene` from a scene file (a path) or a mapping.

    ``name`` (default: the file's stem, or 'scene') names the scene in
    messages ('scene NAME.solid.E: ...') and its studies.  Raises
    ParameterError naming the key for any unreadable, unknown, unphysical
    or dimensionally wrong value.
    """
    if isinstance(source, dict):
        return scene_from_mapping(source, name or "scene")
    path = Path(source)
    try:
        mapping = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as error:
        raise ParameterError(f"cannot read scene file {path}: {error}") from None
    return scene_from_mapping({} if mapping is None else mapping, name or path.stem)


def scene_from_mapping(mapping, name):
    """Validate a scene mapping (see the module docstring) and return its :class:`Scene`."""
    if not NAME.fullmatch(name):
        raise ParameterError(f"scene name {name!r}: use letters, digits, _ and - "
                             "(it names the scene's studies)")
    where = f"scene {name}"
    check_keys(mapping, SCENE_KEYS, where)
    for key in ("liquid", "solid"):
        if key not in mapping:
            raise ParameterError(f"{where}.{key} is required")
    liquid, solid = mapping["liquid"], mapping["solid"]
    check_keys(liquid, LIQUID_KEYS, f"{where}.liquid")
    check_keys(solid, SOLID_KEYS, f"{where}.solid")
    if "theta_Y" not in liquid:
        raise ParameterError(f"{where}.liquid.theta_Y is required")
    tension = exactly_one(solid, ("gamma_SV", "gamma_SL"), f"{where}.solid")
    exactly_one(solid, ("E", "softness"), f"{where}.solid")
    exactly_one(solid, ("h", "h_over_a"), f"{where}.solid", required=False)
    exactly_one(liquid, ("half_width", "half_width_over_a"), f"{where}.liquid", required=False)

    readers = [
        (liquid, "liquid", "gamma", read_positive("tension", "the liquid-vapour tension gamma")),
        (liquid, "liquid", "theta_Y", read_angle("theta_Y")),
        (liquid, "liquid", "half_width", read_positive("length", "the drop's half-width R")),
        (liquid, "liquid", "half_width_over_a", read_dimensionless("half_width_over_a")),
        (solid, "solid", tension, read_tension),
        (solid, "solid", "E", read_positive("modulus", "Young's modulus E", infinite=True)),
        (solid, "solid", "softness", read_dimensionless("softness")),
        (solid, "solid", "h", read_positive("length", "the layer thickness h", infinite=True)),
        (solid, "solid", "h_over_a", read_dimensionless("h_over_a")),
        (solid, "solid", "theta_S", read_angle("theta_S")),
        (solid, "solid", "transmission", read_transmission),
        (mapping, None, "a", read_positive("length", "the molecular size a")),
    ]
    axes, inputs, named = {}, [], set()
    for section, section_name, key, read in readers:
        if section_name and "name" in section and section_name not in named:
            named.add(section_name)
            inputs.append((f"{section_name}.name",
                           text_of(section, "name", f"{where}.{section_name}")))
        if key in section:
            path = f"{where}.{section_name}" if section_name else where
            axes[key] = swept_values(section, key, path, read)
            inputs.append((f"{section_name}.{key}" if section_name else key, written(section[key])))
    horizontal = solid.get("horizontal_displacement", False)
    if not isinstance(horizontal, bool):
        raise ParameterError(f"{where}.solid.horizontal_displacement: expected true or false, "
                             f"got {horizontal!r}")

    swept = [key for key, values in axes.items() if len(values) > 1]
    points = []
    for combination in itertools.product(*axes.values()):
        values = dict(zip(axes, combination))
        label = ", ".join(f"{key} = {values[key].text}" for key in swept)
        points.append(scene_point(values, label))

    outputs, figures, models, accuracy = read_wants(mapping.get("wants", {}), f"{where}.wants")
    check_drop_wanted(points, outputs, figures, models, where)
    return Scene(name=name, description=text_of(mapping, "description", where),
                 reference=text_of(mapping, "reference", where),
                 inputs=tuple(inputs), points=tuple(points), outputs=outputs,
                 figures=figures, models=models, accuracy=accuracy,
                 horizontal_displacement=horizontal)


def scene_point(values, label):
    """The dimensionless :class:`Point` of one combination of the inputs, checked physically."""
    gamma = values["gamma"].value if "gamma" in values else None
    a = values["a"].value if "a" in values else None
    theta_Y = values["theta_Y"].value
    gamma_SV = solid_vapour_tension(values, gamma, theta_Y)
    softness, elastocapillary = softness_of(values, gamma, a)
    theta_S = values["theta_S"].value if "theta_S" in values else math.pi
    if theta_S != math.pi and softness > 0:
        raise ParameterError(f"{values['theta_S'].where}: a wedge angle theta_S is for a rigid "
                             "solid (E: inf or softness: 0)")
    transmission = values["transmission"].value if "transmission" in values else "normal"
    return Point(label, theta_Y, gamma_SV, softness, thickness_of(values, a), theta_S,
                 transmission, elastocapillary, half_width_of(values, a))


def solid_vapour_tension(values, gamma, theta_Y):
    """gamma_SV/gamma from gamma_SV or gamma_SL (Young's law), with gamma_SV, gamma_SL > 0."""
    tension = values["gamma_SV"] if "gamma_SV" in values else values["gamma_SL"]
    if isinstance(tension.value, float):
        given = tension.value
    elif gamma is None:
        raise ParameterError(f"{tension.where} = {tension.text!r}: a tension needs liquid.gamma "
                             f"(tensions are in units of gamma), or give {tension.key}/gamma "
                             "as a plain number")
    else:
        given = rounded(ratio(tension.value, gamma))
    if tension.key == "gamma_SL":
        gamma_SV = rounded(given + math.cos(theta_Y))
        if not gamma_SV > 0:
            raise ParameterError(
                f"{tension.where} = {tension.text}: gamma_SV = gamma_SL + gamma cos(theta_Y) = "
                f"{gamma_SV:.3g} gamma must be > 0")
        return gamma_SV
    gamma_SL = given - math.cos(theta_Y)
    if not gamma_SL > 0:
        raise ParameterError(
            f"{tension.where} = {tension.text}: gamma_SL = gamma_SV - gamma cos(theta_Y) = "
            f"{gamma_SL:.3g} gamma must be > 0 (raise gamma_SV above "
            f"{math.cos(theta_Y):.3g} gamma)")
    return given


def softness_of(values, gamma, a):
    """``(softness, gamma/E)``: gamma/(E a) from softness or E; gamma/E as a length or None."""
    if "softness" in values:
        return values["softness"].value, None
    E = values["E"]
    if is_infinite(E.value):
        return 0.0, None
    if gamma is None or a is None:
        raise ParameterError(f"{E.where} = {E.text!r}: a modulus needs liquid.gamma and a "
                             "(softness = gamma/(E a)); or give solid.softness")
    return rounded(ratio(gamma, E.value * a)), (gamma / E.value).to("m")


def thickness_of(values, a):
    """h/a from h_over_a or h (default inf: a half-space), with h > a."""
    if "h_over_a" in values:
        return values["h_over_a"].value
    if "h" not in values or is_infinite(values["h"].value):
        return math.inf
    h = values["h"]
    if a is None:
        raise ParameterError(f"{h.where} = {h.text!r}: a thickness needs the molecular size a "
                             "(h/a); or give solid.h_over_a")
    h_over_a = rounded(ratio(h.value, a))
    if not h_over_a > 1:
        raise ParameterError(f"{h.where} = {h.text!r}: the layer must be thicker than the "
                             f"molecular size a = {show(a)} (h/a = {h_over_a:.3g})")
    return h_over_a


def half_width_of(values, a):
    """A drop's R/a from half_width_over_a or half_width (inf: no drop), within the drop's
    range (:data:`wetsim.cases.validation.RANGES`)."""
    if "half_width_over_a" in values:
        R = values["half_width_over_a"]
        half_width = R.value
    elif "half_width" in values:
        R = values["half_width"]
        if is_infinite(R.value):
            raise ParameterError(f"{R.where} = {R.text!r}: a drop's half-width must be finite "
                                 "(leave it out for a single contact line)")
        if a is None:
            raise ParameterError(f"{R.where} = {R.text!r}: a half-width needs the molecular "
                                 "size a (R/a); or give liquid.half_width_over_a")
        half_width = rounded(ratio(R.value, a))
    else:
        return math.inf
    allowed = RANGES["half_width"]
    if half_width not in allowed:
        size = f", a = {show(a)}" if a is not None and "half_width" in values else ""
        raise ParameterError(f"{R.where} = {R.text!r}: R/a = {half_width:.3g} is outside the "
                             f"allowed range {allowed} ({allowed.meaning}{size})")
    return half_width


def drop_wanted(outputs, figures):
    """A drop's apparent angle is wanted (as an output or as a figure)."""
    return "apparent_angle" in outputs or "apparent_angle" in figures


def check_drop_wanted(points, outputs, figures, models, where):
    """A drop's apparent angle needs a half-width on every point, a flat solid and normal
    transmission (docs/theory.md 4.6), and a drop or continuum model; a half-width serves
    only that output."""
    wanted = drop_wanted(outputs, figures)
    for point in points:
        here = point.where(where)
        if not wanted:
            if math.isfinite(point.half_width):
                raise ParameterError(f"{here}.liquid.half_width: a drop's half-width serves the "
                                     "output apparent_angle, which wants.outputs does not list")
            continue
        if math.isinf(point.half_width):
            raise ParameterError(f"{here}.wants.outputs: apparent_angle needs the drop's "
                                 "half-width, liquid.half_width (or half_width_over_a)")
        if point.theta_S != math.pi:
            raise ParameterError(f"{here}.wants.outputs: apparent_angle: a drop sits on a flat "
                                 "solid (no solid.theta_S)")
        if point.transmission != "normal" and point.softness > 0:
            raise ParameterError(f"{here}.wants.outputs: apparent_angle: a drop on an elastic "
                                 "solid takes normal transmission (solid.transmission)")
    if wanted and models and not {"dft", "continuum"} & set(models):
        raise ParameterError(f"{where}.wants.model = {', '.join(models)}: the apparent angle "
                             "needs the dft or the continuum model (the closed form has no drop)")


def profiles_wanted(outputs, figures):
    """The tip's profiles are wanted (as an output or as a figure)."""
    return "profiles" in outputs or "profiles" in figures


def ridge_wanted(outputs, figures):
    """The ridge is wanted (as an output or as a figure)."""
    return "ridge" in outputs or "ridge" in figures


def read_wants(wants, where):
    """``(outputs, figures, models, accuracy)`` of the ``wants`` section."""
    check_keys(wants, WANTS_KEYS, where)

    def names(key, choices, default):
        spec = wants.get(key, default)
        items = spec if isinstance(spec, list) else [spec]
        if not items and key != "figures":
            raise ParameterError(f"{where}.{key}: expected a value or a non-empty list")
        return tuple(dict.fromkeys(check_choice(item, choices, f"{where}.{key}") for item in items))

    outputs = names("outputs", OUTPUTS, ["angles"])
    figures = names("figures", FIGURES, [])
    models = names("model", ("auto", *SCENE_MODELS), "auto")
    if "auto" in models:
        if len(models) > 1:
            raise ParameterError(f"{where}.model: auto or a list of models, not both")
        models = ()
    accuracy = check_choice(wants.get("accuracy", "default"), tuple(PRESET_TARGETS),
                            f"{where}.accuracy")
    if models and "dft" not in models and profiles_wanted(outputs, figures):
        raise ParameterError(f"{where}.model = {', '.join(models)}: the tip's profiles need "
                             "the dft model (the closed form gives angles, the continuum the "
                             "ridge beyond the tip)")
    if models and ridge_wanted(outputs, figures) and not {"dft", "continuum"} & set(models):
        raise ParameterError(f"{where}.model = {', '.join(models)}: the ridge needs the dft "
                             "or the continuum model (the closed form gives angles only)")
    return outputs, figures, models, accuracy


# -- decisions --------------------------------------------------------------

@dataclass(frozen=True)
class Decision:
    """One effect switched on or off in a case, and why."""

    effect: str
    on: bool
    reason: str


@dataclass(frozen=True)
class PlannedCase:
    """One case of a scene point: the validated Case, its decisions, warnings and cost."""

    point: Point
    case: Case
    decisions: tuple        # Decision, ...
    warnings: tuple         # str, ...
    seconds: float
    cost_basis: str

    @property
    def case_id(self):
        return self.case.case_id()

    @property
    def key(self):
        """``(point label, model, drop half-width)``: the case's place in its scene."""
        return self.point.label, self.case.model, self.case.half_width


def angle_change(point, softness_from, softness_to):
    """Largest change of theta_L and theta_S of the analytic model between two softnesses."""
    a = wedge.solve(point.theta_Y, point.gamma_SV, softness_from, point.transmission)
    b = wedge.solve(point.theta_Y, point.gamma_SV, softness_to, point.transmission)
    return max(abs(a.theta_L - b.theta_L), abs(a.theta_S - b.theta_S))


def elasticity_decision(scene, point):
    if point.softness == 0.0:
        return Decision("elasticity", False, "E = inf (softness 0): a rigid solid"
                        + ("" if point.theta_S == math.pi else
                           f", a wedge of angle theta_S = {point.theta_S:.4g} rad"))
    if math.isinf(point.softness):
        return Decision("elasticity", True, "softness = inf: the soft limit")
    change = angle_change(point, 0.0, point.softness)
    target = f"the {scene.accuracy} target {scene.target_error:g} rad"
    if change < scene.target_error:
        return Decision("elasticity", False,
                        f"the deformation changes the angles by {change:.2g} rad (closed form, "
                        f"half-space; a layer deforms less), below {target}: a rigid solid")
    return Decision("elasticity", True, f"the deformation changes the angles by {change:.2g} rad "
                                        f"(closed form), above {target}")


def half_space_decision(scene, point, model):
    """Half-space kernel when h is far beyond gamma/E and the half-space solid extent."""
    solid_extent = HALF_SPACE_EXTENT * PRESETS[scene.accuracy].extent
    closure = ("; the closed form (Flamant, eq. 4) does not depend on h" if model == "analytic"
               else "")
    if math.isinf(point.h_over_a):
        return Decision("half-space", True, f"h = inf{closure}")
    reach = HALF_SPACE_FACTOR * max(point.softness, solid_extent)
    scales = (f"{HALF_SPACE_FACTOR:g} x max(gamma/E = {point.softness:.3g} a, "
              f"half-space solid extent {solid_extent:g} a)")
    if point.h_over_a > reach:
        return Decision("half-space", True,
                        f"h = {point.h_over_a:.3g} a > {scales}: the layer's base does not change "
                        "the solution where it is computed; half-space kernel (h/a = inf)"
                        f"{closure}")
    extent = PRESETS[scene.accuracy].extent
    nodes = max(extent, SOLID_EXTENT_IN_H * point.h_over_a)
    return Decision("half-space", False,
                    f"finite layer: h = {point.h_over_a:.3g} a (gamma/(E h) = "
                    f"{point.gamma_over_Eh:.3g}) is not > {scales}; layer kernel, solid nodes to "
                    f"max({extent:g} a, {SOLID_EXTENT_IN_H:g} h) = {nodes:.3g} a{closure}")


def tangential_decision(point):
    if point.transmission == "vectorial":
        return Decision("tangential traction", True,
                        "vectorial transmission: the liquid's tangential pull is transmitted to "
                        "the solid (eq. 8; -d(F t)/dx in the dft)")
    return Decision("tangential traction", False,
                    "normal transmission (the default, eq. 7): only normal tractions act on the "
                    "solid; no tangential traction computed")


def horizontal_decision(scene, model):
    if model == "analytic":
        return Decision("horizontal displacement", False,
                        "the closed form has no displacement field")
    if model == "continuum":
        return Decision("horizontal displacement", False,
                        "the continuum's surface moves by heights u_z(x) (its u_x is recorded)")
    if scene.horizontal_displacement:
        return Decision("horizontal displacement", True,
                        "the scene asks for it: the surface moves by u_x as well as u_z")
    return Decision("horizontal displacement", False,
                    "the surface moves by heights u_z(x), the paper's model "
                    "(solid.horizontal_displacement: true adds u_x)")


def model_decisions(scene, point, elastic):
    """``[(model, drop, Decision), ...]``: the cases that compute the point, each once: those
    of the requested models, or the tip's (:func:`tip_decision`), the ridge's
    (:func:`ridge_decision`) and the drop's (:func:`drop_decision`) for the outputs wanted.
    ``drop``: the case is the drop of the point's half-width, not a single line."""
    drop = drop_wanted(scene.outputs, scene.figures)
    line = any(output != "apparent_angle" for output in scene.outputs) or any(
        figure != "apparent_angle" for figure in scene.figures)
    if scene.models:
        for model in scene.models:
            if model == "dft" and elastic and not point.softness <= DFT_MAX_SOFTNESS:
                raise ParameterError(
                    f"{scene.where}.wants.model = dft: softness {point.softness:.3g} "
                    f"({point.label or 'the scene'}) is beyond the dft model's range "
                    f"[0, {DFT_MAX_SOFTNESS:g}]; use model auto (the closed form) or a stiffer "
                    "solid")
            if model == "continuum" and not (elastic and point.softness < math.inf):
                raise ParameterError(
                    f"{scene.where}.wants.model = continuum: {point.label or 'the scene'} is "
                    "no elastic solid of finite softness (the continuum ridge needs one)")
        requested = [(model, False, Decision("continuum" if model == "continuum" else "dft",
                                             model != "analytic",
                                             f"{model} model requested (wants.model)"))
                     for model in scene.models if line]
        return requested + [(model, True, Decision("drop", True, f"{model} model requested "
                                                   "(wants.model), for the drop's apparent angle"))
                            for model in scene.models if drop and model != "analytic"]
    wanted = []
    ridge = ridge_wanted(scene.outputs, scene.figures) and elastic
    if ridge:
        wanted.append((*ridge_decision(point), False))
    tip = set(TIP_OUTPUTS) & set(scene.outputs) or profiles_wanted(scene.outputs, scene.figures)
    if tip or not (ridge or drop) or ridge_wanted(scene.outputs, scene.figures) and not ridge:
        # a rigid point that wants the ridge gets its angles
        wanted.insert(0, (*tip_decision(scene, point, elastic), False))
    if drop:
        wanted.append((*drop_decision(scene, point, elastic), True))
    decisions = {}
    for model, decision, is_drop in wanted:
        decisions.setdefault((model, is_drop), decision)
    return [(model, is_drop, decision) for (model, is_drop), decision in decisions.items()]


def tip_decision(scene, point, elastic):
    """``(model, Decision)`` of the tip's outputs: the angles and profiles on the scale a,
    the angles at the corner a few a away."""
    beyond_dft = elastic and not point.softness <= DFT_MAX_SOFTNESS
    if beyond_dft:
        return ("analytic", Decision("dft", False,
                                     f"softness {point.softness:.3g} is beyond the dft model's "
                                     f"range [0, {DFT_MAX_SOFTNESS:g}]: the closed form"))
    if profiles_wanted(scene.outputs, scene.figures):
        return ("dft", Decision("dft", True, "the tip's profiles are wanted: only the dft "
                                             "computes the interface and the solid at the "
                                             "scale a"))
    if "corner_angles" in scene.outputs and elastic:
        return ("dft", Decision(
            "dft", True, "the angles at the corner are wanted: the corner's closed form "
                         "(docs/theory.md (C4)-(C5)) needs the liquid's angle, which eq. 3 at "
                         "the corner misses by 0.02-0.15 rad (the liquid is selected at the "
                         "nose); the dft gives both (theta_L_at_corner, theta_S_at_corner)"))
    if not elastic:
        return ("analytic", Decision("dft", False,
                                     "only angles, on a rigid solid: the closed form (eq. 3; "
                                     "Young's law on a flat solid) is exact"))
    gap = angle_change(point, point.softness, math.inf)
    if gap < scene.target_error and point.transmission == "normal":
        return ("dft", Decision(
            "dft", True, f"only angles, within {gap:.2g} rad of the closed form's soft limit "
                         "(Neumann's law), which holds beyond the tip, not at a: there the dft's "
                         "angles stay 0.01-0.3 rad from Neumann's at softness 1e4-4e4 "
                         "(docs/findings.md); the dft computes them"))
    if gap < scene.target_error:
        return ("dft", Decision(
            "dft", True, f"only angles, within {gap:.2g} rad of eq. 8's soft limit, which is not "
                         "the vectorial model's (its liquid angle is 0.02-0.17 rad too large at "
                         "both scales, docs/theory.md 4.4): the dft computes them"))
    return ("dft", Decision(
        "dft", True, "only angles, between the rigid and the soft limits: there the closed form "
                     "rests on the closure eq. 4 (k = 3/(2 pi)), an approximation no resolution "
                     "refines; the dft computes them to the target"))


def ridge_decision(point):
    """``(model, Decision)`` of the ridge, the solid's shape on the elastic scale gamma/E, of
    an elastic point (a rigid one has none: :func:`validity_warnings`)."""
    soft = point.softness >= RIDGE_CONTINUUM_SOFTNESS
    beyond_dft = not point.softness <= DFT_MAX_SOFTNESS
    if point.transmission == "normal" and soft:
        return ("continuum", Decision(
            "continuum", True,
            f"the ridge spreads over gamma/E = {point.softness:.3g} a >= "
            f"{RIDGE_CONTINUUM_SOFTNESS:g} a: the continuum ridge (docs/theory.md 4.7), the "
            "exact membrane of the faces' tensions; normal transmission passes no horizontal "
            "force, so the liquid pulls at Young's angle; measured against the dft's ridge, "
            "within 3e-3 of its height at softness 1e2-4e4 (docs/findings.md)"))
    if beyond_dft:
        return ("continuum", Decision(
            "continuum", True,
            f"softness {point.softness:.3g} is beyond the dft's range [0, "
            f"{DFT_MAX_SOFTNESS:g}]: the continuum ridge, pulled at Young's angle (a "
            "warning says what that leaves out)"))
    if point.transmission == "vectorial":
        return ("dft", Decision(
            "continuum", False,
            "vectorial transmission: the liquid's pull is set at the tip's nose (docs/theory.md "
            "4.4; the dft's vertical load is 2-9 % from Young's), so the dft computes the ridge"))
    return ("dft", Decision(
        "continuum", False,
        f"gamma/E = {point.softness:.3g} a < {RIDGE_CONTINUUM_SOFTNESS:g} a: the ridge is the "
        "tip's own size, where the continuum misses the dft's stress; the dft computes it"))


def drop_decision(scene, point, elastic):
    """``(model, Decision)`` of a drop's apparent angle, on the drop's scale R."""
    R = point.half_width
    if not elastic:
        return ("dft", Decision(
            "drop", True, f"a drop of R = {R:.3g} a on a rigid flat solid: its apparent angle is "
                          "Young's to O(a/R); the dft drop computes it (no elasticity, seconds "
                          "at any R)"))
    scale = f"R = {R:.3g} a, gamma/(E R) = {point.softness / R:.3g}"
    if R <= DROP_DFT_HALF_WIDTH and point.softness <= DFT_MAX_SOFTNESS:
        return ("dft", Decision(
            "drop", True, f"the apparent angle of a drop ({scale}): the dft drop (docs/theory.md "
                          "4.6); the continuum drop (R8), pulled by its tips' balance (R7), lies "
                          "5e-4 to 3.3e-2 rad from it at R = 1e2-1e5 a (study double_transition), "
                          f"above the {scene.accuracy} target {scene.target_error:g} rad"))
    beyond = (f"R beyond the dft drop's measured {DROP_DFT_HALF_WIDTH:g} a"
              if R > DROP_DFT_HALF_WIDTH else
              f"softness beyond the dft model's range [0, {DFT_MAX_SOFTNESS:g}]")
    return ("continuum", Decision(
        "drop", True, f"the apparent angle of a drop ({scale}), {beyond}: the continuum drop "
                      "(docs/theory.md (R8)), pulled by its tips' balance (R7) (a warning says "
                      "how far it was from the dft's)"))


def validity_warnings(scene, point, model, elastic, drop=False):
    """Where the case lies outside what the model can claim, and what is done then."""
    if not elastic:
        return (["no ridge: the solid is rigid here (its surface stays flat); its angles are "
                 "computed"] if ridge_wanted(scene.outputs, scene.figures) else [])
    warnings = []
    unit_strain = UNIT_STRAIN_SOFTNESS[point.transmission]
    if point.softness > unit_strain:
        scale = f"{point.softness:.3g} a"
        if point.elastocapillary_length is not None:
            scale += f" = {show_length(point.elastocapillary_length)}"
        warnings.append(
            f"strain above 1 at the line: the measured max |du/dx| is about "
            f"{SMALL_STRAIN_SLOPE:g} x softness up to softness 1 and reaches 1 near softness "
            f"{unit_strain:g} ({point.transmission} transmission); at softness "
            f"{point.softness:.3g} linear elasticity fails near the line. The linear model (the "
            f"paper's) is solved all the same: its angles follow the tensions towards the soft "
            f"limit, but its displacements within gamma/E = {scale} of the line are no claim "
            "about the material")
    finite = not math.isinf(point.h_over_a)
    if model == "dft" and (point.softness > BENCHMARKED_SOFTNESS
                           or finite and point.h_over_a > BENCHMARKED_H_OVER_A):
        warnings.append(
            f"beyond the benchmarked corners of the coupled solver (softness <= "
            f"{BENCHMARKED_SOFTNESS:g}, h/a <= {BENCHMARKED_H_OVER_A:g}; "
            "the hard-case studies): convergence is not guaranteed; a case that fails "
            "is stored as not converged")
    if model == "continuum" and drop:
        warnings.append(
            "the continuum drop's apparent angle is a closure, the tips' balance (R7): it lay "
            "5e-4 to 3.3e-2 rad from the dft drop's at R = 1e4-1e5 a and softness 0.1-1e4 (study "
            "double_transition, docs/findings.md), more than the targets; take it as an "
            "estimate of that size")
    if model == "continuum" and point.transmission == "vectorial":
        warnings.append(
            "the continuum ridge pulled at Young's angle with vectorial transmission, beyond "
            "the dft's range: the dft's own vertical load is 2-9 % from that pull at softness "
            "10-1e3 (its pull is set at the tip's nose, docs/theory.md 4.4), so the ridge's "
            "height carries that uncertainty")
    if model == "analytic" and finite and point.gamma_over_Eh > 1.0 / HALF_SPACE_FACTOR:
        warnings.append(
            f"the closed form assumes a half-space: with gamma/(E h) = {point.gamma_over_Eh:.3g} "
            "the layer limits the deformation (paper Fig. 1c), which it does not see")
    if point.transmission == "normal":
        try:
            wedge.neumann_angles(point.theta_Y, point.gamma_SV)
        except ValueError as error:
            warnings.append(f"{error}: in the soft limit the solid closes into a cusp "
                            "(theta_S -> 0) instead of Neumann's angles")
    if model == "analytic" and scene.wants_profiles and not point.softness <= DFT_MAX_SOFTNESS:
        warnings.append(f"no profile: softness {point.softness:.3g} is beyond the dft model's "
                        f"{DFT_MAX_SOFTNESS:g}; the closed form gives the angles only")
    return warnings


def plan_point(scene, point):
    """The :class:`PlannedCase` objects of one point (one per model)."""
    elasticity = elasticity_decision(scene, point)
    elastic = elasticity.on
    entries = []
    for model, drop, model_decision in model_decisions(scene, point, elastic):
        if elastic:
            half_space = half_space_decision(scene, point, model)
            substrate = {"kind": "elastic", "softness": point.softness,
                         "h_over_a": math.inf if half_space.on else point.h_over_a,
                         "transmission": point.transmission}
            horizontal = horizontal_decision(scene, model)
            if horizontal.on:
                substrate["horizontal_displacement"] = True
            decisions = (elasticity, half_space, tangential_decision(point), horizontal)
        else:
            substrate = {"kind": "rigid", "theta_S": point.theta_S}
            decisions = (elasticity, *(Decision(effect, False, "no elasticity") for effect in
                                       ("half-space", "tangential traction",
                                        "horizontal displacement")))
        mapping = {"model": model, "theta_Y": point.theta_Y, "gamma_SV": point.gamma_SV,
                   "substrate": substrate}
        if model != "analytic":
            mapping["resolution"] = scene.accuracy
        if drop:      # a continuum drop's pull is its tips' balance (R7), its default
            mapping["drop"] = {"half_width": point.half_width}
            if model == "continuum":
                mapping["membrane"] = RIDGE_CONTINUUM["membrane"]
        elif model == "continuum":
            mapping.update(RIDGE_CONTINUUM)
        case = case_from_mapping(mapping, where=point.where(scene.where))
        seconds, basis = expected_seconds(case, scene.accuracy)
        entries.append(PlannedCase(point, case, (*decisions, model_decision),
                                   tuple(validity_warnings(scene, point, model, elastic, drop)),
                                   seconds, basis))
    return entries


# -- the plan, its studies and figures --------------------------------------

@dataclass(frozen=True)
class Plan:
    """What a scene runs: its planned cases, once each, their cost, studies and figures."""

    scene: Scene
    entries: tuple          # PlannedCase, one per point and model

    def cases(self):
        """``{case_id: Case}``, each case once (points that need the same case share it)."""
        return merge_cases({self.scene.where: {entry.key: entry.case for entry in self.entries}})

    def seconds(self):
        """Expected wall time of the distinct cases, s."""
        costs = {entry.case_id: entry.seconds for entry in self.entries}
        return sum(costs.values())

    def studies(self):
        """``{study: {case_id: Case}}``, each a full Cartesian grid (:func:`scene_studies`)."""
        groups = {}
        for case_id, case in self.cases().items():
            group = (f"{self.scene.name}_{case.model}_{case.substrate.kind}"
                     + ("_drop" if case.drop is not None else ""))
            groups.setdefault(group, {})[case_id] = case
        studies = {}
        for name, cases in groups.items():
            studies.update(grid_tiles(name, cases))
        return studies

    def figure_names(self):
        """The figures the scene wants: requested, or from its outputs and sweeps."""
        if self.scene.figures:
            return self.scene.figures
        softnesses = {point.softness for point in self.scene.points}
        wanted = []
        if "angles" in self.scene.outputs and len(softnesses) > 1:
            wanted.append("angles_vs_softness")
        if self.scene.wants_profiles:
            wanted.append("profiles")
        if "ridge" in self.scene.outputs:
            wanted.append("ridge")
        if "apparent_angle" in self.scene.outputs and len(softnesses) > 1:
            wanted.append("apparent_angle")
        return tuple(wanted)

    def figures(self):
        """``{figure: [study, ...]}``: each wanted figure and the studies it is drawn from."""
        studies = self.studies()
        sources = {
            "angles_vs_softness": [name for name, cases in studies.items()
                                   if any(c.substrate.kind == "elastic" and c.drop is None
                                          for c in cases.values())],
            "profiles": [name for name, cases in studies.items()
                         if any(c.model == "dft" and c.drop is None for c in cases.values())],
            "ridge": [name for name, cases in studies.items()
                      if any(c.model in ("dft", "continuum") and c.substrate.kind == "elastic"
                             and c.drop is None for c in cases.values())],
            "apparent_angle": [name for name, cases in studies.items()
                               if any(c.drop is not None and c.substrate.kind == "elastic"
                                      for c in cases.values())],
        }
        return {figure: sources[figure] for figure in self.figure_names() if sources[figure]}

    def text(self):
        """The readable plan that ``wetsim plan`` prints."""
        return plan_text(self)

    def micrometres_per_a(self):
        """The molecular size a in micrometres when the scene gives it in units and one
        value of it (its figures then draw lengths in micrometres), else None."""
        sizes = {rounded(point.elastocapillary_length.to("um").magnitude / point.softness)
                 for point in self.scene.points if point.elastocapillary_length is not None}
        return sizes.pop() if len(sizes) == 1 else None


def grid_tiles(name, cases):
    """Split ``cases`` into studies that each tile a Cartesian grid of their coordinates.

    A group that leaves holes (decisions that depend on several swept
    inputs, e.g. the half-space on both E and h) is split on its coordinate
    with the fewest values, recursively; a single case is a grid.
    """
    coordinates = {case_id: case.coordinates() for case_id, case in cases.items()}
    values = {key: sorted({point[key] for point in coordinates.values()})
              for key in next(iter(coordinates.values()))}
    if math.prod(len(v) for v in values.values()) == len(cases):
        return {name: cases}
    key = min((k for k, v in values.items() if len(v) > 1), key=lambda k: len(values[k]))
    studies = {}
    for value in values[key]:
        token = value if isinstance(value, str) else format_value(value)
        token = token.replace(".", "p").replace("+", "")
        part = {case_id: case for case_id, case in cases.items()
                if coordinates[case_id][key] == value}
        studies.update(grid_tiles(f"{name}_{STUDY_LABELS[key]}{token}", part))
    return studies


def scene_studies(scene):
    """``{study_name: {case_id: Case}}`` of a scene, for the pipeline.

    Each study holds one model and one substrate kind and tiles a
    Cartesian grid over Case.coordinates() (model, transmission, theta_Y,
    gamma_SV, softness, h_over_a, substrate_angle, half_width), so that it combines into
    one dataset without holes.  A pure function of the scene.
    """
    return scene.plan().studies()


def scene_figures(scene):
    """``{figure: [study_name, ...]}``: the figures the scene wants ('angles_vs_softness',
    'profiles', 'ridge') and the studies of :func:`scene_studies` each is drawn from."""
    return scene.plan().figures()


def merge_plans(plans):
    """``{case_id: Case}`` of several plans: a case shared by scenes is computed once.

    Two different cases on one id are refused (:func:`wetsim.studies.grid.merge_cases`).
    """
    return merge_cases({plan.scene.where: {entry.key: entry.case for entry in plan.entries}
                        for plan in plans})


def combined_text(plans):
    """The closing line of ``wetsim plan`` for several scenes: shared cases are computed once."""
    cases = merge_plans(plans)
    seconds = {entry.case_id: entry.seconds for plan in plans for entry in plan.entries}
    planned = sum(len(plan.cases()) for plan in plans)
    return (f"all {len(plans)} scenes: {planned} cases, {len(cases)} distinct "
            f"({planned - len(cases)} shared with another scene and computed once), expected "
            f"{seconds_text(sum(seconds.values()))} on one core")


def seconds_text(seconds):
    return f"{seconds:.3g} s" if seconds < 120 else f"{seconds / 60:.3g} min"


def wrapped(text, indent):
    return textwrap.fill(text, width=100, initial_indent=indent,
                         subsequent_indent=indent + "    ")


def plan_text(plan):
    scene = plan.scene
    lines = [f"{scene.where}" + (f": {scene.description}" if scene.description else "")]
    if scene.reference:
        lines.append(f"reference: {scene.reference}")
    lines.append("inputs:")
    width = max(len(key) for key, _ in scene.inputs)
    lines += [f"  {key:<{width}}  {value}" for key, value in scene.inputs]
    models = ", ".join(scene.models) if scene.models else "auto"
    lines.append(f"wants: {', '.join(scene.outputs)}; model {models}; accuracy {scene.accuracy} "
                 f"(target error {scene.target_error:g} rad on the angles)")
    lines += [f"  {output}: {OUTPUT_SCALES[output]}" for output in scene.outputs]
    seen = {}
    for index, point in enumerate(scene.points, 1):
        n = point.numbers()
        lines.append("")
        lines.append(f"point {index}/{len(scene.points)}"
                     + (f": {point.label}" if point.label else ""))
        derived = (f"softness gamma/(E a) = {n['softness']:.3g}, h/a = {n['h_over_a']:.3g}, "
                   f"gamma_SV/gamma = {n['gamma_SV']:.4g}, gamma_SL/gamma = {n['gamma_SL']:.4g}, "
                   f"gamma/(E h) = {n['gamma_over_Eh']:.3g}, theta_Y = {point.theta_Y:.4g} rad")
        if point.elastocapillary_length is not None:
            derived += f", gamma/E = {show_length(point.elastocapillary_length)}"
        if "half_width" in n:
            derived += (f"; the drop's R/a = {n['half_width']:.3g}, "
                        f"gamma/(E R) = {n['gamma_over_ER']:.3g}")
        lines.append(wrapped("derived: " + derived, "  "))
        for entry in (e for e in plan.entries if e.point is point):
            case_id = entry.case_id
            if case_id in seen:
                lines.append(f"  case {case_id}: the same case as point {seen[case_id]} "
                             "(computed once)")
                continue
            seen[case_id] = index
            lines.append(f"  case {case_id}")
            for decision in entry.decisions:
                state = "on " if decision.on else "off"
                lines.append(wrapped(f"[{state}] {decision.effect}: {decision.reason}", "    "))
            for warning in entry.warnings:
                lines.append(wrapped(f"warning: {warning}", "    "))
            lines.append(f"    expected {seconds_text(entry.seconds)} ({entry.cost_basis})")
    cases = plan.cases()
    lines += ["", f"total: scene points {len(scene.points)}, cases {len(plan.entries)} "
                  f"({len(cases)} distinct), expected {seconds_text(plan.seconds())} on one core"]
    for name, study in plan.studies().items():
        lines.append(f"study {name}: {len(study)} cases")
    figures = plan.figures()
    for figure in plan.figure_names():
        lines.append(f"figure {figure}: " + (", ".join(figures[figure]) if figure in figures
                                             else "no case to draw it from"))
    return "\n".join(lines)
