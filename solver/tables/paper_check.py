"""results/paper_check.md: every quantitative statement of the paper our tables can test.

The statements, the paper's values and the rule that judges each one come from
config/paper_reference.yaml (`claims`, plus the 36 cells of Table I; its schema is
workflow/schemas/paper_reference.schema.yaml); what we compute lives here, one small
function per kind of claim, each taking the tables (runs.csv, steady.csv, table1.csv as
DataFrames) and the claim's `args`. Every claim is judged in each view of
`solver.tables.groups.VIEWS`: all runs, and the runs the paper could compute (runs.csv as
`groups.as_paper_could` gives it, table1.csv's rows of that view). A claim's `check` names one of `CHECKS` and its
`compare` one of `RULES`. A claim whose data are missing (e.g. the quick preset's short
runs never reach t = 150) is reported as 'untested', not as agreement.
"""
import inspect
import math
import numbers

import numpy as np

from ..files import atomic_path
from ..ranges import TACK_KEYS
from . import groups, table1
from .compression import merged
from .frame import column, read_table

TIMES = ("t1", "t2", "t3")


# --- helpers ---------------------------------------------------------------------------

def _sweep(tabs):
    return groups.sweep(tabs["runs"])


def _usable(tabs):
    return groups.usable_sweep(tabs["runs"])


def _with_groups(df):
    df = df.copy()
    df["group"] = groups.assign(df).to_numpy() if len(df) else []
    df["flipped_IJ"] = df["group"].isin(["I", "J"])
    return df


def _pairs(df, vary):
    """Rows of df joined with the rows that differ only in `vary` (suffixes _a, _b)."""
    keys = [k for k in groups.SWEEP_KEYS if k != vary and k in df.columns]
    d = df.copy()
    for k in keys:
        d[k] = column(d, k).round(8)
    return d.merge(d, on=keys, suffixes=("_a", "_b"))


def _none_if_empty(df, value):
    return None if len(df) == 0 else value


# --- checks (names used by config/paper_reference.yaml) ----------------------------------

def n_sweep(tabs):
    return _none_if_empty(_sweep(tabs), int(len(_sweep(tabs))))


def n_failed_before(tabs, t):
    df = _sweep(tabs)
    return _none_if_empty(df, int((column(df, "t_reached") < t).sum()))


def failed_fraction(tabs, t, R1, tack_time, xi_max):
    df = _sweep(tabs)
    f = df[column(df, "t_reached") < t] if len(df) else df
    if len(f) == 0:
        return None
    sel = (np.isclose(column(f, "R1"), R1) & np.isclose(column(f, "tack_time"), tack_time)
           & (column(f, "xi") <= xi_max + 1e-12))
    return float(sel.mean())


def n_usable(tabs):
    df = _sweep(tabs)
    return _none_if_empty(df, int(len(_usable(tabs))))


def n_usable_below(tabs, t):
    df = _usable(tabs)
    return _none_if_empty(df, int((column(df, "t_reached") < t).sum()))


def n_flipped(tabs):
    df = _usable(tabs)
    return _none_if_empty(df, int(_with_groups(df)["flipped_IJ"].sum()))


def _n_sooner(tabs, vary, pick, sooner=True):
    """Flipped usable runs 'a' that flip sooner (sooner=False: later) than a flipped partner
    'b' by at least one of t1, t2, t3; partners differ only in `vary`, pick(a, b) selects
    them by their values of it. Each run 'a' counts once."""
    df = _usable(tabs)
    if len(df) == 0:
        return None
    df = _with_groups(df)
    df = df[df["flipped_IJ"]]
    if len(df) == 0:
        return 0
    p = _pairs(df, vary)
    p = p[pick(p[f"{vary}_a"], p[f"{vary}_b"])]
    ahead = np.zeros(len(p), dtype=bool)
    for k in TIMES:
        ta, tb = column(p, f"{k}_a"), column(p, f"{k}_b")
        ahead |= (ta < tb) if sooner else (ta > tb)
    p = p[ahead]
    return int(p.drop_duplicates(subset=[c for c in p.columns if c.endswith("_a")]).shape[0])


def n_faster_smaller_A(tabs):
    """Flipped runs at a smaller A that flip faster (by >= 1 measure) than a flipped partner
    with the same other five parameters at a larger A (sec. 6.1)."""
    return _n_sooner(tabs, "A", lambda a, b: a < b)


def n_slower_dt10(tabs):
    """Flipped runs with tack_time 10 slower (by >= 1 measure) than their flipped tack_time
    80 partner (sec. 6.2)."""
    return _n_sooner(tabs, "tack_time", lambda a, b: np.isclose(a, 10) & np.isclose(b, 80),
                     sooner=False)


def _flip_a_not_b(tabs, a, b):
    df = _usable(tabs)
    if len(df) == 0:
        return None
    p = _pairs(_with_groups(df), "tack_time")
    p = p[np.isclose(p["tack_time_a"], a) & np.isclose(p["tack_time_b"], b)]
    return int((p["flipped_IJ_a"] & ~p["flipped_IJ_b"]).sum())


def n_flip_dt10_not_dt80(tabs):
    return _flip_a_not_b(tabs, 10, 80)


def n_flip_dt80_not_dt10(tabs):
    return _flip_a_not_b(tabs, 80, 10)


def pct_flipped_at(tabs, A):
    df = _usable(tabs)
    df = df[np.isclose(column(df, "A"), A)] if len(df) else df
    return _none_if_empty(df, 100.0 * float(_with_groups(df)["flipped_IJ"].mean()) if len(df) else None)


def _ours_table1(tabs):
    t = tabs.get("table1")
    if t is None or t.empty or "n_runs" not in t.columns:
        t = table1.compute(tabs["runs"])
    return t[column(t, "n_runs") > 0]


def table1_two_groups(tabs, small, lo, hi, pct_max):
    t = _ours_table1(tabs)
    if len(t) == 0:
        return None
    m, p = column(t, "mean_y_dist"), column(t, "pct_flipped")
    ok = ((p >= 100 - 1e-9) & (m < small)) | ((p <= pct_max) & (m >= lo) & (m <= hi))
    return bool(ok.all())


def table1_monotonicity_violations(tabs):
    t = _ours_table1(tabs)
    if len(t) == 0:
        return None
    val = {(r.R3, round(r.T0, 8), r.A): r.pct_flipped for r in t.itertuples()}
    n = 0
    for (R3, T0, A), v in val.items():
        for other in ((R3, T0, 2 * A), (R3 * 10, T0, A),
                      (R3, round(T0 * 10, 8), A)):
            w = val.get(other)
            if w is not None and np.isfinite(v) and np.isfinite(w) and w < v - 1e-9:
                n += 1
    return n


def n_initial_shapes(tabs):
    df = _sweep(tabs)
    if len(df) == 0:
        return None
    keys = np.round(np.c_[column(df, "R3"), column(df, "T0"),
                          column(df, "A")], 8)
    return int(len({tuple(k) for k in keys}))


def _steady(tabs):
    df = tabs["steady"]
    if df.empty:
        return df
    if "status" in df.columns:
        df = df[df["status"].astype(str) == "completed"]
    return df


def T0_threshold(tabs, ydefl_zero):
    """Smallest T0 from which on every A = 0 steady shape (R3 = 10) is flat."""
    df = _steady(tabs)
    if len(df) == 0:
        return None
    df = df[np.isclose(column(df, "A"), 0.0) & np.isclose(column(df, "R3"), 10.0)]
    if len(df) == 0:
        return None
    d = df.assign(T0n=column(df, "T0"), yd=np.abs(column(df, "y_defl")))
    d = d.sort_values("T0n")
    flat = (d["yd"] < ydefl_zero).to_numpy()
    if not flat.any():
        return None
    k = len(flat)
    while k > 0 and flat[k - 1]:
        k -= 1
    return float(d["T0n"].iloc[k]) if k < len(flat) else None


def max_steady_drag_ratio(tabs):
    df = _steady(tabs)
    if len(df) == 0:
        return None
    L, D = column(df, "lift"), column(df, "drag")
    ok = np.isfinite(L) & np.isfinite(D) & (np.abs(L) > 1e-6) & (column(df, "A") > 0)
    return float(np.max(np.abs(D[ok] / L[ok]))) if ok.any() else None


def les_monotonicity_violations(tabs):
    """Pairs A < B (same R3, T0) where the size |L - L_noLES| of the suction contribution
    to the lift is smaller at the larger angle B."""
    df = _steady(tabs)
    if len(df) == 0:
        return None
    les = {}
    for r3, t0, a, L, L0 in zip(*(column(df, k) for k in ("R3", "T0", "A", "lift", "lift_noLES"))):
        les[(r3, round(t0, 8), a)] = abs(L - L0)
    n = 0
    for (R3, T0, A), v in les.items():
        for B in (10.0, 20.0):
            w = les.get((R3, T0, B))
            if B > A > 0 and w is not None and np.isfinite(v) and np.isfinite(w) and w < v:
                n += 1
    return n


def lift_R3_order(tabs, T0):
    df = _steady(tabs)
    if len(df) == 0:
        return None
    out = []
    for A in (5, 10, 20):
        sel = np.isclose(column(df, "T0"), T0) & np.isclose(column(df, "A"), A)
        L10 = column(df[sel & np.isclose(column(df, "R3"), 10)], "lift")
        L100 = column(df[sel & np.isclose(column(df, "R3"), 100)], "lift")
        if L10.size and L100.size:
            out.append(L10[0] > L100[0])
    return bool(all(out)) if out else None


def n_flipped_slack(tabs, chord):
    df = tabs["runs"]
    if df.empty:
        return None
    df = df[np.isclose(column(df, "chord", 2.0), chord)
            & (column(df, "t_reached") >= groups.T_MIN)]
    return _none_if_empty(df, int(_with_groups(df)["flipped_IJ"].sum()) if len(df) else None)


def n_not_flipped(tabs, R3, T0, A, tack_time, xi, sigma_min, R1_in=None):
    df = tabs["runs"]
    if df.empty:
        return None
    sel = np.ones(len(df), dtype=bool)
    for k, v in (("R3", R3), ("T0", T0), ("A", A), ("tack_time", tack_time), ("xi", xi)):
        sel &= np.isclose(column(df, k), v)
    sel &= np.nan_to_num(column(df, "sigma", 0.0)) >= sigma_min - 1e-12
    sel &= np.isclose(np.nan_to_num(column(df, "chord", 2.0), nan=2.0), 2.0)
    if R1_in is not None:
        sel &= np.isin(np.round(column(df, "R1"), 8), np.round(R1_in, 8))
    sel &= column(df, "t_reached") >= groups.T_MIN
    d = df[sel]
    if len(d) == 0:
        return None
    d = d.drop_duplicates(subset=[c for c in ("R1", "sigma") if c in d.columns])
    return int((~_with_groups(d)["flipped_IJ"]).sum())


def _select(tabs, params):
    """Rows of runs.csv (any run set) matching `params` (scalars or lists), usable ones only."""
    df = tabs["runs"]
    if df.empty:
        return df
    sel = column(df, "t_reached") >= groups.T_MIN
    defaults = {"sigma": 0.0, "chord": 2.0}
    for k, v in params.items():
        col = column(df, k, defaults.get(k, np.nan))
        if k in defaults:
            col = np.where(np.isnan(col), defaults[k], col)
        vals = np.atleast_1d(np.asarray(v, dtype=float))
        sel &= np.isclose(col[:, None], vals[None, :]).any(axis=1)
    d = df[sel]
    keys = [k for k in TACK_KEYS if k in d.columns]
    return d.drop_duplicates(subset=keys)


def n_flipped_where(tabs, **params):
    d = _select(tabs, params)
    return _none_if_empty(d, int(_with_groups(d)["flipped_IJ"].sum()) if len(d) else None)


def fastest(tabs, vary, measure, **params):
    """Value of the varied parameter with the smallest flip-time `measure` (t1, t2 or t3)."""
    d = _select(tabs, params)
    if len(d) < 2:
        return None
    t = column(d, measure)
    if not np.isfinite(t).any():
        return None
    return float(column(d, vary)[int(np.nanargmin(t))])


def flip_time_order(tabs, vary, **params):
    """True when t1, t2 and t3 all decrease as the varied parameter increases."""
    d = _select(tabs, params)
    if len(d) < 2:
        return None
    d = d.sort_values(vary)
    return bool(all(np.all(np.diff(column(d, k)) < 0) for k in TIMES))


def n_table1_agree(tabs):
    t = tabs.get("table1")
    if t is None or t.empty or "agree_mean_y_dist" not in t.columns:
        return None
    vals = list(t["agree_mean_y_dist"].astype(str)) + list(t["agree_pct_flipped"].astype(str))
    if all(v in ("", "nan") for v in vals):
        return None
    return int(sum(v == "agree" for v in vals))


# --- the registry of checks (the `check` names of config/paper_reference.yaml) -----------

CHECKS = {f.__name__: f for f in (
    n_sweep, n_failed_before, failed_fraction, n_usable, n_usable_below, n_flipped,
    n_faster_smaller_A, n_slower_dt10, n_flip_dt10_not_dt80, n_flip_dt80_not_dt10,
    pct_flipped_at, table1_two_groups, table1_monotonicity_violations, n_initial_shapes,
    T0_threshold, max_steady_drag_ratio, les_monotonicity_violations, lift_R3_order,
    n_flipped_slack, n_not_flipped, n_flipped_where, fastest, flip_time_order,
    n_table1_agree)}


# --- judging and the report -----------------------------------------------------------------

#: compare rule -> whether ours agrees with the paper's value: (ours, paper, number) ->
#: bool. In the YAML a rule is a name (exact, true) or a one-key mapping {abs|rel|le|ge:
#: number}, the tolerance or the bound.
RULES = {
    "exact": lambda ours, paper, _: ours == paper,
    "true": lambda ours, paper, _: ours is True,
    "abs": lambda ours, paper, tol: abs(float(ours) - float(paper)) <= tol,
    "rel": lambda ours, paper, tol: abs(float(ours) - float(paper)) <= tol * abs(float(paper)),
    "le": lambda ours, paper, bound: float(ours) <= bound,
    "ge": lambda ours, paper, bound: float(ours) >= bound,
}
NAMED_RULES = ("exact", "true")     # the rules without a number


def _rule(rule):
    """(name, number or None) of a compare rule as written in the YAML; ValueError if it
    is none of RULES."""
    kind, arg = next(iter(rule.items())) if isinstance(rule, dict) and len(rule) == 1 else (rule, None)
    number = isinstance(arg, numbers.Real) and not isinstance(arg, bool)
    if not (isinstance(kind, str) and kind in RULES
            and (number if kind not in NAMED_RULES else arg is None)):
        raise ValueError(f"unknown compare rule {rule!r} (known: {', '.join(NAMED_RULES)}, "
                         f"or {{{'|'.join(k for k in RULES if k not in NAMED_RULES)}: number}})")
    return kind, (None if arg is None else float(arg))


def rule_text(rule):
    """A compare rule as the report writes it: exact, true, abs:0.15 ..."""
    kind, arg = _rule(rule)
    return kind if arg is None else f"{kind}:{arg:g}"


def judge(ours, paper, rule):
    """'agree', 'differ' or 'untested' for one claim under its `compare` rule."""
    kind, arg = _rule(rule)
    if ours is None or (isinstance(ours, float) and not math.isfinite(ours)):
        return "untested"
    return "agree" if RULES[kind](ours, paper, arg) else "differ"


def claim_check(claim):
    """The function of `CHECKS` that a claim names, its `args` checked against its signature;
    ValueError naming the claim otherwise."""
    fn = CHECKS.get(claim["check"])
    if fn is None:
        raise ValueError(f"claim {claim['id']!r}: unknown check {claim['check']!r} "
                         f"(known: {', '.join(sorted(CHECKS))})")
    try:
        inspect.signature(fn).bind(None, **(claim.get("args") or {}))
    except TypeError as exc:
        raise ValueError(f"claim {claim['id']!r}: args of check {claim['check']!r}: {exc}") from None
    return fn


def _fmt(v):
    if v is None:
        return "–"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def _table1_of(t, view):
    """The rows of a table1.csv of one view (a table without a view column is 'all')."""
    if t.empty or "view" not in t.columns:
        return t if view == "all" else t.iloc[0:0]
    return t[t["view"].astype(str) == view].reset_index(drop=True)


def _in_range(paper, lo, hi):
    return (paper is not None and np.isfinite(paper) and np.isfinite(lo) and np.isfinite(hi)
            and lo - 1e-9 <= paper <= hi + 1e-9)


def evaluate(tables, reference=table1.REFERENCE, view="all", ranges=None):
    """One dict per claim (the YAML claims, then Table I's 36 cells) in one view of
    `solver.tables.groups.VIEWS`. `ranges` (a DataFrame of
    `solver.tables.uncertainty.ranges`): a Table I cell whose paper value lies inside our
    range over the changed numerics agrees too."""
    ref = table1.load_reference(reference)
    tabs = {k: read_table((tables or {}).get(k)) for k in ("runs", "steady", "table1")}
    if (tables or {}).get("compression"):
        tabs["runs"] = merged(tabs["runs"], tables["compression"])
    tabs["runs"] = groups.view(tabs["runs"], view)
    tabs["table1"] = _table1_of(tabs["table1"], view)
    rows = []
    try:
        checks = [claim_check(c) for c in ref["claims"]]     # every claim, before any is run
    except ValueError as exc:
        raise ValueError(f"{reference}: {exc}") from None
    for c, fn in zip(ref["claims"], checks):
        ours = fn(tabs, **(c.get("args") or {}))
        rows.append(dict(id=c["id"], where=c["where"], text=c["text"], paper=c["paper"],
                         ours=ours, verdict=judge(ours, c["paper"], c["compare"]),
                         rule=rule_text(c["compare"])))
    t = tabs["table1"]
    if t.empty or "paper_mean_y_dist" not in t.columns:
        t = table1.with_reference(table1.compute(tabs["runs"]), ref)
    rg = _table1_of(ranges, view) if ranges is not None else None
    for i, r in enumerate(t.itertuples()):
        for q, lab in (("mean_y_dist", "mean(y_dist)"), ("pct_flipped", "% flipped")):
            ours = getattr(r, q)
            ours = None if (ours is None or not np.isfinite(ours)) else float(ours)
            verdict = getattr(r, f"agree_{q}") or "untested"
            if not isinstance(verdict, str) or verdict in ("", "nan"):
                verdict = "untested"
            rule = "table I tolerance"
            if rg is not None and len(rg):
                lo, hi = column(rg, f"{q}_lo")[i], column(rg, f"{q}_hi")[i]
                ours = (ours, float(lo), float(hi))
                rule += " or inside our range"
                if verdict == "differ" and _in_range(getattr(r, f"paper_{q}"), lo, hi):
                    verdict = "agree"
            rows.append(dict(id=f"table1_R3{r.R3:g}_T0{r.T0:g}_A{r.A:g}_{q}",
                             where="table I", text=f"{lab}, R3 = {r.R3:g}, T0 = {r.T0:g}, A = {r.A:g}°",
                             paper=getattr(r, f"paper_{q}"), ours=ours, verdict=verdict,
                             rule=rule))
    return rows


def _fmt_ours(v):
    if isinstance(v, tuple):
        return f"{_fmt(v[0])} [{_fmt(v[1])}, {_fmt(v[2])}]"
    return _fmt(v)


def make(tables, out_md, reference=table1.REFERENCE, ranges=None):
    """Write the paper-vs-ours report (markdown), every statement in each view of
    `solver.tables.groups.VIEWS` side by side, and return {view: rows}. With `ranges`
    (`solver.tables.uncertainty.ranges`), a Table I cell whose paper value lies inside our
    range agrees too, and the cell shows the range."""
    by_view = {v: evaluate(tables, reference, v, ranges) for v in groups.VIEWS}
    first = by_view["all"]
    lines = ["# Paper check: the paper's quantitative statements against our results", ""]
    for v, label in groups.VIEWS.items():
        count = {k: sum(r["verdict"] == k for r in by_view[v])
                 for k in ("agree", "differ", "untested")}
        lines.append(f"- {label}: {len(first)} statements, {count['agree']} agree, "
                     f"{count['differ']} differ, {count['untested']} untested (no data for them "
                     "in these tables).")
    changed = [r["id"] for r, o in zip(first, by_view["paper"]) if r["verdict"] != o["verdict"]]
    lines += ["", f"Verdicts that differ between the views ({len(changed)}): "
              + (", ".join(changed) or "none") + ".", "",
              "Paper-comparable: a sweep run whose membrane is compressed before t = 150 "
              "(t_bend) counts as one the paper could not compute "
              "(`solver.tables.groups.as_paper_could`).", "",
              "Paper values and comparison rules: `config/paper_reference.yaml`; our values: "
              "`solver/tables/paper_check.py` from runs.csv, steady.csv and table1.csv"
              + (", with the ranges over the changed numerics of the uncertainty study "
                 "(ours [lowest, highest])" if ranges is not None else
                 "; `snakemake -j2 uncertainty` writes this report again with each Table I "
                 "cell's range over changed numerics (tables/uncertainty/paper_check_ranges.md)")
              + ".", "",
              "| id | where | statement | paper | rule | " + " | ".join(
                  f"ours ({lab}) | verdict ({lab})" for lab in groups.VIEWS.values()) + " |",
              "|---|---|---|---|---|" + "---|---|" * len(groups.VIEWS)]
    for i, r in enumerate(first):
        text = str(r["text"]).replace("|", "\\|")
        cells = " | ".join(f"{_fmt_ours(by_view[v][i]['ours'])} | **{by_view[v][i]['verdict']}**"
                           for v in groups.VIEWS)
        lines.append(f"| {r['id']} | {r['where']} | {text} | {_fmt(r['paper'])} | "
                     f"{r['rule']} | {cells} |")
    with atomic_path(out_md) as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    return by_view
