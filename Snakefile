# wetsim parameter-study pipeline: config -> cases -> case files -> datasets -> figures, tables.
# Run from the repository root:  snakemake --cores 2
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


# snakemake --report results/report.html: the figures and tables with their captions
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/cases.smk"
include: "workflow/rules/datasets.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/tables.smk"


rule all:
    default_target: True
    input:
        all_outputs(),


# The named targets of the config (snakemake --cores 2 NAME): a target's studies and every
# figure and table that reads one of them.
for _target in TARGETS.values():

    rule:
        name:
            _target.name
        input:
            target_outputs(_target),
