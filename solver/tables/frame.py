"""Reading a written table back: missing or empty CSV files are empty tables, and a
column is a float array whatever pandas guessed its type to be."""
from pathlib import Path

import numpy as np
import pandas as pd


def read_table(path):
    """A CSV table as a DataFrame; missing or empty files give an empty DataFrame."""
    if not path or not Path(path).exists() or Path(path).stat().st_size == 0:
        return pd.DataFrame()
    try:
        return pd.read_csv(path)
    except pd.errors.EmptyDataError:
        return pd.DataFrame()


def column(df, name, default=np.nan):
    """Column `name` of df as a float array (filled with `default` when absent)."""
    if name in df.columns:
        return pd.to_numeric(df[name], errors="coerce").to_numpy(dtype=float)
    return np.full(len(df), default, dtype=float)
