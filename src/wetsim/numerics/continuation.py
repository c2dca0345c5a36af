"""Pseudo-arclength continuation of the coupled problem in log-softness.

The solution branch ``y = (z, lambda)``, ``lambda = log10(softness)``, is
followed from the rigid state at ``CONTINUATION_START`` to the target
softness.  Every step solves the coupled residual ``R(z, lambda) = 0``
(:mod:`wetsim.physics.elastic`) together with one scalar constraint by Newton's
method (Keller's bordered system):

* a natural step fixes ``lambda`` (the first step, and the last one, which
  lands exactly on the target);
* an arclength step fixes the projection of ``y - y_last`` on the secant
  of the last two states, ``(W tau) . (y - y_last) = ds``, so the branch is
  followed through a turning point, where ``dR/dz`` is singular and a step
  at fixed softness has no solution nearby.

The metric ``W`` weighs ``lambda`` by 1 and each geometric unknown (the
interface angles, ``u_z``, and ``u_x`` when it moves the surface) by its
relative change per decade (root mean square), so that ``ds`` is about the
change of ``lambda`` where the displacement grows like the softness, and a
local change of shape (a turning point) still counts.  Turning points
passed on the way are counted (``folds``): there the discrete problem has
several solutions at one softness, and the one reported is the first
reached from the rigid side.  A step of ``ds`` much longer than a fold can
jump over it, so ``folds`` is a lower bound.

:func:`solve_near` solves the same case at another resolution from a solution
already found (the error-estimate solves): Newton at the target softness from
that state, sampled on the new nodes, which lands on the same branch; the
continuation from the rigid state only if that Newton fails.
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from wetsim.numerics.newton import newton

#: First softness of the continuation; first and largest step, smallest step (ds,
#: about decades of softness; the metric makes a fold about 1e-3 long).
CONTINUATION_START = 1e-2
CONTINUATION_STEP = 0.7
CONTINUATION_MIN_STEP = 1e-4
#: Steps after which the continuation gives up (reported as not converged).
MAX_STEPS = 200
#: Newton gives up on a step when the residual has not halved over this many
#: iterations (the step is then halved); an easy step takes at most EASY.
STAGNATION = 8
EASY = 5
#: Largest change of an interface angle per Newton iteration, rad.
ANGLE_STEP_LIMIT = 0.3
#: A natural step lands on the target log-softness to this precision.
TARGET_TOLERANCE = 1e-12
LN10 = math.log(10.0)


@dataclass
class ElasticSolution:
    """State of an elastic problem (:mod:`wetsim.physics.elastic`) and its diagnostics."""

    angles: np.ndarray          # the liquid's unknowns (a wedge's interface angles, rad)
    u: np.ndarray               # (N_s, 2) displacement of the solid nodes, a
    z: np.ndarray               # the state itself (the problem's unknowns)
    residual: float
    iterations: int
    converged: bool
    wall_time: float
    history: list = field(default_factory=list)
    continuation_steps: int = 0     # steps of the continuation in softness
    folds: int = 0                  # turning points of the branch passed on the way
    stop: str = "converged"         # why it stopped (wetsim.cases.status.STATUSES)
    softness_reached: float = 0.0   # last softness of the branch solved on the way
    detail: str = ""                # what ended the branch, in words (interfaces_cross)


@dataclass(frozen=True)
class ContinuationStep:
    """What one step of the continuation did (the argument of a ``progress`` callback)."""

    step: int               # 1 for the first state
    softness: float         # reached by this step (tried, if it failed)
    target: float           # the target softness
    iterations: int         # Newton iterations of the step
    residual: float         # final residual of the step
    accepted: bool          # the step converged and extends the branch
    elapsed: float          # s since the continuation started

    @property
    def fraction(self):
        """How far the branch is from the start to the target, in log-softness (0 to 1)."""
        start = min(math.log10(CONTINUATION_START), math.log10(self.target))
        span = math.log10(self.target) - start
        return 1.0 if span <= 0 else min(1.0, max(0.0, (math.log10(self.softness) - start) / span))

    def line(self):
        """One line of text, e.g. ``step 4: softness 0.2512 of 10, 3 Newton iterations, ...``."""
        verdict = "" if self.accepted else ", failed: step halved"
        return (f"step {self.step}: softness {self.softness:.4g} of {self.target:g}, "
                f"{self.iterations} Newton iterations, residual {self.residual:.2e}, "
                f"{self.elapsed:.1f} s{verdict}")


def softness_derivative(problem, z):
    """``dR/dlambda`` at ``z``: only ``R_S = u / softness - D / softness`` depends on
    softness, ``D / softness = G t`` not at all on a linear layer (docs/theory.md (S6))."""
    derivative = np.zeros_like(z)
    derivative[problem.n_angles:] = -LN10 * problem.split(z)[1].T.ravel() / problem.softness
    derivative[problem.n_angles:] -= LN10 * problem.softness_slope(z)
    return derivative


def corrector(problem, y0, anchor, direction, value, deadline=None):
    """Newton on ``R(z, lambda) = 0`` and ``direction . (y - anchor) = value`` from ``y0``.

    Leaves ``problem.softness`` at the last iterate; returns a
    :class:`ElasticSolution` and the final ``y``.
    """
    start = time.perf_counter()

    def residual(y):
        problem.softness = 10.0 ** y[-1]
        return np.append(problem.residual(y[:-1]), direction @ (y - anchor) - value)

    def jacobian(y):
        problem.softness = 10.0 ** y[-1]
        matrix = np.empty((len(y), len(y)))
        matrix[:-1, :-1] = problem.jacobian(y[:-1])
        matrix[:-1, -1] = softness_derivative(problem, y[:-1])
        matrix[-1] = direction
        return matrix

    tolerance = problem.resolution.tolerance
    y, norm, iterations, history, stop = newton(
        residual, jacobian, y0, tolerance, problem.resolution.max_iterations,
        (problem.n_angles, ANGLE_STEP_LIMIT), reuse=True, stagnation=STAGNATION,
        deadline=deadline)
    problem.softness = 10.0 ** y[-1]
    angles, u = problem.split(y[:-1])
    solution = ElasticSolution(angles, u, y[:-1].copy(), norm, iterations, stop == "converged",
                               time.perf_counter() - start, history, stop=stop)
    return solution, y


def metric(problem, y):
    """Diagonal weights ``W`` of the arclength at state ``y`` (module docstring)."""
    geometric = np.ones(len(y), dtype=bool)
    if not problem.horizontal_displacement:
        geometric[problem.n_angles:problem.n_angles + problem.n_solid] = False  # u_x: an output
    geometric[-1] = False
    weights = np.zeros(len(y))
    weights[geometric] = 1.0 / (LN10 ** 2 * np.count_nonzero(geometric)
                                * (y[geometric] ** 2 + 1.0))
    weights[-1] = 1.0
    return weights


def solve_with_continuation(problem, target_softness, z_start=None, deadline=None,
                            progress=None):
    """Solve at ``target_softness`` by continuation in log-softness from the rigid state.

    Steps double after easy solves (at most ``CONTINUATION_STEP``) and halve
    after a failed one, from the last converged state with a secant
    predictor.  Sets ``problem.softness``; returns the solution with
    ``continuation_steps``, ``folds`` and ``softness_reached``, flagged
    converged only when it solves the target softness (never raised).
    Otherwise ``stop`` says why: the first state's Newton stop,
    ``time_limit`` (past ``deadline``, a ``time.perf_counter()`` value),
    ``continuation_stalled`` (the step fell below ``CONTINUATION_MIN_STEP``
    or ``MAX_STEPS`` were taken), or ``interfaces_cross``: a state of the
    branch has no meaning (``problem.overlap(z)``, said in ``detail``), and the
    branch ends at the state before it.  ``progress``, if given, is called with a
    :class:`ContinuationStep` after every step.
    """
    start = time.perf_counter()
    log_target = math.log10(target_softness)
    log_s = min(math.log10(CONTINUATION_START), log_target)
    z0 = problem.rigid_start() if z_start is None else z_start
    anchor = np.append(z0, log_s)
    natural = np.zeros(len(anchor))
    natural[-1] = 1.0
    solution, y = corrector(problem, anchor, anchor, natural, 0.0, deadline)
    branch = [y] if solution.converged else []   # the last two converged states (z, lambda)
    steps, folds, ds = 1, 0, CONTINUATION_STEP
    stop, detail = solution.stop, ""

    def report(y):
        if progress is not None:
            progress(ContinuationStep(steps, 10.0 ** y[-1], target_softness,
                                      solution.iterations, solution.residual,
                                      solution.converged, time.perf_counter() - start))

    report(y)

    def reached(y):
        return y[-1] >= log_target - TARGET_TOLERANCE

    while branch and not reached(branch[-1]):
        if steps >= MAX_STEPS or ds < CONTINUATION_MIN_STEP:
            stop = "continuation_stalled"
            break
        if deadline is not None and time.perf_counter() > deadline:
            stop = "time_limit"
            break
        steps += 1
        last = branch[-1]
        if len(branch) == 1:
            tangent = natural
        else:
            weights = metric(problem, last)
            secant = last - branch[0]
            tangent = secant / math.sqrt(secant @ (weights * secant))
        advance = ds * tangent[-1]
        if len(branch) == 1 or last[-1] + advance >= log_target:
            advance = min(advance, log_target - last[-1])
            solution, new = corrector(problem, last + tangent * advance / tangent[-1], last,
                                      natural, advance, deadline)
        else:
            solution, new = corrector(problem, last + ds * tangent, last, weights * tangent, ds,
                                      deadline)
        report(new)
        if not solution.converged:
            ds *= 0.5
            continue
        overlap = problem.overlap(new[:-1])
        if overlap:
            stop = "interfaces_cross"
            detail = f"at softness {10.0 ** new[-1]:.4g} {overlap}"
            break
        if len(branch) == 2 and (new[-1] - last[-1]) * (last[-1] - branch[0][-1]) < 0.0:
            folds += 1
        branch = [last, new]
        if solution.iterations <= EASY:
            ds = min(2.0 * ds, CONTINUATION_STEP)
    solution.converged = bool(branch and solution.converged and reached(branch[-1]))
    if solution.converged:
        problem.softness = target_softness
    solution.stop = "converged" if solution.converged else stop
    solution.detail = detail
    solution.softness_reached = 10.0 ** branch[-1][-1] if branch else 0.0
    solution.wall_time = time.perf_counter() - start
    solution.continuation_steps = steps
    solution.folds = folds
    return solution


def solve_near(problem, target_softness, other, z_other, deadline=None, progress=None,
               fallback=True):
    """Solve at ``target_softness`` from the solution ``z_other`` of ``other``, the same
    case at another resolution (:meth:`wetsim.physics.elastic.ElasticProblem.sampled`).

    One natural step at the target softness from the sampled state; if its
    Newton does not converge, :func:`solve_with_continuation` from the rigid
    state (unless ``fallback`` is False: then that Newton's solution, not converged).
    Returns the solution as :func:`solve_with_continuation` does (one
    continuation step when the first Newton converged; ``interfaces_cross`` when
    that state has no meaning).
    """
    start = time.perf_counter()
    problem.softness = target_softness
    y = np.append(problem.sampled(other, z_other), math.log10(target_softness))
    natural = np.zeros(len(y))
    natural[-1] = 1.0
    solution, y = corrector(problem, y, y, natural, 0.0, deadline)
    if progress is not None:
        progress(ContinuationStep(1, target_softness, target_softness, solution.iterations,
                                  solution.residual, solution.converged,
                                  time.perf_counter() - start))
    if not solution.converged and fallback:
        return solve_with_continuation(problem, target_softness, deadline=deadline,
                                       progress=progress)
    if not solution.converged:
        solution.continuation_steps = 1
        return solution
    overlap = problem.overlap(y[:-1])
    if overlap:                     # the one state found has no meaning: none reached
        solution.converged, solution.stop = False, "interfaces_cross"
        solution.detail = f"at softness {target_softness:.4g} {overlap}"
    problem.softness = target_softness
    solution.softness_reached = 0.0 if overlap else target_softness
    solution.continuation_steps = 1
    solution.wall_time = time.perf_counter() - start
    return solution
