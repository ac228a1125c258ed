"""Reproducibility and parallel safety.

* The same command twice gives identical HDF5 data: every dataset bitwise equal except
  `wall_time`, every attribute equal; each file records parameters, versions and commit.
* Two solver processes starting at once on a fresh, empty numba cache both succeed and
  give the same data as a run on the warm default cache (numba's cache writes are
  atomic; concurrent compilation of the same kernel is harmless).
"""
import os
import subprocess
import sys
from pathlib import Path

import h5py
import numba
import numpy as np
import pytest
import scipy

from solver import __version__
from solver import io as sio

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow
STEADY = ["steady", "--R3", "10", "--T0", "1", "--A", "5", "--m", "13", "--dt", "0.05",
          "--tf", "5", "--fixed-step", "--quiet"]
TACK = ["tack", "--R1", "1", "--tack-time", "2", "--xi", "0.1", "--sigma", "0.2", "--tf", "8",
        "--m", "13", "--dt", "0.05", "--fixed-step", "--quiet"]


def solver(args, cwd, env=None, timeout=300):
    # run from outside the checkout, but on its `solver`, not on an installed copy
    env = dict(os.environ if env is None else env)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    return subprocess.Popen([sys.executable, "-m", "solver", *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish(proc, timeout=300):
    out, err = proc.communicate(timeout=timeout)
    assert proc.returncode == 0, err
    return out, err


def assert_same_data(a, b, ignore=()):
    """Every dataset of a and b bitwise equal (but `wall_time`) and every attribute equal
    (but `ignore`); the datasets of a."""
    diff = sio.differences(a, b, ignore=ignore)
    assert not diff, diff
    return sio.contents(a)[0]


@pytest.fixture(scope="module")
def twice(tmp_path_factory):
    """The same steady and tack commands, run twice each in two folders (same argv)."""
    root = tmp_path_factory.mktemp("repro")
    dirs = [root / "a", root / "b"]
    for d in dirs:
        d.mkdir()
    procs = [solver(STEADY + ["-o", "steady.h5"], cwd=d) for d in dirs]
    for p in procs:
        finish(p)
    initial = str(dirs[0] / "steady.h5")   # the same --initial for both tacks
    procs = [solver(TACK + ["--initial", initial, "-o", "tack.h5"], cwd=d) for d in dirs]
    for p in procs:
        finish(p)
    return dirs


@pytest.mark.parametrize("name", ["steady.h5", "tack.h5"])
def test_same_command_twice_identical_data(twice, name):
    a, b = (d / name for d in twice)
    data = assert_same_data(a, b)
    assert data["t"].size > 10 and np.all(np.isfinite(data["y"]))


@pytest.mark.parametrize("name,args", [("steady.h5", STEADY), ("tack.h5", TACK)])
def test_file_records_parameters_versions_commit(twice, name, args):
    path = twice[0] / name
    a = sio.read_attrs(path)
    assert a["status"] == "completed" and a["kind"] == args[0]
    flags = dict(zip(args[1::2], args[2::2]))
    flags.pop("--fixed-step")
    assert a["fixed_step"] == 1
    names = {"--tf": "t_f", "--tack-time": "tack_time"}
    for flag, value in flags.items():
        if flag == "--quiet":
            continue
        key = names.get(flag, flag.lstrip("-").replace("-", "_"))
        assert float(a[key]) == float(value), (flag, a[key])
    for key in ("R1", "R3", "T0", "A", "m", "dt", "delta", "save_dt", "newton_tol",
                "wake_dmin", "wake_eps", "schema_version", "version", "git_commit"):
        assert key in a, key
    assert a["version"] == __version__
    if (REPO / ".git").exists():
        # the commit the run came from: in this repository's history (HEAD may have moved)
        r = subprocess.run(["git", "-C", str(REPO), "merge-base", "--is-ancestor",
                            a["git_commit"], "HEAD"], capture_output=True, text=True)
        assert len(a["git_commit"]) == 40 and r.returncode == 0, a["git_commit"]
    prov = sio.read_provenance(path)
    assert prov["git_commit"] == a["git_commit"] and prov["package"] == __version__
    assert prov["numpy"] == np.__version__ and prov["numba"] == numba.__version__
    assert prov["scipy"] == scipy.__version__ and prov["h5py"] == h5py.version.version
    assert prov["python"] == ".".join(map(str, sys.version_info[:3]))
    assert prov["git_dirty"] in (0, 1, -1)
    if args[0] == "tack":
        assert a["initial"].endswith("steady.h5")
        for key in ("R3", "T0", "A"):
            assert a[key] == sio.read_attrs(a["initial"])[key]


def test_two_processes_on_a_fresh_numba_cache(tmp_path, twice):
    """Both compile at once into one empty NUMBA_CACHE_DIR; both succeed, same data, and
    a third run loading the kernels they cached agrees too."""
    cache = tmp_path / "numba-cache"
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
    dirs = [tmp_path / "p", tmp_path / "q", tmp_path / "r"]
    for d in dirs:
        d.mkdir()
    procs = [solver(STEADY + ["-o", "steady.h5"], cwd=d, env=env) for d in dirs[:2]]
    for p in procs:
        finish(p, timeout=600)
    assert any(cache.rglob("*.nbi")) and any(cache.rglob("*.nbc"))
    finish(solver(STEADY + ["-o", "steady.h5"], cwd=dirs[2], env=env))
    for d in dirs[1:]:
        assert_same_data(d / "steady.h5", dirs[0] / "steady.h5")
    assert_same_data(dirs[0] / "steady.h5", twice[0] / "steady.h5", ignore=sio.COMMIT_ATTRS)
