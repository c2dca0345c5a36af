# Comparison tables, drawn from the study datasets.


rule table:
    input:
        datasets=lambda wildcards: study_datasets(TABLES[wildcards.table]),
    output:
        csv="results/tables/{table}.csv",
        md="results/tables/{table}.md",
        html=report("results/tables/{table}.html", caption="../report/caption.rst",
                    category="Tables", subcategory="Comparisons"),
        caption="results/tables/{table}.caption.rst",
    params:
        table=lambda wildcards: wildcards.table,
        code=DRAWING_CODE["table"],
    wildcard_constraints:
        table="|".join(TABLES) or "(?!)",
    log:
        "results/logs/tables/{table}.log",
    script:
        "../scripts/table.py"


rule scene_cases:
    """The cases of the scene of --config scene=PATH: how each ended, its angles, its limits."""
    input:
        datasets=lambda wildcards: study_datasets(CASES),
    output:
        csv="results/scenes/{scene}/cases.csv",
        md="results/scenes/{scene}/cases.md",
        html=report("results/scenes/{scene}/cases.html", caption="../report/caption.rst",
                    category="Scene {scene}", subcategory="Cases"),
        caption="results/scenes/{scene}/cases.caption.rst",
    params:
        table="cases",
        code=DRAWING_CODE["table"],
    wildcard_constraints:
        scene=SCENE.name if SCENE else "(?!)",
    log:
        "results/logs/scenes/{scene}/cases.log",
    script:
        "../scripts/table.py"
