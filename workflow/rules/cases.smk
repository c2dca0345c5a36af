# One job per case: solve it and write its netCDF file.


rule solve_case:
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
