"""Snakemake script: paper-vs-ours report via solver.tables.paper_check.make(tables, out_md)."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import paper_check

    paper_check.make(dict(snakemake.params.tables), snakemake.output[0])
