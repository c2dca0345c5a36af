# One job per case: solve it and write its netCDF file.


rule numba_cache:
    """Compile the numba kernels once before the fan-out (cached on disk)."""
    output:
        "results/numba_cache.json",
    params:
        solver_version=SOLVER_VERSION,
    log:
        "results/logs/numba_cache.log",
    script:
        "../scripts/numba_cache.py"


rule solve_case:
    input:
        lambda wildcards: (
            rules.numba_cache.output if ALL_CASES[wildcards.case].model == "dft" else []
        ),
    output:
        "results/cases/{case}.nc",
    params:
        case=lambda wildcards: ALL_CASES[wildcards.case].to_mapping(),
        solver_version=SOLVER_VERSION,
    log:
        "results/logs/cases/{case}.log",
    threads: 1
    script:
        "../scripts/solve_case.py"
