"""Kernels: the compiled inner loops of wetsim (numba), on plain arrays.

The pair potentials and their line integrals (``potentials``), the integrals of the
potentials over polygonal domains and their boundary-motion derivatives (``domain``,
docs/theory.md sections 2 and 6), the Green's functions and influence matrices of the
incompressible layer (``layer``, section 3), and the one numba entry point (``jit``).

May import: numpy, numba and the standard library; nothing else of wetsim.
"""
