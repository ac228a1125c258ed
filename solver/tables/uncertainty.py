"""How certain is a Table I cell: the runs it rests on, rerun under changed numerics.

`plan` picks the sweep runs to rerun from a build's runs.csv: every sweep run of a mixed
cell (a (R3, T0, A) that is neither 0 % nor 100 % flipped in one of the views of
`solver.tables.groups.VIEWS`), every sweep run that is ever compressed (its completion and
class depend on the step, docs/failures.md) and every failed one. `settings` gives the
changed numerics: the step tolerance rtol / 10, twice the Chebyshev intervals (m = 97 from
49), the bending rigidity R2 halved and doubled, and the build's own numerics with another
CPU's BLAS kernels (`ENVIRONMENT`: OpenBLAS's AVX kernels in place of the AVX2/FMA ones, so
that the linear algebra rounds differently), a stand-in for another machine. With
bend_latch, R2 acts only from a run's first compressed step on, so a run that is never
compressed is the same run, bitwise, whatever R2: only the compressed runs are rerun at the
changed R2.

`ranges` then takes the build's runs.csv and one runs.csv per setting (the reruns), puts
each setting's runs in place of the build's and gives, per view and cell, the range of
% flipped and mean y_dist over the build and the settings; `sensitive` lists the runs whose
class changes under some setting.
"""
import math

import numpy as np
import pandas as pd

from . import groups
from . import table1 as _table1
from ..ranges import TACK_KEYS
from .frame import column

#: A run's parameters, with the value a runs.csv without the column means.
RUN_KEY_DEFAULTS = {k: {"sigma": 0.0, "chord": 2.0}.get(k, np.nan) for k in TACK_KEYS}

#: The changed numerics: name -> (what it changes, the runs it reruns). 'all': every run of
#: the plan; 'compressed': the plan's runs that are ever compressed.
SETTINGS = {
    "rtol_div10": ("rtol / 10", "all"),
    "m_double": ("m = 2 (m - 1) + 1", "all"),
    "R2_half": ("R2 / 2", "compressed"),
    "R2_double": ("2 R2", "compressed"),
    "blas_other": ("another CPU's BLAS kernels", "all"),
}
#: Environment variables of a setting's solver runs. A setting named here keeps the build's
#: numerics, so its runs go to a run folder of their own (runs/<setting>/<numerics tag>).
#: OPENBLAS_CORETYPE picks the kernels of numpy's and scipy's OpenBLAS (built for every
#: x86-64 core type); SandyBridge's use AVX without FMA.
ENVIRONMENT = {"blas_other": {"OPENBLAS_CORETYPE": "SandyBridge"}}
#: A class: flipped (groups I and J), not flipped, or out (not usable in the view).
CLASSES = ("flipped", "not flipped", "out")


def settings(numerics):
    """{name: numerics dict} of SETTINGS for a config `numerics:` section. rtol / 10 needs
    error-controlled steps and the R2 settings a bending rigidity: ValueError naming the
    key otherwise."""
    if numerics.get("fixed_step", False):
        raise ValueError("numerics.fixed_step: the uncertainty study changes rtol, which "
                         "needs error-controlled steps (fixed_step: false)")
    R2 = float(numerics.get("R2", 0.0))
    if R2 <= 0:
        raise ValueError("numerics.R2: the uncertainty study halves and doubles R2, which "
                         "needs R2 > 0")
    m = int(numerics["m"])
    return {"rtol_div10": {**numerics, "rtol": float(f"{float(numerics['rtol']) / 10:.12g}")},
            "m_double": {**numerics, "m": 2 * (m - 1) + 1},
            "R2_half": {**numerics, "R2": R2 / 2},
            "R2_double": {**numerics, "R2": 2 * R2},
            "blas_other": dict(numerics)}


def _cells(df):
    return list(zip(column(df, "R3"), column(df, "T0"), column(df, "A")))


def mixed_cells(df):
    """(R3, T0, A) of the cells with some but not all usable runs flipped, in some view."""
    out = set()
    for name in groups.VIEWS:
        t = _table1.compute(groups.view(df, name))
        p = column(t, "pct_flipped")
        mixed = np.isfinite(p) & (p > 0) & (p < 100)
        out |= {c for c, m in zip(_cells(t), mixed) if m}
    return sorted(out)


def plan(df):
    """The sweep runs to rerun: one row per run with its TACK_KEYS, `reason` (mixed cell,
    compressed at t = ..., failed) and `compressed` (whether R2 reruns it)."""
    sw = groups.sweep(df)
    if not len(sw):
        return pd.DataFrame(columns=list(groups.SWEEP_KEYS) + ["sigma", "chord", "reason",
                                                               "compressed"])
    mixed = mixed_cells(df)
    cell = np.array([any(np.isclose(c, m).all() for m in mixed) for c in _cells(sw)], bool)
    tc = groups.compressed_at(sw)
    failed = (sw["status"].astype(str) == "failed").to_numpy()
    keep = cell | np.isfinite(tc) | failed
    reasons = []
    for c, t, f in zip(cell, tc, failed):
        why = (["mixed cell"] if c else []) + ([f"compressed at t = {t:.4g}"]
                                              if np.isfinite(t) else []) + (["failed"] if f else [])
        reasons.append("; ".join(why))
    out = sw.loc[keep, [k for k in TACK_KEYS if k in sw.columns]].copy()
    out["reason"] = np.array(reasons, dtype=object)[keep]
    out["compressed"] = np.isfinite(tc)[keep]
    return out.reset_index(drop=True)


def runs_of(plan_df, setting):
    """The plan's runs that a setting reruns (SETTINGS), as dicts of their TACK_KEYS."""
    which = SETTINGS[setting][1]
    sel = plan_df if which == "all" else plan_df[plan_df["compressed"].astype(bool)]
    keys = [k for k in TACK_KEYS if k in sel.columns]
    return [{k: float(r[k]) for k in keys} for _, r in sel.iterrows()]


def _key(df):
    return [tuple(round(v, 8) for v in r) for r in
            np.c_[tuple(column(df, k, d) for k, d in RUN_KEY_DEFAULTS.items())]]


def _pairs(base, reruns):
    """(row of base, row of reruns) of every run the two share, in base's order."""
    index = {k: i for i, k in enumerate(_key(reruns))}
    return [(j, index[k]) for j, k in enumerate(_key(base)) if k in index]


def substitute(base, reruns):
    """base (runs.csv) with each row that `reruns` (a runs.csv of some of its runs under
    other numerics) also has replaced by the rerun's row; the set columns stay the base's.
    """
    if not len(reruns):
        return base
    pairs = _pairs(base, reruns)
    out = base.copy()
    if not pairs:
        return out
    rows = out.index[[j for j, _ in pairs]]
    take = [i for _, i in pairs]
    for c in reruns.columns:
        if c in out.columns and c not in ("sweep", "overshoot", "slack", "sets"):
            out.loc[rows, c] = reruns[c].iloc[take].array
    return out


def classes(df, view_name):
    """Class (CLASSES) of every sweep row of df in a view, a Series on the sweep rows."""
    sw = groups.sweep(groups.view(df, view_name))
    usable = column(sw, "t_reached") >= groups.T_MIN
    flip = groups.flipped(groups.assign(sw)).to_numpy() if len(sw) else np.zeros(0, bool)
    return pd.Series(np.where(~usable, "out", np.where(flip, "flipped", "not flipped")),
                     index=sw.index)


def ranges(base, reruns):
    """Per view and cell: the build's % flipped and mean y_dist, and their smallest and
    largest value over the build and each setting of `reruns` ({setting: runs.csv}).
    Columns: view, R3, T0, A, n_runs, pct_flipped, mean_y_dist, *_lo, *_hi, settings."""
    rows = []
    for name in groups.VIEWS:
        tabs = {"build": _table1.compute(groups.view(base, name))}
        for s, r in reruns.items():
            tabs[s] = _table1.compute(groups.view(substitute(base, r), name))
        b = tabs["build"]
        for i in range(len(b)):
            pct = np.array([column(t, "pct_flipped")[i] for t in tabs.values()])
            yd = np.array([column(t, "mean_y_dist")[i] for t in tabs.values()])
            n = np.array([column(t, "n_runs")[i] for t in tabs.values()])
            rows.append(dict(view=name, R3=b.R3.iloc[i], T0=b.T0.iloc[i], A=b.A.iloc[i],
                             n_runs=int(b.n_runs.iloc[i]), n_lo=int(n.min()), n_hi=int(n.max()),
                             pct_flipped=b.pct_flipped.iloc[i],
                             pct_flipped_lo=np.nanmin(pct) if np.isfinite(pct).any() else math.nan,
                             pct_flipped_hi=np.nanmax(pct) if np.isfinite(pct).any() else math.nan,
                             mean_y_dist=b.mean_y_dist.iloc[i],
                             mean_y_dist_lo=np.nanmin(yd) if np.isfinite(yd).any() else math.nan,
                             mean_y_dist_hi=np.nanmax(yd) if np.isfinite(yd).any() else math.nan,
                             settings=", ".join(["build"] + list(reruns))))
    return pd.DataFrame(rows)


def sensitive(base, reruns):
    """Sweep runs whose class (CLASSES) in some view changes under some setting: one row
    per run and view with its keys, the build's class, y_dist and t_reached, and per
    setting the class it has there; `reason` says which setting moved it where."""
    rows = []
    keys = [k for k in TACK_KEYS if k in base.columns]
    for name in groups.VIEWS:
        ref = classes(base, name)
        sw = groups.sweep(base)
        per = {s: classes(substitute(base, r), name) for s, r in reruns.items()}
        for idx in ref.index:
            moved = {s: c[idx] for s, c in per.items() if c[idx] != ref[idx]}
            if not moved:
                continue
            row = {k: float(sw.at[idx, k]) for k in keys}
            one = sw.loc[[idx]]
            row.update(view=name, build=ref[idx], y_dist=float(column(one, "y_dist")[0]),
                       t_reached=float(column(one, "t_reached")[0]),
                       path=sw.at[idx, "path"] if "path" in sw.columns else "")
            row.update({s: c[idx] for s, c in per.items()})
            row["reason"] = "; ".join(f"{s}: {ref[idx]} -> {c}" for s, c in moved.items())
            rows.append(row)
    return pd.DataFrame(rows)


def setting_summary(base, reruns):
    """What each setting changed: one row per setting with the runs it reran, per view the
    runs whose class (CLASSES) changed, the runs whose status (completed, failed) changed,
    and the median and largest |change| of y_dist over the runs with y_dist in both."""
    rows = []
    for s, r in reruns.items():
        pair = _pairs(base, r)
        b = base.iloc[[j for j, _ in pair]]
        o = r.iloc[[i for _, i in pair]]
        status = (b["status"].astype(str).to_numpy() != o["status"].astype(str).to_numpy())
        dy = np.abs(column(o, "y_dist") - column(b, "y_dist"))
        dy = dy[np.isfinite(dy)]
        row = dict(setting=s, what=SETTINGS[s][0], runs=len(r), status_changed=int(status.sum()),
                   y_dist_change_median=float(np.median(dy)) if len(dy) else math.nan,
                   y_dist_change_max=float(dy.max()) if len(dy) else math.nan)
        moved = substitute(base, r)
        for name in groups.VIEWS:
            ref = classes(base, name)
            row[f"class_changed_{name}"] = int((classes(moved, name).reindex(ref.index)
                                                != ref).sum())
        rows.append(row)
    return pd.DataFrame(rows)


def _fmt_range(v, lo, hi, f):
    if not np.isfinite(v):
        return "–"
    return f"{f(v)} [{f(lo)}, {f(hi)}]"


def render_md(rg, sens, reruns, ref, summary=None):
    """table1_ranges.md: what each setting changed (`setting_summary`), then per view the
    four sub-tables with the build's value and its range over the settings beside the
    paper's; then the sensitive runs."""
    lines = ["# Table I with its range over changed numerics", "",
             "Each cell: the build's value [lowest, highest] over the build and the settings "
             + ", ".join(f"{s} ({SETTINGS[s][0]}, {len(r)} runs)" for s, r in reruns.items())
             + " / the paper's; ✓: the paper's value lies in the range or agrees within "
             "Table I's tolerance. Runs not rerun keep the build's values (R2 changes nothing in "
             "a run that is never compressed).", ""]
    if summary is not None and len(summary):
        lines += ["## What each setting changed", "",
                  "Runs rerun; runs whose class changes, per view; runs whose completion "
                  "changes; |change of y_dist| over the reruns (median, largest).", "",
                  "| setting | runs | class changes (" + ", ".join(groups.VIEWS.values())
                  + ") | completion changes | y_dist change (median, largest) |",
                  "|---|---|---|---|---|"]
        for _, r in summary.iterrows():
            lines.append(f"| {r.setting} ({r.what}) | {r.runs} | "
                         + "; ".join(str(r[f"class_changed_{v}"]) for v in groups.VIEWS)
                         + f" | {r.status_changed} | {r.y_dist_change_median:.2g}, "
                         f"{r.y_dist_change_max:.2g} |")
        lines.append("")
    t1 = ref["table1"]
    for name, label in groups.VIEWS.items():
        v = rg[rg.view == name]
        for lab, q, R3 in _table1.SUBTABLES:
            f = _table1.fmt_mean if q == "mean_y_dist" else _table1.fmt_pct
            lines += [f"## ({lab}) {_table1.TITLES[q]}, R3 = {R3}, {label}", "",
                      "| T0 \\ A | " + " | ".join(f"{A}°" for A in _table1.AS) + " |",
                      "|---|" + "---|" * len(_table1.AS)]
            for T0 in _table1.T0S:
                cells = []
                for A in _table1.AS:
                    r = v[(v.R3 == R3) & np.isclose(v.T0, T0) & (v.A == A)].iloc[0]
                    paper = _table1._ref_cell(t1[q], R3, T0, A)
                    agree = paper is not None and (
                        r[f"{q}_lo"] - 1e-9 <= paper <= r[f"{q}_hi"] + 1e-9
                        or (_table1._agree_mean if q == "mean_y_dist" else _table1._agree_pct)(
                            r[q], paper, t1["tolerance"]) == "agree")
                    n = (f"n={r.n_runs}" if r.n_lo == r.n_hi
                         else f"n={r.n_runs} [{r.n_lo}, {r.n_hi}]")
                    cells.append(f"{_fmt_range(r[q], r[f'{q}_lo'], r[f'{q}_hi'], f)}"
                                 f"{' ✓' if agree else ''} / {f(paper)} ({n})")
                lines.append(f"| {T0:g} | " + " | ".join(cells) + " |")
            lines.append("")
    lines += ["## Sensitive runs", "",
              "Sweep runs whose class (flipped, not flipped, out) changes under a setting.", ""]
    if not len(sens):
        lines.append("None.")
    else:
        keys = [k for k in ("R1", "R3", "T0", "A", "tack_time", "xi") if k in sens.columns]
        lines += ["| view | " + " | ".join(keys) + " | build (y_dist, t_reached) | change |",
                  "|---|" + "---|" * (len(keys) + 2)]
        for _, r in sens.iterrows():
            lines.append(f"| {groups.VIEWS[r.view]} | " + " | ".join(f"{r[k]:g}" for k in keys)
                         + f" | {r.build} ({r.y_dist:.3g}, {r.t_reached:.4g}) | {r.reason} |")
    return "\n".join(lines)


def figure(sens, base, reruns, out):
    """One panel per sensitive run: y at mid-chord, y(0, t), against t in the build and in
    every setting that reran it; x marks where a run stops (status failed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..diagnostics import y_mid
    from ..io import load

    runs = sens.drop_duplicates(subset=list(TACK_KEYS)) if len(sens) else sens
    n = max(len(runs), 1)
    cols = min(n, 3)
    fig, axes = plt.subplots(-(-n // cols), cols, figsize=(4.2 * cols, 2.6 * -(-n // cols)),
                             squeeze=False)
    for ax in axes.flat[len(runs):]:
        ax.axis("off")
    if not len(runs):
        axes.flat[0].text(0.5, 0.5, "no run changes class", ha="center", va="center")
    tables = {"build": base, **reruns}
    for ax, (_, r) in zip(axes.flat, runs.iterrows()):
        key = tuple(round(float(r[k]), 8) for k in TACK_KEYS)
        for s, df in tables.items():
            hit = [i for i, k in enumerate(_key(df)) if k == key]
            if not hit or "path" not in df.columns:
                continue
            res = load(str(df["path"].iloc[hit[0]]), series=("y",))
            y = np.atleast_1d(y_mid(np.asarray(res.series["y"])))
            line, = ax.plot(res.t, y, lw=0.8 if s != "build" else 1.4, label=s,
                            color="k" if s == "build" else None)
            if str(df["status"].iloc[hit[0]]) == "failed" and len(y):
                ax.plot(res.t[-1], y[-1], "x", ms=5, color=line.get_color())   # it stops here
        ax.set_title(", ".join(f"{k}={float(r[k]):g}" for k in
                               ("R1", "R3", "T0", "A", "tack_time", "xi")), fontsize=7)
        ax.set_xlabel("t", fontsize=7)
        ax.set_ylabel("y(0, t)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.legend(fontsize=5)
    fig.tight_layout()
    fig.savefig(out, dpi=120, format="png")
    plt.close(fig)


def make(runs_csv, reruns, out, tables=None, reference=_table1.REFERENCE):
    """Write the ranges (csv, md), what each setting changed (settings), the sensitive runs
    (csv, figure) and the paper check with the ranges. reruns: {setting: its runs.csv};
    out: paths by key csv, md, settings, sensitive, figure, paper_check; tables: the paper
    check's tables (runs, steady, table1)."""
    from ..files import atomic_path
    from . import paper_check
    from .frame import read_table

    unknown = [s for s in reruns if s not in SETTINGS]
    if unknown:
        raise ValueError(f"reruns: unknown setting {unknown[0]!r} (known: {', '.join(SETTINGS)})")
    base = read_table(runs_csv)
    rr = {s: read_table(p) for s, p in reruns.items()}
    rg = ranges(base, rr)
    sens = sensitive(base, rr)
    summary = setting_summary(base, rr)
    ref = _table1.load_reference(reference)
    with atomic_path(out["csv"]) as tmp:
        rg.to_csv(tmp, index=False, float_format="%.6g")
    with atomic_path(out["settings"]) as tmp:
        summary.to_csv(tmp, index=False, float_format="%.6g")
    with atomic_path(out["sensitive"]) as tmp:
        sens.to_csv(tmp, index=False, float_format="%.6g")
    with atomic_path(out["md"]) as tmp:
        tmp.write_text(render_md(rg, sens, rr, ref, summary) + "\n")
    with atomic_path(out["figure"]) as tmp:
        figure(sens, base, rr, tmp)
    paper_check.make(tables or {"runs": runs_csv}, out["paper_check"], reference, ranges=rg)
    return rg, sens
