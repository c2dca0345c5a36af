"""What the pipeline's drawing rules run (``workflow/rules``): a figure, a table or the
accuracy-cost outputs from their input files, with their report captions.  No output of
its own (the registry, :mod:`wetsim.outputs`, lists none here).

The rules run these in Snakemake's own process, one at a time (``workflow/rules/common.smk``,
``in_process``): no Python start-up and no imports per job.
"""

import csv

from wetsim import outputs
from wetsim.cases.resolution import PRESET_TARGETS
from wetsim.io import netcdf
from wetsim.outputs import accuracy_cost, common


def write_text(path, text):
    with open(path, "w") as handle:
        handle.write(text)


def write_dataset(case_paths, study, path):
    """The dataset of ``study`` from its case files (:func:`wetsim.io.netcdf.write_study`)."""
    netcdf.write_study(case_paths, study, path)


def write_figure(name, dataset_paths, case_paths, pdf, png, caption, options=None):
    """Figure ``name`` (``wetsim.outputs.<name>``) drawn from the study datasets and case
    files at the paths, as PDF and PNG, and its caption with the measured comparisons;
    ``options``: the keyword arguments of its draw and caption (a scene's length unit)."""
    figure = outputs.output(name)
    datasets = [netcdf.open_study(path) for path in dataset_paths]
    cases = [netcdf.open_case(path) for path in case_paths]
    options = dict(options or {})
    figure.draw(datasets, cases, [pdf, png], **options)
    write_text(caption, figure.figure_caption(datasets, **options))


def write_table(name, dataset_paths, csv_path, md_path, html_path, caption):
    """Table ``name`` computed from the study datasets at the paths, as CSV, Markdown and
    HTML, and its caption with the measured comparisons."""
    output = outputs.output(name)
    datasets = [netcdf.open_study(path) for path in dataset_paths]
    table = output.table(datasets)
    common.write(table, csv_path, md_path)
    write_text(html_path, common.html_table(name, table))
    write_text(caption, output.table_caption(table, [ds.attrs["study"] for ds in datasets]))


def write_accuracy_cost(rungs, case_paths, benchmark_paths, paths):
    """What accuracy costs in time (:mod:`wetsim.outputs.accuracy_cost`): the ladders'
    table and figure and the presets they propose, from the rungs' case files and
    Snakemake's benchmark records of their jobs; ``paths`` by output name (the rule's)."""
    cases, costs = {}, {}
    for rung, case_path, benchmark_path in zip(rungs, case_paths, benchmark_paths):
        cases[rung["case_id"]] = netcdf.open_case(case_path)
        with open(benchmark_path) as handle:
            record = next(csv.DictReader(handle, delimiter="\t"))
        costs[rung["case_id"]] = (float(record["s"]), netcdf.benchmark_number(record["max_rss"]))
    table = accuracy_cost.accuracy_table(rungs, cases, costs)
    presets = accuracy_cost.propose_presets(table[1], PRESET_TARGETS)
    common.write(table, paths["table_csv"], paths["table_md"])
    common.write(presets, paths["presets_csv"], paths["presets_md"])
    accuracy_cost.draw_ladders(table, [paths["figure_pdf"], paths["figure_png"]])
    for name, text in (("table_html", common.html_table("accuracy_cost", table)),
                       ("presets_html", common.html_table("accuracy_presets", presets)),
                       ("figure_caption", accuracy_cost.ladders_caption(table[1])),
                       ("table_caption", accuracy_cost.accuracy_table_caption(table)),
                       ("presets_caption", accuracy_cost.presets_caption(presets))):
        write_text(paths[name], text)
