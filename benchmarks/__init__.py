"""Benchmarks of wetsim: timings, profiles and numerical checks, not physics.

Each runs from the repository root as ``python -m benchmarks.<name> [--quick]
[--output-dir DIR]`` and writes to ``results/benchmarks/`` by default; ``--quick`` is a
smoke-test size (seconds), which ``tests/test_benchmarks.py`` runs for every benchmark.

* ``bench_interface``: the interface solver and its numba kernels (compile time, cost of
  each preset, numba against NumPy, 1 against 2 threads);
* ``numpy_reference``: the NumPy reference of the domain integral and of the interface and
  coupled residuals; run, numba against NumPy for the coupled residual;
* ``bench_scaling``: the cost of the DFT solvers against the node count;
* ``profile_coupled``: where the time of a coupled case goes;
* ``bench_release``: this tree against a previous release, side by side;
* ``vectorial_soft_end``: the vectorial half-space's angles under changed numerical cut-offs;
* ``same_numbers``: the case files of two trees compared number for number.

``harness`` holds what they share; ``tracing`` and ``kernel_split`` are helpers of
``profile_coupled`` and ``bench_scaling``.
"""
