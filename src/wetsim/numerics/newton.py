"""Damped Newton iteration shared by the DFT solvers."""

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import lu_factor, lu_solve


@dataclass
class BroydenInverse:
    """An approximate inverse Jacobian: LU factors of a Jacobian ``J_0`` with Broyden's
    ("good") rank-one updates.

    After a step ``s`` that changed the residual by ``y`` the inverse ``H`` becomes
    ``H + (s - H y)(H^T s)^T / (s . H y)``, the least change of the Jacobian that maps
    ``s`` to ``y`` (Broyden 1965; Kelley 1995, section 7.3).  ``H`` is kept as
    ``H_0 + sum_k p_k b_k^T`` with ``H_0 = J_0^-1`` in LU form, so applying it or its
    transpose costs one triangular solve and two dot products per update.
    """

    factors: tuple
    updates: list = field(default_factory=list)     # pairs (p_k, b_k)

    def apply(self, v):
        out = lu_solve(self.factors, v, check_finite=False)
        for p, b in self.updates:
            out += p * (b @ v)
        return out

    def apply_transposed(self, v):
        out = lu_solve(self.factors, v, trans=1, check_finite=False)
        for p, b in self.updates:
            out += b * (p @ v)
        return out

    def update(self, s, y):
        """Take the step ``s`` and its change of residual ``y`` into account."""
        h_y = self.apply(y)
        denominator = s @ h_y
        if denominator != 0.0 and np.isfinite(denominator):
            self.updates.append(((s - h_y) / denominator, self.apply_transposed(s)))


def newton(residual, jacobian, z0, tolerance, max_iterations, step_limit, reuse=False,
           stagnation=None, deadline=None):
    """Solve ``residual(z) = 0`` from ``z0``; never raises on non-convergence.

    * Backtracking on the 2-norm of the residual (halving to 1/1000).
    * ``step_limit = (n, largest)``: the first ``n`` unknowns (angles, rad)
      move by at most ``largest`` per step.
    * ``reuse``: keep the LU factors of a Jacobian, improved by Broyden's
      updates after every step (:class:`BroydenInverse`), while they reduce
      the residual at least fourfold per step, then refresh them.
    * ``stagnation``: give up when the max-norm has not halved over that
      many iterations.
    * ``deadline``: a ``time.perf_counter()`` value after which it stops.

    A non-finite Jacobian or step stops the iteration (not converged); a
    non-finite trial residual is backtracked.  Returns ``(z, max |residual|,
    iterations, history of max |residual|, stop)``, z always the last finite
    state and ``stop`` one of :data:`wetsim.cases.status.NEWTON_STOPS`.
    """
    z = np.array(z0, dtype=float)
    r = residual(z)
    norm = np.max(np.abs(r))
    history = [norm]
    iterations = 0
    inverse = None                       # BroydenInverse of the last Jacobian
    n_limited, largest = step_limit
    stop = None                          # why the iteration ended, once it has
    while norm > tolerance and stop is None:
        if iterations >= max_iterations:
            stop = "max_iterations"
            break
        if deadline is not None and time.perf_counter() > deadline:
            stop = "time_limit"
            break
        iterations += 1
        fresh = inverse is None
        if fresh:
            matrix = jacobian(z)
            if not np.all(np.isfinite(matrix)):
                stop = "non_finite"      # reported as not converged, never as a result
                break
            inverse = BroydenInverse(lu_factor(matrix, check_finite=False))
        step = -inverse.apply(r)
        if not np.all(np.isfinite(step)):
            stop = "singular_jacobian"
            break
        biggest = np.max(np.abs(step[:n_limited]))
        if biggest > largest:
            step *= largest / biggest
        length = 1.0
        merit = np.linalg.norm(r)
        while True:
            trial = z + length * step
            trial_r = residual(trial)
            trial_merit = np.linalg.norm(trial_r)
            if not np.isfinite(trial_merit):
                trial_merit = np.inf     # an invalid shape: backtrack
            if trial_merit < (1 - 1e-4 * length) * merit or length < 1e-3:
                break
            length *= 0.5
        if not np.isfinite(trial_merit):
            stop = "non_finite"          # no finite state along the step: keep z
            break
        if not reuse:
            inverse = None
        elif not fresh and trial_merit > 0.25 * merit:
            inverse = None           # a stale Jacobian: refresh it and retry from z
            continue
        else:
            inverse.update(trial - z, trial_r - r)
        z, r = trial, trial_r
        norm = np.max(np.abs(r))
        history.append(norm)
        if stagnation and len(history) > stagnation and (
                norm > 0.5 * min(history[-stagnation - 1:-1])):
            stop = "stagnation" if norm > tolerance else None
            break
    if stop is None:
        stop = "converged" if norm <= tolerance else "non_finite"   # a NaN residual
    return z, float(norm), iterations, history, stop
