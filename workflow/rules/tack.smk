# Tacking runs. A run's path is a function of its parameters only, so members shared by several
# sets are built once. The sweep, overshoot (figs. 14-15) and slack (fig. 16) runs go `bundle`
# to a job (config/README.md): one rule per bundle, with the bundle's result files as explicit
# outputs, which Snakemake prefers to tack_run's pattern. The figure runs that no set makes
# (most of the quick preset's) are bundled the same way, apart from the set runs. tack_run
# makes the rest (a bundle's lone run, and every run with `bundle: 1`).

#: Bundles {name: runs}; runs of one initial shape each, so a bundle has one input.
TACK_BUNDLES = {}
if config["bundle"] > 1:
    for _prefix, _group in (("", SET_RUNS), ("figures_", FIGURE_ONLY_RUNS)):
        TACK_BUNDLES.update({_prefix + name: runs for name, runs in
                             rs.bundles(_group, config["bundle"], R1_STEADY).items()
                             if len(runs) > 1})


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
        **run_resources("tack"),
    conda:
        "../envs/sail.yaml"
    shell:
        solver_shell("tack --initial {input.initial} {params.args} -o {output}")


for _i, (_name, _runs) in enumerate(TACK_BUNDLES.items()):

    rule:
        name:
            f"tack_bundle_{_i}"
        input:
            initial=steady_path(rs.initial_of(_runs[0], R1_STEADY)),
        output:
            [tack_path(s) for s in _runs],
        log:
            f"{LOGS}/runs/{TAG}/tack/bundles/{_name}.log",
        benchmark:
            f"{BENCH}/runs/{TAG}/tack/bundles/{_name}.tsv"
        params:
            commands=batch_commands(_runs),
        threads: config["threads"]
        resources:
            **run_resources("tack", len(_runs)),
        conda:
            "../envs/sail.yaml"
        shell:
            solver_shell("batch {params.commands}")


rule sweep:
    input:
        [tack_path(s) for s in SWEEP_RUNS],


rule overshoot:
    input:
        [tack_path(s) for s in OVERSHOOT_RUNS],


rule slack:
    input:
        [tack_path(s) for s in SLACK_RUNS],
