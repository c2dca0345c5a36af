"""The one numba entry point of wetsim.

Every compiled kernel uses :func:`jit` (serial) or :func:`jit_parallel`
(``prange`` over target points).  Kernels are cached on disk, so the cost
of compilation is paid once per machine and wetsim version.

The fastmath subset is the safe one: contraction, reassociation,
reciprocal and approximate functions, no signed zeros.  The flags that
change NaN and inf handling (``nnan``, ``ninf``) are never set, so a NaN
produced by a kernel propagates and is caught by the caller.
"""

import numba

FASTMATH = frozenset({"contract", "reassoc", "arcp", "afn", "nsz"})

jit = numba.njit(cache=True, fastmath=set(FASTMATH), error_model="numpy")
jit_parallel = numba.njit(
    cache=True, fastmath=set(FASTMATH), error_model="numpy", parallel=True
)


def set_threads(n):
    """Use ``n`` numba threads (at most the number the runtime has)."""
    numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))


def numba_environment():
    """Record of the compiled environment, stored with every result."""
    return {
        "numba_version": numba.__version__,
        "numba_threads": int(numba.get_num_threads()),
        "fastmath": ",".join(sorted(FASTMATH)),
    }
