"""The ridge's tip (docs/theory.md section 7.2.1): the solid turns by pi - theta_S over a
length of about a / softness (M3c), which the solid's nodes graded towards the line (M3a)
resolve, so that the angles converge as the tip's spacing shrinks."""

from dataclasses import replace

import numpy as np
import pytest

from wetsim.cases.resolution import PRESETS
from wetsim.numerics.continuation import solve_near, solve_with_continuation
from wetsim.physics.elastic import ElasticProblem, contact_angles

#: A small wedge: the tip is local, so a thin layer and a short interface do.
SMALL = replace(PRESETS["default"], extent=100.0, tolerance=1e-10)
H_OVER_A = 30.0
#: 0.05: no grading (delta_t = delta_0); then a ladder of tip spacings in steps of 4, all
#: above a tenth of the tip at softness 1000 (1e-4 a, where (M3a) would stop them).
TIP_SPACINGS = (0.05, 4e-3, 1e-3, 2.5e-4)


@pytest.fixture(scope="module")
def solves():
    """``{(softness, tip spacing): (problem, solution)}`` of normal transmission, each
    spacing's solve started from the previous one's solution (``solve_near``)."""
    out = {}
    for softness, spacings in ((1000.0, TIP_SPACINGS), (100.0, TIP_SPACINGS[-1:])):
        previous = None
        for spacing in spacings:
            resolution = replace(SMALL, solid_spacing_at_line=spacing)
            problem = ElasticProblem.wedge(0.96, 1.0, softness, H_OVER_A, resolution)
            if previous is None:
                solution = solve_with_continuation(problem, softness)
            else:
                other, z = previous
                solution = solve_near(problem, softness, other, z)
            assert solution.converged
            out[softness, spacing] = problem, solution
            previous = problem, solution.z
    return out


def half_turn_length(problem, solution):
    """The chord length from the line at which theta_S has turned half-way from pi to its
    value at a (interpolated in log ell)."""
    ells = np.logspace(-4.5, 0.0, 46)
    theta_S = np.array([contact_angles(problem, solution, ell)[1] for ell in ells])
    half = 0.5 * (np.pi + theta_S[-1])
    i = int(np.argmax(theta_S < half))
    assert i > 0, "the chords turn half-way below the shortest chord"
    return float(np.exp(np.interp(half, theta_S[[i, i - 1]], np.log(ells[[i, i - 1]]))))


def test_the_tip_turns_over_a_length_that_scales_as_a_over_softness(solves):
    """(M3c): ten times the softness, a tenth of the turn's length; a / softness in size
    (at softness 100 the tip's spacing is a tenth of a / softness, (M3a))."""
    lengths = {s: half_turn_length(*solves[s, TIP_SPACINGS[-1]]) for s in (100.0, 1000.0)}
    assert 0.3 < lengths[100.0] * 100.0 < 3.0
    assert lengths[100.0] / lengths[1000.0] == pytest.approx(10.0, rel=0.25)


def test_the_angles_converge_as_the_tip_spacing_shrinks(solves):
    """theta_L, theta_S at a and the ridge height converge at order >= 1 in the tip's
    spacing (steps of 4); without the grading theta_L is off by more than the default
    preset's target (1e-3 rad) at softness 1000."""
    values = np.array([[*contact_angles(problem, solution, 1.0)[:2],
                        solution.u[problem.c, 1]]
                       for problem, solution in (solves[1000.0, d] for d in TIP_SPACINGS)])
    steps = np.abs(np.diff(values[1:], axis=0))          # the graded spacings
    orders = np.log(steps[:-1] / steps[1:]) / np.log(4.0)
    assert (orders >= 1.0).all(), orders
    assert abs(values[0, 0] - values[-1, 0]) > 1e-3
