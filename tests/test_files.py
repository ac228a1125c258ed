"""solver.files: the atomic writer shared by result files, checkpoints and tables, and
the plain-value conversion shared by summaries, tables and attribute reads."""
import json
import math
import os
import stat

import numpy as np
import pandas as pd
import pytest

from solver import files
from solver.files import atomic_path, plain
from solver.tables import write_runs_table


class Boom(Exception):
    pass


def _spy_replace(monkeypatch):
    """Record every os.replace and every fsync'ed file name (in call order)."""
    seen = {"replace": [], "fsync": []}
    real_replace, real_fsync = os.replace, files._fsync

    def replace(src, dst):
        seen["replace"].append((os.fspath(src), os.fspath(dst)))
        real_replace(src, dst)

    def fsync(name):
        seen["fsync"].append(os.fspath(name))
        real_fsync(name)

    monkeypatch.setattr(files.os, "replace", replace)
    monkeypatch.setattr(files, "_fsync", fsync)
    return seen


def test_atomic_path_writes_through_a_unique_synced_temporary(tmp_path, monkeypatch):
    seen = _spy_replace(monkeypatch)
    target = tmp_path / "sub" / "out.txt"
    with atomic_path(target) as tmp1, atomic_path(target) as tmp2:
        assert tmp1 != tmp2                     # two writers never share a temporary name
        for tmp in (tmp1, tmp2):
            assert tmp.parent == target.parent
            assert tmp.name.startswith(".out.txt.") and tmp.name.endswith(".tmp")
        assert not target.exists()
        tmp2.write_text("first")
        tmp1.write_text("second")
    assert target.read_text() == "second"      # the outer writer finished last
    assert [dst for _, dst in seen["replace"]] == [str(target)] * 2
    assert seen["fsync"] == [src for src, _ in seen["replace"]]   # synced before renamed
    assert sorted(p.name for p in target.parent.iterdir()) == ["out.txt"]


def test_atomic_path_keeps_the_old_file_on_error(tmp_path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    for exc in (Boom, KeyboardInterrupt):
        with pytest.raises(exc):
            with atomic_path(target) as tmp:
                tmp.write_text("partial")
                raise exc()
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_atomic_path_gives_shared_file_permissions(tmp_path):
    old = os.umask(0o022)
    try:
        with atomic_path(tmp_path / "out.txt") as tmp:
            tmp.write_text("x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "out.txt").stat().st_mode) == 0o644


def test_table_writer_is_atomic(tmp_path, monkeypatch):
    seen = _spy_replace(monkeypatch)
    out = tmp_path / "tables" / "runs.csv"
    summary = {"kind": "tack", "R1": 1.0, "status": "completed"}
    df = write_runs_table(["a.h5"], out, summarize=lambda p: summary)
    (pq_src, pq_dst), (src, dst) = seen["replace"]      # the Parquet table first
    assert dst == str(out) and os.path.basename(src).startswith(".runs.csv.")
    assert pq_dst == str(out.with_suffix(".parquet"))
    assert os.path.basename(pq_src).startswith(".runs.parquet.")
    assert seen["fsync"] == [pq_src, src]
    back = pd.read_csv(out)
    assert list(back.columns) == list(df.columns) and back["R1"].tolist() == [1.0]
    assert pd.read_parquet(pq_dst)["R1"].tolist() == [1.0]


def test_table_writer_leaves_nothing_on_error(tmp_path, monkeypatch):
    out = tmp_path / "runs.csv"

    def fail(self, *a, **k):
        raise Boom()

    for method in ("to_csv", "to_parquet"):
        with monkeypatch.context() as m:
            m.setattr(pd.DataFrame, method, fail)
            with pytest.raises(Boom):
                write_runs_table(["a.h5"], out, summarize=lambda p: {"kind": "tack"})
        assert list(tmp_path.iterdir()) == [], method


@pytest.mark.parametrize("value, expected", [
    (np.float64(1.5), 1.5), (np.int32(3), 3), (np.bool_(True), True),
    (np.array(2.5), 2.5), (np.array([1, 2]), [1, 2]), (b"abc", "abc"),
    (np.bytes_(b"xy"), "xy"), ((1, np.float32(0.5)), [1, 0.5]),
    ({"a": np.array([[1.0], [2.0]])}, {"a": [[1.0], [2.0]]}), ("text", "text"), (None, None),
])
def test_plain_values(value, expected):
    out = plain(value)
    assert out == expected
    assert json.loads(json.dumps(out)) == expected


def test_plain_types_are_python():
    out = plain({"x": np.arange(3.0), "n": np.int64(4), "f": np.float32(1.0)})
    assert type(out["n"]) is int and type(out["f"]) is float
    assert all(type(v) is float for v in out["x"])


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_plain_nonfinite(bad):
    nested = {"a": [np.float64(bad), 1.0], "b": np.array([bad])}
    assert plain(nested) == {"a": [None, 1.0], "b": [None]}
    json.dumps(plain(nested), allow_nan=False)
    kept = plain(nested, finite=False)
    assert repr(kept["a"][0]) == repr(bad) and type(kept["a"][0]) is float
    assert repr(kept["b"][0]) == repr(bad)
