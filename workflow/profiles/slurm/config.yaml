# SLURM profile (official snakemake-executor-plugin-slurm), run on the login node (in tmux):
#   python3 workflow/profiles/slurm/run.py all [--configfile config/quick.yaml]
# run.py is `python3 -m snakemake --profile workflow/profiles/slurm` that SIGTERM stops as
# Ctrl-C does (Snakemake cancels its jobs), and that stops a build waiting for a job the plugin
# has lost, naming it (docs/cluster.md). Snakemake submits one job per run, or per bundle
# of set runs (config `bundle`), with sbatch and polls them. Put your partition/account in
# default-resources below (a --default-resources on the command line replaces this list).
executor: slurm
jobs: 200                 # jobs queued at once
latency-wait: 60          # shared-filesystem delay before outputs are visible
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
retries: 1                # resubmit a job that FAILED, was CANCELLED, hit its TIMEOUT or a NODE_FAIL

# Job states from squeue (slurmctld), not sacct (slurmdbd). With sacct the plugin hangs on a
# cluster without accounting (sacct exits 1 and every job is dropped from the poll) and on a
# scancel'led job (state "CANCELLED by <uid>" is taken for running). squeue needs slurmctld's
# MinJobAge (`scontrol show config`) above the plugin's longest poll interval, 180 s; SLURM's
# default is 300 s. Below 3 x the first delay the plugin goes back to sacct.
slurm-status-command: squeue
# First poll 10 s after a submission or a finished job (the plugin's default, 40 s, waits for
# slurmdbd); the interval then grows by 10 s per poll to the plugin's cap, 180 s.
slurm-init-seconds-before-status-checks: 10
# A poll that fails (slurmctld restarting, a timeout) is repeated, one query per 10 s, up to
# 12 times; after that the plugin forgets the jobs it could not read (docs/cluster.md).
max-status-checks-per-second: 0.1
slurm-status-attempts: 12

default-resources:
  runtime: 30             # minutes
  mem_mb: 2000
  cpus_per_task: 1
  # slurm_partition: "<partition>"
  # slurm_account: "<account>"

# The run rules (steady_run, tack_run, the bundles tack_bundle_<i>, flipmap_point) take
# their runtime and mem_mb from the config's `resources`
# (config/README.md) and their threads from its `threads`; tables, figures, movies and the
# paper check are localrules and run on the submitting host.
