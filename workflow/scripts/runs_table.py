"""Snakemake script: results/tables/runs.csv and runs.parquet from every tack run (solver.tables)."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import write_runs_table

    write_runs_table(list(snakemake.input), snakemake.output[0], sets=dict(snakemake.params.sets),
                     processes=snakemake.threads)
