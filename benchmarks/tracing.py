"""Wall-time tracing of named functions by wrapping them in place (benchmark helper).

:class:`Tracer` replaces module functions, class methods and numba entry
points (``wetsim.kernels.domain._integral_kernel`` and friends, which the Python
wrappers of :mod:`wetsim.kernels.domain` look up as module globals at every call)
by timing wrappers.  Every call is recorded under its *path*, the tuple of
traced names on the call stack, so a kernel called by ``ElasticProblem.stress``
inside ``ElasticProblem.jacobian`` is kept apart from the same kernel inside
``ElasticProblem.residual``.  Per path: inclusive wall time, calls, and for
kernels the number of (target, segment) pairs they evaluated.

Each record also keeps the CPU time of the process (all its threads,
``time.process_time``), which other jobs on the machine inflate less than
the wall time.  The overhead is one ``perf_counter`` and ``process_time`` pair and a dict update per traced call
(about 1 us); the solvers make a few thousand such calls per case.  Only
this process is patched, and :meth:`Tracer.restore` (or leaving the
``with`` block) puts every original back.
"""

import time
from collections import defaultdict


class Tracer:
    """Context manager that times the functions given to :meth:`wrap`."""

    def __init__(self):
        self.stack = []
        self.records = defaultdict(lambda: [0.0, 0, 0])   # path -> [seconds, calls, pairs]
        self.cpu = defaultdict(float)                     # path -> process CPU seconds
        self.counts = defaultdict(int)                    # name -> calls (all paths)
        self._patches = []

    def wrap(self, owner, attr, name=None, label=None, pairs=None, before=None, after=None):
        """Time ``owner.attr`` under ``name`` (default ``Owner.attr``).

        ``label(*args, **kwargs)`` appends ``[label]`` to the name (e.g. which
        continuation); ``pairs(*args)`` counts kernel evaluations;
        ``before(*args, **kwargs)`` returns a token that ``after(token, result)``
        receives when the call returns.
        """
        original = getattr(owner, attr)
        base = name or f"{getattr(owner, '__name__', owner)}.{attr}"
        tracer = self

        def traced(*args, **kwargs):
            key = base if label is None else f"{base}[{label(*args, **kwargs)}]"
            tracer.stack.append(key)
            path = tuple(tracer.stack)
            token = before(*args, **kwargs) if before is not None else None
            cpu_start = time.process_time()
            start = time.perf_counter()
            try:
                result = original(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - start
                tracer.cpu[path] += time.process_time() - cpu_start
                tracer.stack.pop()
                record = tracer.records[path]
                record[0] += elapsed
                record[1] += 1
                tracer.counts[base] += 1
                if pairs is not None:
                    record[2] += int(pairs(*args))
            if after is not None:
                after(token, result)
            return result

        traced.__wrapped__ = original
        setattr(owner, attr, traced)
        self._patches.append((owner, attr, original))
        return self

    def restore(self):
        for owner, attr, original in reversed(self._patches):
            setattr(owner, attr, original)
        self._patches.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.restore()
        return False

    def reset(self):
        self.records.clear()
        self.cpu.clear()
        self.counts.clear()
        self.stack.clear()

    # -- queries ---------------------------------------------------------
    def self_times(self, cpu=False):
        """``path -> seconds`` spent in the path's own function, outside traced children
        (wall time, or with ``cpu`` the CPU time of the process, all threads)."""
        spent = {path: (self.cpu[path] if cpu else record[0])
                 for path, record in self.records.items()}
        own = dict(spent)
        for path in spent:
            if len(path) > 1 and path[:-1] in own:
                own[path[:-1]] -= spent[path]
        return own

    def total(self, predicate):
        """Inclusive seconds, calls and pairs summed over the paths with ``predicate(path)``.

        Paths nested inside another selected path are not counted twice.
        """
        chosen = [p for p in self.records if predicate(p)]
        chosen_set = set(chosen)
        seconds = calls = pairs = 0
        for path in chosen:
            if any(path[:k] in chosen_set for k in range(1, len(path))):
                continue
            s, c, n = self.records[path]
            seconds += s
            calls += c
            pairs += n
        return seconds, calls, pairs

    def leaf_total(self, predicate):
        """Self seconds, calls and pairs summed over every path with ``predicate(path)``."""
        own = self.self_times()
        seconds = calls = pairs = 0
        for path, (s, c, n) in self.records.items():
            if predicate(path):
                seconds += own[path]
                calls += c
                pairs += n
        return seconds, calls, pairs
