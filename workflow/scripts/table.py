"""Write one table from study datasets, as CSV, Markdown and HTML, and its report caption
with the measured comparisons (rules table, scene_cases): the output module
``wetsim.outputs.<params.table>`` computes it and writes its caption."""
import sys

from wetsim import outputs
from wetsim.io import netcdf
from wetsim.outputs import common

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
name = snakemake.params.table  # noqa: F821
output = outputs.output(name)
datasets = [netcdf.open_study(path) for path in snakemake.input.datasets]  # noqa: F821
table = output.table(datasets)
common.write(table, snakemake.output.csv, snakemake.output.md)  # noqa: F821
with open(snakemake.output.html, "w") as handle:  # noqa: F821
    handle.write(common.html_table(name, table))
with open(snakemake.output.caption, "w") as handle:  # noqa: F821
    handle.write(output.table_caption(table, [ds.attrs["study"] for ds in datasets]))
