# Workflow profile: Snakemake loads profiles/default/ (next to the Snakefile) whenever no
# --workflow-profile is given, also together with --profile workflow/profiles/slurm.
# One solver run per core: `snakemake -j2 all` keeps both cores of a small machine busy.
# rerun-incomplete: after Ctrl-C or a kill the same command redoes the jobs that were cut off.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
# greedy job selection: the default ILP scheduler forks the CBC solver at every selection,
# which took about a quarter of a core beside two run jobs (py-spy of a paper build)
scheduler: greedy
