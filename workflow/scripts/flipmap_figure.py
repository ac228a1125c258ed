"""Snakemake script: the figure of one flip-boundary map (figures.flipmap.make)."""
from _log import logged

with logged(snakemake.log[0]):
    from figures import flipmap

    i = snakemake.input
    flipmap.make(dict(snakemake.params.map), i.transitions, i.trials,
                 i.reference[0] if i.reference else None, snakemake.output.png)
