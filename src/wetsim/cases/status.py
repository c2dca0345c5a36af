"""How a solve ends: the ``status`` of every case (a CF flag in its file).

``converged``, or why not: a stop of Newton's method (:mod:`wetsim.numerics.newton`),
the continuation's (``continuation_stalled``: its step fell below the
smallest one, or it took its largest number of steps), ``error`` (an
exception inside a solver, its traceback in the case's ``reason``), or
``interfaces_cross``: the model has no state there, the liquid's interface
crossing the solid's surface (docs/theory.md section 7.5), the only one
that is physics rather than numerics.
"""

#: Why Newton's method stopped.
NEWTON_STOPS = ("converged", "max_iterations", "singular_jacobian", "non_finite", "stagnation",
                "time_limit")
#: Every status a case can end with (the index is the flag value in a file).
STATUSES = (*NEWTON_STOPS, "continuation_stalled", "error", "interfaces_cross")

#: Linear elasticity assumes small displacement gradients: a case whose
#: largest |du/dx| on the surface exceeds this carries a ``warning`` (and is
#: drawn hollow).
LINEAR_ELASTICITY_LIMIT = 1.0
#: The neo-Hookean solid describes elastomers and gels up to stretches of a few; a case
#: whose largest principal stretch exceeds this carries a ``warning`` instead.
NEO_HOOKEAN_STRETCH_LIMIT = 3.0
