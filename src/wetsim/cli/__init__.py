"""The ``wetsim`` command (``main``: ``wetsim angles``, ``wetsim solve``, ``wetsim
scene``) and the warm-up of the numba kernels before a pipeline fans out (``warmup``).

May import: every layer.
"""
