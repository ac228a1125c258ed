"""Snakemake script: one supplementary movie via figures.movies.make_movie(h5_path, mp4_path)."""
from _log import logged

with logged(snakemake.log[0]):
    from figures import movies

    movies.make_movie(snakemake.input.run, snakemake.output[0])
