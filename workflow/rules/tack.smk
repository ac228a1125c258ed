# Tacking runs: one rule for the sweep, overshoot (figs. 14-15), slack (fig. 16) and figure runs.
# A run's path is a function of its parameters only, so members shared by several sets are built once.


rule tack_run:
    input:
        initial=get_initial,
    output:
        f"{TACK_DIR}/{rs.TACK_PATTERN}",
    log:
        f"{LOGS}/runs/{TAG}/tack/{rs.TACK_PATTERN}.log",
    benchmark:
        f"{BENCH}/runs/{TAG}/tack/{rs.TACK_PATTERN}.tsv"
    params:
        args=tack_args,
    threads: config["threads"]
    resources:
        mem_mb=resource("tack", "mem_mb", 4000),
        runtime=resource("tack", "runtime", 720),
    conda:
        "../envs/sail.yaml"
    shell:
        "NUMBA_NUM_THREADS={threads} OMP_NUM_THREADS={threads} MKL_NUM_THREADS={threads} "
        "OPENBLAS_NUM_THREADS={threads} "
        "python3 -m solver tack --initial {input.initial} {params.args} -o {output} > {log} 2>&1"


rule sweep:
    input:
        [tack_path(s) for s in SWEEP_RUNS],


rule overshoot:
    input:
        [tack_path(s) for s in OVERSHOOT_RUNS],


rule slack:
    input:
        [tack_path(s) for s in SLACK_RUNS],
