# Run the study on a SLURM cluster through snakemake-executor-plugin-slurm
# (pip install -e '.[test]' installs it), from the repository root on a
# filesystem the compute nodes share:
#
#   snakemake --profile profiles/slurm
#
# Account and partition are the site's: give them as default resources, e.g.
#
#   snakemake --profile profiles/slurm --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
#
# (or add them under default-resources below). Without them the plugin submits
# without -A and to the cluster's default partition (sinfo's "*"). Per-rule
# resources are under set-resources, so --default-resources replaces none of them.
# Snakemake also applies the workflow profile profiles/default, whose keys
# (cores, keep-going, rerun-incomplete, printshellcmds) take precedence over these.
executor: slurm
jobs: 100                 # SLURM jobs queued or running at a time
latency-wait: 60          # s to wait for outputs to appear on a shared filesystem
rerun-incomplete: true
keep-going: true
printshellcmds: true

# Clusters without an accounting database (slurmdbd): job status from squeue,
# which keeps finished jobs for MinJobAge (default 300 s) after they end.
slurm-status-command: squeue
slurm-no-account: true    # (plugin 2.8.0 accepts it but does not read it: with no
                          # slurm_account it tries sacct, warns, submits without -A)
# the jobs are short (DFT cases 1-360 s): look at the queue often
# (the plugin waits 10 s more each round in which no job ended, up to 180 s)
slurm-init-seconds-before-status-checks: 10

# Memory from measured job costs: a DFT case's script peaks at 215-345 MB
# (results/benchmarks/cases/*.tsv of the default study, 2026-12-14); a whole SLURM
# job (two Snakemake processes, srun, the script) peaked at 770 MB (DFT, fast), 700 MB
# (numba_cache) on the one-node test cluster (RSS summed over the job's
# processes, 2026-12-15). solve_case keeps its own runtime (time_limit // 60 + 5
# min) and threads (1); runtime elsewhere is minutes, 30 times what the jobs took.
default-resources:
  - mem_mb=1000
  - runtime=15
set-resources:
  numba_cache:            # compiles the numba kernels once (or loads them): < 1 min
    mem_mb: 1000
    runtime: 15
    cpus_per_task: 1
  solve_case:
    mem_mb: 1500
    cpus_per_task: 1
# Local jobs: a SLURM job costs seconds of scheduling and Snakemake start-up. The
# analytic and continuum cases (a millisecond, a second) and the datasets, figures, tables
# and the accuracy-cost outputs (seconds each) are no SLURM jobs: they are local rules, run
# in this Snakemake's process (force-use-threads, from profiles/default), one at a time.
# The numba warm-up and each DFT case (1 s to minutes) are SLURM jobs of their own
# (docs/cluster.md).
