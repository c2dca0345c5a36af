"""Draw one of the paper's figures from study datasets and case files, and write its report
caption with the measured comparisons (rules figure, scene_figure)."""
import sys

from wetsim import captions, io, plotting

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
figure = snakemake.params.figure  # noqa: F821
datasets = [io.open_study(path) for path in snakemake.input.datasets]  # noqa: F821
cases = [io.open_case(path) for path in snakemake.input.cases]  # noqa: F821
paths = [snakemake.output.pdf, snakemake.output.png]  # noqa: F821
plotting.FIGURES[figure](datasets, cases, paths)
with open(snakemake.output.caption, "w") as handle:  # noqa: F821
    handle.write(captions.FIGURES[figure](datasets))
