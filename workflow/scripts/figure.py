"""Snakemake script: one paper figure via figures.<module>.make(inputs, tables, output)."""
import importlib

from _log import logged

with logged(snakemake.log[0]):
    module = importlib.import_module(f"figures.{snakemake.params.module}")
    panels = {k: list(v) for k, v in dict(snakemake.params.panels).items()}
    module.make(panels, dict(snakemake.params.tables), snakemake.output.png)
