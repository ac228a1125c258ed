"""Snakemake script: paper-vs-ours report via solver.tables.paper_check.make(tables, out_md)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from _log import logged  # noqa: E402

with logged(snakemake.log[0]):
    from solver.tables import paper_check

    paper_check.make(dict(snakemake.params.tables), snakemake.output[0])
