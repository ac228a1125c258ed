"""Groups A-J of fig. 8 and Table I, by one documented rule.

Input: the usable tack runs of the sweep (runs.csv rows with t_reached >= 150, the paper's
rule, `solver.diagnostics.T_MIN_USABLE`), each with y_dist and the flip class of
`solver.diagnostics.classify_flip`. Rule, in this order:

* J: flip == 'flipped' (settled on the mirror side over [t_f/2, t_f]);
* I: flip == 'indeterminate' and y_dist < Y_SPLIT (still oscillating at t_f but on
  average close to the flipped shape: the paper's R1 = 100 group I, counted as flipped);
* E: flip == 'indeterminate' and y_dist >= Y_SPLIT (oscillating at t_f, on average far
  from the flipped shape: the paper's R1 = 100 group E);
* A, B, C, D, F, G, H: flip == 'not_flipped', by the (R3, A, T0) family the paper's text
  gives each letter: A (10, 5, 0.01), B (10, 5, 0.1), C (10, 5, 1), D (10, 10, 0.01),
  F (10, 10, 0.1), G (100, 5, 0.01), H (100, 5, 0.1); a not-flipped run of any other
  family joins the letter whose median log10(y_dist) is nearest to its own.

"Flipped" in Table I means groups I and J, as in the paper's caption.

Two views of the sweep (`VIEWS`): all usable runs, and the runs the paper could compute
(`as_paper_could`). The paper's membrane has no bending rigidity; ours gains R2 once it is
compressed (`t_bend`, bend_latch). In the paper-comparable view a sweep run whose membrane
is first compressed before t = 150 stops there, as a run the paper could not compute; a run
that failed before t = 150 is out of both views.
"""
import numpy as np
import pandas as pd

from ..diagnostics import T_MIN_USABLE as T_MIN
from ..ranges import TACK_KEYS
from .frame import column

#: The parameters the sweep varies (fig. 8, Table I): a tack's own, without the overshoot
#: sigma and the slack chord.
SWEEP_KEYS = tuple(k for k in TACK_KEYS if k not in ("sigma", "chord"))
Y_SPLIT = 0.1
LETTERS = "ABCDEFGHIJ"
FAMILIES = {"A": (10, 5, 0.01), "B": (10, 5, 0.1), "C": (10, 5, 1.0), "D": (10, 10, 0.01),
            "F": (10, 10, 0.1), "G": (100, 5, 0.01), "H": (100, 5, 0.1)}


def truthy(s):
    """A boolean column as read back from CSV (True/False, 1/0, yes/no)."""
    return s.astype(str).str.strip().str.lower().isin(["true", "1", "yes"])


def sweep(df):
    """Rows of runs.csv that belong to a sweep (column `sweep`; no overshoot or slack run)."""
    return df[truthy(df["sweep"]).to_numpy()] if len(df) else df


def usable_sweep(df, t_min=T_MIN):
    """Rows of runs.csv that enter the statistics: sweep runs with t_reached >= t_min."""
    df = sweep(df)
    return df[column(df, "t_reached") >= t_min] if len(df) else df


#: The views of the sweep: name -> what the report calls it.
VIEWS = {"all": "all runs", "paper": "paper-comparable"}
#: Column of the compression table (`solver.tables.compression`) with the first saved time
#: at which some tension is below -strain R3.
COMPRESSED_COLUMN = "t_compressed_{strain:.0e}"


def compressed_at(df, strain=None):
    """First time each run of df is compressed, as a float array (NaN: never).

    strain None: `t_bend` of a run with bend_latch (its first compressed step, tension
    below -1e-9 R3), else the compression table's first saved time below -1e-9 R3. A
    strain: the compression table's column for it (COMPRESSED_COLUMN; tension below
    -strain R3 in a saved frame)."""
    if strain is not None:
        name = COMPRESSED_COLUMN.format(strain=strain)
        if name not in df.columns:
            raise ValueError(f"strain {strain:g}: no column {name} (merge the compression "
                             "table into runs.csv first)")
        return column(df, name)
    latched = truthy(df["bend_latch"]).to_numpy() if "bend_latch" in df.columns else \
        np.zeros(len(df), dtype=bool)
    fallback = column(df, COMPRESSED_COLUMN.format(strain=1e-9))
    return np.where(latched, column(df, "t_bend"), fallback)


def as_paper_could(df, t_max=T_MIN, strain=None):
    """runs.csv as the paper could have computed it: every sweep run compressed before
    t_max (`compressed_at`) stops there, so its t_reached is the time of compression and
    it drops out of the usable runs (`usable_sweep`). Other rows are unchanged."""
    if not len(df):
        return df
    out = df.copy()
    tc = compressed_at(out, strain)
    cut = truthy(out["sweep"]).to_numpy() & (tc < t_max)
    t = column(out, "t_reached")
    out["t_reached"] = np.where(cut, np.fmin(t, tc), t)
    return out


def view(df, name, strain=None):
    """runs.csv in one of VIEWS: as it is ('all') or as the paper could ('paper')."""
    if name not in VIEWS:
        raise ValueError(f"view {name!r}: not one of {', '.join(VIEWS)}")
    return df if name == "all" else as_paper_could(df, strain=strain)


def counts(df, t_min=T_MIN):
    """The sweep's counts in df (a view of runs.csv): sweep runs, those out of the
    statistics (t_reached < t_min), the usable ones and the flipped ones (I and J)."""
    sw = sweep(df)
    use = usable_sweep(df, t_min)
    n_flip = int(flipped(assign(use)).sum()) if len(use) else 0
    return {"sweep": int(len(sw)), "out": int(len(sw) - len(use)), "usable": int(len(use)),
            "flipped": n_flip}


def assign(df):
    """Group letter of every row of `df` (a Series aligned with df.index)."""
    if df.empty:
        return pd.Series([], dtype=object)
    flip = df.get("flip", pd.Series(["indeterminate"] * len(df), index=df.index)).astype(str)
    yd = pd.Series(column(df, "y_dist"), index=df.index)
    R3, A, T0 = (column(df, k) for k in ("R3", "A", "T0"))
    out = pd.Series([""] * len(df), index=df.index, dtype=object)
    out[flip == "flipped"] = "J"
    ind = flip == "indeterminate"
    out[ind & (yd < Y_SPLIT)] = "I"
    out[ind & ~(yd < Y_SPLIT)] = "E"
    nf = (flip == "not_flipped").to_numpy()
    for letter, (r3, a, t0) in FAMILIES.items():
        fam = nf & np.isclose(R3, r3) & np.isclose(A, a) & np.isclose(T0, t0)
        out[fam] = letter
    rest = nf & (out == "").to_numpy()
    if rest.any():
        logy = np.log10(np.clip(yd.to_numpy(), 1e-12, None))
        med = {L: np.median(logy[(out == L).to_numpy()]) for L in FAMILIES
               if (out == L).any()}
        if not med:
            med = {L: np.log10(v) for L, v in (("A", 2.7), ("D", 1.29), ("G", 0.5))}
        for i in np.nonzero(rest)[0]:
            out.iloc[i] = min(med, key=lambda L: abs(med[L] - logy[i]))
    out[out == ""] = "E"
    return out


def flipped(groups):
    """True for the groups the paper counts as flipped (I and J)."""
    return groups.isin(["I", "J"])
