# Aggregate the case files of a study into one xarray dataset (in Snakemake's process:
# common.smk, in_process).


rule study_dataset:
    input:
        lambda wildcards: case_files(wildcards.study),
    output:
        "results/datasets/{study}.nc",
    log:
        "results/logs/datasets/{study}.log",
    localrule: True
    params:
        study=lambda wildcards: wildcards.study,
    run:
        in_process(log[0], "write_dataset", list(input), params.study, output[0])
