# Configuration checks, run lists and input functions. Run naming: workflow/lib/runspec.py.
import shlex
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

# Snakemake puts the Snakefile's folder, the repository root, on sys.path
from workflow.lib import configcheck
from workflow.lib import flipmaps as fm
from workflow.lib import runspec as rs
from solver import numerics as solver_numerics
from solver.flipmap import scan_values

validate(config, schema="../schemas/config.schema.yaml")

REPO = Path(workflow.basedir)
configcheck.check(config, REPO)
# Every job imports the project from this checkout, as PYTHONPATH: the conda env
# (workflow/envs/sail.yaml) holds only third-party packages, and Snakemake drops an inherited
# PYTHONPATH there. A prefix, not part of any rule's command, so finished runs stay current.
shell.prefix(f"export PYTHONPATH={shlex.quote(str(REPO))}; set -euo pipefail; ")

RES = config["results_dir"].rstrip("/")
TAG = rs.numerics_tag(config["numerics"], config["steady"], config["tack"])
STEADY_DIR = f"{RES}/runs/{TAG}/steady"
TACK_DIR = f"{RES}/runs/{TAG}/tack"
LOGS = f"{RES}/logs"
BENCH = f"{RES}/benchmarks"
TABLES = {
    "runs": f"{RES}/tables/runs.csv",
    "steady": f"{RES}/tables/steady.csv",
    "table1": f"{RES}/tables/table1.csv",
}
#: runs.csv and steady.csv typed (solver.tables.runs.parquet_of), written by the same rules.
TYPED_TABLES = {"runs": f"{RES}/tables/runs.parquet", "steady": f"{RES}/tables/steady.parquet"}
#: The sweep runs' time series in one netCDF-4 file (solver.tables.sweep; target `export`).
SWEEP_NC = f"{RES}/tables/sweep.nc"
#: When each sweep run is first compressed, at several thresholds (solver.tables.compression).
COMPRESSION_CSV = f"{RES}/tables/compression.csv"
TABLE1_MD = f"{RES}/tables/table1.md"
TABLE1_TEX = f"{RES}/tables/table1.tex"
PAPER_CHECK = f"{RES}/paper_check.md"
FIG_IDS = [f"fig{i:02d}" for i in range(1, 19)]

wildcard_constraints:
    R1=rs.NUMBER,
    R3=rs.NUMBER,
    T0=rs.NUMBER,
    A=rs.NUMBER,
    tack_time=rs.NUMBER,
    xi=rs.NUMBER,
    sigma=rs.NUMBER,
    chord=rs.NUMBER,


def _config_error(key, message):
    raise ValueError(f"config key {key}: {message}")


def _named_grids(key, grids, label, expand):
    """Expanded runs of a list of named grids, and run -> membership labels '<label>:<name>'."""
    names = [g["name"] for g in grids]
    for n in names:
        if names.count(n) > 1:
            _config_error(key, f"grid name {n!r} is used twice")
    runs, labels = [], {}
    for grid in grids:
        for spec in expand(grid):
            labels.setdefault(tuple(sorted(spec.items())), []).append(f"{label}:{grid['name']}")
            runs.append(spec)
    return rs.unique(runs), labels


R1_STEADY = config["steady"]["R1"]
SWEEP_RUNS, _sweep_labels = _named_grids("sweeps", config["sweeps"], "sweeps", rs.tack_grid)
OVERSHOOT_RUNS, _overshoot_labels = _named_grids("overshoot", config["overshoot"], "overshoot",
                                                 rs.tack_grid)
SLACK_RUNS, _slack_labels = _named_grids("slack", config["slack"], "slack", rs.tack_grid)
SET_RUNS = rs.unique(SWEEP_RUNS + OVERSHOOT_RUNS + SLACK_RUNS)
_steady_runs, _steady_labels = _named_grids("steady.sets", config["steady"]["sets"], "steady",
                                            lambda grid: rs.steady_grid(grid, R1_STEADY))
INITIAL_RUNS = rs.unique([rs.initial_of(s, R1_STEADY) for s in SET_RUNS])
for _s in INITIAL_RUNS:
    _steady_labels.setdefault(tuple(sorted(_s.items())), []).append("initial")
STEADY_RUNS = rs.unique(_steady_runs + INITIAL_RUNS)


def steady_path(spec):
    return rs.steady_path(STEADY_DIR, spec)


def tack_path(spec):
    return rs.tack_path(TACK_DIR, spec)


def run_path(spec):
    """Result path of a figure-spec run (kind steady or tack)."""
    kind = spec.get("kind")
    if kind == "steady":
        return steady_path(rs.steady_spec(spec, R1_STEADY))
    if kind == "tack":
        return tack_path(rs.tack_spec(spec))
    raise rs.SpecError(f"run spec {spec}: kind must be 'steady' or 'tack'")


def set_memberships(paths):
    """Result path -> ';'-joined set labels of the given runs, for runs.csv and steady.csv."""
    out = {}
    for labels, path_of in ((_sweep_labels, tack_path), (_overshoot_labels, tack_path),
                            (_slack_labels, tack_path), (_steady_labels, steady_path)):
        for key, names in labels.items():
            path = path_of(dict(key))
            out.setdefault(path, [])
            out[path].extend(n for n in names if n not in out[path])
    return {p: ";".join(out[p]) for p in paths if p in out}


# ---- figure spec (config/figures.yaml; contract in docs/interfaces.md)

def _load_figure_spec():
    path = Path(config["figures"]["spec"])
    if not path.is_absolute():
        path = REPO / path
    with open(path) as f:
        spec = yaml.safe_load(f) or {}
    try:
        validate(spec, schema="../schemas/figures.schema.yaml", set_default=False)
    except WorkflowError as exc:
        raise WorkflowError(f"figure spec {path} (schema: workflow/schemas/figures.schema.yaml)",
                            exc) from None
    limit = config["figures"]["max_runs_per_panel"]
    out = {}
    for item, entry in spec.items():
        specs = {panel: runs[:limit] for panel, runs in entry["panels"].items()}
        panels = {panel: [run_path(r) for r in runs] for panel, runs in specs.items()}
        out[item] = {"module": entry["module"], "panels": panels, "specs": specs,
                     "tables": entry["tables"]}
    return out


FIG_SPEC = _load_figure_spec()


def _check_figure_times():
    t_i, t_f = config["tack"]["t_i"], config["tack"]["t_f"]
    for item, entry in FIG_SPEC.items():
        for panel, runs in entry["specs"].items():
            for spec in runs:
                if spec.get("kind") == "tack" and t_f <= t_i + float(spec["tack_time"]):
                    _config_error("tack.t_f", f"t_f = {t_f} must exceed t_i + tack_time = "
                                  f"{t_i + float(spec['tack_time'])} of {item} panel {panel} "
                                  f"({config['figures']['spec']})")


_check_figure_times()
FIGS = [f for f in FIG_IDS if f in FIG_SPEC]
_movie_panels = FIG_SPEC.get("movies", {}).get("panels", {})
MOVIES = {name: paths[0] for name, paths in _movie_panels.items() if paths}
if config["figures"]["max_movies"] is not None:
    MOVIES = dict(list(MOVIES.items())[: config["figures"]["max_movies"]])

#: Runs of the figures and movies the preset draws (a movie draws the first run of its panel).
_drawn = ([r for f in FIGS for runs in FIG_SPEC[f]["specs"].values() for r in runs]
          + [FIG_SPEC["movies"]["specs"][name][0] for name in MOVIES])
_set_paths = {tack_path(s) for s in SET_RUNS}
#: Their tack runs that are not set runs, in the spec's order.
FIGURE_ONLY_RUNS = [s for s in rs.unique(rs.tack_spec(r) for r in _drawn if r.get("kind") == "tack")
                    if tack_path(s) not in _set_paths]
#: Every steady shape the preset's `all` makes: the steady sets', the tacks' initial shapes,
#: and those the figures draw.
ALL_STEADY_RUNS = rs.unique(STEADY_RUNS + [rs.initial_of(s, R1_STEADY) for s in FIGURE_ONLY_RUNS]
                            + [rs.steady_spec(r, R1_STEADY) for r in _drawn
                               if r.get("kind") == "steady"])


def figure_png(fig):
    return f"{RES}/figures/{fig}.png"


def figure_target(fig):
    """Input of the figNN target rule: the PNG, or a clear error when the spec lacks it."""
    if fig not in FIG_SPEC:
        raise ValueError(f"{fig} is not in the figure spec {config['figures']['spec']}")
    return figure_png(fig)


# ---- input functions and parameters

def get_initial(wildcards):
    spec = {"R1": R1_STEADY, "R3": float(wildcards.R3), "T0": float(wildcards.T0),
            "A": float(wildcards.A)}
    return steady_path(spec)


def get_figure_panels(wildcards):
    return FIG_SPEC[wildcards.fig]["panels"]


def get_figure_tables(wildcards):
    return {t: TABLES[t] for t in FIG_SPEC[wildcards.fig]["tables"]}


def get_figure_input(wildcards):
    runs = sorted({p for paths in get_figure_panels(wildcards).values() for p in paths})
    return {"runs": runs, "tables": list(get_figure_tables(wildcards).values()),
            "source": get_figure_source(wildcards)}


REFERENCE = REPO / "config" / "paper_reference.yaml"
REFERENCE_INPUT = [str(REFERENCE)] if REFERENCE.exists() else []


def module_source(module):
    """A module's source file (dotted name), as an input: editing it rebuilds the output."""
    path = REPO.joinpath(*module.split(".")).with_suffix(".py")
    return [str(path)] if path.exists() else []


def get_figure_source(wildcards):
    return module_source(f"figures.{FIG_SPEC[wildcards.fig]['module']}")


def get_movie_input(wildcards):
    return MOVIES[wildcards.movie]


def numerics_args(numerics=None):
    """CLI flags that state every numerics setting of the config's `numerics:`, or of
    another such section (solver.numerics.cli_args)."""
    return [" ".join(solver_numerics.cli_args(numerics or config["numerics"]))]


def steady_args(spec, numerics=None):
    """Flags of one steady run besides -o; spec: a run dict or steady_run's wildcards;
    numerics: another `numerics:` section than the config's."""
    keys = ("R1",) + rs.STEADY_KEYS
    if not isinstance(spec, dict):
        spec = {k: getattr(spec, k) for k in keys}
    args = [f"--{k} {rs.fmt(spec[k])}" for k in keys] + numerics_args(numerics)
    if config["steady"]["tf"] is not None:
        args.append(f"--tf {rs.fmt(config['steady']['tf'])}")
    bump = rs.steady_bump(spec["A"], config["steady"]["bump"])
    if bump:
        args.append(f"--bump {rs.fmt(bump)}")
    return " ".join(args)


def tack_args(spec, numerics=None):
    """Flags of one tack run besides --initial and -o; spec: a run dict or tack_run's
    wildcards; numerics: another `numerics:` section than the config's."""
    t = config["tack"]
    return " ".join([
        f"--R1 {rs.fmt(spec['R1'])}", f"--tack-time {rs.fmt(spec['tack_time'])}",
        f"--xi {rs.fmt(spec['xi'])}", f"--sigma {rs.fmt(spec['sigma'])}",
        f"--chord {rs.fmt(spec['chord'])}",
        f"--ti {rs.fmt(t['t_i'])}", f"--tf {rs.fmt(t['t_f'])}"] + numerics_args(numerics))


def batch_commands(runs, kind="tack", numerics=None):
    """params of a bundle rule: its runs as the arguments of `python -m solver batch`. A
    function of input and output, which Snakemake does not record: a bundle that gains or
    loses runs does not rerun its finished ones (a run's path names all its parameters).
    numerics: another `numerics:` section than the config's."""
    def commands(wildcards, input, output):
        if kind == "steady":
            flags = [steady_args(s, numerics) for s in runs]
        else:
            flags = [f"--initial {shlex.quote(input.initial)} {tack_args(s, numerics)}"
                     for s in runs]
        return " ".join(shlex.quote(f"{kind} {f} -o {shlex.quote(out)}")
                        for f, out in zip(flags, output))
    return commands


def solver_shell(command, environment=""):
    """Shell command of a solver job: `python3 -m solver COMMAND`, its output in the log.
    Snakemake sets OMP_NUM_THREADS, MKL_NUM_THREADS and OPENBLAS_NUM_THREADS of the job to
    its threads (config `threads`); no kernel uses numba's own threads. environment: a
    prefix such as `env NAME=value ` (workflow/lib/uncertainty.environment), or
    "{params.env}" where it comes from a loop: Snakemake evaluates a `shell:` expression again
    when the job runs, so a loop variable in it would have the loop's last value."""
    return f"{environment}python3 -m solver {command} > {{log}} 2>&1"


#: Resources of one run where the config's `resources` names none (config/README.md).
RESOURCE_DEFAULTS = {"steady": {"runtime": 60, "mem_mb": 2000},
                     "tack": {"runtime": 720, "mem_mb": 4000},
                     "flipmap": {"runtime": 600, "mem_mb": 1000}}


def run_resources(kind, n_runs=1):
    """Resources of a job of n_runs runs of one kind (config `resources`, else
    RESOURCE_DEFAULTS): the same memory, n_runs times the runtime of one run (they take
    turns)."""
    res = {**RESOURCE_DEFAULTS[kind], **config.get("resources", {}).get(kind, {})}
    res["runtime"] = n_runs * res["runtime"]
    return res


# ---- flip-boundary maps (config `flipmap:`; rules in flipmap.smk)

def _check_flipmap(i, m):
    key = f"flipmap[{i}] ({m['name']})"
    vary, (lo, hi) = m["vary"], m["range"]
    if vary in m:
        _config_error(key, f"{vary} is the varied parameter and cannot also have a list")
    missing = [k for k in rs.TACK_KEYS if k not in m and k != vary and k not in rs.TACK_DEFAULTS]
    if missing:
        _config_error(key, f"missing lists for {', '.join(missing)}")
    if not lo < hi:
        _config_error(f"{key}.range", f"needs lo < hi, got [{lo}, {hi}]")
    if m["scale"] == "log" and lo <= 0:
        _config_error(f"{key}.range", "a log scale needs lo > 0")
    longest = max([hi] if vary == "tack_time" else m["tack_time"])
    t_i = config["tack"]["t_i"]
    if m["t_f"] <= t_i + longest:
        _config_error(f"{key}.t_f", f"t_f = {m['t_f']} must exceed t_i + tack_time = {t_i + longest}")
    for p in ("x", "panels"):
        name = m["plot"].get(p)
        if name is not None and (name == vary or name not in m):
            _config_error(f"{key}.plot.{p}", f"{name!r} is not one of the map's fixed parameters")


#: What a steady run needs besides its parameters (steady_args), for the maps' own steady runs.
STEADY_SETTINGS = {"R1": R1_STEADY, "tf": config["steady"]["tf"], "bump": config["steady"]["bump"]}
FLIPMAPS = {}
for _i, _m in enumerate(config.get("flipmap", [])):
    if _m["name"] in FLIPMAPS:
        _config_error("flipmap", f"map name {_m['name']!r} is used twice")
    _check_flipmap(_i, _m)
    FLIPMAPS[_m["name"]] = _m
FLIPMAP_POINTS = {name: fm.points(m) for name, m in FLIPMAPS.items()}


def flipmap_tack_dir(name):
    tag = rs.numerics_tag(config["numerics"], config["steady"], fm.tack_settings(config, FLIPMAPS[name]))
    return f"{RES}/runs/{tag}/tack"


def flipmap_json(name, point):
    return f"{RES}/flipmap/{name}/{point}.json"


def flipmap_tables_of(name):
    return {"transitions": f"{RES}/tables/flipmap/{name}/transitions.csv",
            "trials": f"{RES}/tables/flipmap/{name}/trials.csv"}


def flipmap_figure_of(name):
    return f"{RES}/figures/flipmap_{name}.png"


def get_flipmap_steady(wildcards):
    m = FLIPMAPS[wildcards.map]
    scan = scan_values(*m["range"], m["scan"], m["scale"])
    point = FLIPMAP_POINTS[wildcards.map][wildcards.point]
    return [steady_path(s) for s in fm.static_steady(m, point, scan, R1_STEADY)]


def get_flipmap_tf_runs(wildcards):
    """flipmap_tf_check: the sampled trials as ordinary tack runs of the preset (tack_run
    makes them)."""
    import pandas as pd

    sample = pd.read_csv(checkpoints.flipmap_tf_sample.get(map=wildcards.map).output[0])
    return [tack_path(rs.tack_spec({k: r[k] for k in rs.TACK_KEYS}))
            for r in sample.to_dict("records")]
