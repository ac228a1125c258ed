"""Snakemake script: results/tables/compression.csv from the sweep runs (solver.tables.compression)."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import compression

    compression.write(list(snakemake.input), snakemake.output[0])
