# Reproduce "Sail dynamics during tacking maneuvers" (Mavroyiakoumou & Alben): README.md.
#   snakemake -j2 all                                  # paper preset (config/config.yaml)
#   snakemake -j2 all --configfile config/quick.yaml   # quick preset, same DAG shape
#   snakemake -j2 uncertainty                          # after all: Table I's cells rerun (docs/validation.md)
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/steady.smk"
include: "workflow/rules/tack.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/flipmap.smk"
include: "workflow/rules/uncertainty.smk"


rule all:
    default_target: True
    input:
        rules.steady.input,
        rules.sweep.input,
        rules.overshoot.input,
        rules.slack.input,
        rules.tables.input,
        rules.figures.input,
        rules.movies.input,
        PAPER_CHECK,
