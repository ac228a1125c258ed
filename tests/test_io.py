"""HDF5 result files: atomic writes, provenance, checksums, and a clear
one-line error -- never a traceback -- for missing, truncated or corrupt files."""
import contextlib
import io as textio
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest
from conftest import assert_one_line_error

from solver import cli, files
from solver import io as sio
from solver.io import Result, ResultFileError, check_result, load, read_attrs, write_result

REPO = Path(__file__).resolve().parents[1]
M = 9


def fake_result(nt=5, m=M, kind="steady"):
    rng = np.random.default_rng(7)
    a = -np.cos(np.pi * np.arange(m) / (m - 1))
    t = np.linspace(0.0, 1.0, nt)
    series = {"t": t, "x": np.tile(a, (nt, 1)), "y": 0.1 * rng.standard_normal((nt, m)),
              "p": rng.standard_normal((nt, m)), "gamma": rng.standard_normal((nt, m)),
              "lift": rng.standard_normal(nt), "drag": rng.standard_normal(nt),
              "lift_noLES": rng.standard_normal(nt), "drag_noLES": rng.standard_normal(nt),
              "theta": np.zeros(nt), "chord": np.full(nt, 2.0),
              "gamma_bound": rng.standard_normal(nt), "wall_time": np.linspace(0, 1, nt),
              "n_wake": np.arange(nt)}
    attrs = dict(kind=kind, status="completed", status_reason="", t_reached=1.0, R1=0.1,
                 R3=10.0, T0=1.0, A=5.0, m=m, dt=0.05)
    wake = {"x": np.arange(3.0), "y": np.zeros(3), "gamma": np.ones(3)}
    return Result(attrs=attrs, alpha=a, series=series, wake=wake)


def run_summary(path):
    """`python -m solver summary path` in-process: (exit status, stdout, stderr)."""
    out, err = textio.StringIO(), textio.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(["summary", str(path)])
    return rc, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def real_file(tmp_path_factory):
    """One small real steady run (the default numba cache: compiled once per machine)."""
    path = tmp_path_factory.mktemp("real") / "steady.h5"
    r = subprocess.run([sys.executable, "-m", "solver", "steady", "--R3", "10", "--T0", "1",
                        "--A", "5", "--m", "13", "--fixed-step", "--dt", "0.05", "--tf", "5", "--quiet",
                        "-o", str(path)], capture_output=True, text=True, cwd=REPO,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    return path


# ------------------------------------------------------------------ round trip, provenance

def test_roundtrip_and_provenance(tmp_path):
    res = fake_result()
    path = tmp_path / "r.h5"
    write_result(path, res)
    back = load(path)
    assert np.array_equal(back.alpha, res.alpha)
    for k, v in res.series.items():
        assert np.array_equal(back.series[k], v), k
    for k, v in res.wake.items():
        assert np.array_equal(back.wake[k], v), k
    for k, v in res.attrs.items():
        assert back.attrs[k] == v, k
    assert back.attrs["schema_version"] == sio.SCHEMA_VERSION
    assert back.attrs["version"] and back.attrs["git_commit"]
    assert read_attrs(path) == back.attrs
    prov = sio.read_provenance(path)
    for key in ("package", "git_commit", "git_dirty", "python", "numpy", "scipy", "numba",
                "h5py", "hdf5", "argv"):
        assert key in prov, key
    assert prov["numpy"] == np.__version__ and prov["h5py"] == h5py.version.version
    assert prov["git_commit"] == back.attrs["git_commit"]
    assert prov["git_dirty"] in (-1, 0, 1)
    json.loads(prov["argv"])
    # the provenance group is not a dataset of the result
    assert "provenance" not in back.series


def test_every_array_dataset_is_checksummed(tmp_path):
    path = tmp_path / "r.h5"
    write_result(path, fake_result())
    with h5py.File(path, "r") as f:
        names = []
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        assert len(names) > 10
        for n in names:
            assert f[n].fletcher32, n


def test_file_mode_follows_umask(tmp_path):
    """mkstemp makes 0600 files; results must be readable like any file the user writes."""
    old = os.umask(0o022)
    try:
        write_result(tmp_path / "r.h5", fake_result())
    finally:
        os.umask(old)
    assert (tmp_path / "r.h5").stat().st_mode & 0o777 == 0o644


def test_empty_series_and_wake_roundtrip(tmp_path):
    res = fake_result(nt=1)
    res.wake = {"x": np.zeros(0), "y": np.zeros(0), "gamma": np.zeros(0)}
    write_result(tmp_path / "r.h5", res)
    back = load(tmp_path / "r.h5")
    assert back.wake["x"].shape == (0,) and back.series["x"].shape == (1, M)


# ------------------------------------------------------------------------------ atomicity

def test_failed_write_leaves_nothing_and_keeps_the_old_file(tmp_path):
    path = tmp_path / "r.h5"
    write_result(path, fake_result())
    before = path.read_bytes()
    bad = fake_result()
    bad.series["lift"] = np.array([object(), object()], dtype=object)  # h5py cannot store it
    with pytest.raises(TypeError):
        write_result(path, bad)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.h5"]


def test_final_path_appears_only_complete(tmp_path, monkeypatch):
    """Up to the rename the result lives under a temporary name in the same folder."""
    path = tmp_path / "r.h5"
    seen = {}
    real_replace = os.replace

    def spy(src, dst):
        seen["src"], seen["dst"] = Path(src), Path(dst)
        seen["final_existed"] = Path(dst).exists()
        with h5py.File(src, "r") as f:          # complete and closed before the rename
            seen["ok"] = "t" in f and "provenance" in f
        real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", spy)
    write_result(path, fake_result())
    assert seen["dst"] == path and seen["src"].parent == path.parent
    assert seen["src"].name.startswith(".r.h5.") and seen["src"].name.endswith(".tmp")
    assert not seen["final_existed"] and seen["ok"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.h5"]


def test_process_killed_while_writing_leaves_no_final_file(tmp_path):
    """SIGKILL at the worst moment (file written, rename not yet done): no r.h5 appears."""
    code = f"""
import os, signal, sys
sys.path.insert(0, {str(REPO / 'tests')!r})
from test_io import fake_result
from solver import files, io
files.os.replace = lambda *a: os.kill(os.getpid(), signal.SIGKILL)
io.write_result({str(tmp_path / 'r.h5')!r}, fake_result())
"""
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                       timeout=120)
    assert r.returncode == -signal.SIGKILL
    names = [p.name for p in tmp_path.iterdir()]
    assert "r.h5" not in names
    assert all(n.startswith(".r.h5.") and n.endswith(".tmp") for n in names)
    rc, _, err = run_summary(tmp_path / "r.h5")
    assert_one_line_error(rc, err, "no such file")


# ------------------------------------------------------------------- unreadable files

def test_summary_of_good_file_is_strict_json(real_file):
    rc, out, err = run_summary(real_file)
    assert rc == 0, err
    s = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    assert s["kind"] == "steady" and s["status"] == "completed"


@pytest.mark.parametrize("frac", [0.0, 1e-4, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.9999])
def test_truncated_file(real_file, tmp_path, frac):
    data = real_file.read_bytes()
    bad = tmp_path / "trunc.h5"
    bad.write_bytes(data[:int(frac * len(data))])
    with pytest.raises(ResultFileError, match="trunc.h5"):
        load(bad)
    rc, out, err = run_summary(bad)
    assert_one_line_error(rc, err, "trunc.h5")
    assert out == ""


def test_byte_flips_never_crash_summary(real_file, tmp_path):
    """Flip one bit at 200 places: a one-line error, or -- for a flip in unused bytes -- the
    unchanged summary; never a traceback, never silently changed numbers. HDF5 metadata
    checksums, Fletcher-32 on the data and the attribute digest catch the rest."""
    data = real_file.read_bytes()
    rc, out, _ = run_summary(real_file)
    original = json.loads(out)
    rng = np.random.default_rng(20261214)
    bad = tmp_path / "flip.h5"
    detected = 0
    for _ in range(200):
        b = bytearray(data)
        off = int(rng.integers(len(b)))
        b[off] ^= 1 << int(rng.integers(8))
        bad.write_bytes(bytes(b))
        rc, out, err = run_summary(bad)
        if rc == 0:
            assert json.loads(out) == original, f"silent change from a flip at byte {off}"
        else:
            assert_one_line_error(rc, err, "flip.h5")
            detected += 1
    assert detected > 100


def test_flipped_data_byte_is_detected_by_checksum(tmp_path):
    path = tmp_path / "r.h5"
    write_result(path, fake_result())
    with h5py.File(path, "r") as f:
        off = f["alpha"].id.get_offset()  # chunked: offset of the chunk via the chunk index
        if off is None:
            off = f["alpha"].id.get_chunk_info(0).byte_offset
    b = bytearray(path.read_bytes())
    b[off + 3] ^= 0x01
    path.write_bytes(bytes(b))
    with pytest.raises(ResultFileError, match="r.h5"):
        load(path)


@pytest.mark.parametrize("text", [b"completed", b"steady", b"numpy"])
def test_flipped_string_attribute_is_detected(real_file, tmp_path, text):
    """Variable-length strings live in HDF5's global heap, which has no checksum; the
    attribute digest in /provenance catches a change there."""
    b = bytearray(real_file.read_bytes())
    off = bytes(b).index(text)
    b[off + 1] ^= 0x04
    bad = tmp_path / "s.h5"
    bad.write_bytes(bytes(b))
    with pytest.raises(ResultFileError, match="checksum"):
        load(bad)
    with pytest.raises(ResultFileError, match="checksum"):
        read_attrs(bad)
    with pytest.raises(ResultFileError, match="checksum"):
        sio.read_provenance(bad)


def _hdf5(path, build):
    with h5py.File(path, "w") as f:
        build(f)
    return path


def _bytes(path, data):
    path.write_bytes(data)
    return path


def _drop(res, name):
    del res.series[name]
    return res


BAD_FILES = {
    "missing": (lambda d: d / "nope.h5", "no such file"),
    "directory": (lambda d: d, "is a directory"),
    "empty": (lambda d: _bytes(d / "e.h5", b""), "not a readable HDF5"),
    "text": (lambda d: _bytes(d / "t.h5", b"hello\n"), "not a readable HDF5"),
    "hdf5 without data": (lambda d: _hdf5(d / "h.h5", lambda f: f.attrs.create("x", 1)),
                          "not a solver result file"),
    "unknown kind": (lambda d: _write(d, fake_result(kind="flow")), "unknown kind"),
    "short x": (lambda d: _write(d, _set(fake_result(), "x", np.zeros((3, M)))),
                "dataset x has shape"),
    "2-d t": (lambda d: _write(d, _set(fake_result(), "t", np.zeros((5, 2)))),
              "dataset t has shape"),
    "lift too long": (lambda d: _write(d, _set(fake_result(), "lift", np.zeros(6))),
                      "dataset lift has shape"),
    "y wrong m": (lambda d: _write(d, _set(fake_result(), "y", np.zeros((5, M + 1)))),
                  "dataset y has shape"),
}


def _set(res, name, value):
    res.series[name] = value
    return res


def _write(d, res):
    write_result(d / "r.h5", res)
    return d / "r.h5"


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_result_files(tmp_path, case):
    make, needle = BAD_FILES[case]
    path = make(tmp_path)
    with pytest.raises(ResultFileError, match=needle):
        load(path)
    rc, out, err = run_summary(path)
    assert_one_line_error(rc, err, needle)
    assert out == ""


def test_check_result_accepts_partial_results_and_still_checks_what_is_there():
    res = fake_result()
    for name in ("p", "gamma", "wall_time", "n_wake"):
        _drop(res, name)
    assert check_result(res) is res
    assert "p" not in res.series and "x" in res.series
    res.series["x"] = res.series["x"][:, :-1]        # what is left is still checked
    with pytest.raises(ResultFileError, match="dataset x has shape"):
        check_result(res)


def test_summary_subprocess_exit_status(real_file, tmp_path):
    """The real command line: exit status 2 and one line on stderr, no traceback."""
    bad = tmp_path / "half.h5"
    bad.write_bytes(real_file.read_bytes()[:1000])
    r = subprocess.run([sys.executable, "-m", "solver", "summary", str(bad)],
                       capture_output=True, text=True, cwd=REPO, timeout=120)
    assert_one_line_error(r.returncode, r.stderr, "half.h5")
    assert r.stdout == ""


def test_readers_open_read_only(real_file, monkeypatch):
    """Tables and figures read through load/read_attrs/read_provenance: mode 'r' only, and
    the file's bytes and mtime are untouched (parallel readers never race a writer)."""
    modes = []
    real_open = h5py.File

    def spy(name, mode="r", *args, **kwargs):
        modes.append(mode)
        return real_open(name, mode, *args, **kwargs)

    before, mtime = real_file.read_bytes(), real_file.stat().st_mtime_ns
    monkeypatch.setattr(sio.h5py, "File", spy)
    load(real_file)
    read_attrs(real_file)
    sio.read_provenance(real_file)
    from solver.tables import summarize_file
    summarize_file(real_file)
    assert modes and set(modes) == {"r"}
    assert real_file.read_bytes() == before and real_file.stat().st_mtime_ns == mtime
