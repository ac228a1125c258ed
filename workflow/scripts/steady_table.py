"""Snakemake script: results/tables/steady.csv from every steady run of the preset (solver.tables)."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import write_steady_table

    write_steady_table(list(snakemake.input), snakemake.output[0], sets=dict(snakemake.params.sets))
