"""runs.csv and steady.csv: one CSV row per run.

`runs.csv` has one row per tack run, `steady.csv` one row per steady run; both are built
from `solver.diagnostics.summarize(solver.io.load(path))` (keys in docs/interfaces.md).
Result files are opened read-only. A file that cannot be read raises
`solver.io.ResultFileError` naming it: a table is never built from a partial set.
"""
import math

import pandas as pd

from ..files import atomic_path, plain
from ..io import load
from ..ranges import TACK_KEYS
from ..runname import mismatch

#: Parameter columns of runs.csv, in order (docs/hdf5.md attribute names).
TACK_PARAMS = TACK_KEYS + ("t_i", "t_f", "m", "dt", "delta", "save_dt")
#: Result columns of runs.csv (summary keys, docs/interfaces.md).
TACK_RESULTS = ("status", "status_reason", "t_reached", "y_defl", "y_dist", "t1", "t2", "t3",
                "flip", "oscillation", "oscillating", "lift", "drag", "lift_noLES", "drag_noLES",
                "kappa_bar", "prox_min", "n_absorbed", "tension_min", "turn_max",
                "failure_mechanism", "failure_t")
#: Parameter and result columns of steady.csv.
STEADY_PARAMS = ("R1", "R3", "T0", "A", "eta", "t_f", "m", "dt", "delta")
STEADY_RESULTS = ("status", "status_reason", "t_reached", "steady_converged", "y_defl",
                  "lift", "lift_noLES", "drag", "drag_noLES", "kappa_bar")
#: Run sets a tack run can belong to (membership columns of runs.csv).
SET_KINDS = ("sweep", "overshoot", "slack")

RUNS_COLUMNS = TACK_PARAMS + TACK_RESULTS + SET_KINDS + ("sets", "path")
STEADY_COLUMNS = STEADY_PARAMS + STEADY_RESULTS + ("sets", "path")


def summarize_file(path):
    """Summary dict of one result file (`solver.diagnostics.summarize` of the loaded file)."""
    from ..diagnostics import summarize

    return summarize(load(path))


def _cell(value):
    # None is an empty cell that pandas can keep in a float column
    return math.nan if value is None else plain(value, finite=False)


def row(summary, path, params, results, sets=""):
    """One table row: the listed parameter and result keys of `summary` (NaN when absent)."""
    out = {k: _cell(summary.get(k)) for k in params + results}
    out["sets"] = sets
    out["path"] = str(path)
    return out


def _membership(sets):
    """Boolean set-kind columns from a ';'-joined label list like 'sweeps:paper;overshoot:fig14'."""
    kinds = {label.split(":", 1)[0] for label in sets.split(";") if label}
    return {"sweep": "sweeps" in kinds, "overshoot": "overshoot" in kinds,
            "slack": "slack" in kinds}


def _summaries(paths, kind, summarize):
    """(path, summary) for each file, refusing a file of another kind or one whose
    parameters are not those its path names (a result copied onto another run's path)."""
    for p in paths:
        summary = summarize(p)
        if summary.get("kind", kind) != kind:
            raise ValueError(f"{p}: a {summary.get('kind')} run in the table of {kind} runs")
        wrong = mismatch(p, summary, kind)
        if wrong is not None:
            raise ValueError(f"{p}: not the run its path names ({wrong})")
        yield p, summary


def build_runs_table(paths, sets=None, summarize=summarize_file):
    """DataFrame with one row per tack result file (columns RUNS_COLUMNS), sorted by parameters.

    `sets` maps a path to its ';'-joined set labels (``sweeps:<name>``, ``overshoot:<name>``,
    ``slack:<name>``), which give the boolean columns sweep / overshoot / slack.
    """
    sets = sets or {}
    rows = []
    for p, summary in _summaries(paths, "tack", summarize):
        labels = sets.get(str(p), "")
        r = row(summary, p, TACK_PARAMS, TACK_RESULTS, labels)
        r.update(_membership(labels))
        rows.append(r)
    df = pd.DataFrame(rows, columns=list(RUNS_COLUMNS))
    return df.sort_values(list(TACK_KEYS), kind="stable", ignore_index=True)


def build_steady_table(paths, sets=None, summarize=summarize_file):
    """DataFrame with one row per steady result file (columns STEADY_COLUMNS), sorted by parameters."""
    sets = sets or {}
    rows = []
    for p, summary in _summaries(paths, "steady", summarize):
        rows.append(row(summary, p, STEADY_PARAMS, STEADY_RESULTS, sets.get(str(p), "")))
    df = pd.DataFrame(rows, columns=list(STEADY_COLUMNS))
    return df.sort_values(["R3", "A", "T0", "R1"], kind="stable", ignore_index=True)


def _write(df, out_csv):
    with atomic_path(out_csv) as tmp:
        df.to_csv(tmp, index=False)
    return df


def write_runs_table(paths, out_csv, sets=None, summarize=summarize_file):
    """Write runs.csv (atomically) and return its DataFrame."""
    return _write(build_runs_table(paths, sets, summarize), out_csv)


def write_steady_table(paths, out_csv, sets=None, summarize=summarize_file):
    """Write steady.csv (atomically) and return its DataFrame."""
    return _write(build_steady_table(paths, sets, summarize), out_csv)
