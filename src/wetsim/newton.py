"""Damped Newton iteration shared by the DFT solvers."""

import numpy as np
from scipy.linalg import lu_factor, lu_solve


def newton(residual, jacobian, z0, tolerance, max_iterations, step_limit, reuse=False,
           stagnation=None):
    """Solve ``residual(z) = 0`` from ``z0``; never raises on non-convergence.

    * Backtracking on the 2-norm of the residual (halving to 1/1000).
    * ``step_limit = (n, largest)``: the first ``n`` unknowns (angles, rad)
      move by at most ``largest`` per step.
    * ``reuse``: keep the LU factors of a Jacobian (chord steps) while they
      reduce the residual at least fourfold per step, then refresh them.
    * ``stagnation``: give up when the max-norm has not halved over that
      many iterations.

    A non-finite Jacobian or step stops the iteration (not converged); a
    non-finite trial residual is backtracked.  Returns ``(z, max |residual|,
    iterations, history of max |residual|)``, z always the last finite state.
    """
    z = np.array(z0, dtype=float)
    r = residual(z)
    norm = np.max(np.abs(r))
    history = [norm]
    iterations = 0
    factors = None
    n_limited, largest = step_limit
    while norm > tolerance and iterations < max_iterations:
        iterations += 1
        fresh = factors is None
        if fresh:
            matrix = jacobian(z)
            if not np.all(np.isfinite(matrix)):
                break                    # reported as not converged, never as a result
            factors = lu_factor(matrix, check_finite=False)
        step = lu_solve(factors, -r, check_finite=False)
        if not np.all(np.isfinite(step)):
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
            break                        # no finite state along the step: keep z
        if not reuse:
            factors = None
        elif not fresh and trial_merit > 0.25 * merit:
            factors = None           # a stale Jacobian: refresh it and retry from z
            continue
        z, r = trial, trial_r
        norm = np.max(np.abs(r))
        history.append(norm)
        if stagnation and len(history) > stagnation and (
                norm > 0.5 * min(history[-stagnation - 1:-1])):
            break
    return z, float(norm), iterations, history
