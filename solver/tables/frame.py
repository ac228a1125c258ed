"""Reading a written table back: missing or empty files are empty tables.

runs.parquet and steady.parquet keep their types (solver.tables.runs.typed); a CSV table
(what the pipeline's figures, Table I and paper check read, or one written by hand) gets
the types pandas infers, hence `column`.
"""
from pathlib import Path

import numpy as np
import pandas as pd


def read_table(path):
    """A Parquet or CSV table as a DataFrame; missing or empty files give an empty DataFrame."""
    if not path or not Path(path).exists() or Path(path).stat().st_size == 0:
        return pd.DataFrame()
    if Path(path).suffix == ".parquet":
        return pd.read_parquet(path)
    try:
        return pd.read_csv(path)
    except pd.errors.EmptyDataError:
        return pd.DataFrame()


def column(df, name, default=np.nan):
    """Column `name` of df as a float array (filled with `default` when absent); a CSV
    column pandas read as text, or a missing typed value, is NaN where not a number."""
    if name in df.columns:
        return pd.to_numeric(df[name], errors="coerce").to_numpy(dtype=float, na_value=np.nan)
    return np.full(len(df), default, dtype=float)
