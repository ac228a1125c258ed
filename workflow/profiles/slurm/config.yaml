# SLURM profile (official snakemake-executor-plugin-slurm):
#   snakemake all --profile workflow/profiles/slurm [--configfile config/quick.yaml]
# Run it on the login node (inside tmux/screen): Snakemake submits one job per run, or per
# bundle of set runs (config `bundle`), with sbatch and polls them. Put your partition/account in default-resources below (a
# --default-resources on the command line would replace this whole list).
executor: slurm
jobs: 200                 # jobs queued at once
latency-wait: 60          # shared-filesystem delay before outputs are visible
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
retries: 1                # resubmit a job killed e.g. by a node failure

default-resources:
  runtime: 30             # minutes
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_partition: "<partition>"
  # slurm_account: "<account>"

# Per-rule resources of the two rules that become SLURM jobs; tables, figures, movies and
# the paper check are localrules and run on the submitting host. A paper-resolution
# tack run is single-threaded and needs about 220 MB (measured max_rss, results/benchmarks);
# runtime is its wall-time limit in minutes, generous against the measured 10 s - 2 min per
# run (docs/performance.md). The bundle rules (tack_bundle_<i>, generated, so not nameable
# here) take the config's resources.tack instead, runtime times their number of runs.
set-threads:
  steady_run: 1
  tack_run: 1
set-resources:
  steady_run:
    runtime: 30
    mem_mb: 1000
    cpus_per_task: 1
  tack_run:
    runtime: 120
    mem_mb: 1000
    cpus_per_task: 1
  flipmap_point:          # one boundary point of a flip map: its ~11 trials one after another
    runtime: 360
    mem_mb: 1000
    cpus_per_task: 1
