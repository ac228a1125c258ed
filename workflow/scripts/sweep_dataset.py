"""Snakemake script: results/tables/sweep.nc, the time series of every sweep run (solver.tables.sweep)."""
from _log import logged

with logged(snakemake.log[0]):
    import time

    from solver.tables.sweep import write_sweep

    start = time.perf_counter()
    names = write_sweep(list(snakemake.input), snakemake.output[0])
    print(f"{len(names)} runs in {snakemake.output[0]} ({time.perf_counter() - start:.1f} s)")
