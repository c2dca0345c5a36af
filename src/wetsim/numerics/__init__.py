"""Numerics: the methods that do not know which physical problem they solve.

Newton's method with a line search (``newton``), pseudo-arclength continuation in
softness (``continuation``), the declared free-interface systems of polylines, domains
and DFT equations with their exact Jacobian (``assembly``, docs/theory.md section 6.5)
and the geometry of polylines and the angles measured on them (``geometry``, section 7).

May import: :mod:`wetsim.kernels`, numpy and scipy.
"""
