"""The one resolution object: node spacing, extent and tolerance of every solver.

Interfaces are polylines whose nodes sit at arclengths ``s_j`` from the
contact line: uniform spacing ``spacing_at_line`` out to ``core`` (the
potentials vary on the scale of the cut-off a), then growing by
``growth_ratio`` per node out to ``extent``, where a straight ray takes
over.  ``tolerance`` is the residual at which Newton stops.  On an elastic
solid the DFT stress acts within ``dft_extent`` of the line (the continuum
stress beyond), on solid nodes that grow by ``solid_growth_ratio``: from a spacing
in proportion to the ridge tip's length a/softness (at least ``solid_spacing_at_line``)
up to ``spacing_at_line``, and again beyond the core (docs/theory.md section 7.2).
Lengths in a.

Presets trade accuracy against time (``wetsim.cases.resolution.PRESETS``); a case
names a preset, gives the values, or asks for an error
(``{target_error: 1e-4}``: the cheapest setting measured by the pipeline's
accuracy-cost study that meets it, :func:`setting_for_error`).
:meth:`Resolution.refined` halves the spacings for convergence studies (the
node count roughly doubles).
"""

import csv
import functools
import math
from dataclasses import asdict, dataclass, fields, replace
from importlib import resources

import numpy as np

from wetsim.cases.validation import ParameterError, check_keys

#: Solid nodes extend to this many layer thicknesses (the layer response
#: decays like exp(-0.74 |x|/h)), and at least to the interface extent.
SOLID_EXTENT_IN_H = 12.0
#: Half-space: solid extent in units of the interface extent (gauge point).
HALF_SPACE_EXTENT = 10.0
#: DFT stress where the solid nodes resolve a: within ``dft_extent`` of the line
#: (6 a by default) and where the node spacing is at most DFT_MAX_SPACING (a); the
#: continuum Laplace stress elsewhere.
DFT_MAX_SPACING = 0.25
#: The ridge's tip turns over about a/softness (docs/theory.md (M3c)); a tip at least this
#: long (a) is resolved by ``spacing_at_line``, the solid's nodes at a shorter one are
#: graded towards a spacing in proportion (M3a): with the default spacing, a tenth of the tip,
#: down to ``solid_spacing_at_line`` (docs/theory.md section 7.2.1); 1 a or more leaves every
#: tip to ``spacing_at_line`` (the nodes of wetsim 0.6.0).
TIP_RESOLVED = 0.5
#: The allowed range of ``dft_extent`` (a): at least the cut-off a, at most 100 a.
DFT_EXTENT_RANGE = (1.0, 100.0)


@dataclass(frozen=True)
class Resolution:
    """Discretisation and stopping rule of the DFT and elasticity solvers."""

    spacing_at_line: float = 0.05   # node spacing near the contact line, a
    growth_ratio: float = 1.03      # ratio of consecutive spacings beyond the core
    core: float = 1.0               # arclength of uniform spacing, a
    extent: float = 2000.0          # arclength of the last node; a ray beyond, a
    tolerance: float = 1e-11        # max |residual| at convergence (units of the equations)
    solid_growth_ratio: float = 1.12  # spacing ratio of the elastic solid's nodes beyond the core
    dft_extent: float = 6.0         # elastic solid: DFT stress within this distance of the line, a
    max_iterations: int = 60        # Newton iterations before giving up
    solid_spacing_at_line: float = 1e-6  # elastic solid: least node spacing at the ridge's tip, a

    def __post_init__(self):
        checks = {
            "spacing_at_line": 0.0 < self.spacing_at_line <= 1.0,
            "growth_ratio": 1.0 <= self.growth_ratio <= 4.0,
            "solid_growth_ratio": 1.0 < self.solid_growth_ratio <= 4.0,   # grows from the tip
            "core": 0.0 <= self.core < self.extent,
            "extent": 10.0 <= self.extent <= 1e8,
            "tolerance": 0.0 < self.tolerance < 1e-3,
            "dft_extent": DFT_EXTENT_RANGE[0] <= self.dft_extent <= DFT_EXTENT_RANGE[1],
            "max_iterations": isinstance(self.max_iterations, int) and self.max_iterations >= 1,
            "solid_spacing_at_line": 0.0 < self.solid_spacing_at_line < math.inf,
        }
        allowed = {"spacing_at_line": "(0, 1]", "growth_ratio": "[1, 4]",
                   "solid_growth_ratio": "(1, 4]",
                   "core": "[0, extent)", "extent": "[10, 1e8]", "tolerance": "(0, 1e-3)",
                   "dft_extent": "[{:g}, {:g}]".format(*DFT_EXTENT_RANGE),
                   "max_iterations": "integer >= 1",
                   "solid_spacing_at_line": "(0, inf)"}
        for name, ok in checks.items():
            if not ok:
                raise ParameterError(f"resolution.{name} = {getattr(self, name)!r} is outside "
                                     f"the allowed range {allowed[name]}")

    def arclengths(self, growth_ratio=None, extent=None, capped_until=0.0, cap=math.inf):
        """Node arclengths ``s_0 = 0 < s_1 < ... <= extent`` from the contact line, in a
        (docs/theory.md (M3)).

        ``growth_ratio`` and ``extent`` default to the interface's; the
        spacing stays at most ``cap`` out to ``capped_until`` (the elastic
        solid keeps its nodes within a/4 where the DFT stress is evaluated).
        """
        growth_ratio = self.growth_ratio if growth_ratio is None else growth_ratio
        extent = self.extent if extent is None else extent
        s = [0.0]
        step = self.spacing_at_line
        while s[-1] + step < extent * (1 - 1e-12):
            s.append(s[-1] + step)
            if s[-1] >= self.core:
                step *= growth_ratio
            if s[-1] < capped_until:
                step = min(step, cap)
        if extent - s[-1] < 0.5 * (s[-1] - s[-2]):
            s[-1] = extent  # no sliver of a last segment
        else:
            s.append(extent)
        return np.array(s)

    def solid_extent(self, h_over_a, load_width=0.0):
        """Arclength of the elastic solid's last node from the line, a: on a layer
        ``SOLID_EXTENT_IN_H`` thicknesses, and at least the interface extent and 4 times
        the width of the load (a drop's half-width); on the half-space
        ``HALF_SPACE_EXTENT`` times the larger of the interface extent and the load's
        width (its gauge point)."""
        if math.isinf(h_over_a):
            return HALF_SPACE_EXTENT * max(self.extent, load_width)
        return max(self.extent, SOLID_EXTENT_IN_H * h_over_a, 4.0 * load_width)

    def solid_arclengths(self, extent, dft_extent, softness, core=None, along=None):
        """Distances from the line of the elastic solid's nodes on one side, out to
        ``extent``: the interface's rule (uniform out to ``core``, the interface's by
        default) with the solid's growth ratio, the spacing at most ``DFT_MAX_SPACING``
        within ``dft_extent``, where the DFT stress is evaluated; graded at the ridge's tip
        (:meth:`tip_arclengths`) for the ``softness`` gamma/(E a).

        ``along = (d, S)``: the material distances ``d`` (increasing from 0 to ``extent``)
        of the points of a deformed surface and their arclengths ``S`` along it from the
        line.  The rule is then measured along that surface, out to the arclength of
        ``extent`` and capped out to that of ``dft_extent``, and the nodes are returned as
        material distances (docs/theory.md (M3e)); without it, along the material
        coordinate."""
        nodes = self if core is None else replace(self, core=core)
        if along is None:
            return self.tip_arclengths(nodes.arclengths(self.solid_growth_ratio, extent,
                                                        capped_until=dft_extent,
                                                        cap=DFT_MAX_SPACING), softness)
        d, S = along
        arclength = nodes.solid_arclengths(float(np.interp(extent, d, S)),
                                           float(np.interp(dft_extent, d, S)), softness)
        material = np.interp(arclength, S, d)
        material[-1] = extent
        return material

    def tip_spacing(self, softness):
        """The solid's spacing at the line, docs/theory.md (M3a): ``spacing_at_line`` times
        the ridge tip's length a/softness (M3c) over ``TIP_RESOLVED``, kept between
        ``solid_spacing_at_line`` and ``spacing_at_line``."""
        wanted = self.spacing_at_line / (softness * TIP_RESOLVED) if softness > 0 else math.inf
        return min(self.spacing_at_line, max(self.solid_spacing_at_line, wanted))

    def tip_arclengths(self, s, softness):
        """The solid's nodes ``s`` graded towards the line, docs/theory.md (M3a): spacings
        :meth:`tip_spacing` ``* ratio**k`` (the solid's ratio) while below
        ``spacing_at_line``, stretched (by at most one spacing over their sum) so that they
        end on a node of ``s``; ``s`` itself beyond."""
        first = self.tip_spacing(softness)
        if first >= self.spacing_at_line:
            return s
        steps = [first]
        while steps[-1] * self.solid_growth_ratio < self.spacing_at_line:
            steps.append(steps[-1] * self.solid_growth_ratio)
        graded = np.cumsum(steps)
        end = min(int(np.searchsorted(s, graded[-1] * (1 - 1e-12))), len(s) - 1)
        return np.concatenate([[0.0], graded * (s[end] / graded[-1]), s[end + 1:]])

    @staticmethod
    def resolves_dft(spacing):
        """Where a solid node ``spacing`` (a) resolves the cut-off a for the DFT stress: at
        most ``DFT_MAX_SPACING``."""
        return spacing <= DFT_MAX_SPACING * (1.0 + 1e-9)

    def refined(self, factor=2):
        """Spacings divided by ``factor`` (growth ratio to the power 1/factor)."""
        return replace(self, spacing_at_line=self.spacing_at_line / factor,
                       solid_spacing_at_line=self.solid_spacing_at_line / factor,
                       growth_ratio=self.growth_ratio ** (1.0 / factor),
                       solid_growth_ratio=self.solid_growth_ratio ** (1.0 / factor))

    def describe(self):
        n = len(self.arclengths())
        name = preset_name(self)
        return ((f"preset {name}: " if name else "")
                + f"{n} nodes per interface: spacing {self.spacing_at_line:g} a to "
                f"{self.core:g} a, "
                f"ratio {self.growth_ratio:g}, extent {self.extent:g} a; solid ratio "
                f"{self.solid_growth_ratio:g}, DFT stress within {self.dft_extent:g} a; "
                f"tolerance {self.tolerance:g}")

    def as_dict(self):
        return asdict(self)


#: ``default`` and ``accurate`` (= default refined twice) are two points of the
#: accuracy-cost study's refinement ladder; ``fast`` is the combination of its
#: ladder values that the study proposed for an error of 3e-3 rad (the knobs'
#: errors added up), with the interface extent kept; their measured errors are the
#: shipped table's (:data:`MEASURED`, docs/theory.md section 7.2).
PRESETS = {
    "fast": Resolution(growth_ratio=1.06, solid_growth_ratio=1.24, dft_extent=3.0,
                       tolerance=1e-9),
    "default": Resolution(),
    "accurate": Resolution().refined(2),
}
#: Earlier names of the presets, still accepted.
ALIASES = {"coarse": "fast", "fine": "accurate"}
#: Error of the angles (rad) that each preset is to meet on the accuracy-cost study's
#: representative cases (measured: the shipped table, :data:`MEASURED`).
PRESET_TARGETS = {"fast": 3e-3, "default": 1e-3, "accurate": 3e-4}
#: The pipeline's accuracy-cost table as shipped with wetsim (see README).
MEASURED = "accuracy_cost.csv"
KNOBS = tuple(f.name for f in fields(Resolution) if f.name not in ("core", "max_iterations"))


def preset_name(resolution):
    """The name of the preset equal to ``resolution``, or None."""
    return next((name for name, preset in PRESETS.items() if preset == resolution), None)


@functools.cache
def measured_rows():
    """The rows of the shipped accuracy-cost table (``wetsim/data/accuracy_cost.csv``), read
    once."""
    with resources.files("wetsim.data").joinpath(MEASURED).open() as handle:
        return tuple(csv.DictReader(line for line in handle if not line.startswith("#")))


def measured_settings(softness=math.inf):
    """Settings of the shipped accuracy-cost table: kind, knob values, worst error, mean seconds;
    over the representative cases up to the first softness at or above ``softness`` (all of
    them by default), which bracket a case of that softness."""
    settings = {}
    for row in measured_rows():
        if float(row["softness"]) > bracketing_softness(row["kind"], softness):
            continue
        key = (row["kind"], *(float(row[k]) for k in KNOBS))
        error = max(float(row[name]) for name in ("error_theta_L", "error_theta_S")
                    if row.get(name) not in (None, "", "nan"))
        worst, seconds = settings.get(key, (0.0, []))
        settings[key] = (max(worst, error), seconds + [float(row["seconds"])])
    return [(key[0], dict(zip(KNOBS, key[1:])), worst, sum(seconds) / len(seconds))
            for key, (worst, seconds) in settings.items()]


def bracketing_softness(kind, softness):
    """The least softness of the table's representative cases of ``kind`` at or above
    ``softness`` (infinite above them all)."""
    above = [float(row["softness"]) for row in measured_rows()
             if row["kind"] == kind and float(row["softness"]) >= softness]
    return min(above, default=math.inf)


def setting_for_error(target_error, kind, where="resolution", softness=math.inf):
    """The cheapest measured :class:`Resolution` for case ``kind`` whose error meets the target.

    Errors are the worst of theta_L and theta_S over the representative cases of that
    kind in the shipped accuracy-cost table, up to the first one at or above the case's
    ``softness`` (all of them by default): a case at softness 0.1 is held to the cases at
    10, one at 100 to those at 10 and 1000 (docs/theory.md section 7.4).
    """
    settings = [(values, worst, seconds) for row_kind, values, worst, seconds
                in measured_settings(softness) if row_kind == kind]
    if not settings:
        raise ParameterError(f"{where}.target_error: the accuracy-cost study measured no "
                             f"{kind} cases; give a preset or the resolution values")
    meeting = [(seconds, values) for values, worst, seconds in settings if worst <= target_error]
    if not meeting:
        best = min(worst for _, worst, _ in settings)
        raise ParameterError(f"{where}.target_error = {target_error:g}: no measured setting for "
                             f"{kind} cases reaches it (the smallest measured error is {best:.2g}"
                             f"); give the resolution values explicitly")
    values = min(meeting, key=lambda item: item[0])[1]
    for preset in PRESETS.values():     # the table keeps 6 digits: a preset is itself
        if all(f"{getattr(preset, k):.6g}" == f"{v:.6g}" for k, v in values.items()):
            return preset
    return Resolution(**{**values, "max_iterations": PRESETS["default"].max_iterations})


#: What a case may ask for, narrower than what a :class:`Resolution` can hold, so that its
#: error-estimate resolution (twice the spacing, :meth:`Resolution.refined` by 0.5) is one.
CASE_RANGES = {"spacing_at_line": (lambda value: 0.0 < value <= 0.5, "(0, 0.5]"),
               "growth_ratio": (lambda value: 1.0 <= value <= 2.0, "[1, 2]"),
               "solid_growth_ratio": (lambda value: 1.0 < value <= 2.0, "(1, 2]"),
               "solid_spacing_at_line": (lambda value: 0.0 < value < math.inf, "(0, inf)")}


def resolution_from(spec, where="resolution", kind="rigid", softness=math.inf):
    """A :class:`Resolution` from a preset name, ``{target_error: e}`` or a mapping of values
    (missing keys: default); ``kind`` (rigid, normal, vectorial) and ``softness`` select the
    measurements that a target error is met on (:func:`setting_for_error`)."""
    if spec is None:
        return PRESETS["default"]
    if isinstance(spec, str):
        name = ALIASES.get(spec, spec)
        if name not in PRESETS:
            raise ParameterError(f"{where} = {spec!r} is not one of "
                                 f"{', '.join([*PRESETS, *ALIASES])}")
        return PRESETS[name]
    if isinstance(spec, dict) and "target_error" in spec:
        check_keys(spec, {"target_error"}, where)
        target = spec["target_error"]
        if isinstance(target, bool) or not isinstance(target, (int, float)) or not target > 0:
            raise ParameterError(f"{where}.target_error = {target!r}: expected a number > 0 (rad)")
        return setting_for_error(float(target), kind, where, softness)
    check_keys(spec, set(Resolution.__dataclass_fields__) | {"preset"}, where)
    base = resolution_from(spec.get("preset", "default"), f"{where}.preset")
    values = {**base.as_dict(), **{k: v for k, v in spec.items() if k != "preset"}}
    for key, value in values.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or (
                isinstance(value, float) and math.isnan(value)):
            raise ParameterError(f"{where}.{key}: expected a number, got {value!r}")
    if values["max_iterations"] != int(values["max_iterations"]):
        raise ParameterError(f"{where}.max_iterations = {values['max_iterations']!r}: "
                             f"expected an integer >= 1")
    values["max_iterations"] = int(values["max_iterations"])
    for name, (inside, allowed) in CASE_RANGES.items():
        if not inside(values[name]):
            raise ParameterError(
                f"{where}.{name} = {values[name]!r} is outside the allowed range {allowed} "
                f"(every DFT case also solves at twice the spacing for its error estimate, "
                f"which doubles spacing_at_line and squares the growth ratios)")
    return Resolution(**values)
