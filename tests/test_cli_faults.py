"""Faults of the machine around a run: a file name too long for the folder, a full disk.
Each gives one line and a documented exit status (2 before the run, 3 after it), and
leaves no partial file; the checkpoint of a run whose result could not be written is kept."""
import errno
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import FAST, assert_one_line_error, run_cli

from solver import cli
from solver import io as sio

REPO = Path(__file__).resolve().parents[1]
STEADY = ["steady", "--R3", "10", "--T0", "1", "--A", "5", *FAST]


@pytest.mark.parametrize("extra", [[], ["--no-checkpoint"]])
def test_a_too_long_file_name_is_refused_before_the_run(tmp_path, monkeypatch, extra):
    def no_run(*args, **kwargs):
        raise AssertionError("the run started")
    monkeypatch.setattr("solver.api.simulate_steady", no_run)
    name = "x" * 250 + ".h5"             # fits NAME_MAX (255), its temporary name does not
    rc, _, err = run_cli(STEADY + ["--tf", "1", "-o", tmp_path / name, *extra])
    assert_one_line_error(rc, err, "-o")
    assert "too long" in err and list(tmp_path.iterdir()) == []
    rc, _, err = run_cli(STEADY + ["--tf", "1", "-o", tmp_path / ("d" * 300) / "r.h5", *extra])
    assert_one_line_error(rc, err, "File name too long")


def test_the_longest_accepted_name_is_written(tmp_path):
    longest = os.pathconf(tmp_path, "PC_NAME_MAX") - len("..XXXXXXXX.tmp")
    out = tmp_path / ("y" * (longest - 3) + ".h5")
    rc, _, err = run_cli(STEADY + ["--tf", "0.5", "--no-checkpoint", "-o", out])
    assert rc == 0 and out.exists(), err


@pytest.fixture
def full_disk(tmp_path):
    """A 64 KiB tmpfs (CI runs as root), or None where mounting is refused."""
    mnt = tmp_path / "small"
    mnt.mkdir()
    if shutil.which("mount") is None or subprocess.run(
            ["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)],
            capture_output=True).returncode != 0:
        yield None
        return
    try:
        yield mnt
    finally:
        subprocess.run(["umount", str(mnt)], capture_output=True)


def _check_full_disk(rc, err, folder, ckpt):
    assert rc == cli.EXIT_OUTPUT, err
    assert "Traceback" not in err
    assert_one_line_error(rc, err, "-o", "No space left on device", status=3)
    assert f"the checkpoint {ckpt} is kept" in err and ckpt.exists()
    assert list(folder.iterdir()) == [], "no partial file"


def test_a_full_disk_exits_3_in_one_line_and_keeps_the_checkpoint(tmp_path, full_disk):
    ckpt = tmp_path / "run.ckpt"
    argv = STEADY + ["--tf", "40", "--checkpoint", ckpt, "--checkpoint-every", "1e-9"]
    if full_disk is not None:         # the real thing: HDF5 itself used to crash here
        proc = subprocess.run([sys.executable, "-m", "solver", *map(str, argv),
                               "-o", str(full_disk / "X.h5")], cwd=REPO,
                              capture_output=True, text=True, timeout=300)
        _check_full_disk(proc.returncode, proc.stderr, full_disk, ckpt)
    else:                             # ENOSPC injected where the file is written
        folder = tmp_path / "out"
        folder.mkdir()
        real_open = open

        def enospc_open(path, mode="r", *args, **kwargs):
            if "w" in mode and Path(path).parent == folder:
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            return real_open(path, mode, *args, **kwargs)
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(sio, "open", enospc_open, raising=False)
            rc, _, err = run_cli(argv + ["-o", folder / "X.h5"])
        _check_full_disk(rc, err, folder, ckpt)
    # space again: the same command resumes from the checkpoint kept
    out = tmp_path / "X.h5"
    proc = subprocess.run([sys.executable, "-m", "solver", *map(str, argv), "-o", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and out.exists(), proc.stderr
    assert "resuming from checkpoint" in proc.stderr and not ckpt.exists()


def test_other_write_errors_stay_bugs(tmp_path, monkeypatch):
    """Only the machine's write errors (full disk, quota, I/O) are exit 3."""
    def denied(*args, **kwargs):
        raise OSError(errno.EACCES, "injected")
    monkeypatch.setattr(sio, "write_result", denied)
    with pytest.raises(OSError, match="injected"):
        run_cli(STEADY + ["--tf", "0.5", "-o", tmp_path / "r.h5"])


def test_summary_into_a_closed_pipe_is_quiet(tmp_path):
    """`python -m solver summary F | head -c 10`: no BrokenPipeError traceback."""
    out = tmp_path / "s.h5"
    rc, _, err = run_cli(STEADY + ["--tf", "0.5", "-o", out])
    assert rc == 0, err
    proc = subprocess.Popen([sys.executable, "-m", "solver", "summary", str(out)], cwd=REPO,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()               # the reader is gone before the summary is printed
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 0 and err == "", err
