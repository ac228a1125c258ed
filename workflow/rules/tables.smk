# Tables (results/tables), computed by solver/tables/: runs.csv, steady.csv and the same typed,
# runs.parquet, steady.parquet (runs.py), compression.csv (compression.py), table1 (table1.py)
# and sweep.nc (sweep.py).
# Tables run on the submitting host (localrules), not as cluster jobs: they only read finished runs.


localrules:
    runs_table,
    steady_table,
    make_table1,
    compression_table,
    sweep_dataset,


rule runs_table:
    input:
        [tack_path(s) for s in SET_RUNS],
    output:
        csv=report(TABLES["runs"], category="Tables", caption="../report/runs.rst"),
        parquet=TYPED_TABLES["runs"],
    log:
        f"{LOGS}/tables/runs.log",
    benchmark:
        f"{BENCH}/tables/runs.tsv"
    # it waits for every tack and the figures wait for it: summarise the files side by side
    # (Snakemake gives a job at most --cores threads)
    threads: 8
    params:
        sets=set_memberships([tack_path(s) for s in SET_RUNS]),
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/runs_table.py"


rule steady_table:
    input:
        [steady_path(s) for s in STEADY_RUNS],
    output:
        csv=report(TABLES["steady"], category="Tables", caption="../report/steady.rst"),
        parquet=TYPED_TABLES["steady"],
    log:
        f"{LOGS}/tables/steady.log",
    benchmark:
        f"{BENCH}/tables/steady.tsv"
    params:
        sets=set_memberships([steady_path(s) for s in STEADY_RUNS]),
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/steady_table.py"


rule compression_table:
    input:
        [tack_path(s) for s in SWEEP_RUNS],
    output:
        COMPRESSION_CSV,
    log:
        f"{LOGS}/tables/compression.log",
    benchmark:
        f"{BENCH}/tables/compression.tsv"
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/compression_table.py"


rule make_table1:
    input:
        runs=TABLES["runs"],
        compression=COMPRESSION_CSV,
        reference=REFERENCE_INPUT,
        source=module_source("solver.tables.table1"),
    output:
        csv=report(TABLES["table1"], category="Tables", caption="../report/table1.rst"),
        md=report(TABLE1_MD, category="Tables", caption="../report/table1.rst"),
        tex=TABLE1_TEX,
    log:
        f"{LOGS}/tables/table1.log",
    benchmark:
        f"{BENCH}/tables/table1.tsv"
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/table1.py"


rule table1:
    input:
        TABLES["table1"],
        TABLE1_MD,


rule tables:
    input:
        TABLES.values(),
        TYPED_TABLES.values(),
        TABLE1_MD,
        COMPRESSION_CSV,


rule sweep_dataset:
    input:
        [tack_path(s) for s in SWEEP_RUNS],
    output:
        SWEEP_NC,
    log:
        f"{LOGS}/tables/sweep.log",
    benchmark:
        f"{BENCH}/tables/sweep.tsv"
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/sweep_dataset.py"


rule export:
    input:
        SWEEP_NC,
        TYPED_TABLES.values(),
