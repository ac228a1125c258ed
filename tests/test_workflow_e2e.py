"""End-to-end run of the tiny preset (tests/data/tiny.yaml): solver runs -> tables -> Table I,
a figure and a movie -> report."""
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def snakemake(*args, results, config=(), configfiles=()):
    """Snakemake on the tiny preset, then `configfiles` over it, then `config` KEY=VALUEs."""
    cmd = [sys.executable, "-m", "snakemake", "--nolock", *args,
           "--configfile", "tests/data/tiny.yaml", *configfiles,
           "--config", f"results_dir={results}", *config]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{' '.join(cmd)}\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}"
    return proc.stdout + proc.stderr


def test_tiny_preset_end_to_end(tmp_path):
    res = tmp_path / "results"
    targets = [f"{res}/tables/runs.csv", f"{res}/tables/steady.csv", "table1", "fig07", "movies"]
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

    # every run job left a log and a benchmark: the steady shape, and the 4 tack runs in two
    # bundles (bundle: 3) whose logs report each run; a rerun has nothing to do, also with
    # other bundles (the runs' paths, commands and input are the same)
    logs = sorted((res / "logs" / "runs").rglob("*.log"))
    bench = list((res / "benchmarks" / "runs").rglob("*.tsv"))
    assert len(logs) == 3 and len(bench) == 3
    bundles = [f for f in logs if f.parent.name == "bundles"]
    assert [f.name for f in bundles] == [f"R3=10_T0=0.1_A=5_part{j}of2_2runs.log" for j in (1, 2)]
    for f in bundles:
        status = [line for line in f.read_text().splitlines() if line.startswith("batch run")]
        assert len(status) == 2 and all(line.endswith("exit status 0") for line in status)
    assert len(list((res / "runs").rglob("tack/*.h5"))) == 4
    assert "Nothing to be done" in snakemake("-n", *targets, results=res)
    assert "Nothing to be done" in snakemake("-n", *targets, results=res, config=["bundle=4"])
    assert (res / "figures" / "fig07.png").stat().st_size > 0
    assert (res / "figures" / "fig07.pdf").stat().st_size > 0

    report = tmp_path / "report.html"
    snakemake("--report", str(report), *targets, results=res)
    assert report.stat().st_size > 0


def test_uncertainty_runs_each_setting_in_its_own_environment(tmp_path):
    """The uncertainty study's steady jobs, run for real: blas_other's solver runs under
    OPENBLAS_CORETYPE=SandyBridge (its files record it), every other setting's under the
    environment of the build (this one's). A hand-made runs.csv of one compressed sweep run puts the tiny preset's shape in
    every setting's plan."""
    from solver import io as sio
    from solver.tables.uncertainty import SETTINGS

    res = tmp_path / "results"
    (res / "tables").mkdir(parents=True)
    pd.DataFrame([dict(R1=1, R3=10, T0=0.1, A=5, tack_time=5, xi=0.0, sigma=0.0, chord=2.0,
                       status="completed", t_reached=12.0, y_dist=1.0, flip="not_flipped",
                       t_bend=3.0, bend_latch=True, sweep=True, overshoot=False, slack=False,
                       path="")]).to_csv(res / "tables" / "runs.csv", index=False)
    adaptive = tmp_path / "adaptive.yaml"          # the study needs error-controlled steps
    adaptive.write_text("numerics: {fixed_step: false, R2: 1.0e-4, bend_latch: true}\n")
    rules = [f"uncertainty_steady_{s}_R1=0.1_R3=10_T0=0.1_A=5" for s in SETTINGS]
    snakemake("-j2", *rules, results=res, configfiles=[str(adaptive)])
    files = sorted((res / "runs").rglob("steady/*.h5"))
    assert len(files) == len(SETTINGS)
    for f in files:
        forced = sio.read_provenance(f)["openblas_coretype"]
        build = os.environ.get("OPENBLAS_CORETYPE", "")
        assert forced == ("SandyBridge" if "/blas_other/" in str(f) else build), f
