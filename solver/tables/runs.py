"""runs.csv and steady.csv (and the same tables typed, runs.parquet and steady.parquet):
one row per run.

`runs` has one row per tack run, `steady` one row per steady run; both are built from
`solver.diagnostics.summarize(solver.io.load(path))` and the file's provenance (columns in
docs/interfaces.md). Result files are opened read-only. A file that cannot be read raises
`solver.io.ResultFileError` naming it: a table is never built from a partial set.
"""
import math
import multiprocessing
import os
from pathlib import Path

import pandas as pd

from ..files import atomic_path, plain
from ..io import load, read_provenance
from ..numerics import Numerics, settings
from ..ranges import TACK_KEYS
from ..runname import mismatch

#: Parameter columns of runs.csv, in order (docs/hdf5.md attribute names).
TACK_PARAMS = TACK_KEYS + ("t_i", "t_f", "m", "dt", "delta", "save_dt")
#: Result columns of runs.csv (summary keys, docs/interfaces.md).
TACK_RESULTS = ("status", "status_reason", "t_reached", "y_defl", "y_dist", "t1", "t2", "t3",
                "flip", "oscillation", "oscillating", "lift", "drag", "lift_noLES", "drag_noLES",
                "kappa_bar", "prox_min", "n_absorbed", "tension_min", "turn_max",
                "self_gap_min", "t_bend", "failure_mechanism", "failure_t")
#: Parameter and result columns of steady.csv.
STEADY_PARAMS = ("R1", "R3", "T0", "A", "eta", "t_f", "m", "dt", "delta")
STEADY_RESULTS = ("status", "status_reason", "t_reached", "steady_converged", "y_defl",
                  "lift", "lift_noLES", "drag", "drag_noLES", "kappa_bar", "t_bend")
#: Run sets a tack run can belong to (membership columns of runs.csv).
SET_KINDS = ("sweep", "overshoot", "slack")


def numerics_columns(cls=Numerics):
    """Every numerical setting of a run (the table `solver.numerics.Numerics`), a column of
    both tables."""
    return tuple(s.name for s in settings(cls))


NUMERICS_COLUMNS = numerics_columns()
#: Column -> key of the file's /provenance group it is read from.
PROVENANCE = {"version": "package", "git_commit": "git_commit", "git_dirty": "git_dirty"}


def _columns(params, results, sets=(), cls=Numerics):
    """params, results, set columns, then the numerics settings not among params, provenance."""
    return (params + results + sets + ("sets",)
            + tuple(c for c in numerics_columns(cls) if c not in params) + tuple(PROVENANCE)
            + ("path",))


RUNS_COLUMNS = _columns(TACK_PARAMS, TACK_RESULTS, SET_KINDS)
STEADY_COLUMNS = _columns(STEADY_PARAMS, STEADY_RESULTS)

#: Types of the non-float columns (pandas nullable dtypes, so a missing value stays missing).
#: (the numerics settings' from their kind in the table)
_SETTING_KINDS = {kind: tuple(s.name for s in settings() if s.kind is kind)
                  for kind in (str, int, bool)}
STRING_COLUMNS = ("status", "status_reason", "flip", "sets", "version", "git_commit", "path",
                  "failure_mechanism") + _SETTING_KINDS[str]
INT_COLUMNS = ("steady_converged", "git_dirty", "n_absorbed") + _SETTING_KINDS[int]
BOOL_COLUMNS = ("oscillating",) + _SETTING_KINDS[bool] + SET_KINDS


def typed(df):
    """df with every column of its type: string, Int64, boolean, float64 for the other
    numbers; a column not listed that holds something else gets the type pandas infers."""
    kinds = {**dict.fromkeys(STRING_COLUMNS, "string"), **dict.fromkeys(INT_COLUMNS, "Int64"),
             **dict.fromkeys(BOOL_COLUMNS, "boolean")}

    def kind(c):
        if c in kinds:
            return kinds[c]
        numeric = pd.api.types.is_numeric_dtype(df[c]) or df[c].isna().all()
        return "float64" if numeric else df[c].convert_dtypes().dtype

    return df.astype({c: kind(c) for c in df.columns})


def summarize_file(path):
    """Summary dict of one result file (`solver.diagnostics.summarize` of the loaded file),
    with the version, commit and dirty flag of its /provenance (PROVENANCE)."""
    from ..diagnostics import SUMMARY_SERIES, summarize

    summary = summarize(load(path, series=SUMMARY_SERIES))
    prov = read_provenance(path)
    summary.update({col: prov[key] for col, key in PROVENANCE.items() if key in prov})
    return summary


def _cell(value):
    # None is an empty cell that pandas can keep in a float column
    return math.nan if value is None else plain(value, finite=False)


def row(summary, path, params, results, sets=""):
    """One table row: the listed parameter and result keys of `summary`, then the numerics
    and provenance keys (NaN when absent)."""
    out = {k: _cell(summary.get(k)) for k in params + results}
    out["sets"] = sets
    out.update({k: _cell(summary.get(k)) for k in NUMERICS_COLUMNS + tuple(PROVENANCE)
                if k not in out})
    out["path"] = str(path)
    return out


def _membership(sets):
    """Boolean set-kind columns from a ';'-joined label list like 'sweeps:paper;overshoot:fig14'."""
    kinds = {label.split(":", 1)[0] for label in sets.split(";") if label}
    return {"sweep": "sweeps" in kinds, "overshoot": "overshoot" in kinds,
            "slack": "slack" in kinds}


def _summaries(paths, kind, summarize, processes=1):
    """(path, summary) for each file, refusing a file of another kind or one whose
    parameters are not those its path names (a result copied onto another run's path).
    With processes > 1 the files are summarised by that many worker processes, in order."""
    paths = list(paths)
    if processes > 1 and len(paths) > 1:
        n = min(processes, len(paths), os.cpu_count() or 1)
        with multiprocessing.get_context("fork").Pool(n) as pool:
            summaries = pool.map(summarize, paths, chunksize=8)
    else:
        summaries = map(summarize, paths)
    for p, summary in zip(paths, summaries):
        if summary.get("kind", kind) != kind:
            raise ValueError(f"{p}: a {summary.get('kind')} run in the table of {kind} runs")
        wrong = mismatch(p, summary, kind)
        if wrong is not None:
            raise ValueError(f"{p}: not the run its path names ({wrong})")
        yield p, summary


def build_runs_table(paths, sets=None, summarize=summarize_file, processes=1):
    """DataFrame with one row per tack result file (columns RUNS_COLUMNS), sorted by parameters.

    `sets` maps a path to its ';'-joined set labels (``sweeps:<name>``, ``overshoot:<name>``,
    ``slack:<name>``), which give the boolean columns sweep / overshoot / slack. `processes`
    summarise the files side by side.
    """
    sets = sets or {}
    rows = []
    for p, summary in _summaries(paths, "tack", summarize, processes):
        labels = sets.get(str(p), "")
        r = row(summary, p, TACK_PARAMS, TACK_RESULTS, labels)
        r.update(_membership(labels))
        rows.append(r)
    df = typed(pd.DataFrame(rows, columns=list(RUNS_COLUMNS)))
    return df.sort_values(list(TACK_KEYS), kind="stable", ignore_index=True)


def build_steady_table(paths, sets=None, summarize=summarize_file):
    """DataFrame with one row per steady result file (columns STEADY_COLUMNS), sorted by parameters."""
    sets = sets or {}
    rows = []
    for p, summary in _summaries(paths, "steady", summarize):
        rows.append(row(summary, p, STEADY_PARAMS, STEADY_RESULTS, sets.get(str(p), "")))
    df = typed(pd.DataFrame(rows, columns=list(STEADY_COLUMNS)))
    return df.sort_values(["R3", "A", "T0", "R1"], kind="stable", ignore_index=True)


def parquet_of(out_csv):
    """The typed table written beside a CSV table: runs.csv -> runs.parquet."""
    return Path(out_csv).with_suffix(".parquet")


def _write(df, out_csv):
    # both or neither: each file appears only complete, the Parquet one first
    with atomic_path(out_csv) as csv_tmp, atomic_path(parquet_of(out_csv)) as pq_tmp:
        df.to_csv(csv_tmp, index=False)
        df.to_parquet(pq_tmp, index=False)
    return df


def write_runs_table(paths, out_csv, sets=None, summarize=summarize_file, processes=1):
    """Write runs.csv and runs.parquet beside it (atomically); return the DataFrame."""
    return _write(build_runs_table(paths, sets, summarize, processes), out_csv)


def write_steady_table(paths, out_csv, sets=None, summarize=summarize_file):
    """Write steady.csv and steady.parquet beside it (atomically); return the DataFrame."""
    return _write(build_steady_table(paths, sets, summarize), out_csv)
