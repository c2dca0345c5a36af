"""Solve one case of the study and write its netCDF file (rule solve_case)."""
import sys

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cli.main import StepPrinter
from wetsim.io import case_file
from wetsim.kernels.jit import set_threads

# line-buffered: the continuation steps reach the log as they happen
sys.stdout = sys.stderr = open(snakemake.log[0], "w", buffering=1)  # noqa: F821 (snakemake object)
set_threads(snakemake.threads)  # noqa: F821
case = case_from_mapping(snakemake.params.case)  # noqa: F821
time_limit = snakemake.resources.time_limit  # noqa: F821
print(f"time limit: {time_limit} s")
result = solver.solve_case(case, time_limit=time_limit, progress=StepPrinter(sys.stderr))
case_file.write_case(result, snakemake.output[0])  # noqa: F821
print(result.summary())
