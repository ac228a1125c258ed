# Figures, movies and the paper check, as listed in the figure spec (config/figures.yaml).
# Each figure rule gets the result files of its panels' runs and the tables it asks for.
# They run on the submitting host (localrules), not as cluster jobs: they only read finished runs.


localrules:
    figure,
    movie,
    paper_check,


rule figure:
    input:
        unpack(get_figure_input),
    output:
        png=report(f"{RES}/figures/{{fig}}.png", category="Figures", caption="../report/figure.rst"),
        pdf=f"{RES}/figures/{{fig}}.pdf",
    log:
        f"{LOGS}/figures/{{fig}}.log",
    benchmark:
        f"{BENCH}/figures/{{fig}}.tsv"
    wildcard_constraints:
        fig="fig[0-9][0-9]",
    params:
        module=lambda wildcards: FIG_SPEC[wildcards.fig]["module"],
        panels=get_figure_panels,
        tables=get_figure_tables,
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/figure.py"


rule movie:
    input:
        run=get_movie_input,
        source=module_source("figures.movies"),
    output:
        report(f"{RES}/movies/{{movie}}.mp4", category="Movies", caption="../report/movie.rst"),
    log:
        f"{LOGS}/movies/{{movie}}.log",
    benchmark:
        f"{BENCH}/movies/{{movie}}.tsv"
    wildcard_constraints:
        movie="[A-Za-z0-9_]+",
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/movie.py"


rule paper_check:
    input:
        tables=TABLES.values(),
        compression=COMPRESSION_CSV,
        reference=REFERENCE_INPUT,
        source=module_source("solver.tables.paper_check"),
    output:
        report(PAPER_CHECK, category="Tables", caption="../report/paper_check.rst"),
    log:
        f"{LOGS}/paper_check.log",
    benchmark:
        f"{BENCH}/paper_check.tsv"
    params:
        tables={**TABLES, "compression": COMPRESSION_CSV},
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/paper_check.py"


rule figures:
    input:
        [figure_png(f) for f in FIGS],


rule movies:
    input:
        [f"{RES}/movies/{m}.mp4" for m in MOVIES],


for _fig in FIG_IDS:

    rule:
        name:
            _fig
        input:
            lambda wildcards, fig=_fig: figure_target(fig),
