"""Where the time of one ``wetsim.kernels.domain._integral_kernel`` call goes (benchmark helper).

The kernel sums, over every (target, segment) pair, the outer pieces of the
segment (``|t| >= t1``: the closed-form ``rho^-5`` tail, and the subtended
angle, by an ``atan2`` per piece for segments within a of the target and
telescoped over runs of farther edges) and, for pairs within the unit circle,
the inner piece (Gauss-Legendre of order up to ``domain.GAUSS_ORDER`` of ``g(rho)``,
each node an ``asin``-free ``sin``/``cos`` plus ``f`` by its 40-term series or
its closed form).  "Outer only" is the kernel itself with an empty
Gauss-Legendre rule; the two kernels here run the same loops with the same
compiled helpers of :mod:`wetsim.kernels.domain` and the same fastmath flags but do
only the inner pieces, or only the loop and the local coordinates, so the cost
of a call splits into those parts.  They are
compiled on first use and cached by numba (``benchmarks/__pycache__``).
Timed with one numba thread by default (a loaded machine disturbs a single
thread least) and summarised by the minimum over interleaved rounds.
"""

import numba
import numpy as np

from benchmarks.harness import batch_size, sample
from wetsim.kernels import domain
from wetsim.kernels.jit import FASTMATH

_local = domain._local
_inner_radius = domain._inner_radius
_inner_remainder = domain._inner_remainder
#: Gauss-Legendre rules of no node: the full kernel then skips the inner pieces'
#: quadrature (it still finds their angles and intervals), which is its "outer only" part.
_NO_NODES = domain.gauss_rules([(float("inf"), 0)])

_njit = numba.njit(parallel=True, fastmath=set(FASTMATH), error_model="numpy", cache=True)


@_njit
def inner_only(start, tangent, s0, s1, targets, rules):
    out = np.empty(targets.shape[0])
    for m in numba.prange(targets.shape[0]):
        rx = targets[m, 0]
        rz = targets[m, 1]
        integral = 0.0
        for j in range(start.shape[0]):
            d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
            t1 = _inner_radius(d)
            na = max(ta, -t1)
            nb = min(tb, t1)
            if na < nb:
                integral += d * _inner_remainder(d, t1, na, nb, rules)
        out[m] = integral
    return out


@_njit
def loop_only(start, tangent, s0, s1, targets):
    out = np.empty(targets.shape[0])
    for m in numba.prange(targets.shape[0]):
        rx = targets[m, 0]
        rz = targets[m, 1]
        total = 0.0
        for j in range(start.shape[0]):
            d, ta, tb = _local(start, tangent, s0, s1, j, rx, rz)
            total += _inner_radius(d) + ta - tb
        out[m] = total
    return out


def inner_pairs(boundary, targets):
    """Number of (target, segment) pairs of ``boundary`` that have an inner piece."""
    start, tangent, s0, s1 = domain._segment_table(boundary)
    targets = np.asarray(targets, dtype=np.float64).reshape(-1, 2)
    count = 0
    for chunk in np.array_split(targets, max(1, len(targets) // 512)):
        px = start[None, :, 0] - chunk[:, None, 0]
        pz = start[None, :, 1] - chunk[:, None, 1]
        tx, tz = tangent[None, :, 0], tangent[None, :, 1]
        t_start = px * tx + pz * tz
        d = px * tz - pz * tx
        t1 = np.sqrt(np.clip((1.0 - d) * (1.0 + d), 0.0, None))
        inside = np.abs(d) < 1.0
        na = np.maximum(t_start + s0[None, :], -t1)
        nb = np.minimum(t_start + s1[None, :], t1)
        count += int(np.count_nonzero(inside & (na < nb)))
    return count


def split(boundary, targets, rounds=7, budget=0.05, threads=1):
    """Seconds per call of the full kernel and of its parts (minimum over ``rounds``
    interleaved rounds of batches of about ``budget`` s each, with ``threads`` numba
    threads), pairs and pairs with an inner piece."""
    start, tangent, s0, s1 = domain._segment_table(boundary)
    arc = domain._arc_at_infinity(boundary)
    targets = np.ascontiguousarray(np.asarray(targets, dtype=np.float64).reshape(-1, 2))
    rules = domain._RULES
    calls = {
        "full": lambda: domain._integral_kernel(start, tangent, s0, s1, arc, targets, rules),
        "outer_only": lambda: domain._integral_kernel(start, tangent, s0, s1, arc, targets,
                                                      _NO_NODES),
        "inner_only": lambda: inner_only(start, tangent, s0, s1, targets, rules),
        "loop_only": lambda: loop_only(start, tangent, s0, s1, targets),
    }
    original = numba.get_num_threads()
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    try:
        batches = {}
        for name, call in calls.items():
            call()                                  # compile / warm
            batches[name] = batch_size(call, budget)
        best = dict.fromkeys(calls, float("inf"))
        for _ in range(rounds):
            for name, call in calls.items():
                best[name] = min(best[name], sample(call, batches[name])[0])
    finally:
        numba.set_num_threads(original)
    return {"targets": len(targets), "segments": len(start), "pairs": len(targets) * len(start),
            "inner_pairs": inner_pairs(boundary, targets), "threads": threads,
            **{f"{name}_s": value for name, value in best.items()}}
