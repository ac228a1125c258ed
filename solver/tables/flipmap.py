"""flipmap.csv, flipmap_trials.csv and the consistency of a map with the sweep (runs.csv).

Input: the per-point JSON files of the boundary search (workflow/scripts/flipmap_point.py):
{map, point, params, vary, scale, tol, t_f, trials: [...], transitions: [...]}.
Columns: docs/interfaces.md ("Flip-boundary maps").
"""
import json
import math

import pandas as pd

from ..files import atomic_path
from ..flipmap import FAILED, class_at, trial_class
from ..ranges import TACK_KEYS

TRANSITION_COLUMNS = (("map", "point", "vary") + TACK_KEYS
                      + ("lo", "hi", "mid", "width", "tol", "within_tol", "reason", "direction",
                         "class_lo", "class_hi", "with_indeterminate", "with_oscillating",
                         "with_failed", "n_trials", "n_bisect", "t_f"))
TRIAL_COLUMNS = (("map", "point", "vary", "value") + TACK_KEYS
                 + ("t_f", "status", "t_reached", "y_dist", "flip", "oscillating", "class", "path"))


def load_points(paths):
    out = []
    for p in paths:
        with open(p) as fh:
            out.append(json.load(fh))
    return out


def _fixed(point):
    """The point's parameters, with NaN in the column of the varied one."""
    return {k: point["params"].get(k, math.nan) for k in TACK_KEYS} | {point["vary"]: math.nan}


def transitions_frame(points):
    """One row per transition; a point without any gets one row, direction 'none', with its
    single class in class_lo and class_hi (or 'none' without trials)."""
    rows = []
    for pt in points:
        base = dict(map=pt["map"], point=pt["point"], vary=pt["vary"], **_fixed(pt),
                    tol=pt["tol"], n_trials=len(pt["trials"]), t_f=pt["t_f"])
        for tr in pt["transitions"]:
            rows.append(base | {k: tr[k] for k in TRANSITION_COLUMNS if k in tr})
        if not pt["transitions"]:
            cls = sorted({t["class"] for t in pt["trials"]}) or ["none"]
            rows.append(base | dict(lo=math.nan, hi=math.nan, mid=math.nan, width=math.nan,
                                    within_tol=True, reason="", direction="none",
                                    class_lo=cls[0], class_hi=cls[0], n_bisect=0,
                                    with_indeterminate=False, with_oscillating=False,
                                    with_failed=cls[0] == FAILED))
    df = pd.DataFrame(rows, columns=list(TRANSITION_COLUMNS))
    return df.sort_values(["map", "point", "lo"], kind="stable", ignore_index=True)


def trials_frame(points):
    rows = []
    for pt in points:
        for tr in pt["trials"]:
            rows.append(dict(map=pt["map"], point=pt["point"], vary=pt["vary"], t_f=pt["t_f"],
                             **{k: tr.get(k) for k in TRIAL_COLUMNS if k in tr}))
    df = pd.DataFrame(rows, columns=list(TRIAL_COLUMNS))
    return df.sort_values(["map", "point", "value"], kind="stable", ignore_index=True)


def write_tables(paths, transitions_csv, trials_csv):
    """Both tables of the given per-point files, written atomically; returns the frames."""
    points = load_points(paths)
    frames = transitions_frame(points), trials_frame(points)
    for df, out in zip(frames, (transitions_csv, trials_csv)):
        with atomic_path(out) as tmp:
            df.to_csv(tmp, index=False)
    return frames


def concat_csv(paths, out_csv):
    """One table from several with the same columns (the per-map tables)."""
    frames = [pd.read_csv(p) for p in paths]
    df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    with atomic_path(out_csv) as tmp:
        df.to_csv(tmp, index=False)
    return df


def _none(v):
    return v is None or (isinstance(v, float) and math.isnan(v))


def sweep_consistency(transitions, trials, runs):
    """Sweep runs (runs.csv rows) that a map covers, with the class the map gives them.

    For each map point and each sweep run with the point's fixed parameters and the varied
    one in the scanned range: map_class is `solver.flipmap.class_at` (None inside a
    bracket), sweep_class the run's own class (`solver.flipmap.trial_class` of its row),
    and consistent whether they agree (None inside a bracket). The sweep run has the
    preset's t_f, the map's trials their own.
    """
    rows = []
    for (name, point), tr in trials.groupby(["map", "point"], sort=False):
        vary = tr["vary"].iloc[0]
        fixed = {k: tr[k].iloc[0] for k in TACK_KEYS if k != vary}
        sel = transitions[(transitions["map"] == name) & (transitions["point"] == point)]
        brackets = [(r.lo, r.hi) for r in sel.itertuples() if r.direction != "none"]
        match = runs
        for k, v in fixed.items():
            match = match[match[k] == v]
        if "sweep" in match:
            match = match[match["sweep"].astype(bool)]
        for r in match.to_dict("records"):
            summary = {k: (None if _none(r.get(k)) else r.get(k))
                       for k in ("status", "flip", "oscillating")}
            sweep_class = trial_class(summary)
            mc = class_at(float(r[vary]), zip(tr["value"], tr["class"]), brackets)
            if mc is None and not (tr["value"].min() <= r[vary] <= tr["value"].max()):
                continue
            rows.append(dict(map=name, point=point, vary=vary, value=float(r[vary]),
                             sweep_class=sweep_class, map_class=mc,
                             consistent=None if mc is None else mc == sweep_class,
                             y_dist=r.get("y_dist"), sweep_t_f=r.get("t_f"),
                             path=r.get("path")))
    return pd.DataFrame(rows, columns=["map", "point", "vary", "value", "sweep_class",
                                       "map_class", "consistent", "y_dist", "sweep_t_f", "path"])


def boundary_sample(transitions, trials, n):
    """Up to n trials at the ends of the brackets (the most marginal runs of a map), taken
    point by point in turn, so that the sample spreads over the map."""
    per_point = []
    for (_, point), tr in transitions[transitions["direction"] != "none"].groupby(
            ["map", "point"], sort=True):
        ends = []
        for r in tr.sort_values("lo").itertuples():
            ends += [v for v in (r.lo, r.hi) if v not in ends]
        per_point.append([(r.map, point, v) for v in ends])
    keys = []
    for k in range(max(map(len, per_point), default=0)):
        keys += [ends[k] for ends in per_point if k < len(ends)]
    keys = keys[:n]
    idx = trials.set_index(["map", "point", "value"])
    return idx.loc[keys].reset_index() if keys else trials.iloc[:0]
