"""Accuracy against cost: table and figure of the convergence ladders, the presets they
propose, and the report captions of all three (rule accuracy_cost; the output module
``wetsim.outputs.accuracy_cost``)."""
import csv
import sys

from wetsim.cases.resolution import PRESET_TARGETS
from wetsim.io import netcdf
from wetsim.outputs import accuracy_cost, common

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
output = snakemake.output  # noqa: F821
rungs = snakemake.params.rungs  # noqa: F821
cases, costs = {}, {}
for rung, case_path, benchmark_path in zip(rungs, snakemake.input.cases,  # noqa: F821
                                           snakemake.input.benchmarks):  # noqa: F821
    cases[rung["case_id"]] = netcdf.open_case(case_path)
    with open(benchmark_path) as handle:
        record = next(csv.DictReader(handle, delimiter="\t"))
    costs[rung["case_id"]] = (float(record["s"]), netcdf.benchmark_number(record["max_rss"]))
table = accuracy_cost.accuracy_table(rungs, cases, costs)
presets = accuracy_cost.propose_presets(table[1], PRESET_TARGETS)
common.write(table, output.table_csv, output.table_md)
common.write(presets, output.presets_csv, output.presets_md)
accuracy_cost.draw_ladders(table, [output.figure_pdf, output.figure_png])
for path, text in ((output.table_html, common.html_table("accuracy_cost", table)),
                   (output.presets_html, common.html_table("accuracy_presets", presets)),
                   (output.figure_caption, accuracy_cost.ladders_caption(table[1])),
                   (output.table_caption, accuracy_cost.accuracy_table_caption(table)),
                   (output.presets_caption, accuracy_cost.presets_caption(presets))):
    with open(path, "w") as handle:
        handle.write(text)
