"""Snakemake script: Table I's per-cell ranges, the sensitive runs and the paper check with
the ranges, via solver.tables.uncertainty.make."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import uncertainty

    inp = snakemake.input
    uncertainty.make(inp.runs, dict(zip(snakemake.params.settings, inp.reruns)),
                     dict(snakemake.output), tables=dict(snakemake.params.tables))
