"""Compile (or load from the cache) every numba kernel; record the time (rule numba_cache)."""
import json
import sys

from wetsim.cli.warmup import warm_up

sys.stdout = sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 (snakemake object)
record = warm_up()
with open(snakemake.output[0], "w") as handle:  # noqa: F821
    json.dump(record, handle, indent=2)
print(record)
