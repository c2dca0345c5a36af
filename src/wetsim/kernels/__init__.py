"""Kernels: the compiled inner loops of wetsim (numba), on plain arrays.

The pair potentials and their line integrals (``potentials``), the integrals of the
potentials over polygonal domains and their boundary-motion derivatives (``domain``,
docs/theory.md sections 2 and 6), their integrals along the depth lines of vectorial
transmission (``depth_line``, (T3a)), the Green's functions and influence matrices of the
incompressible layer (``layer``, section 3), and the one numba entry point (``jit``).

May import: numpy, numba, the standard library and one another; nothing else of wetsim.
"""
