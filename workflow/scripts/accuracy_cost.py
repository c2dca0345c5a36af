"""Accuracy against cost: table and figure of the convergence ladders, the presets they
propose, and the report captions of all three (rule accuracy_cost)."""
import csv
import sys

from wetsim import accuracy, captions, io, plotting, tables
from wetsim.resolution import PRESET_TARGETS

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
output = snakemake.output  # noqa: F821
rungs = snakemake.params.rungs  # noqa: F821
cases, costs = {}, {}
for rung, case_path, benchmark_path in zip(rungs, snakemake.input.cases,  # noqa: F821
                                           snakemake.input.benchmarks):  # noqa: F821
    cases[rung["case_id"]] = io.open_case(case_path)
    with open(benchmark_path) as handle:
        record = next(csv.DictReader(handle, delimiter="\t"))
    costs[rung["case_id"]] = (float(record["s"]), io.benchmark_number(record["max_rss"]))
table = accuracy.accuracy_table(rungs, cases, costs)
presets = accuracy.propose_presets(table[1], PRESET_TARGETS)
tables.write(table, output.table_csv, output.table_md)
tables.write(presets, output.presets_csv, output.presets_md)
plotting.accuracy_cost(table, [output.figure_pdf, output.figure_png])
for path, text in ((output.table_html, captions.html_table("accuracy_cost", table)),
                   (output.presets_html, captions.html_table("accuracy_presets", presets)),
                   (output.figure_caption, captions.accuracy_cost_figure(table[1])),
                   (output.table_caption, captions.accuracy_cost_table(table)),
                   (output.presets_caption, captions.accuracy_presets_table(presets))):
    with open(path, "w") as handle:
        handle.write(text)
