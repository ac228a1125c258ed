"""Snakemake script: the flip-map tables, of one map (from its points' JSON files) or of
every map (the per-map tables concatenated); solver.tables.flipmap."""
from _log import logged

with logged(snakemake.log[0]):
    from solver.tables import flipmap

    out = snakemake.output
    if "map" in snakemake.wildcards.keys():
        flipmap.write_tables(list(snakemake.input), out.transitions, out.trials)
    else:
        flipmap.concat_csv(list(snakemake.input.transitions), out.transitions)
        flipmap.concat_csv(list(snakemake.input.trials), out.trials)
