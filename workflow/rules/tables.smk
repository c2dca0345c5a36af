# The tables, computed from the study datasets by their output modules (wetsim.outputs), in
# Snakemake's process (common.smk, in_process).


rule table:
    input:
        datasets=lambda wildcards: study_datasets(TABLES[wildcards.table]),
    output:
        csv="results/tables/{table}.csv",
        md="results/tables/{table}.md",
        html=report(
            "results/tables/{table}.html",
            caption="../report/caption.rst",
            category="Tables",
            subcategory="Comparisons",
        ),
        caption="results/tables/{table}.caption.rst",
    log:
        "results/logs/tables/{table}.log",
    wildcard_constraints:
        table="|".join(TABLES) or "(?!)",
    localrule: True
    params:
        table=lambda wildcards: wildcards.table,
        code=lambda wildcards: drawing_code(wildcards.table),
    run:
        in_process(
            log[0],
            "write_table",
            params.table,
            input.datasets,
            output.csv,
            output.md,
            output.html,
            output.caption,
        )


rule scene_cases:
    """The cases of the scene of --config scene=PATH: how each ended, its angles, its limits."""
    input:
        datasets=lambda wildcards: study_datasets(CASES),
    output:
        csv="results/scenes/{scene}/cases.csv",
        md="results/scenes/{scene}/cases.md",
        html=report(
            "results/scenes/{scene}/cases.html",
            caption="../report/caption.rst",
            category="Scene {scene}",
            subcategory="Cases",
        ),
        caption="results/scenes/{scene}/cases.caption.rst",
    log:
        "results/logs/scenes/{scene}/cases.log",
    wildcard_constraints:
        scene=SCENE.name if SCENE else "(?!)",
    localrule: True
    params:
        table="cases",
        code=drawing_code("cases"),
    run:
        in_process(
            log[0],
            "write_table",
            params.table,
            input.datasets,
            output.csv,
            output.md,
            output.html,
            output.caption,
        )
