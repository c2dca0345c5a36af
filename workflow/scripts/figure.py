"""Draw one of the paper's figures from study datasets and case files (rule figure)."""
import sys

from wetsim import io, plotting

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
datasets = [io.open_study(path) for path in snakemake.input.datasets]  # noqa: F821
cases = [io.open_case(path) for path in snakemake.input.cases]  # noqa: F821
plotting.FIGURES[snakemake.params.figure](datasets, cases,  # noqa: F821
                                          [snakemake.output.pdf, snakemake.output.png])  # noqa: F821
