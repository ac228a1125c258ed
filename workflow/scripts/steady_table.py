"""Snakemake script: results/tables/steady.csv and steady.parquet from every steady run (solver.tables)."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import write_steady_table

    write_steady_table(list(snakemake.input), snakemake.output[0], sets=dict(snakemake.params.sets))
