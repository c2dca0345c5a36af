"""Expected wall time of one case before it is solved, from measured costs.

The measurements are the pipeline's accuracy-cost study as shipped with
wetsim (``wetsim/data/accuracy_cost.csv``, see the README): the solve times
(error-estimate solves included, Python and numba start-up not) of its
representative cases at each preset.  A coupled case's time is interpolated log-log in
softness between the representative cases of its transmission (softness 10 and 1000, h/a =
1000) and held constant outside them.  A time is an order of magnitude:
these hosts drift by a factor of 2, and a thin layer or a hard corner can
cost several times more.
"""

import math

from wetsim.cases.resolution import ALIASES, measured_rows

#: The analytic model: a closed form or one bracketed root.
ANALYTIC_SECONDS = 1e-3
#: The continuum ridge: three solves (the case and its two error estimates) of a few
#: hundred nodes, each one linear solve and, for the exact membrane, some Newton steps.
CONTINUUM_SECONDS = 1.0
#: A DFT drop (two lines and the cap) against the wedge of its solid at the same preset:
#: 5-24 times at the default preset, softness 0-1e4, R = 1e2-1e5 a (studies
#: double_transition and drops_rigid of the default study, 2026-12-21).
DROP_COST_FACTOR = 10.0


def preset_seconds(kind, preset):
    """``[(softness, seconds), ...]`` of the measured cases of ``kind`` at ``preset``."""
    points = {}
    for row in measured_rows():
        if row["kind"] == kind and row["knob"] == "preset" and row["value"] == preset:
            points.setdefault(float(row["softness"]), []).append(float(row["seconds"]))
    return sorted((s, sum(t) / len(t)) for s, t in points.items())


def _interpolate(points, softness):
    """Log-log interpolation in softness, constant outside the measured range."""
    if softness <= points[0][0] or len(points) == 1:
        return points[0][1]
    if softness >= points[-1][0]:
        return points[-1][1]
    (s0, t0), (s1, t1) = next((a, b) for a, b in zip(points, points[1:]) if softness <= b[0])
    w = (math.log(softness) - math.log(s0)) / (math.log(s1) - math.log(s0))
    return math.exp((1 - w) * math.log(t0) + w * math.log(t1))


def expected_seconds(case, preset="default"):
    """``(seconds, basis)``: the expected wall time of ``case`` and where it comes from."""
    if case.model == "analytic":
        return ANALYTIC_SECONDS, "analytic closed form"
    if case.model == "continuum":
        return CONTINUUM_SECONDS, "continuum ridge: three solves of a few hundred nodes" + (
            ", a drop's pull by Brent's method" if case.drop is not None else "")
    preset = ALIASES.get(preset, preset)
    kind = case.kind
    points = preset_seconds(kind, preset)
    basis = f"measured {kind} cases at the {preset} preset (wetsim/data/accuracy_cost.csv)"
    factor, of_drop = ((DROP_COST_FACTOR, f", times {DROP_COST_FACTOR:g} for a drop")
                       if case.drop is not None else (1.0, ""))
    if kind == "rigid":
        return factor * sum(t for _, t in points) / len(points), basis + of_drop
    return (factor * _interpolate(points, case.softness),
            basis + ", interpolated in softness" + of_drop)
