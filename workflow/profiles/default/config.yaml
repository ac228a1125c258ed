# Local profile (used automatically by Snakemake 9 when no --profile is given).
# One solver run per core: `snakemake -j2 all` keeps both cores of a small machine busy.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
