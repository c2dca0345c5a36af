# The paper's figures, drawn from the study datasets.


rule figure:
    input:
        dataset=lambda wildcards: study_dataset("figures", wildcards.figure),
    output:
        pdf="results/figures/{figure}.pdf",
        png="results/figures/{figure}.png",
    params:
        figure=lambda wildcards: wildcards.figure,
    wildcard_constraints:
        figure="|".join(config["figures"]) or "(?!)",
    log:
        "results/logs/figures/{figure}.log",
    script:
        "../scripts/figure.py"
