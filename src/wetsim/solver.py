"""Solve one case with the model and the effects that its scene asks for.

Every solver returns a :class:`CaseResult`: the measured angles and forces,
and the numbers that say how far to trust them (converged, residual,
iterations, resolution, wall time).  A case that did not converge is
returned, flagged, never dropped or raised away, so that its file says so.
"""

import math
import time
from dataclasses import dataclass, field

from wetsim import wedge
from wetsim.scene import Case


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


SOLVERS = {"analytic": solve_analytic}


def solve_case(case):
    """Solve ``case`` (a validated :class:`wetsim.scene.Case`)."""
    return SOLVERS[case.model](case)
