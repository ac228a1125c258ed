"""Checks of a preset that its schema cannot state, run when the workflow loads
(workflow/rules/common.smk): a config that passes them gives jobs that do not exit with
bad input. Each failure is a ValueError 'config key KEY: ...' naming the key.

- no NaN or infinity in any number (JSON schema bounds let NaN through);
- t_f > t_i + tack_time for every tack of the grids;
- `numerics` as `solver.numerics.Numerics.validate` checks it (save_dt a multiple of dt,
  dt_min <= dt_max), and run sizes as the CLI checks them (`solver.ranges.run_size_problem`);
- a Theta(t) profile for every tack of the grids (`solver.kinematics.tack_problem`);
- `results_dir` not / nor a system folder;
- the figure spec exists.
"""
import math
from pathlib import Path

from . import flipmaps as fm
from . import runspec as rs

#: Folders a results_dir may not be, or be inside.
SYSTEM_TREES = ("/bin", "/boot", "/dev", "/etc", "/lib", "/lib32", "/lib64", "/proc", "/run",
                "/sbin", "/sys", "/usr")
#: Folders a results_dir may be inside, but not be.
SYSTEM_FOLDERS = ("/", "/home", "/mnt", "/media", "/opt", "/root", "/srv", "/tmp", "/var")

GRID_SECTIONS = ("sweeps", "overshoot", "slack")


def error(key, message):
    raise ValueError(f"config key {key}: {message}")


def _numbers(node, key=""):
    """(key, value) of every number in a config, keys like 'sweeps.paper.xi'."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _numbers(v, f"{key}.{k}" if key else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            sub = v.get("name", i) if isinstance(v, dict) else None
            yield from _numbers(v, f"{key}.{sub}" if sub is not None else key)
    elif isinstance(node, float):
        yield key, node


def check_finite(config):
    for key, v in _numbers(config):
        if not math.isfinite(v):
            error(key, f"must be a finite number, got {v}")


def check_results_dir(config):
    raw = str(config["results_dir"])
    res = Path(raw).expanduser().resolve()
    if str(res) in SYSTEM_FOLDERS or any(str(res) == t or str(res).startswith(t + "/")
                                         for t in SYSTEM_TREES):
        error("results_dir", f"{raw!r} is a system folder ({res}); choose a folder of its own")


def check_times(config):
    """Every tack of the grids ends after its tack: t_f > t_i + tack_time."""
    t_i, t_f = config["tack"]["t_i"], config["tack"]["t_f"]
    for section in GRID_SECTIONS:
        for grid in config[section]:
            longest = max(grid["tack_time"])
            if t_f <= t_i + longest:
                error("tack.t_f", f"t_f = {t_f} must exceed t_i + tack_time = "
                                  f"{t_i + longest} of {section} grid {grid['name']!r}")


def check_numerics(config):
    """Numerics and run sizes, as the solver CLI checks them."""
    from solver.kinematics import tack_problem
    from solver.numerics import from_config
    from solver.ranges import DEFAULTS, run_size_problem

    try:
        num = from_config(config["numerics"]).validate()
    except ValueError as exc:
        error("numerics", str(exc))
    h_min = None if num.fixed_step else num.dt_min
    h = num.dt if num.fixed_step else num.dt_max
    times = {"steady.tf": config["steady"]["tf"] or DEFAULTS.steady_t_f,
             "tack.t_f": config["tack"]["t_f"]}
    times.update({f"flipmap.{m['name']}.t_f": m["t_f"] for m in config.get("flipmap", [])})
    for key, t_f in times.items():
        if num.fixed_step and t_f < num.dt:
            error(key, f"t_f = {t_f} is shorter than one time step dt = {num.dt}")
        why = run_size_problem(t_f, num.save_dt, num.m, h, h_min)
        if why is not None:
            error(key, why)
    t = config["tack"]
    for section in GRID_SECTIONS:
        for grid in config[section]:
            for spec in rs.unique([{k: s[k] for k in ("A", "tack_time", "xi", "sigma", "chord")}
                                   for s in rs.tack_grid(grid)]):
                why = tack_problem(t_i=t["t_i"], t_f=t["t_f"], **spec)
                if why is not None:
                    error(f"{section}.{grid['name']}",
                          f"no Theta(t) profile for {spec} ({why})")


def check_figure_spec(config, repo):
    path = Path(config["figures"]["spec"])
    if not (path if path.is_absolute() else Path(repo) / path).is_file():
        error("figures.spec", f"{path} is not a file (the figure spec, relative to the "
                              "repository root)")


def check(config, repo):
    """Every check above, in order; the first failure raises."""
    check_finite(config)
    check_results_dir(config)
    check_times(config)
    check_numerics(config)
    check_figure_spec(config, repo)
