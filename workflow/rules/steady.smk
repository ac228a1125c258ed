# Steady shapes (ramp of eq. (13), eq:transientVartheta, then a steady polish): figs. 2, 4, 5,
# 6, 18 and the initial shape of every tack.


rule steady_run:
    output:
        f"{STEADY_DIR}/{rs.STEADY_PATTERN}",
    log:
        f"{LOGS}/runs/{TAG}/steady/{rs.STEADY_PATTERN}.log",
    benchmark:
        f"{BENCH}/runs/{TAG}/steady/{rs.STEADY_PATTERN}.tsv"
    params:
        args=steady_args,
    threads: config["threads"]
    resources:
        **run_resources("steady"),
    conda:
        "../envs/sail.yaml"
    shell:
        solver_shell("steady {params.args} -o {output}")


rule steady:
    input:
        [steady_path(s) for s in STEADY_RUNS],
