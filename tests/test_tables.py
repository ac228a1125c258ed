"""solver.tables: runs.csv / steady.csv rows from result files."""
import math
import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from solver import io, tables


def _result(path, kind, **params):
    """A small synthetic result file: a one-hump membrane that flips sign during a tack."""
    m, nt = 9, 41
    alpha = -np.cos(np.pi * np.arange(m) / (m - 1))
    t = np.linspace(0.0, 200.0 if kind == "tack" else 40.0, nt)
    hump = 0.1 * (1 - alpha**2)
    sign = np.where(t < 20.0, 1.0, -1.0) if kind == "tack" else np.ones(nt)
    x = np.tile(alpha, (nt, 1))
    y = sign[:, None] * hump[None, :]
    series = {"t": t, "x": x, "y": y, "p": np.zeros((nt, m)), "gamma": np.zeros((nt, m)),
              "lift": np.full(nt, 0.7), "drag": np.full(nt, 0.01),
              "lift_noLES": np.full(nt, 0.6), "drag_noLES": np.full(nt, 0.05),
              "theta": np.zeros(nt), "chord": np.full(nt, 2.0), "gamma_bound": np.zeros(nt),
              "wall_time": np.linspace(0, 1, nt), "n_wake": np.zeros(nt, dtype=int)}
    attrs = {"kind": kind, "status": "completed", "status_reason": "", "t_reached": t[-1],
             "m": m, "dt": 0.01, "delta": 0.2, "save_dt": 5.0, "t_f": t[-1]}
    attrs.update(params)
    io.write_result(path, io.Result(attrs=attrs, alpha=alpha, series=series))
    return str(path)


TACK = {"R1": 1.0, "R3": 10.0, "T0": 0.1, "A": 5.0, "tack_time": 10.0, "xi": 0.0,
        "sigma": 0.0, "chord": 2.0, "t_i": 5.0}


@pytest.fixture
def tack_files(tmp_path):
    a = _result(tmp_path / "a.h5", "tack", **TACK)
    b = _result(tmp_path / "b.h5", "tack", **{**TACK, "R1": 0.1, "sigma": 0.4})
    return a, b


def test_runs_table_has_one_row_per_run_and_every_column(tack_files, tmp_path):
    a, b = tack_files
    sets = {a: "sweeps:paper", b: "overshoot:fig14"}
    out = tmp_path / "tables" / "runs.csv"
    df = tables.write_runs_table([a, b], out, sets=sets)
    back = pd.read_csv(out)
    assert list(back.columns) == list(tables.RUNS_COLUMNS)
    assert len(back) == 2 and len(df) == 2
    # sorted by parameters: R1 = 0.1 first
    assert list(back["R1"]) == [0.1, 1.0]
    assert list(back["sweep"]) == [False, True]
    assert list(back["overshoot"]) == [True, False]
    assert not back["slack"].any()
    assert set(back["status"]) == {"completed"}
    assert np.allclose(back["lift"], 0.7) and np.allclose(back["drag_noLES"], 0.05)
    for col in ("y_defl", "flip", "t_reached"):
        assert back[col].notna().all(), col
    assert set(back["flip"]) <= {"flipped", "not_flipped", "indeterminate"}


def test_runs_table_has_the_oscillation_flag(tmp_path):
    """A membrane that settles after its flip and one that keeps swinging by 30 % of its
    mean at mid-chord after it: the columns hold the measure and the flag."""
    still = _result(tmp_path / "still.h5", "tack", **TACK)
    res = io.load(still)
    t = res.series["t"]
    res.series["y"] = res.series["y"] * (1 + 0.3 * np.where(t > 20, np.sin(0.9 * t), 0))[:, None]
    swinging = tmp_path / "swinging.h5"
    io.write_result(swinging, io.Result(attrs={**res.attrs, "R1": 100.0}, alpha=res.alpha,
                                        series=res.series))
    out = tmp_path / "runs.csv"
    tables.write_runs_table([still, str(swinging)], out)
    back = pd.read_csv(out)
    assert {"oscillation", "oscillating"} <= set(back.columns)
    assert list(back["R1"]) == [1.0, 100.0]
    assert list(back["oscillating"]) == [False, True]
    assert back["oscillation"][0] == pytest.approx(0.0, abs=1e-12)
    assert back["oscillation"][1] > 0.1
    assert set(back["flip"]) == {"flipped"}


def test_runs_columns_are_documented():
    text = (Path(__file__).resolve().parents[1] / "docs" / "interfaces.md").read_text()
    listed = text.split("`TACK_RESULTS` (summary keys: ")[1].split(")")[0]
    assert [c.strip() for c in listed.split(",")] == list(tables.TACK_RESULTS)


def test_steady_table(tmp_path):
    paths = [_result(tmp_path / f"s{i}.h5", "steady", R1=0.1, R3=10.0, T0=T0, A=5.0, eta=5.0,
                     steady_converged=1)
             for i, T0 in enumerate([1.0, 0.01])]
    df = tables.write_steady_table(paths, tmp_path / "steady.csv", sets={paths[0]: "steady:fig05"})
    assert list(df.columns) == list(tables.STEADY_COLUMNS)
    assert list(df["T0"]) == [0.01, 1.0]
    assert list(df["sets"].fillna("")) == ["", "steady:fig05"]
    assert np.allclose(df["y_defl"], 0.1)
    assert df["kappa_bar"].notna().all()


def test_missing_summary_values_are_nan(tmp_path):
    def fake(path):
        return {"kind": "tack", "status": "failed", "status_reason": "Newton diverged",
                "t_reached": 42.0, "y_dist": None, **TACK}

    df = tables.build_runs_table(["x.h5"], summarize=fake)
    assert df.loc[0, "status"] == "failed"
    assert math.isnan(df.loc[0, "y_dist"]) and math.isnan(df.loc[0, "lift"])


def test_wrong_kind_is_refused(tmp_path):
    s = _result(tmp_path / "s.h5", "steady", R1=0.1, R3=10.0, T0=0.1, A=5.0)
    with pytest.raises(ValueError, match="steady run in the table of tack runs"):
        tables.build_runs_table([s])


def test_corrupt_file_names_itself(tmp_path, tack_files):
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not hdf5 at all")
    with pytest.raises(io.ResultFileError, match="bad.h5"):
        tables.build_runs_table([tack_files[0], str(bad)])
    assert not (tmp_path / "runs.csv").exists()


def test_result_files_are_opened_read_only(tack_files, tmp_path):
    for p in tack_files:
        os.chmod(p, 0o444)
    before = [os.stat(p).st_mtime_ns for p in tack_files]
    tables.write_runs_table(list(tack_files), tmp_path / "runs.csv")
    assert [os.stat(p).st_mtime_ns for p in tack_files] == before


def test_the_tack_parameters_are_ranged_swept_and_labelled():
    """ranges.TACK_KEYS, the one list of a tack's parameters: each has a range, the paper
    preset's sweep grids list exactly SWEEP_KEYS, the run-spec defaults are among them, and
    the figures have a label for each."""
    import yaml

    from figures._common import PARAM_LABELS
    from solver import ranges
    from solver.tables import groups
    from workflow.lib import runspec

    assert set(ranges.TACK_KEYS) <= set(ranges.PARAMETERS)
    cfg = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    assert [set(g) - {"name"} for g in cfg["sweeps"]] == [set(groups.SWEEP_KEYS)] * len(cfg["sweeps"])
    assert set(runspec.TACK_DEFAULTS) == set(ranges.TACK_KEYS) - set(groups.SWEEP_KEYS)
    assert set(PARAM_LABELS) == set(ranges.TACK_KEYS)


def test_typed_tables_hold_numerics_and_provenance(tmp_path):
    """runs.parquet beside runs.csv: the same rows, typed, with every numerics setting and
    the version, commit and dirty flag of each file's /provenance."""
    a = _result(tmp_path / "a.h5", "tack", **TACK, rtol=3e-5, shedding="segment", fixed_step=0,
                newton_maxit=12)
    b = _result(tmp_path / "b.h5", "tack", **{**TACK, "R1": 0.1}, rtol=1e-4,
                shedding="point", fixed_step=1)
    out = tmp_path / "runs.csv"
    tables.write_runs_table([a, b], out, sets={a: "sweeps:paper"})
    typed = pd.read_parquet(tmp_path / "runs.parquet")
    csv = pd.read_csv(out)
    assert list(typed.columns) == list(csv.columns) == list(tables.RUNS_COLUMNS)
    assert {"rtol", "atol", "dt_max", "dt_min", "shedding", "delta0", "fixed_step", "m",
            "version", "git_commit", "git_dirty"} <= set(typed.columns)
    assert str(typed["m"].dtype) == "Int64" and str(typed["status"].dtype).startswith("string")
    assert str(typed["sweep"].dtype) == "boolean" and typed["lift"].dtype == np.float64
    assert list(typed["path"]) == [b, a]
    assert list(typed["rtol"]) == [1e-4, 3e-5] and list(typed["shedding"]) == ["point", "segment"]
    assert list(typed["fixed_step"]) == [True, False] and list(typed["sweep"]) == [False, True]
    assert typed["newton_maxit"].isna().tolist() == [True, False]   # a missing value stays missing
    assert typed["atol"].isna().all()                               # not in these files
    for r in typed.itertuples():
        prov = io.read_provenance(r.path)
        assert (r.version, r.git_commit, r.git_dirty) == (prov["package"], prov["git_commit"],
                                                          prov["git_dirty"])
    for col in ("R1", "rtol", "lift", "y_dist", "m"):
        assert np.allclose(typed[col].astype(float), csv[col], equal_nan=True), col
    steady = tables.write_steady_table([_result(tmp_path / "s.h5", "steady", R1=0.1, R3=10.0,
                                                T0=1.0, A=5.0, eta=5.0, steady_converged=1)],
                                       tmp_path / "steady.csv")
    back = pd.read_parquet(tmp_path / "steady.parquet")
    assert list(back.columns) == list(steady.columns) == list(tables.STEADY_COLUMNS)
    assert back["steady_converged"].tolist() == [1] and back["git_commit"].notna().all()


def test_every_table_column_is_documented():
    """docs/interfaces.md has one row per column of runs and steady (and no other)."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "interfaces.md").read_text()
    section = re.split(r"\n##+ ", text.split("### Columns of runs and steady")[1])[0]
    documented = set()
    for line in section.splitlines():
        if line.startswith("| `"):
            documented |= set(re.findall(r"`([A-Za-z0-9_]+)`", line.split("|")[1]))
    assert documented == set(tables.RUNS_COLUMNS) | set(tables.STEADY_COLUMNS)


def test_typed_keeps_a_new_column_of_any_kind(tmp_path):
    """A column the type lists do not name: a number column is float, text stays text."""
    from solver.tables.runs import typed

    df = typed(pd.DataFrame({"new_text": ["a", None], "new_number": [1, None],
                             "flip": ["flipped", None]}))
    assert df["new_number"].dtype == np.float64 and str(df["new_text"].dtype).startswith("string")
    df.to_parquet(tmp_path / "t.parquet")
    assert pd.read_parquet(tmp_path / "t.parquet")["new_text"].tolist()[0] == "a"


def test_read_table_reads_both_formats(tack_files, tmp_path):
    from solver.tables.frame import column, read_table

    tables.write_runs_table(list(tack_files), tmp_path / "runs.csv")
    typed, csv = read_table(tmp_path / "runs.parquet"), read_table(tmp_path / "runs.csv")
    assert str(typed["m"].dtype) == "Int64" and len(typed) == len(csv) == 2
    for name in ("R1", "m", "newton_maxit", "lift"):      # a missing typed value is NaN
        assert np.array_equal(column(typed, name), column(csv, name), equal_nan=True), name
    assert read_table(tmp_path / "missing.parquet").empty


def test_worker_processes_give_the_same_table(tmp_path):
    """Summarising the files in worker processes keeps their order and values."""
    paths = [_result(tmp_path / f"r{i}.h5", "tack", **{**TACK, "R1": 10.0 ** (i - 2),
                                                       "xi": 0.1 * (i % 3 - 1)})
             for i in range(5)]
    one = tables.build_runs_table(paths)
    pd.testing.assert_frame_equal(tables.build_runs_table(paths, processes=2), one)
    assert list(one["R1"]) == sorted(one["R1"])


def test_a_table_loads_only_the_series_it_summarises(tack_files):
    """`io.load(path, series=...)` reads t and the named series and no free sheet, and the
    summary of such a load is the summary of the whole file."""
    from solver.diagnostics import SUMMARY_SERIES, summarize
    a, _ = tack_files
    part = io.load(a, series=SUMMARY_SERIES)
    assert set(part.series) == {"t"} | (set(SUMMARY_SERIES) & set(io.load(a).series))
    assert "p" not in part.series and part.wake == {} and part.wake_snapshots == {}
    assert summarize(part) == summarize(io.load(a))
