# Flip-boundary maps (config `flipmap:`; docs/diagnostics.md): one job per boundary point
# runs the search of solver/flipmap.py, whose trials are ordinary result files; then one
# table pair and one figure per map. Not part of `all`: `snakemake -j2 flipmap`.

wildcard_constraints:
    map="[A-Za-z0-9_]+",


localrules:
    flipmap_table,
    flipmap_tables,
    flipmap_figure,
    flipmap_check,
    flipmap_tf_sample,
    flipmap_tf_check,


rule flipmap_point:
    input:
        get_flipmap_steady,
    output:
        f"{RES}/flipmap/{{map}}/{{point}}.json",
    log:
        f"{LOGS}/flipmap/{{map}}/{{point}}.log",
    benchmark:
        f"{BENCH}/flipmap/{{map}}/{{point}}.tsv"
    wildcard_constraints:
        point="[^/]+",
    params:
        map=lambda wildcards: FLIPMAPS[wildcards.map],
        point=lambda wildcards: FLIPMAP_POINTS[wildcards.map][wildcards.point],
        numerics=config["numerics"],
        steady=STEADY_SETTINGS,
        t_i=config["tack"]["t_i"],
        steady_dir=STEADY_DIR,
        tack_dir=lambda wildcards: flipmap_tack_dir(wildcards.map),
    threads: config["threads"]
    resources:
        **run_resources("flipmap"),
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_point.py"


rule flipmap_table:
    input:
        lambda wildcards: [flipmap_json(wildcards.map, p) for p in FLIPMAP_POINTS[wildcards.map]],
    output:
        transitions=f"{RES}/tables/flipmap/{{map}}/transitions.csv",
        trials=f"{RES}/tables/flipmap/{{map}}/trials.csv",
    log:
        f"{LOGS}/tables/flipmap_{{map}}.log",
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_table.py"


rule flipmap_tables:
    input:
        transitions=[flipmap_tables_of(n)["transitions"] for n in FLIPMAPS],
        trials=[flipmap_tables_of(n)["trials"] for n in FLIPMAPS],
    output:
        transitions=report(f"{RES}/tables/flipmap.csv", category="Flip-boundary maps",
                           caption="../report/flipmap_table.rst"),
        trials=f"{RES}/tables/flipmap_trials.csv",
    log:
        f"{LOGS}/tables/flipmap.log",
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_table.py"


rule flipmap_figure:
    input:
        unpack(lambda wildcards: flipmap_tables_of(wildcards.map)),
        reference=REFERENCE_INPUT,
        source=module_source("figures.flipmap"),
    output:
        png=report(f"{RES}/figures/flipmap_{{map}}.png", category="Flip-boundary maps",
                   caption="../report/flipmap.rst"),
        pdf=f"{RES}/figures/flipmap_{{map}}.pdf",
    log:
        f"{LOGS}/figures/flipmap_{{map}}.log",
    params:
        map=lambda wildcards: FLIPMAPS[wildcards.map],
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_figure.py"


rule flipmap_check:
    input:
        transitions=f"{RES}/tables/flipmap.csv",
        trials=f"{RES}/tables/flipmap_trials.csv",
        runs=TABLES["runs"],
    output:
        f"{RES}/tables/flipmap_consistency.csv",
    log:
        f"{LOGS}/tables/flipmap_consistency.log",
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_check.py"


#: Trials of the t_f check: the bracket ends, rerun to the preset's tack.t_f.
FLIPMAP_TF_SAMPLE = 12


checkpoint flipmap_tf_sample:
    input:
        unpack(lambda wildcards: flipmap_tables_of(wildcards.map)),
    output:
        f"{RES}/tables/flipmap/{{map}}/tf_sample.csv",
    log:
        f"{LOGS}/tables/flipmap_{{map}}_tf_sample.log",
    params:
        n=FLIPMAP_TF_SAMPLE,
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_tf_sample.py"


rule flipmap_tf_check:
    input:
        sample=f"{RES}/tables/flipmap/{{map}}/tf_sample.csv",
        runs=get_flipmap_tf_runs,
    output:
        f"{RES}/tables/flipmap/{{map}}/tf_check.csv",
    log:
        f"{LOGS}/tables/flipmap_{{map}}_tf_check.log",
    params:
        t_f=config["tack"]["t_f"],
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/flipmap_tf_check.py"


rule flipmap:
    input:
        rules.flipmap_tables.output,
        [flipmap_figure_of(n) for n in FLIPMAPS],


for _name in FLIPMAPS:

    rule:
        name:
            f"flipmap_{_name}"
        input:
            flipmap_tables_of(_name).values(),
            flipmap_figure_of(_name),
