"""Deployment: the conda env holds third-party packages only, and the rules find the project
through PYTHONPATH (workflow.basedir, common.smk), so they run where it is not installed."""
import os
import site
import subprocess
import venv
from pathlib import Path

import pandas as pd
import pytest
import yaml

import solver

REPO = Path(__file__).resolve().parents[1]


def test_conda_env_lists_third_party_packages_only():
    """No pip section, no path to the repository: the env builds the same anywhere."""
    env = yaml.safe_load((REPO / "workflow" / "envs" / "sail.yaml").read_text())
    deps = env["dependencies"]
    assert all(isinstance(d, str) for d in deps), deps
    names = {d.split("==")[0] for d in deps}
    assert not names & {"pip", "sail-tacking"}
    assert not any(d.startswith("-e") or "/" in d for d in deps), deps


@pytest.fixture(scope="module")
def bare_env(tmp_path_factory):
    """A venv that sees this interpreter's third-party packages (a .pth naming its
    site-packages, whose own .pth files, an editable install among them, are not run) but
    not the project; the environment of a command run there, without PYTHONPATH."""
    d = tmp_path_factory.mktemp("bare")
    venv.create(d / "venv", with_pip=False)
    py = d / "venv" / "bin" / "python"
    purelib = subprocess.run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             capture_output=True, text=True, check=True).stdout.strip()
    base = [p for p in site.getsitepackages() if os.path.isdir(p)]
    Path(purelib, "third_party.pth").write_text("\n".join(base) + "\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PATH"] = f"{py.parent}{os.pathsep}{env['PATH']}"
    work = d / "work"
    work.mkdir()
    probe = subprocess.run([py, "-c", "import solver"], env=env, cwd=work, capture_output=True)
    if probe.returncode == 0:
        pytest.skip("the project is installed in site-packages here (not editable)")
    subprocess.run([py, "-c", "import numpy, numba, h5py, snakemake"], env=env, cwd=work,
                   check=True)
    return py, env, work


@pytest.mark.slow
def test_rules_run_with_only_pythonpath(bare_env):
    """Snakemake from the bare venv, its working directory outside the repository (so no
    job finds the project in its current folder): steady and tack runs (shell rules), the
    tables and sweep.nc (script rules) are built, from this checkout's code."""
    py, env, work = bare_env
    res = work / "results"
    targets = [f"{res}/tables/runs.parquet", f"{res}/tables/sweep.nc"]
    cmd = [str(py), "-m", "snakemake", "-s", str(REPO / "Snakefile"), "-d", str(work), "-j2",
           "--nolock", "--configfile", str(REPO / "tests" / "data" / "tiny.yaml"),
           "--config", f"results_dir={res}", "--", *targets]
    proc = subprocess.run(cmd, env=env, cwd=work, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    runs = pd.read_parquet(res / "tables" / "runs.parquet")
    assert len(runs) == 4 and set(runs["status"]) <= {"completed", "failed"}
    # the runs record this checkout's commit, and the version its install recorded (the venv
    # sees that install's metadata, though not its import hook) or none
    head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True,
                          text=True).stdout.strip()
    if (REPO / ".git").exists():
        assert set(runs["git_commit"]) == {head}
    assert set(runs["version"]) <= {solver.__version__, "0+unknown"}
    assert (res / "tables" / "sweep.nc").stat().st_size > 0
