"""What accuracy costs in time: the convergence ladders of the accuracy-cost study.

Each representative case is solved on a ladder of values of one resolution
knob, the others at the ``default`` preset (:func:`wetsim.studies.grid.expand_convergence`).
Along a ladder the knob's small parameter ``h`` (:func:`ladder_step`)
shrinks by a constant ratio ``r``; the knob's reference is extrapolated
from the two finest rungs (Richardson, with the order observed on the
three finest, or 2 on a two-rung ladder; the finest rung where the last two
changes differ in sign, :func:`extrapolate`):

    f_ref = f_n + (f_n - f_{n-1}) / (r^p - 1).

``refinement`` moves the four :data:`SPACING_KNOBS` at once, whose errors do not add;
the errors of :data:`OTHER_KNOBS` add to it to first order (docs/theory.md (M6)).  The
rungs that no other beats in both time and error
are the Pareto front (:func:`pareto_front`).  The table of the rungs against
their reference, the presets the ladders propose and the figure are the
output ``wetsim.outputs.accuracy_cost``.
"""

import math

import numpy as np

#: Knobs that set the node spacings; refinement moves them together, and their errors do
#: not add (the solid's spacing near the line depends on two of them, docs/theory.md (M6)).
SPACING_KNOBS = ("spacing_at_line", "growth_ratio", "solid_growth_ratio", "solid_spacing_at_line")
OTHER_KNOBS = ("extent", "dft_extent", "tolerance")
#: Bounds of the observed order of a ladder (noise at round-off gives any number).
ORDER_RANGE = (0.5, 4.0)


def ladder_step(knob, value):
    """The small parameter of a ladder: the spacing, ratio - 1, 1/extent, the tolerance,
    1/refinement factor."""
    if knob in ("growth_ratio", "solid_growth_ratio"):
        return value - 1.0
    if knob in ("extent", "dft_extent", "refinement"):
        return 1.0 / value
    return value


def extrapolate(steps, values):
    """Reference value of a ladder (steps shrinking by a constant ratio), and the order used.

    A ladder whose last two changes differ in sign is not in its asymptotic range (the
    knob's error is below what else moves the result, e.g. where the nodes are re-placed
    along the surface): its finest rung is the reference, with no order (NaN)."""
    order = np.argsort(steps)[::-1]
    h = np.asarray(steps, float)[order]
    f = np.asarray(values, float)[order]
    ratio = h[-2] / h[-1]
    p = 2.0
    if len(f) >= 3 and f[-1] != f[-2] and f[-2] != f[-3]:
        if (f[-1] - f[-2]) * (f[-2] - f[-3]) < 0.0:
            return f[-1], math.nan
        p = math.log(abs(f[-3] - f[-2]) / abs(f[-2] - f[-1])) / math.log(ratio)
        p = min(max(p, ORDER_RANGE[0]), ORDER_RANGE[1])
    return f[-1] + (f[-1] - f[-2]) / (ratio ** p - 1.0), p


def case_reference(knob_references, default):
    """A case's reference value of one quantity, docs/theory.md (M6): the extrapolation of
    ``refinement`` corrected by each of :data:`OTHER_KNOBS` (``f_ref,k - f_default``);
    without a refinement ladder, the corrections of the :data:`SPACING_KNOBS` summed
    instead.  ``knob_references``: knob -> its ladder's reference (:func:`extrapolate`);
    ``default``: the value at the ``default`` preset."""
    spacing = (["refinement"] if "refinement" in knob_references
               else [k for k in SPACING_KNOBS if k in knob_references])
    return default + sum(knob_references[k] - default
                         for k in spacing + [k for k in OTHER_KNOBS if k in knob_references])


def pareto_front(seconds, errors):
    """Mask of the points that no other point beats in both time and error."""
    seconds, errors = np.asarray(seconds, float), np.asarray(errors, float)
    front = np.zeros(len(seconds), bool)
    for i in range(len(seconds)):
        better = (seconds <= seconds[i]) & (errors <= errors[i]) & (
            (seconds < seconds[i]) | (errors < errors[i]))
        front[i] = np.isfinite(errors[i]) and not better.any()
    return front
