"""Combine the case files of one study into its dataset (rule study_dataset)."""
import sys

from wetsim.io import netcdf

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
netcdf.write_study(snakemake.input, snakemake.params.study, snakemake.output[0])  # noqa: F821
