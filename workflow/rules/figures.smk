# The paper's figures, drawn from the study datasets.


rule figure:
    input:
        datasets=lambda wildcards: study_datasets("figures", wildcards.figure),
        cases=lambda wildcards: (
            study_cases("figures", wildcards.figure)
            if wildcards.figure in PROFILE_OUTPUTS
            else []
        ),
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
