"""Snakemake script: Table I (csv, md, tex) from runs.csv and compression.csv via
solver.tables.table1.make."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import table1

    out = snakemake.output
    table1.make(snakemake.input.runs, out.csv, out.md, out.tex,
                compression=snakemake.input.compression)
