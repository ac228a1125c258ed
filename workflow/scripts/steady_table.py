"""Snakemake script: results/tables/steady.csv from every steady run of the preset (solver.tables)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from _log import logged  # noqa: E402

with logged(snakemake.log[0]):
    from solver.tables import write_steady_table

    write_steady_table(list(snakemake.input), snakemake.output[0], sets=dict(snakemake.params.sets))
