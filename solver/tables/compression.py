"""compression.csv: when each tack run is first compressed, at several thresholds.

A run saves the smallest tension of each saved frame (`tension_min`, docs/hdf5.md). For
each strain s of STRAINS this table gives the first saved time at which it is below -s R3
(column `t_compressed_<s>`, `solver.tables.groups.COMPRESSED_COLUMN`; NaN: never). The
bending latch (bend_latch) fires on the same test at s = 1e-9, but at every accepted step,
so its `t_bend` can be earlier than the first saved frame below -1e-9 R3, or a dip between
two frames can latch where no frame is compressed. After t_bend a latched run carries R2:
its later tensions, and so the times at the larger strains, are those of the bending
membrane.
"""
import numpy as np
import pandas as pd

from ..files import atomic_path
from ..io import load
from ..ranges import TACK_KEYS
from .frame import read_table
from .groups import COMPRESSED_COLUMN

#: Thresholds, as strains: compressed where some tension < -strain R3.
STRAINS = (1e-9, 1e-3, 1e-2)


def first_below(t, tension_min, level):
    """First time of `t` at which tension_min < level (NaN: never)."""
    t, tm = np.asarray(t, float), np.asarray(tension_min, float)
    hit = np.nonzero(tm < level)[0]
    return float(t[hit[0]]) if hit.size else np.nan


def compression_row(path, strains=STRAINS):
    """One row: the run's TACK_KEYS, `t_compressed_<s>` per strain, t_bend and path."""
    res = load(path, series=("tension_min",))
    if res.attrs.get("kind") != "tack":
        raise ValueError(f"{path}: a {res.attrs.get('kind')} run in the compression table")
    R3 = float(res.attrs["R3"])
    tm = res.series.get("tension_min")
    if tm is None:
        raise ValueError(f"{path}: no tension_min series (a result file written before it "
                         "was saved)")
    row = {k: float(res.attrs.get(k, {"sigma": 0.0, "chord": 2.0}.get(k, np.nan)))
           for k in TACK_KEYS}
    row.update({COMPRESSED_COLUMN.format(strain=s): first_below(res.t, tm, -s * R3)
                for s in strains})
    t_bend = res.attrs.get("t_bend")
    row["t_bend"] = np.nan if t_bend is None else float(t_bend)
    row["path"] = str(path)
    return row


def build(paths, strains=STRAINS):
    """DataFrame with one compression_row per tack result file."""
    cols = list(TACK_KEYS) + [COMPRESSED_COLUMN.format(strain=s) for s in strains] + \
        ["t_bend", "path"]
    return pd.DataFrame([compression_row(p, strains) for p in paths], columns=cols)


def write(paths, out_csv, strains=STRAINS):
    """Write compression.csv (atomically); return the DataFrame."""
    df = build(paths, strains)
    with atomic_path(out_csv) as tmp:
        df.to_csv(tmp, index=False, float_format="%.10g")
    return df


def merged(runs, compression):
    """runs.csv with the compression table's t_compressed_* columns beside each run
    (matched by its TACK_KEYS; NaN for a run the table lacks). `compression` may be a
    DataFrame or a path (a missing path adds no columns)."""
    comp = compression if isinstance(compression, pd.DataFrame) else read_table(compression)
    if not len(runs) or not len(comp):
        return runs
    add = [c for c in comp.columns if c.startswith("t_compressed_")]
    key = [k for k in TACK_KEYS if k in runs.columns and k in comp.columns]
    left = runs.drop(columns=[c for c in add if c in runs.columns])
    r = left[key].apply(pd.to_numeric, errors="coerce").astype(float).round(8)
    c = comp[key + add].copy()
    c[key] = c[key].apply(pd.to_numeric, errors="coerce").astype(float).round(8)
    c = c.drop_duplicates(subset=key)
    m = r.merge(c, on=key, how="left")
    out = left.copy()
    for col in add:
        out[col] = m[col].to_numpy()
    return out
