# Aggregate the case files of a study into one xarray dataset.


rule study_dataset:
    input:
        lambda wildcards: case_files(wildcards.study),
    output:
        "results/datasets/{study}.nc",
    log:
        "results/logs/datasets/{study}.log",
    params:
        study=lambda wildcards: wildcards.study,
    script:
        "../scripts/study_dataset.py"
