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

# The run rules (steady_run, tack_run, the bundles tack_bundle_<i>, flipmap_point) take
# their runtime and mem_mb from the config's `resources`
# (config/README.md) and their threads from its `threads`; tables, figures, movies and the
# paper check are localrules and run on the submitting host.
