"""Snakemake script: the trials of a map's t_f check, the ends of its brackets
(solver.tables.flipmap.boundary_sample), one row each."""
from _log import logged

with logged(snakemake.log[0]):
    import pandas as pd

    from solver.files import atomic_path
    from solver.tables.flipmap import boundary_sample

    sample = boundary_sample(pd.read_csv(snakemake.input.transitions),
                             pd.read_csv(snakemake.input.trials), snakemake.params.n)
    with atomic_path(snakemake.output[0]) as tmp:
        sample.to_csv(tmp, index=False)
    print(f"{len(sample)} trials to rerun to the preset's t_f")
