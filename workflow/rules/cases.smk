# One job per case: solve it and write its netCDF file.


rule numba_cache:
    """Compile the numba kernels once before the first fan-out (cached on disk).

    No params: it runs once per results folder.  After a change of the kernels' code
    the first case jobs recompile them (numba's cache notices the new source)."""
    output:
        "results/numba_cache.json",
    log:
        "results/logs/numba_cache.log",
    script:
        "../scripts/numba_cache.py"


rule solve_case:
    """Solve one DFT case; a case that fails still writes its file (converged = 0, status)."""
    input:
        # the kernels are compiled first; ancient: a new warm-up reruns no case (a case
        # reruns when the code of its own solver changes, params.code).  A warm-up that
        # reruns hides, for that invocation, the cases' own changes (Snakemake 9 does not
        # check the jobs below a job that reruns): hence no params on numba_cache.
        ancient(rules.numba_cache.output),
    output:
        "results/cases/{case}.nc",
    log:
        "results/logs/cases/{case}.log",
    benchmark:
        job_benchmark("{case}")
    wildcard_constraints:
        case=r"dft_[A-Za-z0-9_.+-]+",
    threads: 1
    resources:
        # the DFT solvers stop themselves at time_limit (s) and write the case; runtime
        # (min) leaves a scheduler the margin to let them
        time_limit=lambda wildcards: TIME_LIMITS[wildcards.case],
        runtime=lambda wildcards: TIME_LIMITS[wildcards.case] // 60 + 5,
    params:
        case=lambda wildcards: ALL_CASES[wildcards.case].identity(),
        code=lambda wildcards: solver_code(wildcards.case),
    script:
        "../scripts/solve_case.py"


rule solve_quick_case:
    """Solve one case of the wedge model (a millisecond) or of the continuum ridge (a
    fraction of a second) in Snakemake's own process: a local rule whose run block the
    profiles' force-use-threads keeps in that process, so that it costs no Python start-up
    and no imports (benchmarks/job_overhead.py); on a cluster it runs where Snakemake does."""
    output:
        "results/cases/{case}.nc",
    log:
        "results/logs/cases/{case}.log",
    benchmark:
        job_benchmark("{case}")
    wildcard_constraints:
        case=r"(analytic|continuum)_[A-Za-z0-9_.+-]+",
    localrule: True
    threads: 1
    params:
        case=lambda wildcards: ALL_CASES[wildcards.case].identity(),
        code=lambda wildcards: solver_code(wildcards.case),
    run:
        solve_in_process(params.case, output[0], log[0])


rule accuracy_cost:
    """What accuracy costs in time: the convergence ladders against their references (in
    Snakemake's process: common.smk, in_process)."""
    input:
        cases=[f"results/cases/{rung.case_id}.nc" for rung in RUNGS],
        benchmarks=[job_benchmark(rung.case_id) for rung in RUNGS],
    output:
        # the files of ACCURACY_COST, three of them in the report with their captions
        **{
            name: path
            for name, path in ACCURACY_COST.items()
            if name not in ("figure_png", "table_html", "presets_html")
        },
        figure_png=report(
            ACCURACY_COST["figure_png"],
            caption="../report/accuracy_cost_figure.rst",
            category="Figures",
            subcategory="Accuracy and cost",
        ),
        table_html=report(
            ACCURACY_COST["table_html"],
            caption="../report/accuracy_cost_table.rst",
            category="Tables",
            subcategory="Accuracy and cost",
        ),
        presets_html=report(
            ACCURACY_COST["presets_html"],
            caption="../report/accuracy_presets_table.rst",
            category="Tables",
            subcategory="Accuracy and cost",
        ),
    log:
        "results/logs/accuracy_cost.log",
    localrule: True
    params:
        rungs=[
            dict(label=r.label, kind=r.kind, knob=r.knob, value=r.value, case_id=r.case_id)
            for r in RUNGS
        ],
        # redrawn when its output module changes (wetsim.io.provenance.source_hash)
        code=drawing_code("accuracy_cost"),
    run:
        in_process(
            log[0],
            "write_accuracy_cost",
            params.rungs,
            input.cases,
            input.benchmarks,
            {name: output[name] for name in ACCURACY_COST},
        )
