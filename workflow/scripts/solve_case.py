"""Solve one case of the study and write its netCDF file (rule solve_case)."""
import sys

from wetsim import io, solver
from wetsim._jit import set_threads
from wetsim.cli import StepPrinter
from wetsim.scene import case_from_mapping

# line-buffered: the continuation steps reach the log as they happen
sys.stdout = sys.stderr = open(snakemake.log[0], "w", buffering=1)  # noqa: F821 (snakemake object)
set_threads(snakemake.threads)  # noqa: F821
case = case_from_mapping(snakemake.params.case)  # noqa: F821
result = solver.solve_case(case, time_limit=snakemake.resources.time_limit,  # noqa: F821
                           progress=StepPrinter(sys.stderr))
io.write_case(result, snakemake.output[0])  # noqa: F821
print(f"{case.case_id()}: status={result.status} residual={result.residual:.3g} "
      f"iterations={result.iterations} wall_time={result.wall_time:.3g} s {result.reason}")
