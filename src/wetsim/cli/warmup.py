"""Compile every numba kernel of wetsim once, e.g. before a pipeline fans out."""

import math
import time

from wetsim.kernels.jit import numba_environment


def warm_up():
    """Run every compiled path once; return the timings and the numba environment.

    One small rigid case is solved twice (the domain kernels: the first solve
    compiles them or loads them from numba's on-disk cache, the second shows the
    cost after that), and the influence matrices of a layer and of a half-space are
    built and the depth lines of vectorial transmission integrated (the elastic kernels,
    which only coupled cases use).  Otherwise the first coupled jobs of a study would each
    compile those at once.
    """
    start = time.perf_counter()
    from wetsim.cases.case import case_from_mapping
    from wetsim.cases.resolution import PRESETS
    from wetsim.cases.solver import solve_case
    from wetsim.kernels import depth_line
    from wetsim.kernels.domain import Boundary
    from wetsim.physics.elastic import DEPTH_RULE, ElasticProblem

    case = case_from_mapping({"model": "dft", "theta_Y": 1.0, "gamma_SV": 1.0,
                              "substrate": {"kind": "rigid"}, "resolution": "fast"})
    solve_case(case)
    first = time.perf_counter() - start
    second = solve_case(case).wall_time
    elastic_start = time.perf_counter()
    for h_over_a in (10.0, math.inf):
        ElasticProblem.wedge(1.0, 1.0, 1.0, h_over_a, PRESETS["fast"])
    quadrant = Boundary([[0.0, 0.0]], [-1.0, 0.0], [0.0, 1.0])
    lines = ([[-2.0, 0.0], [2.0, 0.0]], [[0.0, 1.0], [0.0, 1.0]])
    for kernel in (depth_line.depth_line_integral, depth_line.depth_line_derivatives,
                   depth_line.depth_line_ray_turn):
        kernel(quadrant, *lines, DEPTH_RULE)
    return {"first_solve_s": first, "second_solve_s": second,
            "elastic_kernels_s": time.perf_counter() - elastic_start, **numba_environment()}
