"""Cases: what one case asks for and how it is solved.

The case and its validation (``case``, ``validation``), the resolution and its presets
(``resolution``), the physical units of scenes (``units``), the statuses a solve ends
with (``status``), and ``solver``: the one registry of solvers (which solver runs a
case, which source its code hash covers), the error estimates and the
:class:`~wetsim.cases.solver.CaseResult` every solve returns.

May import: :mod:`wetsim.physics` and the layers below, pint, threadpoolctl.
"""
