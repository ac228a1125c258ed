"""Snakemake script: one supplementary movie via figures.movies.make_movie(h5_path, mp4_path)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from _log import logged  # noqa: E402

with logged(snakemake.log[0]):
    from figures import movies

    movies.make_movie(snakemake.input.run, snakemake.output[0])
