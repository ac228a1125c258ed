"""A config that validates runs: workflow/lib/configcheck.py refuses, naming the key, what
the schema lets through (NaN, infinity, rules between keys, system folders, a missing
figure spec), and every config that passes gives solver command lines that are not bad
input (fuzzed from the ranges table)."""
import copy
import math
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import run_cli
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from solver import cli
from solver.numerics import NUMERICS, cli_args
from solver.ranges import PARAMETERS
from workflow.lib import configcheck
from workflow.lib import flipmaps as fm
from workflow.lib import runspec as rs

REPO = Path(__file__).resolve().parents[1]
SCHEMA = str(REPO / "workflow" / "schemas" / "config.schema.yaml")
PRESETS = {p: yaml.safe_load((REPO / p).read_text())
           for p in ("config/config.yaml", "config/quick.yaml", "tests/data/tiny.yaml")}
TINY = PRESETS["tests/data/tiny.yaml"]


def loaded(cfg):
    """The config as the workflow sees it after the schema (defaults filled), or None."""
    cfg = copy.deepcopy(cfg)
    try:
        validate(cfg, SCHEMA)
    except WorkflowError:
        return None
    return cfg


def refusal(cfg):
    try:
        configcheck.check(cfg, REPO)
    except ValueError as exc:
        return str(exc)
    return None


@pytest.mark.parametrize("path", sorted(PRESETS))
def test_the_presets_pass(path):
    base = copy.deepcopy(PRESETS["config/config.yaml"]) if path != "config/config.yaml" else {}
    cfg = loaded(_merge(base, PRESETS[path]))
    assert cfg is not None and refusal(cfg) is None


def _merge(base, top):
    for k, v in top.items():
        base[k] = _merge(base.get(k, {}), v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
    return base


def _set(cfg, dotted, value):
    node = cfg
    *path, last = dotted.split(".")
    for p in path:
        node = node[int(p)] if p.isdigit() else node[p]
    node[last] = value
    return cfg


@pytest.mark.parametrize("key, value, named", [
    ("numerics.dt", math.nan, "numerics.dt"),
    ("numerics.save_dt", math.inf, "numerics.save_dt"),
    ("tack.t_f", math.nan, "tack.t_f"),
    ("sweeps.0.xi", [0.0, math.nan], "sweeps.tiny.xi"),
    ("numerics.save_dt", 0.12, "config key numerics: --save-dt"),
    ("sweeps.0.xi", [0.4299], "sweeps.tiny"),
    ("numerics.save_dt", 1e-5, "config key numerics"),          # below dt
    ("results_dir", "/", "results_dir"),
    ("results_dir", "/usr/local/results", "results_dir"),
    ("results_dir", "/etc", "results_dir"),
    ("figures.spec", "tests/data/tiny_figures.yml", "figures.spec"),
])
def test_what_the_schema_lets_through_is_refused_naming_the_key(key, value, named):
    cfg = loaded(_set(copy.deepcopy(TINY), key, value))
    assert cfg is not None, "the schema alone refuses it: not a case for this test"
    why = refusal(cfg)
    assert why is not None and named.replace("--save-dt", "save_dt") in why, why


def test_a_results_dir_of_its_own_passes(tmp_path):
    assert refusal(loaded(_set(copy.deepcopy(TINY), "results_dir", str(tmp_path / "r")))) is None


# ------------------------------------------------------------------------- fuzz

def numerics_flags(cfg):
    """The numerics flags of a job, as common.smk's numerics_args writes them."""
    return cli_args(cfg["numerics"])


def job_exit_statuses(cfg, tmp_path, monkeypatch):
    """Exit statuses of the first steady and tack job of `cfg` (the runs replaced by a
    fake: only the command line's checks run). The tack starts from a steady file of the
    config's model and m, as the workflow's do."""
    from solver.io import write_result
    from solver.numerics import from_config, numerics_attrs
    from tests.test_cli_errors import _fake_result

    num = from_config(cfg["numerics"])
    initial = _fake_result("steady", m=num.m)
    initial.attrs.update(numerics_attrs(num))
    steady_file = tmp_path / "initial.h5"
    write_result(steady_file, initial)

    monkeypatch.setattr("solver.api.simulate_steady", lambda *a, **k: _fake_result("steady"))
    monkeypatch.setattr("solver.api.simulate_tack", lambda *a, **k: _fake_result("tack"))
    g = cfg["steady"]["sets"][0]
    steady = ["steady", "--R1", rs.fmt(cfg["steady"]["R1"]), "--R3", rs.fmt(g["R3"][0]),
              "--T0", rs.fmt(g["T0"][0]), "--A", rs.fmt(g["A"][0]), *numerics_flags(cfg)]
    if cfg["steady"]["tf"] is not None:
        steady += ["--tf", rs.fmt(cfg["steady"]["tf"])]
    spec = rs.tack_grid(cfg["sweeps"][0])[0]
    tack = ["tack", "--initial", str(steady_file), "--R1", rs.fmt(spec["R1"]),
            "--tack-time", rs.fmt(spec["tack_time"]), "--xi", rs.fmt(spec["xi"]),
            "--sigma", rs.fmt(spec["sigma"]), "--chord", rs.fmt(spec["chord"]),
            "--ti", rs.fmt(cfg["tack"]["t_i"]), "--tf", rs.fmt(cfg["tack"]["t_f"]),
            *numerics_flags(cfg)]
    out = []
    for i, argv in enumerate((steady, tack)):
        rc, _, err = run_cli(argv + ["--quiet", "-o", str(tmp_path / f"job{i}.h5")])
        out.append((rc, err))
    return out


#: Config keys and their ranges in the table (solver.ranges).
FUZZED = ([(f"numerics.{k}", NUMERICS[k]) for k in ("m", "dt", "delta", "delta0", "save_dt")]
          + [("steady.R1", PARAMETERS["R1"]), ("steady.tf", PARAMETERS["t_f"]),
             ("tack.t_i", PARAMETERS["t_i"]), ("tack.t_f", PARAMETERS["t_f"])]
          + [(f"sweeps.0.{k}", PARAMETERS[k]) for k in ("R1", "A", "tack_time", "xi", "sigma",
                                                         "chord")])


def _get(cfg, dotted):
    node = cfg
    for p in dotted.split("."):
        node = node[int(p)] if p.isdigit() else node[p]
    return node[0] if isinstance(node, list) else node


def _values(rng, current):
    out = {math.nan, math.inf, -1.0, 0.0, 1e308, float(current)}
    for b in (rng.lo, rng.hi):
        if b is not None:
            out |= {b, math.nextafter(b, -math.inf), math.nextafter(b, math.inf)}
    return sorted(out, key=lambda v: (math.isnan(v), v))


@pytest.mark.parametrize("key, rng", FUZZED, ids=[k for k, _ in FUZZED])
def test_a_config_that_passes_gives_jobs_that_are_not_bad_input(key, rng, tmp_path,
                                                               monkeypatch):
    passed = 0
    for v in _values(rng, _get(loaded(TINY), key)):
        v = int(v) if rng.integer and math.isfinite(v) else v
        value = [v] if key.startswith("sweeps") else v
        cfg = loaded(_set(copy.deepcopy(TINY), key, value))
        if cfg is None:
            continue                                 # the schema names the key
        why = refusal(cfg)
        if why is not None:
            assert "config key " in why, why
            continue
        passed += 1
        for rc, err in job_exit_statuses(cfg, tmp_path, monkeypatch):
            assert rc == 0, (key, v, err)
    assert passed, "some probe is a valid config"


@pytest.mark.slow
@pytest.mark.parametrize("extra, named", [
    ("results_dir: /\n", "config key results_dir"),
    ("figures: {spec: tests/data/tiny_figure.yaml}\n", "config key figures.spec"),
])
def test_snakemake_stops_at_load_naming_the_key(extra, named, tmp_path):
    (tmp_path / "extra.yaml").write_text(extra)
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile",
                           "tests/data/tiny.yaml", str(tmp_path / "extra.yaml")], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0 and named in proc.stdout + proc.stderr, proc.stderr[-2000:]
