# Comparison tables, drawn from the study datasets.


rule table:
    input:
        datasets=lambda wildcards: study_datasets("tables", wildcards.table),
    output:
        csv="results/tables/{table}.csv",
        md="results/tables/{table}.md",
    params:
        table=lambda wildcards: wildcards.table,
    wildcard_constraints:
        table="|".join(config["tables"]) or "(?!)",
    log:
        "results/logs/tables/{table}.log",
    script:
        "../scripts/table.py"
