"""Workflow checks: DAG shape of the presets, figure inputs, config schema, lint.

Dry-runs only (no solver needed): every call uses a temporary results_dir, so results on
disk never change the job counts. The end-to-end run is in test_workflow_e2e.py.
"""
import itertools
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.numerics import cli_args
from workflow.lib import runspec as rs

REPO = Path(__file__).resolve().parents[1]

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"
FIGURE_SCHEMA = REPO / "workflow" / "schemas" / "figures.schema.yaml"
PAPER = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
QUICK = yaml.safe_load((REPO / "config" / "quick.yaml").read_text())
FIGURE_SPEC = yaml.safe_load((REPO / "config" / "figures.yaml").read_text())
FIGURES = sorted(k for k in FIGURE_SPEC if re.fullmatch(r"fig\d\d", k))
#: One job per tack run: a target's DAG holds its own runs only, not their bundle-mates.
BUNDLE1 = ("bundle=1",)


def snakemake(*args, tmp_path, check=True, config=()):
    """Run snakemake in the repository with results under tmp_path and the `config` KEY=VALUEs
    (one --config: a second would replace the first); return the completed process."""
    cmd = [sys.executable, "-m", "snakemake", "--nolock", *args,
           "--config", f"results_dir={tmp_path}/results", *config]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def is_tack(rule):
    """A rule that makes tack runs: tack_run, or a bundle of runs (config `bundle`)."""
    return rule == "tack_run" or re.fullmatch(r"tack_bundle_\d+", rule) is not None


def is_steady(rule):
    """A rule that makes steady shapes: steady_run, or a bundle of them (config `bundle`)."""
    return rule == "steady_run" or re.fullmatch(r"steady_bundle_\d+", rule) is not None


def job_counts(*args, tmp_path, config=()):
    """Jobs per rule of a dry-run (the 'Job stats' table); bundles summed as 'tack_bundle'
    and 'steady_bundle'."""
    out = snakemake("-n", *args, "--quiet", "rules", tmp_path=tmp_path, config=config)
    text = out.stdout + out.stderr
    table = text.split("Job stats:")[1]
    counts = {}
    for line in table.splitlines()[3:]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        bundle = re.fullmatch(r"(tack|steady)_bundle_\d+", parts[0])
        name = f"{bundle.group(1)}_bundle" if bundle else parts[0]
        counts[name] = counts.get(name, 0) + int(parts[1])
    return counts


def dag_files(target, *args, tmp_path, config=()):
    """Output files of every job that `target` needs (snakemake --summary)."""
    out = snakemake(target, "--summary", *args, tmp_path=tmp_path, config=config)
    rows = [line.split("\t") for line in out.stdout.splitlines()[1:] if "\t" in line]
    return {(r[0], r[2]) for r in rows}


def parse_run(path):
    """Parameters of a result file from its name (independent of the workflow's own code)."""
    name = Path(path).name[: -len(".h5")]
    params = {}
    for item in name.split("_"):
        key, value = item.split("=")
        params["tack_time" if key == "tack" else key] = float(value)
    return params


def key(d):
    return tuple(sorted(d.items()))


def expected_runs(spec_entry, limit=None):
    """(tack, steady) parameter sets of one figure-spec entry, initial shapes included."""
    tack, steady = set(), set()
    for runs in (spec_entry.get("panels") or {}).values():
        for r in (runs[:limit] if limit else runs):
            if r["kind"] == "tack":
                full = {"sigma": 0.0, "chord": 2.0}
                full.update({k: float(v) for k, v in r.items() if k != "kind"})
                tack.add(key(full))
                steady.add(key({"R1": 0.1, "R3": full["R3"], "T0": full["T0"], "A": full["A"]}))
            else:
                steady.add(key({"R1": 0.1, **{k: float(r[k]) for k in ("R3", "T0", "A")}}))
    return tack, steady


def files_by_rule(files, rule):
    return {key(parse_run(f)) for f, r in files if r == rule}


def tack_runs(files):
    return {key(parse_run(f)) for f, r in files if is_tack(r)}


def steady_runs(files):
    return {key(parse_run(f)) for f, r in files if is_steady(r)}


# ---------------------------------------------------------------- DAG shape


@pytest.mark.slow
def test_paper_sweep_is_540_runs_from_18_shapes(tmp_path):
    # bundle=1: the sweep's own runs (a bundle can also hold overshoot or slack runs)
    counts = job_counts("sweep", tmp_path=tmp_path, config=BUNDLE1)
    assert counts["tack_run"] == 540
    assert counts["steady_run"] == 18


@pytest.mark.slow
def test_paper_sweep_parameters_are_the_papers(tmp_path):
    files = dag_files("sweep", tmp_path=tmp_path, config=BUNDLE1)
    runs = [dict(k) for k in files_by_rule(files, "tack_run")]
    grid = {"R1": {0.01, 0.1, 1, 10, 100}, "R3": {10, 100}, "T0": {0.01, 0.1, 1},
            "A": {5, 10, 20}, "tack_time": {10, 80}, "xi": {-0.2, 0, 0.2},
            "sigma": {0}, "chord": {2}}
    expected = {key(dict(zip(grid, combo))) for combo in itertools.product(*grid.values())}
    assert {key(r) for r in runs} == {key({k: float(v) for k, v in dict(e).items()})
                                      for e in expected}
    shapes = files_by_rule(files, "steady_run")
    assert {(d["R3"], d["T0"], d["A"]) for d in map(dict, shapes)} == set(
        itertools.product([10.0, 100.0], [0.01, 0.1, 1.0], [5.0, 10.0, 20.0]))


@pytest.mark.slow
def test_paper_all_builds_each_run_once(tmp_path):
    files = dag_files("all", tmp_path=tmp_path)
    tack = [f for f, r in files if is_tack(r)]
    # 540 sweep + 12 overshoot (fig. 14, sigma > 0) + 6 (fig. 15) + 8 slack (C = 1.9, 1.5)
    assert len(tack) == len(set(tack)) == 566
    counts = job_counts("all", tmp_path=tmp_path)
    assert counts["tack_bundle"] == 95 and "tack_run" not in counts
    # 44 (fig. 4) + 42 (fig. 5) steady runs, 3 in both: the 18 initial shapes in 3 bundles,
    # the other 65 in 11
    steady = [f for f, r in files if is_steady(r)]
    assert len(steady) == len(set(steady)) == 83
    assert counts["steady_bundle"] == 14 and "steady_run" not in counts
    assert counts["figure"] == len(FIGURES)
    assert counts["movie"] == len(FIGURE_SPEC["movies"]["panels"])
    for rule in ("runs_table", "steady_table", "make_table1", "paper_check"):
        assert counts[rule] == 1


@pytest.mark.slow
def test_paper_figure_runs_are_preset_runs(tmp_path):
    """No figure of the paper preset needs a run outside the sweep, overshoot and slack sets."""
    sets = tack_runs(dag_files("sweep", tmp_path=tmp_path))
    sets |= tack_runs(dag_files("overshoot", tmp_path=tmp_path))
    sets |= tack_runs(dag_files("slack", tmp_path=tmp_path))
    every = tack_runs(dag_files("all", tmp_path=tmp_path))
    assert every == sets


@pytest.mark.slow
def test_overshoot_and_slack_sets(tmp_path):
    over = [dict(k) for k in files_by_rule(dag_files("overshoot", tmp_path=tmp_path,
                                                     config=BUNDLE1), "tack_run")]
    assert len(over) == 16 + 8
    assert {r["sigma"] for r in over} == {0.0, 0.2, 0.4, 0.6}
    slack = [dict(k) for k in files_by_rule(dag_files("slack", tmp_path=tmp_path, config=BUNDLE1),
                                            "tack_run")]
    assert len(slack) == 12
    assert {r["chord"] for r in slack} == {2.0, 1.9, 1.5}


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([0.1, 1, 10, 100]), st.sampled_from([10, 100]),
                          st.sampled_from([0.01, 0.1]), st.sampled_from([5, 20])),
                min_size=1, max_size=60, unique=True), st.integers(1, 12))
def test_bundles_cover_each_run_once_per_initial_shape(params, size):
    runs = [{"R1": float(r1), "R3": float(r3), "T0": float(t0), "A": float(a), "tack_time": 10.0,
             "xi": 0.0, "sigma": 0.0, "chord": 2.0} for r1, r3, t0, a in params]
    bundles = rs.bundles(runs, size, 0.1)
    assert sorted(map(key, (r for b in bundles.values() for r in b))) == sorted(map(key, runs))
    by_shape = {}
    for name, members in bundles.items():
        shapes = {(r["R3"], r["T0"], r["A"]) for r in members}
        assert len(shapes) == 1 and 1 <= len(members) <= size
        assert name.endswith(f"_{len(members)}runs")
        by_shape.setdefault(shapes.pop(), []).append(len(members))
    for sizes in by_shape.values():      # as few parts as it takes, of near-equal size
        assert max(sizes) - min(sizes) <= 1 and len(sizes) == -(-sum(sizes) // size)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 90), st.integers(1, 12))
def test_parts_cut_a_list_into_near_equal_parts_in_order(n, size):
    parts = rs.parts(list(range(n)), size, "k")
    assert [i for p in parts.values() for i in p] == list(range(n))
    sizes = [len(p) for p in parts.values()]
    assert len(sizes) == -(-n // size) and max(sizes) <= size and max(sizes) - min(sizes) <= 1
    assert all(name.endswith(f"of{len(sizes)}_{len(p)}runs") for name, p in parts.items())


@pytest.mark.slow
def test_paper_bundles_hold_the_set_runs(tmp_path):
    """Default preset: every set run in exactly one bundle of at most 6 runs of one initial
    shape, whose steady shape is the bundle's one input; bundle 1 has no bundle rules."""
    files = dag_files("all", tmp_path=tmp_path)
    bundles = {}
    for f, r in files:
        if is_tack(r):
            assert r != "tack_run"           # every figure run is a set run
            bundles.setdefault(r, []).append(parse_run(f))
    assert len(bundles) == 95 and sum(map(len, bundles.values())) == 566
    for members in bundles.values():
        assert 2 <= len(members) <= 6 and len({(r["R3"], r["T0"], r["A"]) for r in members}) == 1
    lines = {}
    for cmd, line in run_commands(snakemake("all", "-n", "-p", tmp_path=tmp_path).stdout).values():
        if " -m solver batch " in line and cmd[0] == "tack":
            lines.setdefault(line, set()).add(cmd[cmd.index("--initial") + 1])
    assert len(lines) == 95 and all(len(initial) == 1 for initial in lines.values())
    assert not any(is_tack(r) and r != "tack_run"
                   for r in job_counts("all", tmp_path=tmp_path, config=BUNDLE1))


@pytest.mark.slow
def test_figure_only_runs_are_bundled_apart_from_the_sets(tmp_path):
    """Quick preset: its 4 set runs share one shape, one bundle; the figure runs outside the
    sets go to bundles of their own, one initial shape each (a lone run is a tack_run job),
    and with bundle 1 every run is a tack_run job."""
    sets = {key(r) for grids in (QUICK["sweeps"], QUICK["overshoot"], QUICK["slack"])
            for g in grids for r in rs.tack_grid({k: v for k, v in g.items() if k != "name"})}
    files = dag_files("all", "--configfile", "config/quick.yaml", tmp_path=tmp_path)
    bundles = {}
    for f, r in files:
        if is_tack(r) and r != "tack_run":
            bundles.setdefault(r, []).append(parse_run(f))
    members = [{key(m) for m in ms} for ms in bundles.values()]
    assert sets in members and len(sets) == 4
    for ms, runs in zip(members, bundles.values()):
        assert ms == sets or not ms & sets
        assert len(runs) >= 2 and len({(m["R3"], m["T0"], m["A"]) for m in runs}) == 1
    alone = files_by_rule(files, "tack_run")
    assert len(members) > 1 and not alone & sets
    counts = job_counts("all", "--configfile", "config/quick.yaml", tmp_path=tmp_path)
    assert counts["tack_bundle"] == len(bundles) and counts["tack_run"] == len(alone)
    counts1 = job_counts("all", "--configfile", "config/quick.yaml", tmp_path=tmp_path,
                         config=BUNDLE1)
    assert counts1.get("tack_bundle", 0) == 0
    assert counts1["tack_run"] == len(alone) + sum(map(len, members))


def job_resources(out):
    """[(rule, {resource: value})] of the run jobs of a dry-run's output."""
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:\n)", out):
        rule = re.match(r"(?:local)?rule (\w+):", block)
        res = re.search(r"^    resources: (.*)$", block, re.M)
        if rule and res and (rule.group(1) == "flipmap_point" or is_tack(rule.group(1))
                             or is_steady(rule.group(1))):
            jobs.append((rule.group(1), dict(kv.split("=", 1) for kv in res.group(1).split(", "))))
    return jobs


@pytest.mark.slow
def test_run_jobs_take_their_resources_from_the_config(tmp_path):
    """Runtime and memory of every run job are the config's `resources` (here the quick preset
    with the steady runtime changed by one more config file): a bundle of n runs gets n times
    the runtime of one; a key the presets leave alone keeps its value."""
    extra = tmp_path / "extra.yaml"
    extra.write_text(yaml.safe_dump({"resources": {"steady": {"runtime": 7}}}))
    out = snakemake("-n", "all", "flipmap", "--configfile", "config/quick.yaml", str(extra),
                    tmp_path=tmp_path).stdout
    jobs = job_resources(out)
    want = {k: dict(v) for k, v in QUICK["resources"].items()}
    want["steady"]["runtime"] = 7
    kinds = {"steady_run": "steady", "tack_run": "tack", "flipmap_point": "flipmap"}
    assert {r for r, _ in jobs} >= set(kinds)
    assert any(is_tack(r) and r != "tack_run" for r, _ in jobs)
    assert any(is_steady(r) and r != "steady_run" for r, _ in jobs)
    n_runs = {m.group(1): len(m.group(2).split(", ")) for m in re.finditer(
        r"rule ((?:tack|steady)_bundle_\d+):\n(?:    input: .*\n)?    output: (.*)\n", out)}
    for rule, res in jobs:
        w = want["steady" if is_steady(rule) else kinds.get(rule, "tack")]
        assert int(res["mem_mb"]) == w["mem_mb"], rule
        assert int(res["runtime"]) == w["runtime"] * n_runs.get(rule, 1), rule


@pytest.fixture(scope="module")
def paper_sets(tmp_path_factory):
    """(tack, steady) parameter sets that runs.csv and steady.csv of the paper preset need."""
    tmp = tmp_path_factory.mktemp("sets")
    tack, steady = set(), set()
    for target in ("sweep", "overshoot", "slack", "steady"):
        files = dag_files(target, tmp_path=tmp, config=BUNDLE1)
        tack |= files_by_rule(files, "tack_run")
        steady |= files_by_rule(files, "steady_run")
    return tack, steady


@pytest.mark.slow
@pytest.mark.parametrize("fig", FIGURES)
def test_figure_target_depends_on_its_runs(fig, tmp_path, paper_sets):
    files = dag_files(fig, tmp_path=tmp_path, config=BUNDLE1)   # a figure's own runs
    tack, steady = expected_runs(FIGURE_SPEC[fig])
    tables = set(FIGURE_SPEC[fig].get("tables") or [])
    if tables & {"runs", "table1"}:          # runs.csv: every tack run of the preset's sets
        tack |= paper_sets[0]
        steady |= {key({"R1": 0.1, "R3": d["R3"], "T0": d["T0"], "A": d["A"]})
                   for d in map(dict, paper_sets[0])}
    if "steady" in tables:                    # steady.csv: every steady run of the preset
        steady |= paper_sets[1]
    assert files_by_rule(files, "tack_run") == tack
    assert files_by_rule(files, "steady_run") == steady
    rules = {r for _, r in files}
    assert ("runs_table" in rules) == bool(tables & {"runs", "table1"})
    assert ("steady_table" in rules) == ("steady" in tables)


@pytest.mark.slow
def test_quick_preset_same_dag_shape(tmp_path):
    def shape(counts):      # the paper's figure runs are all bundled, the quick preset's not
        return {"tack" if is_tack(r) or r == "tack_bundle" else
                "steady" if is_steady(r) or r == "steady_bundle" else r for r in counts}
    paper = job_counts("all", tmp_path=tmp_path)
    quick = job_counts("all", "--configfile", "config/quick.yaml", tmp_path=tmp_path)
    assert shape(quick) == shape(paper)
    assert quick["figure"] == paper["figure"]
    files = dag_files("all", "--configfile", "config/quick.yaml", tmp_path=tmp_path)
    assert len(tack_runs(files)) <= 60 and len(steady_runs(files)) <= 25
    for fig in FIGURES:
        tack, steady = expected_runs(FIGURE_SPEC[fig], limit=1)
        assert tack <= tack_runs(files)
        assert steady <= steady_runs(files)


@pytest.mark.slow
@pytest.mark.parametrize("target", ["steady", "sweep", "overshoot", "slack", "tables", "figures",
                                    "table1", "movies"] + [f"fig{i:02d}" for i in range(1, 19)])
def test_every_target_dry_runs(target, tmp_path):
    snakemake(target, "-n", "--configfile", "config/quick.yaml", "--quiet", "all", tmp_path=tmp_path)


@pytest.mark.slow
def test_slurm_profile_dry_runs(tmp_path):
    out = snakemake("-n", "--profile", "workflow/profiles/slurm", "sweep",
                    "--configfile", "config/quick.yaml", tmp_path=tmp_path)
    assert "tack_bundle_0" in out.stdout + out.stderr


RULE_SITES = """
import json, sys
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.types import ConfigSettings, OutputSettings, Quietness, ResourceSettings
from snakemake_interface_executor_plugins.registry import ExecutorPluginRegistry

with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
    workflow = api.workflow(resource_settings=ResourceSettings(),
                            config_settings=ConfigSettings(config={"results_dir": sys.argv[1]}),
                            snakefile=Path("Snakefile"), workdir=Path.cwd())._workflow
    # the executor of workflow/profiles/slurm, which asks the workflow what stays local
    workflow._executor_plugin = ExecutorPluginRegistry().get_plugin("slurm")
    print(json.dumps({rule.name: workflow.is_local(rule) for rule in workflow.rules}))
"""


@pytest.mark.slow
def test_only_solver_runs_are_cluster_jobs(tmp_path):
    """Under the SLURM executor only the solver runs are submitted: tables, figures, movies and
    the paper check run on the submitting host."""
    proc = subprocess.run([sys.executable, "-c", RULE_SITES, str(tmp_path / "results")], cwd=REPO,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    local = json.loads(proc.stdout.splitlines()[-1])
    assert {"runs_table", "steady_table", "figure", "movie", "all"} <= set(local)
    cluster = {rule for rule, is_local in local.items() if not is_local}
    bundles = {rule for rule in cluster if rule not in ("tack_run", "steady_run")
               and (is_tack(rule) or is_steady(rule))}
    assert len(bundles) == 95 + 14
    assert cluster - bundles == {"steady_run", "tack_run", "flipmap_point"}


@pytest.mark.slow
@pytest.mark.parametrize("preset", ["config/config.yaml", "config/quick.yaml"])
def test_lint_is_clean(preset, tmp_path):
    out = snakemake("--lint", "--configfile", preset, tmp_path=tmp_path)
    assert "Congratulations, your workflow is in a good condition!" in out.stdout + out.stderr


def _schema_keys(node):
    """Every key that a schema lists under `properties`, at any depth."""
    if isinstance(node, list):
        return set().union(*map(_schema_keys, node))
    if not isinstance(node, dict):
        return set()
    keys = set(node.get("properties", {}))
    return keys.union(*map(_schema_keys, node.values()))


def test_config_readme_describes_every_key():
    readme = (REPO / "config" / "README.md").read_text()
    keys = set()
    for schema in (SCHEMA, FIGURE_SCHEMA):
        keys |= _schema_keys(yaml.safe_load(schema.read_text()))
    assert len(keys) > 30
    assert sorted(k for k in keys if f"`{k}`" not in readme) == []


def test_conda_env_pins_every_runtime_dependency():
    """workflow/envs/sail.yaml pins exactly (==) python and every package the project and its
    pipeline extra need at run time (the workflow tools themselves run outside it)."""
    env = yaml.safe_load((REPO / "workflow" / "envs" / "sail.yaml").read_text())
    conda = [d for d in env["dependencies"] if isinstance(d, str) and d != "pip"]
    assert [d for d in conda if not re.fullmatch(r"[A-Za-z0-9_.-]+==[0-9][0-9A-Za-z.]*", d)] == []
    pinned = {d.split("==")[0].lower() for d in conda}
    text = (REPO / "pyproject.toml").read_text()
    needs = "".join(re.search(rf"^{name} = \[(.*?)\]", text, re.S | re.M).group(1)
                    for name in ("dependencies", "pipeline"))
    names = {re.match(r"[A-Za-z0-9_.-]+", req).group(0).lower()
             for req in re.findall(r'"([^"]+)"', needs)}
    assert pinned == {"python"} | names - {"snakemake", "snakemake-executor-plugin-slurm"}


# ---------------------------------------------------------------- config schema


def validate(cfg):
    from snakemake.utils import validate as sm_validate

    sm_validate(cfg, str(SCHEMA))


@pytest.mark.parametrize("cfg", [PAPER, QUICK, yaml.safe_load((REPO / "tests/data/tiny.yaml").read_text())])
def test_presets_are_complete_and_valid(cfg):
    validate(yaml.safe_load(yaml.safe_dump(cfg)))


def _with(cfg, path, value):
    cfg = yaml.safe_load(yaml.safe_dump(cfg))
    node = cfg
    for p in path[:-1]:
        node = node[p]
    if value is KeyError:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return cfg


BAD = [
    (("numerics", "m"), "many", "m"),                 # wrong type
    (("numerics", "m"), 17.5, "m"),                   # not an integer
    (("numerics", "m"), 2, "m"),                      # out of range
    (("numerics", "dt"), -0.01, "dt"),
    (("numerics", "dt"), 0, "dt"),
    (("numerics", "delta"), "0.2", "delta"),
    (("numerics", "mm"), 33, "mm"),                   # unknown key
    (("steady", "R1"), KeyError, "R1"),               # missing key (numerics: defaults)
    (("tack", "t_f"), -5, "t_f"),
    (("tack", "t_i"), None, "t_i"),
    (("steady", "bump"), 0.5, "bump"),
    (("steady", "tf"), "long", "tf"),
    (("steady", "sets", 0, "A"), [0, 90], "A"),
    (("steady", "sets", 0, "T0"), [], "T0"),
    (("sweeps", 0, "R1"), [0.01, -1], "R1"),
    (("sweeps", 0, "R1"), [1, 1], "R1"),              # repeated value
    (("sweeps", 0, "xi"), [0.45], "xi"),
    (("sweeps", 0, "T0"), [-1], "T0"),
    (("sweeps", 0, "A"), [0], "A"),                   # tack needs A > 0
    (("sweeps", 0, "tack_time"), "10", "tack_time"),
    (("sweeps", 0, "Delta_t"), [10], "Delta_t"),
    (("sweeps", 0, "name"), "my sweep!", "name"),
    (("overshoot", 0, "sigma"), [3], "sigma"),
    (("slack", 0, "chord"), [2.5], "chord"),
    (("figures", "max_runs_per_panel"), 0, "max_runs_per_panel"),
    (("figures", "spec"), KeyError, "spec"),
    (("threads",), 0, "threads"),
    (("resources", "tack", "runtime"), "1h", "runtime"),
    (("colour",), "blue", "colour"),
    (("numerics", "shedding"), "vortex", "shedding"),
    (("sweeps",), {"paper": {}}, "sweeps"),
]


@pytest.mark.parametrize("path,value,name", BAD, ids=[f"{'.'.join(map(str, p))}={v!r}" for p, v, _ in BAD])
def test_schema_rejects_bad_values_naming_the_key(path, value, name):
    from snakemake.exceptions import WorkflowError

    with pytest.raises(WorkflowError) as err:
        validate(_with(PAPER, path, value))
    assert name in str(err.value)


@settings(max_examples=40, deadline=None)
@given(st.one_of(st.text(max_size=5), st.booleans(), st.lists(st.integers(), max_size=2),
                 st.integers(), st.floats(allow_nan=True)))
def test_schema_rejects_any_bad_m(value):
    from snakemake.exceptions import WorkflowError

    from solver.numerics import NUMERICS

    if NUMERICS["m"].contains(value):
        return                                      # a valid m (JSON Schema: 33.0 is an integer)
    with pytest.raises(WorkflowError, match="m"):
        validate(_with(PAPER, ("numerics", "m"), value))


def _write_config(tmp_path, cfg):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return str(path)


@pytest.mark.slow
@pytest.mark.parametrize("cfg,message", [
    ({"numerics": {"m": "abc"}}, r"instance\['numerics'\]\['m'\]"),
    ({"numerics": {"resolution": 3}}, "'resolution' was unexpected"),
    ({"tack": {"t_f": 50}}, "tack.t_f"),               # t_f <= t_i + tack_time (80)
])
def test_snakemake_refuses_bad_config(cfg, message, tmp_path):
    out = snakemake("-n", "--configfile", _write_config(tmp_path, cfg), tmp_path=tmp_path, check=False)
    assert out.returncode != 0
    assert re.search(message, out.stdout + out.stderr)


@pytest.mark.slow
def test_duplicate_grid_names_are_refused(tmp_path):
    grid = dict(PAPER["sweeps"][0])
    out = snakemake("-n", "--configfile", _write_config(tmp_path, {"sweeps": [grid, grid]}),
                    tmp_path=tmp_path, check=False)
    assert out.returncode != 0 and "used twice" in out.stdout + out.stderr


@pytest.mark.slow
def test_user_sweep_by_config_alone(tmp_path):
    mine = {"name": "mine", "R1": [0.5], "R3": [30], "T0": [0.2], "A": [7.5],
            "tack_time": [20], "xi": [0.1, -0.1], "sigma": [0.3]}
    cfg = {"sweeps": PAPER["sweeps"] + [mine]}
    counts = job_counts("sweep", "--configfile", _write_config(tmp_path, cfg), tmp_path=tmp_path,
                        config=BUNDLE1)
    assert counts["tack_run"] == 542 and counts["steady_run"] == 19


# ---------------------------------------------------------------- run naming


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_fmt_round_trips_and_matches_wildcard(x):
    s = rs.fmt(x)
    assert float(s) == x or (x == 0 and float(s) == 0)
    assert re.fullmatch(rs.NUMBER, s)


def test_fmt_examples():
    assert [rs.fmt(v) for v in (100, 1e-2, -0.2, 0, 10.0, 0.03162, 1.5e-7)] == \
        ["100", "0.01", "-0.2", "0", "10", "0.03162", "1.5e-07"]


def test_run_names_are_parameter_functions():
    a = rs.tack_spec({"kind": "tack", "R1": 1, "R3": 10, "T0": 0.1, "A": 5, "tack_time": 10, "xi": 0})
    b = rs.tack_spec({"R1": 1.0, "R3": 10.0, "T0": 0.1, "A": 5.0, "tack_time": 10.0, "xi": 0.0,
                      "sigma": 0, "chord": 2})
    assert rs.tack_name(a) == rs.tack_name(b) == \
        "R1=1_R3=10_T0=0.1_A=5_tack=10_xi=0_sigma=0_chord=2.h5"
    assert parse_run(rs.tack_name(a)) == a


def test_shedding_model_names_its_own_run_folder():
    n = dict(m=49, dt=0.01, delta=0.2, save_dt=0.1, fixed_step=True, R2=0.0, bend_latch=False)
    steady, tack = {"tf": None, "bump": 1e-3}, {"t_i": 5, "t_f": 500}
    point = rs.numerics_tag(dict(n, shedding="point"), steady, tack)
    segment = rs.numerics_tag(dict(n, shedding="segment", delta0=0.001), steady, tack)
    assert segment == point + "_shedsegment_delta0=0.001"
    assert rs.numerics_tag(n, steady, tack) == segment      # the default model
    # the segment model's blob floor is part of it; the point model does not use it
    assert rs.numerics_tag(dict(n, shedding="segment", delta0=0.0), steady, tack) != segment
    assert rs.numerics_tag(dict(n, shedding="point", delta0=0.0), steady, tack) == point


def test_fixed_and_adaptive_steps_never_share_a_run_folder():
    steady, tack = {"tf": None, "bump": 1e-3}, {"t_i": 5, "t_f": 500}
    adaptive = dict(m=49, dt=0.01, delta=0.2, save_dt=0.1, rtol=1e-4, atol=1e-5, dt_max=0.1,
                    dt_min=1e-6)
    tags = {rs.numerics_tag(dict(adaptive, fixed_step=True), steady, tack),
            rs.numerics_tag(dict(adaptive, fixed_step=False), steady, tack),
            rs.numerics_tag(dict(adaptive, rtol=1e-5), steady, tack),
            rs.numerics_tag(dict(adaptive, dt_max=0.05), steady, tack)}
    assert len(tags) == 4


@pytest.mark.parametrize("spec,message", [
    ({"kind": "tack", "R1": 1, "R3": 10, "T0": 0.1, "A": 5, "xi": 0}, "tack_time"),
    ({"kind": "tack", "R1": 1, "R3": 10, "T0": 0.1, "A": 5, "tack_time": 10, "xi": 0, "Xi": 1}, "Xi"),
])
def test_bad_tack_spec(spec, message):
    with pytest.raises(rs.SpecError, match=message):
        rs.tack_spec(spec)


@pytest.mark.slow
def test_bad_figure_spec_names_the_panel(tmp_path):
    spec = {"fig07": {"module": "fig07_examples",
                      "panels": {"a": [{"kind": "tack", "R1": 1, "R3": 10, "T0": 0.1, "A": 5}]},
                      "tables": []}}
    (tmp_path / "figs.yaml").write_text(yaml.safe_dump(spec))
    out = snakemake("-n", "--configfile", _write_config(tmp_path, {"figures": {"spec": str(tmp_path / "figs.yaml")}}),
                    tmp_path=tmp_path, check=False)
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert f"figure spec {tmp_path / 'figs.yaml'}" in text
    assert "'tack_time' is a required property" in text
    assert "On instance['fig07']['panels']['a'][0]" in text


# ---------------------------------------------------------------- figure spec schema


def validate_figures(spec):
    from snakemake.utils import validate as sm_validate

    sm_validate(spec, str(FIGURE_SCHEMA), set_default=False)


@pytest.mark.parametrize("path", ["config/figures.yaml", "tests/data/tiny_figures.yaml"])
def test_shipped_figure_specs_are_valid(path):
    validate_figures(yaml.safe_load((REPO / path).read_text()))


FIG7A = ("fig07", "panels", "a", 0)
STEADY = ("fig02", "panels", "shape", 0)
FIG_BAD = [
    (FIG7A + ("xi",), 0.5, r"On instance\['fig07'\]\['panels'\]\['a'\]\[0\]\['xi'\]"),
    (FIG7A + ("A",), 0, r"On instance\['fig07'\]\['panels'\]\['a'\]\[0\]\['A'\]"),  # tack: A > 0
    (FIG7A + ("R1",), "1", r"On instance\['fig07'\]\['panels'\]\['a'\]\[0\]\['R1'\]"),
    (FIG7A + ("tack_time",), KeyError, "'tack_time' is a required property"),
    (FIG7A + ("Xi",), 0.1, "'Xi' was unexpected"),
    (("fig14", "panels", "a", 1, "sigma"), 3, r"\['fig14'\]\['panels'\]\['a'\]\[1\]\['sigma'\]"),
    (("fig16", "panels", "a", 1, "chord"), 2.5, r"\['fig16'\]\['panels'\]\['a'\]\[1\]\['chord'\]"),
    (STEADY + ("kind",), "stedy", r"On instance\['fig02'\]\['panels'\]\['shape'\]\[0\]\['kind'\]"),
    (STEADY + ("kind",), KeyError, "'kind' is a required property"),
    (STEADY + ("sigma",), 0.2, "'sigma' was unexpected"),     # a steady run has no sigma
    (STEADY + ("A",), 90, r"\['fig02'\]\['panels'\]\['shape'\]\[0\]\['A'\]"),
    (("fig07", "module"), KeyError, "'module' is a required property"),
    (("fig07", "module"), "fig07-examples", r"On instance\['fig07'\]\['module'\]"),
    (("fig07", "modul"), "fig07_examples", "'modul' was unexpected"),
    (("fig06", "tables"), ["runs", "run"], r"On instance\['fig06'\]\['tables'\]\[1\]"),
    (("fig04", "panels", "A0"), [], r"On instance\['fig04'\]\['panels'\]\['A0'\]"),
    (("movies", "panels", "Fig 7a"), [{"kind": "steady", "R3": 10, "T0": 1, "A": 5}], "'Fig 7a'"),
    (("fig19",), {"module": "fig19", "panels": {}, "tables": []}, "'fig19' does not match"),
    (("fig7",), {"module": "fig07_examples", "panels": {}, "tables": []}, "'fig7' does not match"),
]


@pytest.mark.parametrize("path,value,message", FIG_BAD,
                         ids=[f"{'.'.join(map(str, p))}={v!r}" for p, v, _ in FIG_BAD])
def test_figure_schema_rejects_bad_specs_naming_the_key(path, value, message):
    from snakemake.exceptions import WorkflowError

    spec = _with(FIGURE_SPEC, path, value)
    with pytest.raises(WorkflowError) as err:
        validate_figures(spec)
    assert re.search(message, str(err.value))


@pytest.mark.parametrize("name,pointer", [
    ("positive", "$defs/positive_list/items"),
    ("nonnegative", "$defs/nonnegative_list/items"),
    ("angle", "$defs/angle_list/items"),
    ("tack_angle", "$defs/tack_grid/properties/A/items"),
    ("xi", "$defs/tack_grid/properties/xi/items"),
    ("sigma", "$defs/tack_grid/properties/sigma/items"),
    ("chord", "$defs/tack_grid/properties/chord/items"),
])
def test_figure_schema_ranges_are_the_config_schemas(name, pointer):
    node = yaml.safe_load(SCHEMA.read_text())
    for part in pointer.split("/"):
        node = node[part]
    ours = yaml.safe_load(FIGURE_SCHEMA.read_text())["$defs"][name]
    assert ours == {k: v for k, v in node.items() if k != "description"}


def test_figure_schema_run_keys_are_runspecs():
    """The schema's run specs have exactly the keys that runspec names runs by."""
    runs = yaml.safe_load(FIGURE_SCHEMA.read_text())["$defs"]
    tack, steady = runs["tack_run"], runs["steady_run"]
    assert set(tack["properties"]) == set(rs.TACK_KEYS) | {"kind"}
    assert set(tack["required"]) == set(rs.TACK_KEYS) - set(rs.TACK_DEFAULTS) | {"kind"}
    assert set(steady["properties"]) == set(rs.STEADY_KEYS) | {"kind", "R1"}
    assert set(steady["required"]) == set(rs.STEADY_KEYS) | {"kind"}


def run_commands(out):
    """{output path: (argv of its solver run, its job's shell line)} of a dry-run's -p output:
    tack_run and steady_run lines, and each command of a `solver batch` line."""
    runs = {}
    for line in out.splitlines():
        if "python3 -m solver " not in line:
            continue
        argv = shlex.split(line.split("python3 -m solver ", 1)[1].split(" > ")[0])
        for cmd in (map(shlex.split, argv[1:]) if argv[0] == "batch" else [argv]):
            runs[cmd[cmd.index("-o") + 1]] = (cmd, line)
    return runs


@pytest.mark.slow
def test_run_commands_follow_the_cli_contract(tmp_path):
    """Shell commands of the run jobs: resolution flags, --bump only at A = 0, no thread
    variables of their own (test_snakemake_sets_the_threads_of_a_job); a bundle's runs get
    exactly the commands tack_run and steady_run give them."""
    out = snakemake("fig04", "fig07", "-n", "-p", tmp_path=tmp_path, config=BUNDLE1).stdout
    runs = run_commands(out)
    steady = [cmd for cmd, _ in runs.values() if cmd[0] == "steady"]
    tack = [cmd for cmd, _ in runs.values() if cmd[0] == "tack"]
    # fig. 7 needs 4 initial shapes; (R3, T0, A) = (10, 1, 5) is also a fig. 4 run: built once
    assert len(steady) == 44 + 3 and len(tack) == 5
    num = yaml.safe_load((REPO / "config" / "config.yaml").read_text())["numerics"]
    for cmd, line in runs.values():
        assert line.startswith("Shell command: python3 -m solver ") and "THREADS" not in line
        # every setting stated, the model included: the command is the whole run
        assert " ".join(cli_args(num)) in shlex.join(cmd)
        assert (f"--m {num['m']} --delta {num['delta']:g}" in shlex.join(cmd)
                and f"--rtol {num['rtol']:g}" in shlex.join(cmd)
                and f"--R2 {num['R2']:g}" in shlex.join(cmd) and "--bend-latch" in cmd)
        assert "--fixed-step" not in cmd and "--no-fixed-step" in cmd and "--dt" not in cmd
    assert all(("--bump" in cmd) == (cmd[cmd.index("--A") + 1] == "0") for cmd in steady)
    assert sum("--bump" in cmd for cmd in steady) == 11
    for cmd in tack:
        assert re.fullmatch(r"\S+/steady/R1=0\.1_R3=\S+\.h5", cmd[cmd.index("--initial") + 1])
        assert "--ti 5 --tf 500" in shlex.join(cmd) and "--sigma 0 --chord 2" in shlex.join(cmd)

    bundled = run_commands(snakemake("fig07", "-n", "-p", tmp_path=tmp_path).stdout)
    batch = {o: cmd for o, (cmd, line) in bundled.items() if " -m solver batch " in line}
    assert len(batch) > 5 and {cmd[0] for cmd in batch.values()} == {"steady", "tack"}
    assert {o for o, (cmd, _) in runs.items() if cmd[0] == "tack"} <= set(batch)
    alone = run_commands(snakemake(*batch, "-n", "-p", tmp_path=tmp_path, config=BUNDLE1).stdout)
    assert not any(" -m solver batch " in line for _, line in alone.values())
    assert {o: cmd for o, (cmd, _) in alone.items() if o in batch} == batch


UNCERTAINTY_ROW = dict(R1=0.1, R3=10, T0=0.1, A=10, tack_time=10.0, xi=0.0, sigma=0.0, chord=2.0,
                       status="completed", t_reached=500.0, y_dist=1.0, flip="not_flipped",
                       t_bend="", bend_latch=True, sweep=True, overshoot=False, slack=False, path="")


@pytest.mark.slow
def test_uncertainty_reruns_the_plan_in_each_setting_blas_other_in_its_environment(tmp_path):
    """The target uncertainty on a hand-made runs.csv of one mixed cell (the R1 = 100 run
    flipped, compressed at t = 30): every setting reruns its runs with its own numerics;
    blas_other reruns all three with the build's numerics under OPENBLAS_CORETYPE, in a run
    folder of its own."""
    import pandas as pd

    rows = [{**UNCERTAINTY_ROW, "R1": R1} for R1 in (0.01, 0.1)]
    rows.append({**UNCERTAINTY_ROW, "R1": 100, "flip": "flipped", "t_bend": 30.0})
    tables = tmp_path / "results" / "tables"
    tables.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(tables / "runs.csv", index=False)
    out = snakemake("uncertainty", "-n", "-p", tmp_path=tmp_path, config=BUNDLE1).stdout
    num = yaml.safe_load((REPO / "config" / "config.yaml").read_text())["numerics"]
    build = rs.numerics_tag(num, PAPER["steady"], PAPER["tack"])
    tacks = {}                                  # run folder -> R1 of its tack runs
    for o, (cmd, line) in run_commands(out).items():
        folder = re.search(r"/runs/(blas_other/[^/]+|[^/]+)/tack/", o)
        if folder is None or folder.group(1) == build:
            continue
        tacks.setdefault(folder.group(1), set()).add(float(cmd[cmd.index("--R1") + 1]))
        env = "env OPENBLAS_CORETYPE=SandyBridge " if folder.group(1).startswith("blas_") else ""
        assert line.startswith(f"Shell command: {env}python3 -m solver "), line
        if env:
            assert " ".join(cli_args(num)) in shlex.join(cmd)
    assert tacks.pop(f"blas_other/{build}") == {0.01, 0.1, 100.0}
    # rtol / 10 and m = 97 rerun the cell; R2 / 2 and 2 R2 only its compressed run
    assert sorted(map(sorted, tacks.values())) == [[0.01, 0.1, 100.0]] * 2 + [[100.0]] * 2


def test_snakemake_sets_the_threads_of_a_job(tmp_path):
    """The run rules' commands set no thread variables: Snakemake gives every shell and script
    job OMP_NUM_THREADS, MKL_NUM_THREADS and OPENBLAS_NUM_THREADS = its threads."""
    (tmp_path / "Snakefile").write_text(
        'rule all:\n    input: "shell.txt", "script.txt"\n\n'
        'rule shell_job:\n    output: "shell.txt"\n    threads: 3\n'
        '    shell: "env > {output}"\n\n'
        'rule script_job:\n    output: "script.txt"\n    threads: 3\n    script: "env.py"\n')
    (tmp_path / "env.py").write_text(
        "import os\nwith open(snakemake.output[0], 'w') as f:\n"
        "    f.writelines(f'{k}={v}\\n' for k, v in os.environ.items())\n")
    env = {k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-c3", "--nolock"], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    for name in ("shell.txt", "script.txt"):
        got = dict(l.split("=", 1) for l in (tmp_path / name).read_text().splitlines() if "=" in l)
        assert {k: got.get(k) for k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")} \
            == dict.fromkeys(("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"), "3"), name


def test_no_kernel_uses_numba_threads():
    """NUMBA_NUM_THREADS would only matter for parallel kernels (parallel=True): there are none,
    so the workflow does not set it."""
    import importlib
    import pkgutil

    import solver
    from numba.core.registry import CPUDispatcher

    kernels = {}
    for m in pkgutil.walk_packages(solver.__path__, "solver."):
        if not m.name.endswith("__main__"):
            mod = importlib.import_module(m.name)
            kernels.update({f"{m.name}.{k}": v for k, v in vars(mod).items()
                            if isinstance(v, CPUDispatcher)})
    assert len(kernels) > 20
    assert [k for k, v in kernels.items() if v.targetoptions.get("parallel")] == []
