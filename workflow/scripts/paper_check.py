"""Snakemake script: paper-vs-ours report via figures.paper_check.make(tables, out_md)."""
from _log import logged

with logged(snakemake.log[0]):
    from figures import paper_check

    paper_check.make(dict(snakemake.params.tables), snakemake.output[0])
