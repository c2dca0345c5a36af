"""Write one comparison table from a study dataset (rule table)."""
import sys

from wetsim import io, tables

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
dataset = io.open_study(snakemake.input.dataset)  # noqa: F821
tables.write(tables.TABLES[snakemake.params.table](dataset), snakemake.output.csv,  # noqa: F821
             snakemake.output.md)  # noqa: F821
