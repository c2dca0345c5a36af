"""Write one comparison table from study datasets (rule table)."""
import sys

from wetsim import io, tables

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
datasets = [io.open_study(path) for path in snakemake.input.datasets]  # noqa: F821
tables.write(tables.TABLES[snakemake.params.table](datasets), snakemake.output.csv,  # noqa: F821
             snakemake.output.md)  # noqa: F821
