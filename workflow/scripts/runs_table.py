"""Snakemake script: results/tables/runs.csv and runs.parquet from every tack run (solver.tables).

The job's threads summarise the files in as many worker processes, each with single-threaded
linear algebra (set before numpy loads): workers of several threads each are slower than
one process, the matrix products of a summary being small."""
import os

os.environ.update(dict.fromkeys(("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"), "1"))

from _log import logged  # noqa: E402

with logged(snakemake.log[0]):
    from solver.tables import write_runs_table

    write_runs_table(list(snakemake.input), snakemake.output[0], sets=dict(snakemake.params.sets),
                     processes=snakemake.threads)
