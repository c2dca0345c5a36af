"""The one resolution object: node spacing, extent and tolerance of every solver.

Interfaces are polylines whose nodes sit at arclengths ``s_j`` from the
contact line: uniform spacing ``spacing_at_line`` out to ``core`` (the
potentials vary on the scale of the cut-off a), then growing by
``growth_ratio`` per node out to ``extent``, where a straight ray takes
over.  ``tolerance`` is the residual at which Newton stops.  Lengths in a.

Presets trade accuracy against time (``wetsim.resolution.PRESETS``); a case
names a preset or gives the values.  :meth:`Resolution.refined` halves the
spacings for convergence studies (the node count roughly doubles).
"""

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from wetsim.validation import ParameterError, check_keys


@dataclass(frozen=True)
class Resolution:
    """Discretisation and stopping rule of the DFT and elasticity solvers."""

    spacing_at_line: float = 0.05   # node spacing near the contact line, a
    growth_ratio: float = 1.03      # ratio of consecutive spacings beyond the core
    core: float = 1.0               # arclength of uniform spacing, a
    extent: float = 2000.0          # arclength of the last node; a ray beyond, a
    tolerance: float = 1e-11        # max |residual| at convergence (units of the equations)
    solid_growth_ratio: float = 1.12  # spacing ratio of the elastic solid's nodes beyond the core
    max_iterations: int = 60        # Newton iterations before giving up

    def __post_init__(self):
        checks = {
            "spacing_at_line": 0.0 < self.spacing_at_line <= 1.0,
            "growth_ratio": 1.0 <= self.growth_ratio <= 2.0,
            "solid_growth_ratio": 1.0 <= self.solid_growth_ratio <= 2.0,
            "core": 0.0 <= self.core < self.extent,
            "extent": 10.0 <= self.extent <= 1e8,
            "tolerance": 0.0 < self.tolerance < 1e-3,
            "max_iterations": isinstance(self.max_iterations, int) and self.max_iterations >= 1,
        }
        allowed = {"spacing_at_line": "(0, 1]", "growth_ratio": "[1, 2]", "solid_growth_ratio": "[1, 2]",
                   "core": "[0, extent)", "extent": "[10, 1e8]", "tolerance": "(0, 1e-3)",
                   "max_iterations": "integer >= 1"}
        for name, ok in checks.items():
            if not ok:
                raise ParameterError(f"resolution.{name} = {getattr(self, name)!r} is outside "
                                     f"the allowed range {allowed[name]}")

    def arclengths(self, growth_ratio=None, extent=None, capped_until=0.0, cap=math.inf):
        """Node arclengths ``s_0 = 0 < s_1 < ... <= extent`` from the contact line, in a.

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

    def refined(self, factor=2):
        """Spacings divided by ``factor`` (growth ratio to the power 1/factor)."""
        return replace(self, spacing_at_line=self.spacing_at_line / factor,
                       growth_ratio=self.growth_ratio ** (1.0 / factor),
                       solid_growth_ratio=self.solid_growth_ratio ** (1.0 / factor))

    def describe(self):
        n = len(self.arclengths())
        return (f"{n} nodes per interface: spacing {self.spacing_at_line:g} a to {self.core:g} a, "
                f"ratio {self.growth_ratio:g}, extent {self.extent:g} a; "
                f"tolerance {self.tolerance:g}")

    def as_dict(self):
        return asdict(self)


#: Measured on a flat rigid solid (far-field angle minus theta_Y, worst of
#: theta_Y in {0.3, 0.96, 1.57, 2.4, 2.9}): coarse 2.9e-3 (131 nodes),
#: default 8.3e-4 (260 nodes), fine 2.3e-4 (519 nodes); second order.
PRESETS = {
    "coarse": Resolution().refined(0.5),
    "default": Resolution(),
    "fine": Resolution().refined(2),
}


def resolution_from(spec, where="resolution"):
    """A :class:`Resolution` from a preset name or a mapping of values (missing keys: default)."""
    if spec is None:
        return PRESETS["default"]
    if isinstance(spec, str):
        if spec not in PRESETS:
            raise ParameterError(f"{where} = {spec!r} is not one of {', '.join(PRESETS)}")
        return PRESETS[spec]
    check_keys(spec, set(Resolution.__dataclass_fields__) | {"preset"}, where)
    base = resolution_from(spec.get("preset", "default"), f"{where}.preset")
    values = {**base.as_dict(), **{k: v for k, v in spec.items() if k != "preset"}}
    for key, value in values.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or (
                isinstance(value, float) and math.isnan(value)):
            raise ParameterError(f"{where}.{key}: expected a number, got {value!r}")
    values["max_iterations"] = int(values["max_iterations"])
    return Resolution(**values)
