"""End-to-end run of the tiny preset (tests/data/tiny.yaml): solver runs -> tables (-> table 1,
a figure and a movie where those modules exist) -> report. Needs the solver CLI."""
import importlib
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def _solver_cli_works():
    proc = subprocess.run([sys.executable, "-m", "solver", "--help"], cwd=REPO,
                          capture_output=True, text=True)
    return proc.returncode == 0


def _has(module, function):
    try:
        return callable(getattr(importlib.import_module(module), function, None))
    except Exception:
        return False


def snakemake(*args, results):
    cmd = [sys.executable, "-m", "snakemake", "--nolock", *args,
           "--configfile", "tests/data/tiny.yaml", "--config", f"results_dir={results}"]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{' '.join(cmd)}\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}"
    return proc.stdout + proc.stderr


@pytest.mark.skipif(not _solver_cli_works(),
                    reason="`python3 -m solver --help` fails: the solver CLI is missing")
def test_tiny_preset_end_to_end(tmp_path):
    res = tmp_path / "results"
    targets = [f"{res}/tables/runs.csv", f"{res}/tables/steady.csv"]
    if _has("figures.table1", "make"):
        targets.append("table1")
    if _has("figures.fig07_examples", "make"):
        targets.append("fig07")
    if _has("figures.movies", "make_movie"):
        targets.append("movies")
    snakemake("-j2", *targets, results=res)

    runs = pd.read_csv(res / "tables" / "runs.csv")
    assert len(runs) == 4                                  # 2 sweep + 1 overshoot + 1 slack
    assert runs["sweep"].sum() == 2 and runs["overshoot"].sum() == 1 and runs["slack"].sum() == 1
    assert set(runs["status"]) <= {"completed", "failed"}
    assert set(runs["sigma"]) == {0.0, 0.4} and set(runs["chord"]) == {2.0, 1.9}
    assert (runs["m"] == 13).all() and (runs["t_f"] == 12).all()
    done = runs[runs["status"] == "completed"]
    assert (done["t_reached"] > 11.99).all()
    steady = pd.read_csv(res / "tables" / "steady.csv")
    assert len(steady) == 1 and steady.loc[0, "sets"] == "steady:tiny;initial"
    assert steady["lift"].notna().all()

    # every run job left a log and a benchmark, and a rerun has nothing to do
    logs = list((res / "logs" / "runs").rglob("*.log"))
    bench = list((res / "benchmarks" / "runs").rglob("*.tsv"))
    assert len(logs) == 5 and len(bench) == 5
    assert "Nothing to be done" in snakemake("-n", *targets, results=res)
    if "fig07" in targets:
        assert (res / "figures" / "fig07.png").stat().st_size > 0
        assert (res / "figures" / "fig07.pdf").stat().st_size > 0

    report = tmp_path / "report.html"
    snakemake("--report", str(report), *targets, results=res)
    assert report.stat().st_size > 0
