"""Solve one case with the model and the effects that its scene asks for.

Every solver returns a :class:`CaseResult`: the measured angles and forces,
and the numbers that say how far to trust them (converged, residual,
iterations, resolution, wall time).  A case that did not converge is
returned, flagged, never dropped or raised away, so that its file says so.
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from wetsim import geometry, wedge
from wetsim.continuation import solve_with_continuation
from wetsim.coupled import CoupledProblem, contact_angles
from wetsim.elastic import node_weights
from wetsim.interface import LiquidInterface, SolidShape
from wetsim.scene import Case
from wetsim.stress import surface_force

#: Observed order of convergence of the DFT angles under refinement (second
#: order, measured 1.8-1.9 on flat and wedge solids): used for the error estimate.
DFT_ORDER = 2.0


@dataclass
class CaseResult:
    """Outcome of one case.  ``values`` maps variable names of :mod:`wetsim.io` to floats."""

    case: Case
    values: dict
    converged: bool
    residual: float
    iterations: int
    wall_time: float
    resolution: str
    profiles: dict = field(default_factory=dict)


def solve_analytic(case):
    """Analytic wedge model: eq. 3 on a rigid wedge, eqs. 3-8 closed by eq. 4 on an elastic solid."""
    start = time.perf_counter()
    if case.substrate.kind == "rigid":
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


def _rigid_interface(case, resolution):
    solid = SolidShape.wedge(case.substrate_angle)
    problem = LiquidInterface(case.theta_Y, solid, resolution)
    guess = float(wedge.liquid_angle(case.substrate_angle, case.theta_Y))
    return solid, problem.solve(problem.straight(guess))


def _richardson_error(theta_L, coarse_theta_L):
    """Discretisation error of theta_L from a solve at twice the spacing (order DFT_ORDER)."""
    return abs(theta_L - coarse_theta_L) / (2.0 ** DFT_ORDER - 1.0)


def _interface_profiles(lv, wet, dry):
    """The three interfaces as polylines from the contact line (case-file profiles)."""
    return {f"{name}_{axis}": (name, nodes[:, column])
            for name, nodes in (("lv", lv), ("wet", wet), ("dry", dry))
            for column, axis in enumerate("xz")}


def _resolution_values(resolution, nodes):
    return {"n_nodes": nodes, "spacing_at_line": resolution.spacing_at_line,
            "growth_ratio": resolution.growth_ratio, "extent": resolution.extent,
            "tolerance": resolution.tolerance}


def solve_dft_rigid(case):
    """Sharp-kink DFT interface on a rigid wedge (physics.md section 3).

    Angles are measured on chords of arclength ``measure_distance``; the
    discretisation error of theta_L is estimated by Richardson from a
    second solve at twice the spacing (order :data:`DFT_ORDER`).
    """
    start = time.perf_counter()
    resolution = case.resolution
    solid, interface = _rigid_interface(case, resolution)
    _, coarse = _rigid_interface(case, resolution.refined(0.5))
    ell = case.measure_distance
    theta_L, theta_S, theta_SL, theta_SV = geometry.contact_angles(
        solid.wet, solid.wet_direction, solid.dry, solid.dry_direction, interface.lv_direction, ell)
    coarse_theta_L = geometry.contact_angles(
        solid.wet, solid.wet_direction, solid.dry, solid.dry_direction, coarse.lv_direction, ell)[0]
    arclengths = resolution.arclengths()
    liquid = solid.liquid_boundary(interface.lv, interface.lv_direction)
    f_x, f_z = surface_force(case.theta_Y, case.gamma_SV, solid, liquid, arclengths)
    values = {
        "theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL, "theta_SV": theta_SV,
        "theta_micro": interface.theta_micro, "f_x": float(f_x), "f_z": float(f_z),
        "theta_L_error": _richardson_error(theta_L, coarse_theta_L),
        "measure_distance": ell,
        **_resolution_values(resolution, len(interface.lv)),
    }
    extent = arclengths[-1]
    profiles = _interface_profiles(
        interface.lv,
        np.stack([solid.wet[0], solid.wet[0] + extent * solid.wet_direction]),
        np.stack([solid.dry[0], solid.dry[0] + extent * solid.dry_direction]))
    converged = interface.converged and coarse.converged
    return CaseResult(case, values, converged=converged, residual=interface.residual,
                      iterations=interface.iterations, wall_time=time.perf_counter() - start,
                      resolution=resolution.describe(), profiles=profiles)


def solve_dft_elastic(case):
    """Sharp-kink DFT coupled to the elastic layer (wetsim.coupled), continuation in softness.

    The error estimate of theta_L compares with a solve at twice the spacing.
    """
    start = time.perf_counter()
    problem, solution = _coupled(case, case.resolution)
    coarse_problem, coarse = _coupled(case, case.resolution.refined(0.5))
    ell = case.measure_distance
    theta_L, theta_S, theta_SL, theta_SV = contact_angles(problem, solution, ell)
    coarse_theta_L = contact_angles(coarse_problem, coarse, ell)[0]
    _, _, P, lv, liquid, solid_boundary = problem.state(problem.join(solution.angles, solution.u))
    solid = problem.solid_shape(P)
    traction = problem.traction(P, liquid, solid_boundary)
    f_x, f_z = node_weights(problem.x) @ traction
    values = {
        "theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL, "theta_SV": theta_SV,
        "theta_micro": (solid.wet_angle() - solution.angles[0]) % (2 * math.pi),
        "f_x": float(f_x), "f_z": float(f_z), "ridge_height": float(P[problem.c, 1]),
        "theta_L_error": _richardson_error(theta_L, coarse_theta_L),
        "measure_distance": ell, "continuation_steps": solution.continuation_steps,
        "continuation_folds": solution.folds,
        **_resolution_values(case.resolution, len(lv)),
    }
    values["max_displacement_gradient"] = problem.displacement_gradient(solution.u)
    if math.isfinite(case.h_over_a):
        values["theta_S_at_h"] = contact_angles(problem, solution, case.h_over_a)[1]
    profiles = {
        **_interface_profiles(lv, solid.wet, solid.dry),
        "x_solid": ("solid", problem.x), "u_x": ("solid", solution.u[:, 0]),
        "u_z": ("solid", solution.u[:, 1]), "t_x": ("solid", traction[:, 0]),
        "t_z": ("solid", traction[:, 1]),
    }
    return CaseResult(case, values, converged=solution.converged and coarse.converged,
                      residual=solution.residual, iterations=solution.iterations,
                      wall_time=time.perf_counter() - start,
                      resolution=case.resolution.describe() + f"; {problem.n_solid} solid nodes",
                      profiles=profiles)


def _coupled(case, resolution):
    problem = CoupledProblem(case.theta_Y, case.gamma_SV, case.softness, case.h_over_a,
                             resolution, transmission=case.transmission,
                             horizontal_displacement=case.substrate.horizontal_displacement)
    return problem, solve_with_continuation(problem, case.softness)


def solve_dft(case):
    """Sharp-kink DFT model on a rigid wedge or on the elastic layer."""
    if case.substrate.kind == "rigid" or case.softness == 0.0:
        return solve_dft_rigid(case)
    return solve_dft_elastic(case)


SOLVERS = {"analytic": solve_analytic, "dft": solve_dft}


def solve_case(case):
    """Solve ``case`` (a validated :class:`wetsim.scene.Case`)."""
    return SOLVERS[case.model](case)
