"""Solve one case with the model and the effects that its scene asks for.

Every solver returns a :class:`CaseResult`: the measured angles and forces,
and the numbers that say how far to trust them (converged, residual,
iterations, resolution, wall time).  A case that did not converge is
returned, flagged, never dropped or raised away, so that its file says so:
``status`` names why (:data:`wetsim.cases.status.STATUSES`), ``reason`` says it in words, and
its results are NaN (never a value that looks solved).  A case that leaves
linear elasticity (largest |du/dx| above 1) carries a ``warning``.
"""

import functools
import math
import time
import traceback
from dataclasses import dataclass, field, replace

import numpy as np
from threadpoolctl import ThreadpoolController

from wetsim.cases.case import Case
from wetsim.cases.resolution import DFT_EXTENT_RANGE, DFT_MAX_SPACING
from wetsim.cases.status import LINEAR_ELASTICITY_LIMIT, NEO_HOOKEAN_STRETCH_LIMIT, STATUSES
from wetsim.cases.validation import ParameterError
from wetsim.kernels.layer import node_weights
from wetsim.numerics import geometry
from wetsim.numerics.continuation import (
    CONTINUATION_START,
    solve_near,
    solve_with_continuation,
)
from wetsim.physics import continuum, corner, elastic_drop, wedge
from wetsim.physics.drop import DropProblem
from wetsim.physics.elastic import ElasticProblem, contact_angles
from wetsim.physics.interface import SolidShape
from wetsim.physics.lens import LensProblem
from wetsim.physics.rigid_wedge import RigidWedgeProblem
from wetsim.physics.stress import surface_force

#: The order of the Richardson estimate (docs/theory.md (M4)): the order observed from the
#: solves at spacings h, 2h and 4h, kept in [MIN_ORDER, DFT_ORDER].  DFT_ORDER is the
#: asymptotic order of the angles (second-order quadrature of smooth potentials), so the
#: estimate is never below the classical order-2 one; MIN_ORDER is the least order the
#: accuracy-cost ladders observe over three refinements, so an observed order below it
#: says the 4h solve is pre-asymptotic, not that the angles converge that slowly.
DFT_ORDER = 2.0
MIN_ORDER = 1.0
#: docs/theory.md (M4b): the order in 1/dft_extent at which the DFT region's truncation
#: error falls, for the error estimate of an elastic case.  The dft_extent ladders of the
#: accuracy-cost study observe 1.1-5 between 3, 6 and 12 a (mostly 2-3.9); 2 makes the
#: estimate of the truncation no smaller than with a higher order.
TRUNCATION_ORDER = 2.0
#: docs/theory.md (M3e): a coupled case's solid nodes are re-placed along its solved surface
#: until its segments there are within a factor 1 + FOLLOWS of the rule's spacing, at most
#: MAX_REGRIDS times.
FOLLOWS = 0.1
MAX_REGRIDS = 3
#: The continuations of a coupled case: the solve, and the error-estimate solves.
SOLVES = ("solve", "error estimate at 2h", "error estimate at 4h",
          "error estimate at 2h, other dft_extent")
#: docs/theory.md (N6): the continuation from the rigid state runs at the first of these
#: multiples of the case's spacing that still resolves the cut-off (:func:`_continued`).
PREDICTOR_FACTORS = (4, 2)
#: BLAS threads of a solve.  Its LU factorisations are of a few hundred unknowns, where
#: OpenBLAS threads cost more than they gain and compete with numba's threads: the LU of
#: the 751 unknowns of a coupled case took 204 ms on OpenBLAS's two threads against 11 ms
#: on one (benchmarks/profile_coupled.py, 2026-12-15, loaded host).  The pipeline's jobs
#: get one BLAS thread from Snakemake already; this holds for every caller.
BLAS_THREADS = 1
#: The angles at the corner scale of an elastic DFT case (docs/theory.md section 4.4) are
#: measured on the faces' chords between arclengths CORNER_DISTANCE/2 and CORNER_DISTANCE
#: (a): beyond the vectorial model's nose, whose faces reach their corner tilts within
#: 0.5-1.2 a (a chord from the line would keep 0.03 rad of it at 10 a), and well inside
#: the elastic length Gamma/E of the soft cases (at softness 1e4 the elastic load within
#: 10 a is 0.002 gamma, and the corner balance (C4)-(C5) gives theta_S to 1e-3 rad).
CORNER_DISTANCE = 10.0
#: docs/theory.md section 4.7: a coupled wedge's ridge is compared with the continuum
#: ridge beyond these distances from the line (a): inside the DFT's exact near field
#: (NEAR_FIELD_EXTENT, 50 a, where its stress differs from the continuum's by
#: construction) and from its edge on.
MISMATCH_DISTANCES = (10.0, 50.0)
#: The angles at the corner scale, in the order of :func:`wetsim.physics.elastic.contact_angles`.
CORNER_ANGLES = ("theta_L_at_corner", "theta_S_at_corner", "theta_SL_at_corner",
                 "theta_SV_at_corner")
#: Results of a case that are NaN unless it converged (diagnostics stay).
DIAGNOSTIC_VALUES = {"measure_distance", "corner_distance", "n_nodes", "spacing_at_line",
                     "growth_ratio", "extent", "tolerance", "continuation_steps",
                     "continuation_folds", "softness_reached", "solid_regrids",
                     "closure_k"}


@dataclass
class CaseResult:
    """Outcome of one case.  ``values`` maps variable names of :mod:`wetsim.io.netcdf` to floats."""

    case: Case
    values: dict
    converged: bool
    residual: float
    iterations: int
    wall_time: float
    resolution: str
    profiles: dict = field(default_factory=dict)
    status: str = "converged"       # one of wetsim.cases.status.STATUSES
    reason: str = ""                # why it did not converge, in words
    warning: str = ""               # e.g. outside linear elasticity

    def __post_init__(self):
        """A result that did not converge claims no value: its results become NaN."""
        assert self.status in STATUSES and (self.status == "converged") == self.converged
        if not self.converged:
            self.values = {name: (value if name in DIAGNOSTIC_VALUES else math.nan)
                           for name, value in self.values.items()}
            self.profiles = {}

    def summary(self):
        """One line for a job's log: the case, how it ended, and why."""
        return (f"{self.case.case_id()}: status={self.status} residual={self.residual:.3g} "
                f"iterations={self.iterations} wall_time={self.wall_time:.3g} s {self.reason}")


def solve_analytic(case):
    """Analytic wedge model: eq. 3 on a rigid wedge, eqs. 3-8 closed by eq. 4 on an elastic
    solid."""
    start = time.perf_counter()
    if case.substrate.kind == "liquid":
        theta_L, theta_S = wedge.neumann_angles(case.theta_Y, case.gamma_SV)
        values = {"theta_L": theta_L, "theta_S": theta_S, "theta_SL": math.pi - theta_S,
                  "theta_SV": 0.0}
        residual, iterations = 0.0, 0
        resolution = "analytic: Neumann's triangle in closed form (W11), the dry face level"
    elif case.substrate.kind == "rigid":
        theta_S = case.substrate.theta_S
        theta_L = float(wedge.liquid_angle(theta_S, case.theta_Y))
        f_t, f_n = wedge.liquid_on_solid_force(theta_L, theta_S, case.theta_Y)
        tilt = 0.5 * (math.pi - theta_S)
        values = {"theta_L": theta_L, "theta_S": theta_S, "theta_SL": tilt, "theta_SV": tilt,
                  "f_t": float(f_t), "f_n": float(f_n)}
        residual, iterations = 0.0, 0
        resolution = "analytic: eq. 3 in closed form"
    else:
        angles = wedge.solve(case.theta_Y, case.gamma_SV, case.softness,
                             case.transmission, case.closure_k)
        values = angles.as_dict()
        residual, iterations = angles.residual, angles.iterations
        resolution = (f"analytic: closure eq. 4 by Brent's method, "
                      f"relative tolerance {wedge.CLOSURE_RTOL:.1e} on (pi - theta_S)/2")
    values["closure_k"] = case.closure_k
    return CaseResult(case, values, converged=True, residual=residual, iterations=iterations,
                      wall_time=time.perf_counter() - start, resolution=resolution)


def continuum_pull_angle(case):
    """The angle of the liquid's pull to the undeformed surface for a continuum case
    (docs/theory.md (R2)): Young's angle; the corner's soft limit (Neumann's triangle
    turned as (C5) with normal transmission, (C4)-(C5) with vectorial) or eqs. 3-8 closed by
    eq. 4, each as its liquid angle less the wet face's tilt; or the given value.  None for
    ``tip``: the pull the ridge's own tip balances (R7), solved with the ridge."""
    source = case.line_force.liquid_angle
    if source == "young":
        return case.theta_Y
    if source == "tip":
        return None
    if source == "neumann":
        limit = (corner.normal_soft_limit if case.transmission == "normal"
                 else corner.vectorial_soft_limit)
        theta_L, _, theta_SL, _ = limit(case.theta_Y, case.gamma_SV)
        return theta_L - theta_SL
    if source == "wedge":
        angles = wedge.solve(case.theta_Y, case.gamma_SV, case.softness, case.transmission,
                             case.closure_k)
        return angles.theta_L - angles.theta_SL
    return source


def _continuum_solution(case, resolution):
    """``(ridge, pull, drop)`` of ``case`` at ``resolution``: the continuum ridge
    (:func:`wetsim.physics.continuum.solve_ridge`) of the faces' tensions of the case's
    transmission (T8) and its membrane, pulled at :func:`continuum_pull_angle` or at the
    tip's balance (R7); a drop's (:func:`wetsim.physics.continuum.solve_drop`, its ridge
    and apparent angle), else ``drop`` None."""
    gamma_wet, gamma_dry = corner.effective_tensions(case.theta_Y, case.gamma_SV,
                                                     case.transmission)
    tension, exact = max(gamma_wet, gamma_dry), case.membrane == "exact"
    if case.drop is not None:
        x, c = continuum.drop_nodes(resolution, case.softness, case.h_over_a, tension,
                                    case.half_width)
        drop = continuum.solve_drop(case.softness, case.h_over_a, gamma_wet, gamma_dry,
                                    case.theta_Y, case.half_width, x, c,
                                    case.measure_distance, exact)
        return drop.ridge, drop.theta, drop
    x, c = continuum.ridge_nodes(resolution, case.softness, case.h_over_a, tension)
    matrix = continuum.layer_matrix(x, case.h_over_a)

    def ridge_of(pull):
        return continuum.solve_ridge(case.softness, case.h_over_a, gamma_wet, gamma_dry,
                                     continuum.bulk_force(pull, gamma_wet, gamma_dry), x, c,
                                     spread=case.line_force.spread, matrix=matrix,
                                     exact=exact)

    pull = continuum_pull_angle(case)
    if pull is None:
        pull, ridge = continuum.balanced_pull(ridge_of, case.theta_Y, case.measure_distance)
        return ridge, pull, None
    return ridge_of(pull), pull, None


#: A continuum case's measured values: those of a ridge, and a drop's apparent angle.
CONTINUUM_VALUES = ("theta_L", "theta_S", "theta_SL", "theta_SV", "ridge_height")
CONTINUUM_DROP_VALUES = ("theta_macro", "laplace_pressure", "dimple_depth")


def _continuum_values(solution, ell):
    """The measured values of a continuum solution ``(ridge, pull, drop)``: the faces' tilts
    on chords of length ``ell`` from the tip, the pull's angle against the wet chord, the
    tip's height, and a drop's apparent angle, pressure and dimple."""
    ridge, pull, drop = solution
    theta_SL, theta_SV = ridge.tip(ell)
    values = dict(zip(CONTINUUM_VALUES, (pull + theta_SL, math.pi - theta_SL - theta_SV,
                                         theta_SL, theta_SV, ridge.height)))
    if drop is not None:
        values.update(theta_macro=drop.theta, laplace_pressure=drop.laplace_pressure,
                      dimple_depth=drop.dimple_depth)
    return values


def solve_continuum(case):
    """The continuum ridge (docs/theory.md section 4.7) or drop (R8): the membrane of the
    faces' tensions on the layer, pulled at the line(s); Richardson errors from the
    solutions at 2 and 4 times the spacing (:func:`_richardson_error`).  An exact membrane
    whose Newton stops short, at the case's resolution or at an estimate's, fails the case
    with Newton's status."""
    start = time.perf_counter()
    names = CONTINUUM_VALUES + (CONTINUUM_DROP_VALUES if case.drop is not None else ())
    coarser = _coarser(case.resolution)
    try:
        solution = _continuum_solution(case, case.resolution)
        estimates = [_continuum_values(_continuum_solution(case, resolution),
                                       case.measure_distance) if resolution
                     else dict.fromkeys(names, math.nan)
                     for resolution in (case.resolution.refined(0.5), coarser)]
    except continuum.MembraneNotConverged as failure:
        return CaseResult(case, dict.fromkeys(names, math.nan), converged=False,
                          residual=failure.residual, iterations=failure.iterations,
                          wall_time=time.perf_counter() - start,
                          resolution=f"continuum ridge, {case.membrane} membrane",
                          status=failure.status, reason=str(failure))
    ridge, pull, drop = solution
    values = _continuum_values(solution, case.measure_distance)
    coarse, coarsest = estimates
    estimated = ("theta_L", "theta_S", "ridge_height") + (("theta_macro",) if drop else ())
    errors = {name: _richardson_error(values[name], coarse[name], coarsest[name])
              for name in estimated}
    values.update({f"{name}_error": error for name, (error, _) in errors.items()},
                  theta_L_order=errors["theta_L"][1])
    f_z = ridge.force[1] if drop is None else drop.vertical_force()
    slopes = np.abs(np.gradient(ridge.u_z, ridge.x))
    gradient = float(max(slopes.max(), np.abs(np.gradient(ridge.u_x, ridge.x)).max()))
    values.update(pull_angle=pull, f_x=ridge.force[0], f_z=f_z,
                  elastocapillary_length=continuum.elastocapillary_length(
                      case.softness, max(ridge.membrane.gamma_wet, ridge.membrane.gamma_dry)),
                  max_displacement_gradient=gradient, measure_distance=case.measure_distance)
    warning = ""
    if gradient > LINEAR_ELASTICITY_LIMIT:
        warning = (f"outside linear elasticity: largest |du/dx| = {gradient:.3g} > "
                   f"{LINEAR_ELASTICITY_LIMIT:g} on the surface"
                   + (" (the linear membrane also takes its slopes small)"
                      if case.membrane == "linear" else ""))
    solve = ("one linear solve" if case.membrane == "linear" else
             f"exact membrane, Newton from the linear ridge in {ridge.iterations} iterations")
    if case.line_force.liquid_angle == "tip":
        solve += f"; the pull {pull:.6g} rad from the tip's balance (R7), Brent's method"
    lines = "two lines, 2R apart" if drop is not None else "the line"
    describe = (f"continuum {'drop' if drop is not None else 'ridge'}: {len(ridge.x)} "
                f"surface nodes out to {ridge.x[-1]:.4g} a, spacing "
                f"{case.resolution.spacing_at_line:g} a at {lines}, ratio "
                f"{case.resolution.solid_growth_ratio:g}; {solve}")
    profiles = {"x_solid": ("solid", ridge.x), "u_x": ("solid", ridge.u_x),
                "u_z": ("solid", ridge.u_z)}
    return CaseResult(case, values, converged=True, residual=ridge.residual,
                      iterations=max(ridge.iterations, 1),
                      wall_time=time.perf_counter() - start, resolution=describe,
                      profiles=profiles, warning=warning)


def _rigid_interface(case, resolution, deadline, near=None):
    """``(problem, solution)``: Newton from a straight interface at eq. 3's angle, or, given
    ``near = (problem, solution)`` at another resolution, from that solution resampled."""
    solid = SolidShape.wedge(case.substrate_angle)
    problem = RigidWedgeProblem(case.theta_Y, solid, resolution)
    if near is None:
        start = problem.straight(float(wedge.liquid_angle(case.substrate_angle, case.theta_Y)))
    else:
        start = problem.free.sampled(near[1].angles, near[0].free)
    return problem, problem.solve(start, deadline)


def _richardson_error(value, coarse_value, coarser_value):
    """``(error, order)``: discretisation error of ``value`` from solves at 2 and 4 times the
    spacing (docs/theory.md (M4)).

    error = |f_h - f_2h| / (2^p - 1), with the order p = log2(|f_2h - f_4h| / |f_h - f_2h|)
    kept in [MIN_ORDER, DFT_ORDER]; p = DFT_ORDER when the 4h solve has no value (NaN).
    """
    step, coarse_step = abs(value - coarse_value), abs(coarse_value - coarser_value)
    order = DFT_ORDER
    if step > 0 and math.isfinite(coarse_step):
        observed = math.log2(coarse_step / step) if coarse_step > 0 else -math.inf
        order = min(DFT_ORDER, max(MIN_ORDER, observed))
    return step / (2.0 ** order - 1.0), order


def _truncated_dft_extent(dft_extent):
    """The DFT extent of an elastic wedge's truncation estimate (docs/theory.md (M4b)): twice
    the case's, or half of it where twice would leave ``DFT_EXTENT_RANGE``."""
    twice = 2.0 * dft_extent
    return twice if twice <= DFT_EXTENT_RANGE[1] else dft_extent / 2.0


def _estimated_error(value, coarse_value, coarser_value, truncated_value, extent_ratio):
    """``(error, order)``: the error of an elastic wedge's ``value`` from its spacing and from
    the truncation of its DFT region, docs/theory.md (M4b): the Richardson error in the
    spacing (:func:`_richardson_error`) plus |f_2h - f'_2h| / |r^q - 1| in 1/dft_extent, with
    ``truncated_value`` = f'_2h the value at twice the spacing and dft_extent / r
    (``extent_ratio`` = r, 1/2 where f' extends the DFT region to twice the case's),
    q = TRUNCATION_ORDER."""
    spacing, order = _richardson_error(value, coarse_value, coarser_value)
    truncation = abs(coarse_value - truncated_value) / abs(extent_ratio ** TRUNCATION_ORDER - 1.0)
    return spacing + truncation, order


def _coarser(resolution, factor=4):
    """The resolution at ``factor`` times the spacing, or None where its spacing at the line
    would no longer resolve the cut-off a (above ``DFT_MAX_SPACING``) or a growth ratio
    would leave its range (a ratio to the power ``factor``).  Without the 4h resolution the
    order cannot be observed and the estimate takes order 2 (:func:`_richardson_error`)."""
    if factor * resolution.spacing_at_line > DFT_MAX_SPACING:
        return None
    try:
        return resolution.refined(1.0 / factor)
    except ParameterError:
        return None


def _continued(case, deadline, progress):
    """``(problem, solution, branch)``: the case at its resolution solved from the rigid
    state (docs/theory.md (N6)); ``branch`` is the continuation whose steps, folds and
    reach the case reports.

    Above the continuation's first softness the continuation runs at the first of
    :data:`PREDICTOR_FACTORS` times the spacing that resolves the cut-off
    (:func:`_coarser`; labelled ``continuation at 4h``), Newton solves at each finer factor
    from the last state (``newton at 2h``; one that fails is passed over), and the case's
    own nodes solve by Newton from the last state at the target softness (falling back to
    the continuation on them, :func:`wetsim.numerics.continuation.solve_near`).  Where the
    coarse continuation does not reach the target, the continuation runs on the case's own
    nodes, so that a status other than ``converged`` is theirs; but for a time limit, which
    ends the case there."""
    coarser = [(factor, resolution) for factor in PREDICTOR_FACTORS
               if (resolution := _coarser(case.resolution, factor)) is not None]
    if coarser and case.softness > CONTINUATION_START:
        (first, resolution), *finer = coarser
        coarse_problem, branch = _elastic_solve(case, resolution, deadline, progress,
                                                f"continuation at {first}h")
        if branch.converged:
            near = (coarse_problem, branch.z)
            for factor, resolution in finer:
                step = _elastic_solve(case, resolution, deadline, progress,
                                      f"newton at {factor}h", near, fallback=False)
                if step[1].converged:
                    near = (step[0], step[1].z)
            problem, solution = _elastic_solve(case, case.resolution, deadline, progress,
                                               SOLVES[0], near)
            # one step: Newton from the coarse state converged; more: it fell back to the
            # continuation on the case's nodes, whose branch the case then reports
            return problem, solution, (branch if solution.continuation_steps == 1 else solution)
        if branch.stop == "time_limit":
            branch.detail = f"the continuation at {first} times the spacing"
            return _elastic_problem(case, case.resolution, None), branch, branch
    problem, solution = _elastic_solve(case, case.resolution, deadline, progress, SOLVES[0])
    return problem, solution, solution


def _error_estimate_solves(solve, resolution, near):
    """The solves at 2 and 4 times the spacing of the Richardson estimates, each from the
    solution ``near`` resampled: ``solve(resolution, near, label)`` for each, ``label`` of
    :data:`SOLVES`.  Returns the two ``(problem, solution)`` pairs, the second ``(None,
    None)`` where 4 times the spacing no longer resolves a (:func:`_coarser`)."""
    coarse = solve(resolution.refined(0.5), near, SOLVES[1])
    coarser_resolution = _coarser(resolution)
    return coarse, (solve(coarser_resolution, near, SOLVES[2]) if coarser_resolution
                    else (None, None))


def _solved_with_estimates(solve, case, deadline):
    """``problem, solution, coarse, coarser``: ``solve(case, resolution, deadline[, near])``
    at the case's resolution, then from its solution the error-estimate solves
    (:func:`_error_estimate_solves`, each a ``(problem, solution)`` pair)."""
    problem, solution = solve(case, case.resolution, deadline)
    coarse, coarser = _error_estimate_solves(
        lambda resolution, near, label: solve(case, resolution, deadline, near),
        case.resolution, (problem, solution))
    return problem, solution, coarse, coarser


def _status(solution, coarse, resolution, what, truncated=None):
    """``(status, reason)`` of a case from its solve and its error-estimate solves: at twice
    the spacing (``coarse``) and, on an elastic wedge, at another DFT extent (``truncated``,
    docs/theory.md (M4b))."""
    for label, result in (("", solution),
                          ("the error-estimate solve at twice the spacing: ", coarse),
                          ("the error-estimate solve at twice the spacing and another DFT "
                           "extent: ", truncated)):
        if result is not None and result.stop != "converged":
            detail = getattr(result, "detail", "")
            reason = (f"{label}{result.stop}: {detail + '; ' if detail else ''}{what(result)}, "
                      f"residual {result.residual:.3g} (tolerance {resolution.tolerance:g}), "
                      f"{result.iterations} Newton iterations")
            return result.stop, reason
    return "converged", ""


def _interface_profiles(lv, wet, dry):
    """The three interfaces as polylines from the contact line (case-file profiles)."""
    return {f"{name}_{axis}": (name, nodes[:, column])
            for name, nodes in (("lv", lv), ("wet", wet), ("dry", dry))
            for column, axis in enumerate("xz")}


def _resolution_values(resolution, nodes):
    return {"n_nodes": nodes, "spacing_at_line": resolution.spacing_at_line,
            "growth_ratio": resolution.growth_ratio, "extent": resolution.extent,
            "tolerance": resolution.tolerance}


def solve_dft_rigid(case, deadline=None):
    """Sharp-kink DFT interface on a rigid wedge (wetsim.physics.interface).

    Angles are measured on chords of arclength ``measure_distance``; the
    discretisation error of theta_L is estimated by Richardson from solves at
    2 and 4 times the spacing, each from the solution resampled on its nodes.
    """
    start = time.perf_counter()
    resolution = case.resolution
    problem, interface, (_, coarse), (_, coarser) = _solved_with_estimates(
        _rigid_interface, case, deadline)
    solid = problem.solid
    ell = case.measure_distance

    def liquid_angle(result):
        if not (result and result.converged):
            return math.nan
        return geometry.contact_angles(solid.wet, solid.wet_direction, solid.dry,
                                       solid.dry_direction, result.lv_direction, ell)[0]

    theta_L, theta_S, theta_SL, theta_SV = geometry.contact_angles(
        solid.wet, solid.wet_direction, solid.dry, solid.dry_direction, interface.lv_direction, ell)
    theta_L_error, theta_L_order = _richardson_error(theta_L, liquid_angle(coarse),
                                                     liquid_angle(coarser))
    arclengths = resolution.arclengths()
    liquid = solid.liquid_boundary(interface.lv, interface.lv_direction)
    f_x, f_z = surface_force(case.theta_Y, case.gamma_SV, solid, liquid, arclengths)
    values = {
        "theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL, "theta_SV": theta_SV,
        "theta_micro": interface.theta_micro, "f_x": float(f_x), "f_z": float(f_z),
        "theta_L_error": theta_L_error, "theta_L_order": theta_L_order,
        "measure_distance": ell,
        **_resolution_values(resolution, len(interface.lv)),
    }
    extent = arclengths[-1]
    profiles = _interface_profiles(
        interface.lv,
        np.stack([solid.wet[0], solid.wet[0] + extent * solid.wet_direction]),
        np.stack([solid.dry[0], solid.dry[0] + extent * solid.dry_direction]))
    status, reason = _status(interface, coarse, resolution, lambda result: "interface Newton")
    return CaseResult(case, values, converged=status == "converged", residual=interface.residual,
                      iterations=interface.iterations, wall_time=time.perf_counter() - start,
                      resolution=resolution.describe(), profiles=profiles, status=status,
                      reason=reason)


def solve_dft_elastic(case, deadline=None, progress=None):
    """Sharp-kink DFT coupled to the elastic layer (wetsim.physics.elastic), continuation in
    softness; a drop's (wetsim.physics.elastic_drop) as well.  At the target softness the
    solid's nodes are then placed along the solved surface (:func:`_following_the_surface`).

    The error estimates compare with solves at 2 and 4 times the spacing
    (skipped when the first one failed), each by Newton from the solution
    sampled on its nodes (:func:`wetsim.numerics.continuation.solve_near`).
    ``progress(label, step)``, if given, hears of every step of each
    continuation (:class:`wetsim.numerics.continuation.ContinuationStep`), with
    ``label`` one of :data:`SOLVES`.
    """
    start = time.perf_counter()
    problem, solution, continued = _continued(case, deadline, progress)
    regrids = 0
    if solution.converged:
        problem, solution, regrids = _following_the_surface(case, problem, solution, deadline,
                                                            progress)
    describe = case.resolution.describe() + (
        f"; a drop, {problem.liquid.drop.n_unknowns - 1} cap nodes" if case.drop is not None else ""
    ) + f"; {problem.n_solid} solid nodes" + (
        f", placed along the solved surface ({regrids}x)" if regrids else "")

    def branch_reached(result):
        return (f"continuation reached softness {result.softness_reached:.4g} of "
                f"{case.softness:g} in {result.continuation_steps} steps")

    if not solution.converged:      # no state at the target softness: nothing to measure
        status, reason = _status(solution, None, case.resolution, branch_reached)
        values = {**dict.fromkeys(("theta_L", "theta_S", "theta_SL", "theta_SV"), math.nan),
                  "continuation_steps": solution.continuation_steps,
                  "continuation_folds": solution.folds,
                  "softness_reached": solution.softness_reached}
        return CaseResult(case, values, converged=False, residual=solution.residual,
                          iterations=solution.iterations, wall_time=time.perf_counter() - start,
                          resolution=describe, status=status, reason=reason)
    near = (problem, solution.z)
    along = problem.surface_arclengths(solution.u) if regrids else None

    def estimate_solve(resolution, near, label):
        return _elastic_solve(case, resolution, deadline, progress, label, near, along)

    coarse, coarser = _error_estimate_solves(estimate_solve, case.resolution, near)
    truncated = (None, None)            # a wedge's solve at another DFT extent, (M4b)
    if case.drop is not None:
        values, profiles = _elastic_drop_values(case, problem, solution, coarse, coarser)
    else:
        if coarse[1].converged:
            truncated = estimate_solve(
                replace(coarse[0].resolution,
                        dft_extent=_truncated_dft_extent(case.resolution.dft_extent)),
                (coarse[0], coarse[1].z), SOLVES[3])
        values, profiles = _elastic_wedge_values(case, problem, solution, coarse, coarser,
                                                 truncated)
    gradient = problem.displacement_gradient(solution.u)
    values.update(max_displacement_gradient=gradient,
                  continuation_steps=continued.continuation_steps,
                  continuation_folds=continued.folds, softness_reached=solution.softness_reached,
                  solid_regrids=regrids,
                  **_resolution_values(case.resolution, len(problem.fields(near[1]).lv)))
    traction = problem.traction_at(near[1])
    profiles.update(x_solid=("solid", problem.x + case.half_width if case.drop is not None
                             else problem.x),
                    u_x=("solid", solution.u[:, 0]), u_z=("solid", solution.u[:, 1]),
                    t_x=("solid", traction[:, 0]), t_z=("solid", traction[:, 1]))
    status, reason = _status(solution, coarse[1], case.resolution, branch_reached,
                             truncated[1])
    notes = []
    if case.drop is None:
        compared, continuum_profile, note = _continuum_comparison(
            case, problem, solution, (values["f_x"], values["f_z"]))
        values.update(compared)
        profiles.update(continuum_profile)
        notes += [note] if note else []
    if case.substrate.elasticity == "neo_hookean":
        values["max_stretch"] = problem.solid.response.largest_stretch(traction.T.ravel(),
                                                                       case.softness)
    notes[:0] = _material_notes(case, gradient, values.get("max_stretch"))
    warning = "; ".join(notes)
    return CaseResult(case, values, converged=status == "converged",
                      residual=solution.residual, iterations=solution.iterations,
                      wall_time=time.perf_counter() - start, resolution=describe,
                      profiles=profiles, status=status, reason=reason, warning=warning)


def _material_notes(case, gradient, stretch):
    """Where the solid's model stops describing the material, in words: the linear layer
    beyond ``LINEAR_ELASTICITY_LIMIT`` in ``|du/dx|``, the neo-Hookean one beyond
    ``NEO_HOOKEAN_STRETCH_LIMIT`` in its largest principal ``stretch`` (a gel stiffens
    there)."""
    if case.substrate.elasticity == "neo_hookean":
        if stretch > NEO_HOOKEAN_STRETCH_LIMIT:
            return [f"beyond neo-Hookean elasticity: largest principal stretch {stretch:.3g} "
                    f"> {NEO_HOOKEAN_STRETCH_LIMIT:g} in the solid"]
        return []
    if gradient > LINEAR_ELASTICITY_LIMIT:
        return [f"outside linear elasticity: largest |du/dx| = {gradient:.3g} > "
                f"{LINEAR_ELASTICITY_LIMIT:g} on the surface"]
    return []


def _elastic_wedge_values(case, problem, solution, coarse, coarser, truncated):
    """The values and interface profiles of a coupled wedge: the angles at
    ``measure_distance`` and at the corner scale, the forces, the ridge, their errors
    (:func:`_estimated_error`) from the ``(problem, solution)`` pairs ``coarse`` and
    ``coarser`` (2 and 4 times the spacing) and ``truncated`` (twice the spacing, another
    DFT extent)."""
    ell = case.measure_distance
    theta_L, theta_S, theta_SL, theta_SV = contact_angles(problem, solution, ell)
    corner = contact_angles(problem, solution, CORNER_DISTANCE, CORNER_DISTANCE / 2)
    z = solution.z
    state = problem.fields(z)              # kept from Newton's last residual at z
    P, lv = state.P, state.lv
    solid = problem.solid_shape(P)
    f_x, f_z = node_weights(problem.x) @ problem.traction_at(z)
    values = {
        "theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL, "theta_SV": theta_SV,
        "theta_micro": _micro_angle(solid.wet, solid.wet_direction, solution.angles[0],
                                    case.resolution),
        "f_x": float(f_x), "f_z": float(f_z), "ridge_height": float(P[problem.c, 1]),
        "measure_distance": ell, **dict(zip(CORNER_ANGLES, corner)),
        "corner_distance": CORNER_DISTANCE,
    }

    def measured(problem, result):
        """theta_L, theta_S, the ridge height and the two angles at the corner scale of a
        solve (NaN where it failed)."""
        if not (result and result.converged):
            return (math.nan,) * 5
        return (*contact_angles(problem, result, ell)[:2],
                problem.surface(result.u)[problem.c, 1],
                *contact_angles(problem, result, CORNER_DISTANCE, CORNER_DISTANCE / 2)[:2])

    extent_ratio = case.resolution.dft_extent / _truncated_dft_extent(case.resolution.dft_extent)
    estimates = [_estimated_error(*solves, extent_ratio) for solves in zip(
        (theta_L, theta_S, values["ridge_height"], *corner[:2]),
        measured(*coarse), measured(*coarser), measured(*truncated))]
    values.update(theta_L_error=estimates[0][0], theta_L_order=estimates[0][1],
                  theta_S_error=estimates[1][0], ridge_height_error=estimates[2][0],
                  theta_L_at_corner_error=estimates[3][0],
                  theta_S_at_corner_error=estimates[4][0])
    if math.isfinite(case.h_over_a):
        values["theta_S_at_h"] = contact_angles(problem, solution, case.h_over_a)[1]
    return values, _interface_profiles(lv, solid.wet, solid.dry)


def _continuum_comparison(case, problem, solution, force):
    """``(values, profiles, note)``: the continuum ridge (docs/theory.md section 4.7) of a
    coupled wedge, ``u_z_continuum``, and its distance to the wedge's ridge beyond each of
    :data:`MISMATCH_DISTANCES`, ``continuum_mismatch_<d>a``.  The continuum ridge has the
    faces' tensions (T8) on the exact membrane (R1a), whose traction is the coupled
    solver's continuum stress, and the wedge's net force ``force`` concentrated at the
    line, on its nodes and influence matrix (so in its gauge).  Where its Newton fails the
    values are NaN and ``note`` says why."""
    gamma_wet, gamma_dry = corner.effective_tensions(case.theta_Y, case.gamma_SV,
                                                     case.transmission)
    names = [f"continuum_mismatch_{distance:g}a" for distance in MISMATCH_DISTANCES]
    try:
        ridge = continuum.solve_ridge(case.softness, case.h_over_a, gamma_wet, gamma_dry,
                                      force, problem.x, problem.c, matrix=problem.solid.G,
                                      exact=True)
    except continuum.MembraneNotConverged as error:
        return dict.fromkeys(names, math.nan), {}, f"no continuum ridge to compare: {error}"
    apart = np.abs(solution.u[:, 1] - ridge.u_z)
    values = {name: float(apart[np.abs(problem.x) >= distance].max())
              for name, distance in zip(names, MISMATCH_DISTANCES)}
    return values, {"u_z_continuum": ("solid", ridge.u_z)}, ""


def _micro_angle(wet, wet_direction, first_direction, resolution):
    """The liquid's angle at the line: its first segment (of length ``spacing_at_line``)
    against the wet solid's chord of the same length, which spans the graded nodes of the
    ridge's tip (docs/theory.md (M3a)) as the liquid's first node does."""
    wet_angle = geometry.chord_angle(wet, wet_direction, resolution.spacing_at_line)
    return (wet_angle - first_direction) % (2 * math.pi)


def _elastic_drop_values(case, problem, solution, coarse, coarser):
    """The values and interface profiles (drop-centred) of a drop on the layer: the angles
    at ``measure_distance``, the apparent angle, the Laplace pressure, the ridge and the
    dimple, the net force, their errors from ``coarse`` and ``coarser``."""
    ell = case.measure_distance

    def measured(problem, result):
        """theta_macro, theta_L, theta_S at ell, dp (NaN where the solve failed)."""
        if not (result and result.converged):
            return (math.nan,) * 4
        cap = elastic_drop.cap_solution(problem, result)
        return (problem.liquid.drop.macro(cap)[0],
                *elastic_drop.angles_at(problem, result, ell)[:2],
                cap.laplace_pressure)

    cap = elastic_drop.cap_solution(problem, solution)
    theta_macro, radius = problem.liquid.drop.macro(cap)
    P = problem.surface(solution.u)
    estimates = [_richardson_error(*triple) for triple in zip(
        measured(problem, solution), measured(*coarse), measured(*coarser))]
    values = {
        **dict(zip(("theta_L", "theta_S", "theta_SL", "theta_SV"),
                   elastic_drop.angles_at(problem, solution, ell))),
        "theta_micro": _micro_angle(P[problem.c::-1], None, solution.angles[0], case.resolution),
        "theta_macro": theta_macro, "macro_radius": radius,
        "laplace_pressure": cap.laplace_pressure,
        "apex_height": float(cap.cap[-1, 1]), "ridge_height": float(P[problem.c, 1]),
        "dimple_depth": float(-P[0, 1]),
        "f_z": elastic_drop.solid_force(problem, solution)[1],
        "theta_macro_error": estimates[0][0], "theta_L_error": estimates[1][0],
        "theta_L_order": estimates[1][1], "theta_S_error": estimates[2][0],
        "laplace_pressure_error": estimates[3][0], "measure_distance": ell,
    }
    shift = np.array([case.half_width, 0.0])       # drop-centred: the axis at x = 0
    return values, _interface_profiles(cap.cap + shift, P[problem.c::-1] + shift,
                                       P[problem.c:] + shift)


def _elastic_problem(case, resolution, along=None):
    """The coupled problem of ``case`` at ``resolution``, its solid nodes placed along the
    deformed surface ``along`` if given (docs/theory.md (M3e))."""
    if case.drop is not None:
        return elastic_drop.elastic_drop(case.theta_Y, case.gamma_SV, case.half_width,
                                         case.softness, case.h_over_a, resolution, along)
    return ElasticProblem.wedge(case.theta_Y, case.gamma_SV, case.softness, case.h_over_a,
                                resolution, transmission=case.transmission,
                                horizontal_displacement=case.substrate.horizontal_displacement,
                                along=along, response=_finite_strain_response(case))


def _finite_strain_response(case):
    """The builder of the solid's response on its nodes for a solid at finite strain (the
    neo-Hookean layer's finite elements, imported only for its cases, whose code hash alone
    covers them), or None for the linear layer."""
    if case.substrate.elasticity == "linear":
        return None
    from wetsim.physics.finite_strain import NeoHookeanSurface
    return NeoHookeanSurface


def _elastic_solve(case, resolution, deadline, progress, label, near=None, along=None,
                   problem=None, fallback=True):
    """``(problem, solution)`` of ``case`` at ``resolution`` (its nodes along ``along``, if
    given; ``problem``, if given, is that problem already built): by continuation from the
    rigid state, or, given ``near = (problem, z)`` (its solution at another resolution), by
    Newton from that state (:func:`wetsim.numerics.continuation.solve_near`, falling back
    to the continuation unless ``fallback`` is False)."""
    problem = problem or _elastic_problem(case, resolution, along)
    report = None if progress is None else (lambda step: progress(label, step))
    if near is not None:
        return problem, solve_near(problem, case.softness, *near, deadline=deadline,
                                   progress=report, fallback=fallback)
    return problem, solve_with_continuation(problem, case.softness, deadline=deadline,
                                            progress=report)


def _follows(x, placed, along):
    """Whether the solid nodes ``x`` follow the rule along their solved surface ``along``
    (:meth:`wetsim.physics.elastic.ElasticProblem.surface_arclengths`), whose nodes
    are ``placed``: every segment's length along the surface is within a factor
    ``1 + FOLLOWS`` of the rule's spacing there (docs/theory.md (M3e))."""
    S = np.concatenate([-along["wet"][1][:0:-1], along["dry"][1]])  # signed, at the nodes x
    rule = np.interp(placed, x, S)
    middle = 0.5 * (S[1:] + S[:-1])
    spacing = np.diff(rule)[np.clip(np.searchsorted(rule, middle) - 1, 0, len(rule) - 2)]
    return bool(np.all(np.abs(np.log(np.diff(S) / spacing)) <= math.log1p(FOLLOWS)))


def _following_the_surface(case, problem, solution, deadline, progress):
    """``(problem, solution, regrids)``: while the solid's nodes do not follow the
    resolution's rule along the deformed surface they solve (:func:`_follows`), they are
    re-placed by the rule along it and solved there by Newton from the solution, at most
    ``MAX_REGRIDS`` times (docs/theory.md (M3e))."""
    for regrids in range(MAX_REGRIDS):
        along = problem.surface_arclengths(solution.u)
        placed = _elastic_problem(case, case.resolution, along)
        if _follows(problem.x, placed.x, along):
            return problem, solution, regrids
        following = _elastic_solve(case, case.resolution, deadline, progress, SOLVES[0],
                                   (problem, solution.z), problem=placed)
        if not following[1].converged:
            return (*following, regrids + 1)
        problem, solution = following
    return problem, solution, MAX_REGRIDS


def _lens(case, resolution, deadline, near=None):
    """``(problem, solution)``: Newton from Neumann's straight rays, or, given
    ``near = (problem, solution)`` at another resolution, from that solution resampled."""
    problem = LensProblem(case.theta_Y, case.gamma_SV, resolution)
    start = None if near is None else problem.sampled(near[0], near[1].z)
    return problem, problem.solve(start, deadline)


def solve_dft_lens(case, deadline=None):
    """Sharp-kink DFT liquid lens (wetsim.physics.lens): the three interfaces free.

    The far-field angles are those of the far rays; the angles at a, at the
    corner scale and the microscopic ones are measured as on a solid.  Their
    discretisation errors come by Richardson from solves at 2 and 4 times the
    spacing, each from the solution resampled on its nodes.
    """
    start = time.perf_counter()
    resolution = case.resolution
    problem, lens, (_, coarse), (_, coarser) = _solved_with_estimates(_lens, case, deadline)
    ell = case.measure_distance

    def measured(result):
        """Far theta_L, theta_S, and theta_L, theta_S at a and at the corner scale."""
        if not (result and result.converged):
            return (math.nan,) * 6
        return (*result.far_angles(), *result.chord_angles(ell)[:2],
                *result.chord_angles(CORNER_DISTANCE, CORNER_DISTANCE / 2)[:2])

    at_a = lens.chord_angles(ell)
    corner = lens.chord_angles(CORNER_DISTANCE, CORNER_DISTANCE / 2)
    theta_L_far, theta_S_far = lens.far_angles()
    micro = lens.micro_angles()
    values = {
        "theta_L": at_a[0], "theta_S": at_a[1], "theta_SL": at_a[2], "theta_SV": at_a[3],
        "theta_L_far": theta_L_far, "theta_S_far": theta_S_far,
        "theta_micro": micro[0], "theta_micro_substrate": micro[1],
        "theta_micro_vapour": micro[2],
        **dict(zip(CORNER_ANGLES, corner)), "corner_distance": CORNER_DISTANCE,
        **{f"{name}_curved_length": lens.curved_length(name, problem.steps)
           for name in ("lv", "wet", "dry")},
        "measure_distance": ell, **_resolution_values(resolution, len(lens.nodes["lv"])),
    }
    estimates = [_richardson_error(*triple)
                 for triple in zip(measured(lens), measured(coarse), measured(coarser))]
    for name, (error, _) in zip(("theta_L_far_error", "theta_S_far_error", "theta_L_error",
                                 "theta_S_error", "theta_L_at_corner_error",
                                 "theta_S_at_corner_error"), estimates):
        values[name] = error
    values["theta_L_order"] = estimates[2][1]
    profiles = _interface_profiles(lens.nodes["lv"], lens.nodes["wet"], lens.nodes["dry"])
    status, reason = _status(lens, coarse, resolution, lambda result: "lens Newton")
    return CaseResult(case, values, converged=status == "converged", residual=lens.residual,
                      iterations=lens.iterations, wall_time=time.perf_counter() - start,
                      resolution=resolution.describe() + "; three free interfaces",
                      profiles=profiles, status=status, reason=reason)


def _drop(case, resolution, deadline, near=None):
    """``(problem, solution)``: Newton from Young's circle, or, given ``near = (problem,
    solution)`` at another resolution, from that solution resampled."""
    problem = DropProblem(case.theta_Y, case.gamma_SV, case.half_width, resolution)
    start = None if near is None else problem.sampled(near[0], near[1].z)
    return problem, problem.solve(start, deadline)


def solve_dft_drop(case, deadline=None):
    """Sharp-kink DFT drop of half-width R on a rigid flat solid (wetsim.physics.drop).

    The apparent angle, the angle at ``measure_distance`` and the Laplace pressure carry
    Richardson errors from solves at 2 and 4 times the spacing, each from the solution
    resampled on its nodes.
    """
    start = time.perf_counter()
    resolution = case.resolution
    problem, drop, (coarse_problem, coarse), (coarser_problem, coarser) = (
        _solved_with_estimates(_drop, case, deadline))
    ell = case.measure_distance

    def measured(problem, result):
        """theta_macro, theta_L at ell, dp (NaN where the solve failed)."""
        if not (result and result.converged):
            return (math.nan,) * 3
        return (problem.macro(result)[0], problem.local_angle(result, ell),
                result.laplace_pressure)

    theta_macro, radius = problem.macro(drop)
    estimates = [_richardson_error(*triple) for triple in zip(
        measured(problem, drop), measured(coarse_problem, coarse),
        measured(coarser_problem, coarser))]
    values = {
        "theta_L": problem.local_angle(drop, ell), "theta_S": math.pi, "theta_SL": 0.0,
        "theta_SV": 0.0, "theta_micro": problem.micro_angle(drop), "theta_macro": theta_macro,
        "macro_radius": radius, "laplace_pressure": drop.laplace_pressure,
        "apex_height": float(drop.cap[-1, 1]), "drop_area": problem.area(drop),
        "f_z": problem.solid_force(drop)[1],
        "theta_macro_error": estimates[0][0], "theta_L_error": estimates[1][0],
        "theta_L_order": estimates[1][1], "laplace_pressure_error": estimates[2][0],
        "measure_distance": ell, **_resolution_values(resolution, len(drop.cap)),
    }
    R = case.half_width
    cap = drop.cap + np.array([R, 0.0])           # drop-centred: the axis at x = 0
    extent = resolution.extent
    profiles = _interface_profiles(cap, np.array([[R, 0.0], [0.0, 0.0]]),
                                   np.array([[R, 0.0], [R + extent, 0.0]]))
    status, reason = _status(drop, coarse, resolution, lambda result: "drop Newton")
    return CaseResult(case, values, converged=status == "converged", residual=drop.residual,
                      iterations=drop.iterations, wall_time=time.perf_counter() - start,
                      resolution=resolution.describe() + f"; a drop, {len(drop.cap)} cap nodes",
                      profiles=profiles, status=status, reason=reason)


@dataclass(frozen=True)
class Solver:
    """A solver of cases: ``solve(case, deadline, progress)``, and the modules whose source
    (with every wetsim module they import) its code hash covers
    (:func:`wetsim.io.provenance.code_hash`), so that a change of that code reruns exactly
    the cases it solves."""

    solve: object
    sources: tuple


#: The modules of the coupled wedge on the linear layer (the neo-Hookean one adds its own).
ELASTIC_WEDGE_SOURCES = ("wetsim.physics.elastic", "wetsim.numerics.continuation",
                         "wetsim.kernels.layer", "wetsim.physics.transmission",
                         "wetsim.physics.interface", "wetsim.physics.stress",
                         "wetsim.numerics.geometry", "wetsim.cases.resolution",
                         "wetsim.physics.continuum", "wetsim.physics.corner")
#: The one registry of solvers: which function solves a case (:func:`solver_name`) and which
#: source its code hash covers.
SOLVERS = {
    "analytic": Solver(lambda case, deadline, progress: solve_analytic(case),
                       ("wetsim.physics.wedge",)),
    "continuum": Solver(lambda case, deadline, progress: solve_continuum(case),
                        ("wetsim.physics.continuum", "wetsim.physics.corner",
                         "wetsim.physics.wedge", "wetsim.kernels.layer",
                         "wetsim.cases.resolution")),
    "dft_rigid": Solver(lambda case, deadline, progress: solve_dft_rigid(case, deadline),
                        ("wetsim.physics.rigid_wedge", "wetsim.physics.stress",
                         "wetsim.numerics.geometry", "wetsim.cases.resolution")),
    "dft_elastic": Solver(solve_dft_elastic, ELASTIC_WEDGE_SOURCES),
    "dft_elastic_neo_hookean": Solver(solve_dft_elastic,
                                      (*ELASTIC_WEDGE_SOURCES, "wetsim.physics.finite_strain")),
    "dft_lens": Solver(lambda case, deadline, progress: solve_dft_lens(case, deadline),
                       ("wetsim.physics.lens", "wetsim.numerics.assembly",
                        "wetsim.physics.interface", "wetsim.physics.stress",
                        "wetsim.numerics.geometry", "wetsim.cases.resolution")),
    "dft_drop": Solver(lambda case, deadline, progress: solve_dft_drop(case, deadline),
                       ("wetsim.physics.drop", "wetsim.numerics.assembly",
                        "wetsim.physics.interface", "wetsim.numerics.geometry",
                        "wetsim.cases.resolution")),
    "dft_elastic_drop": Solver(solve_dft_elastic,
                               ("wetsim.physics.elastic_drop", "wetsim.physics.drop",
                                "wetsim.physics.elastic",
                                "wetsim.numerics.continuation", "wetsim.kernels.layer",
                                "wetsim.physics.interface", "wetsim.numerics.geometry",
                                "wetsim.cases.resolution")),
}


def solver_name(case):
    """The key of :data:`SOLVERS` that solves ``case``: the analytic or continuum model; the
    DFT on a liquid (the lens), on a rigid solid or at zero softness (a wedge or a drop), or
    on the elastic layer (a wedge or a drop; a wedge on the neo-Hookean layer)."""
    if case.model in ("analytic", "continuum"):
        return case.model
    if case.substrate.kind == "liquid":
        return "dft_lens"
    if case.substrate.kind == "rigid" or case.softness == 0.0:
        return "dft_rigid" if case.drop is None else "dft_drop"
    if case.drop is not None:
        return "dft_elastic_drop"
    return "dft_elastic" if case.substrate.elasticity == "linear" else "dft_elastic_neo_hookean"


@functools.cache
def _blas_controller():
    """The process's thread pools, found once (a search of the loaded libraries, ~5 ms)."""
    return ThreadpoolController()


def solve_case(case, time_limit=None, progress=None):
    """Solve ``case`` (a validated :class:`wetsim.cases.case.Case`), never raising.

    ``time_limit`` (s) stops the DFT solvers with ``status = "time_limit"``;
    ``progress(label, step)`` hears of every continuation step of a coupled
    case (:func:`solve_dft_elastic`).
    An exception inside a solver is a failed case (``status = "error"``,
    its traceback in ``reason``), so that one case never stops a study.
    """
    start = time.perf_counter()
    try:
        solver = SOLVERS[solver_name(case)]
        if case.model == "analytic":
            return solver.solve(case, None, None)
        with _blas_controller().limit(limits=BLAS_THREADS, user_api="blas"):
            return solver.solve(case, None if time_limit is None else start + time_limit,
                                progress)
    except Exception as error:   # noqa: BLE001 (any failure of the numerics is reported)
        angles = dict.fromkeys(("theta_L", "theta_S", "theta_SL", "theta_SV"), math.nan)
        return CaseResult(case, angles, converged=False, residual=math.nan, iterations=0,
                          wall_time=time.perf_counter() - start,
                          resolution=case.resolution.describe(), status="error",
                          reason=f"{type(error).__name__}: {error}\n{traceback.format_exc()}")
