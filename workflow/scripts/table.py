"""Write one comparison table from study datasets, as CSV, Markdown and HTML, and its report
caption with the measured comparisons (rules table, scene_cases)."""
import sys

from wetsim import captions, io, tables

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
name = snakemake.params.table  # noqa: F821
datasets = [io.open_study(path) for path in snakemake.input.datasets]  # noqa: F821
table = tables.TABLES[name](datasets)
tables.write(table, snakemake.output.csv, snakemake.output.md)  # noqa: F821
with open(snakemake.output.html, "w") as handle:  # noqa: F821
    handle.write(captions.html_table(name, table))
with open(snakemake.output.caption, "w") as handle:  # noqa: F821
    handle.write(captions.TABLES[name](table, [ds.attrs["study"] for ds in datasets]))
