"""Snakemake script: one paper figure via figures.<module>.make(inputs, tables, output)."""
import importlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from _log import logged  # noqa: E402

with logged(snakemake.log[0]):
    module = importlib.import_module(f"figures.{snakemake.params.module}")
    panels = {k: list(v) for k, v in dict(snakemake.params.panels).items()}
    module.make(panels, dict(snakemake.params.tables), snakemake.output.png)
