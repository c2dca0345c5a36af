"""Pseudo-arclength continuation through turning points, on a branch known in closed form."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.optimize import brentq

from wetsim.numerics.continuation import solve_with_continuation


def load(u):
    """A response that stiffens between u = 1 and 30: softness(u) = u / load(u) is S-shaped."""
    return 1.0 + 900.0 * u ** 2 / (900.0 + u ** 2)


def load_slope(u):
    return 1.62e6 * u / (900.0 + u ** 2) ** 2


class FoldingProblem:
    """The coupled problem's form, ``R = (angle - 1, u_x / s, u_z / s - load(u_z))``.

    Its branch ``softness = u_z / load(u_z)`` rises to 0.5 at u_z = 1, falls to
    0.066 near u_z = 40 and rises again: two turning points.
    """

    n_angles, n_solid, c = 1, 1, 0
    horizontal_displacement = False
    resolution = SimpleNamespace(tolerance=1e-12, max_iterations=60)

    def __init__(self):
        self.softness = 1.0

    def split(self, z):
        return z[:1], z[1:].reshape(2, 1).T

    def join(self, angles, u):
        return np.concatenate([angles, u.T.ravel()])

    def rigid_start(self):
        return np.array([1.0, 0.0, 0.0])

    def overlap(self, z):
        return None

    def residual(self, z):
        return np.array([z[0] - 1.0, z[1] / self.softness, z[2] / self.softness - load(z[2])])

    def jacobian(self, z):
        return np.diag([1.0, 1.0 / self.softness, 1.0 / self.softness - load_slope(z[2])])

    def softness_slope(self, z):
        """``load`` does not depend on the softness (a linear layer's ``G t`` neither)."""
        return 0.0


def branch_root(softness, low, high):
    return brentq(lambda u: u - softness * load(u), low, high, xtol=1e-14)


def test_folding_branch_has_two_turning_points():
    u = np.linspace(0.0, 1000.0, 100001)
    softness = u / load(u)
    turning = np.flatnonzero(np.diff(np.sign(np.diff(softness))))
    assert len(turning) == 2
    assert softness[turning[0]] > 0.2 > softness[turning[1]]


def test_continuation_follows_the_branch_through_both_turning_points():
    problem = FoldingProblem()
    solution = solve_with_continuation(problem, 1.0)
    assert solution.converged is True and solution.residual < 1e-12
    assert solution.folds == 2
    assert problem.softness == 1.0
    assert solution.u[0, 1] == pytest.approx(branch_root(1.0, 100.0, 2000.0), abs=1e-10)


def test_inside_the_hysteresis_the_branch_from_the_rigid_side_is_reported():
    problem = FoldingProblem()
    solution = solve_with_continuation(problem, 0.2)
    assert solution.converged and solution.folds == 0
    assert solution.u[0, 1] == pytest.approx(branch_root(0.2, 0.0, 1.0), abs=1e-10)
