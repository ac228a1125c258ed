# How certain each Table I cell is (target `uncertainty`, not in `all`): the sweep runs of the
# mixed cells and every compressed or failed sweep run (solver.tables.uncertainty.plan, from
# the build's runs.csv) rerun under each of solver.tables.uncertainty.SETTINGS, each setting in
# its own run folder (its numerics tag) beside the build's; blas_other, the build's numerics
# with another CPU's BLAS kernels, in runs/blas_other/<numerics tag>. Build `all` (or `tables`) first:
# the plan is read from runs.csv when the workflow is parsed.
from workflow.lib import uncertainty as unc_runs

localrules:
    uncertainty_table,
    uncertainty,


UNCERTAINTY_DIR = f"{RES}/tables/uncertainty"
UNCERTAINTY_OUT = {
    "csv": f"{UNCERTAINTY_DIR}/table1_ranges.csv",
    "md": f"{UNCERTAINTY_DIR}/table1_ranges.md",
    "settings": f"{UNCERTAINTY_DIR}/settings.csv",
    "sensitive": f"{UNCERTAINTY_DIR}/sensitive.csv",
    "figure": f"{UNCERTAINTY_DIR}/sensitive.png",
    "paper_check": f"{UNCERTAINTY_DIR}/paper_check_ranges.md",
}


UNCERTAINTY_NUMERICS, UNCERTAINTY_RUNS, _UNCERTAINTY_WHY = unc_runs.setup(config, TABLES["runs"])


for _s, (_steady_dir, _tack_dir, _runs) in UNCERTAINTY_RUNS.items():
    _num = UNCERTAINTY_NUMERICS[_s]
    # through params, which are evaluated here: a `shell:` expression is evaluated again when
    # the job runs, and would see the loop's last setting
    _env = unc_runs.environment(_s)
    # one job per steady shape: a plan that gains shapes leaves the finished ones as they are
    for _shape in rs.unique([rs.initial_of(r, R1_STEADY) for r in _runs]):
        _name = rs.steady_name(_shape).removesuffix(".h5")

        rule:
            name:
                f"uncertainty_steady_{_s}_{_name}"
            output:
                rs.steady_path(_steady_dir, _shape),
            log:
                f"{LOGS}/uncertainty/{_s}/steady/{_name}.log",
            benchmark:
                f"{BENCH}/uncertainty/{_s}/steady/{_name}.tsv"
            params:
                args=steady_args(_shape, _num),
                env=_env,
            threads: config["threads"]
            resources:
                **run_resources("steady"),
            conda:
                "../envs/sail.yaml"
            shell:
                solver_shell("steady {params.args} -o {output}", "{params.env}")

    for _j, (_name, _part) in enumerate(rs.bundles(_runs, config["bundle"], R1_STEADY).items()):

        rule:
            name:
                f"uncertainty_tack_{_s}_{_j}"
            input:
                initial=rs.steady_path(_steady_dir, rs.initial_of(_part[0], R1_STEADY)),
            output:
                [rs.tack_path(_tack_dir, s) for s in _part],
            log:
                f"{LOGS}/uncertainty/{_s}/tack/{_name}.log",
            benchmark:
                f"{BENCH}/uncertainty/{_s}/tack/{_name}.tsv"
            params:
                commands=batch_commands(_part, "tack", _num),
                env=_env,
            threads: config["threads"]
            resources:
                **run_resources("tack", len(_part)),
            conda:
                "../envs/sail.yaml"
            shell:
                solver_shell("batch {params.commands}", "{params.env}")

    rule:
        name:
            f"uncertainty_runs_{_s}"
        localrule: True
        input:
            unc_runs.tack_paths(UNCERTAINTY_RUNS, _s),
        output:
            f"{UNCERTAINTY_DIR}/{_s}/runs.csv",
        log:
            f"{LOGS}/uncertainty/{_s}/runs.log",
        threads: 2
        params:
            sets={p: "sweeps:uncertainty" for p in unc_runs.tack_paths(UNCERTAINTY_RUNS, _s)},
        conda:
            "../envs/sail.yaml"
        script:
            "../scripts/runs_table.py"


rule uncertainty_table:
    input:
        unpack(lambda wildcards: unc_runs.table_input(
            UNCERTAINTY_RUNS, _UNCERTAINTY_WHY, TABLES, COMPRESSION_CSV, REFERENCE_INPUT,
            module_source("solver.tables.uncertainty"), UNCERTAINTY_DIR)),
    output:
        **UNCERTAINTY_OUT,
    log:
        f"{LOGS}/uncertainty/table.log",
    params:
        settings=list(UNCERTAINTY_RUNS),
        tables={**TABLES, "compression": COMPRESSION_CSV},
    conda:
        "../envs/sail.yaml"
    script:
        "../scripts/uncertainty.py"


rule uncertainty:
    input:
        UNCERTAINTY_OUT.values(),
