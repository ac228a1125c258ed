"""The uncertainty study's runs (workflow/rules/uncertainty.smk): per setting of
solver.tables.uncertainty.SETTINGS, its run folders (its numerics tag under results_dir, or
under results_dir/runs/<setting> for a setting of the build's numerics in another
environment), the runs of the plan it reruns and its solver commands' environment."""
import shlex
from pathlib import Path

from solver.tables import uncertainty as unc
from solver.tables.frame import read_table

from . import runspec as rs


def setup(config, runs_csv):
    """({setting: numerics}, {setting: (steady folder, tack folder, runs)}, why): why is the
    one-line reason there are no runs (no R2, fixed steps, no runs.csv yet), else ''."""
    try:
        numerics = unc.settings(config["numerics"])
    except ValueError as exc:
        return {}, {}, str(exc)
    if not Path(runs_csv).exists():
        return numerics, {}, f"{runs_csv} is missing: build it first (snakemake tables)"
    plan = unc.plan(read_table(runs_csv))
    res = config["results_dir"].rstrip("/")
    runs = {}
    for s, num in numerics.items():
        tag = rs.numerics_tag(num, config["steady"], config["tack"])
        if s in unc.ENVIRONMENT:
            tag = f"{s}/{tag}"
        runs[s] = (f"{res}/runs/{tag}/steady", f"{res}/runs/{tag}/tack", unc.runs_of(plan, s))
    return numerics, runs, ""


def environment(setting):
    """`env NAME=value ... ` to put before a setting's solver commands ('' for none)."""
    env = unc.ENVIRONMENT.get(setting)
    return "env " + " ".join(f"{k}={shlex.quote(v)}" for k, v in env.items()) + " " if env else ""


def tack_paths(runs, setting):
    """Result files of a setting's runs."""
    steady_dir, tack_dir, specs = runs[setting]
    return [rs.tack_path(tack_dir, s) for s in specs]


def table_input(runs, why, tables, compression, reference, source, folder):
    """Input of the rule uncertainty_table; ValueError with `why` when there are no runs."""
    if not runs:
        raise ValueError(f"target uncertainty: {why}")
    return {"runs": tables["runs"], "compression": compression, "reference": reference,
            "reruns": [f"{folder}/{s}/runs.csv" for s in runs], "source": source}
