# Steady shapes (ramp of eq. (13), eq:transientVartheta, then a steady polish): figs. 2, 4, 5,
# 6, 18 and the initial shape of every tack. The shapes that `all` needs go `bundle` to a job,
# the tacks' initial shapes first and apart from the others (so that tacks can start early):
# one rule per bundle, as for tacks (tack.smk); steady_run makes the rest (a flip map's scan
# shapes, a bundle's lone shape, and every shape with `bundle: 1`).

#: Bundles {name: shapes}.
STEADY_BUNDLES = {}
if config["bundle"] > 1:
    _initial = {steady_path(rs.initial_of(s, R1_STEADY)) for s in SET_RUNS + FIGURE_ONLY_RUNS}
    for _key, _group in (("initial", [s for s in ALL_STEADY_RUNS if steady_path(s) in _initial]),
                         ("others", [s for s in ALL_STEADY_RUNS if steady_path(s) not in _initial])):
        if _group:
            STEADY_BUNDLES.update({name: runs for name, runs in
                                   rs.parts(_group, config["bundle"], _key).items()
                                   if len(runs) > 1})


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


for _i, (_name, _runs) in enumerate(STEADY_BUNDLES.items()):

    rule:
        name:
            f"steady_bundle_{_i}"
        output:
            [steady_path(s) for s in _runs],
        log:
            f"{LOGS}/runs/{TAG}/steady/bundles/{_name}.log",
        benchmark:
            f"{BENCH}/runs/{TAG}/steady/bundles/{_name}.tsv"
        params:
            commands=batch_commands(_runs, "steady"),
        threads: config["threads"]
        resources:
            **run_resources("steady", len(_runs)),
        conda:
            "../envs/sail.yaml"
        shell:
            solver_shell("batch {params.commands}")


rule steady:
    input:
        [steady_path(s) for s in STEADY_RUNS],
