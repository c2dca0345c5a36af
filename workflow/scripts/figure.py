"""Draw one of the paper's figures from a study dataset (rule figure)."""
import sys

from wetsim import io, plotting

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
dataset = io.open_study(snakemake.input.dataset)  # noqa: F821
plotting.FIGURES[snakemake.params.figure](dataset, [snakemake.output.pdf, snakemake.output.png])  # noqa: F821
