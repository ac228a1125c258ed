"""Table I: mean(y_dist) and the percentage of flipped cases in (T0, A) for R3 = 10, 100.

Ours is computed from runs.csv over the usable sweep runs (t_reached >= 150, the paper's
rule; sweep runs only, no overshoot or slack runs): for every (R3, T0, A), the mean of
y_dist and the percentage of runs in groups I and J (`solver.tables.groups`: the paper's
"flipped"). The paper's 36 numbers come from config/paper_reference.yaml. Outputs:
table1.csv (one row per view and (R3, T0, A): ours, theirs, differences, agreement),
table1.md and table1.tex (the four sub-tables of the paper with ours beside theirs).

Every cell is given in the views of `VIEW_ROWS`: all usable runs, and the runs the paper
could compute (`solver.tables.groups.as_paper_could`: a run compressed before t = 150
stops there), the latter also at the larger compression thresholds of the compression
table (`solver.tables.compression`) when it is given. table1.md adds the counts of each
view and the test of the paper-comparable rule cell by cell (`hypothesis`): the n and the
number flipped that each of the paper's percentages allows, against ours.
"""
import math
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import yaml

from ..files import atomic_path
from . import groups as _groups
from .compression import merged
from .frame import column, read_table

REFERENCE = Path(__file__).resolve().parents[2] / "config" / "paper_reference.yaml"
REFERENCE_SCHEMA = (Path(__file__).resolve().parents[2] / "workflow" / "schemas"
                    / "paper_reference.schema.yaml")
R3S = (10, 100)
T0S = (1.0, 0.1, 0.01)  # rows top to bottom, as in the paper
AS = (5, 10, 20)
#: The views of Table I: (name, label, view of solver.tables.groups.VIEWS, compression
#: strain or None for t_bend). The strain views need the compression table.
VIEW_ROWS = (("all", "all runs", "all", None),
             ("paper", "paper-comparable", "paper", None),
             ("paper_1e-03", "paper-comparable, T < -1e-3 R3", "paper", 1e-3),
             ("paper_1e-02", "paper-comparable, T < -1e-2 R3", "paper", 1e-2))
#: The paper's own counts (sec. 4): sweep runs, lost before t = 150, analysed, flipped; the
#: claims of config/paper_reference.yaml that hold them.
PAPER_COUNTS = {"sweep": "n_cases", "out": "n_failed", "usable": "n_analysed",
                "flipped": "n_flipped"}
#: Largest n of a cell: 2 tack times x 3 xi x 5 R1.
N_CELL = 30


def _entry(ref, where):
    """An entry of the reference file by its path, a claim by its id: claims[3] (n_analysed)."""
    out, node = "", ref
    for k in where:
        name = f"{out}[{k}]" if isinstance(k, int) and isinstance(node, list) else f"{out}.{k}"
        node = node[k]
        if isinstance(node, dict) and isinstance(node.get("id"), str):
            name += f" ({node['id']})"
        out = name
    return out.lstrip(".") or "the whole file"


def load_reference(path=REFERENCE):
    """The paper's numbers, checked against REFERENCE_SCHEMA: ValueError naming the bad
    entry (a claim by its id) otherwise."""
    with open(path) as f:
        ref = yaml.safe_load(f)
    with open(REFERENCE_SCHEMA) as f:
        schema = yaml.safe_load(f)
    err = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema).iter_errors(ref))
    if err is not None:
        raise ValueError(f"{path}: {_entry(ref, err.absolute_path)}: {err.message} "
                         f"(schema: {REFERENCE_SCHEMA.name})")
    ids = [c["id"] for c in ref["claims"]]
    twice = sorted({i for i in ids if ids.count(i) > 1})
    if twice:
        raise ValueError(f"{path}: claims: id {twice[0]!r} is used twice")
    return ref


def _ref_cell(tab, R3, T0, A):
    for kr, rows in tab.items():
        if math.isclose(float(kr), R3):
            for kt, cols in rows.items():
                if math.isclose(float(kt), T0):
                    for ka, v in cols.items():
                        if math.isclose(float(ka), A):
                            return v
    return None


def compute(df, t_min=_groups.T_MIN):
    """Our Table I from a runs.csv DataFrame: one row per (R3, T0, A)."""
    use = _groups.usable_sweep(df, t_min) if len(df) else df
    groups = _groups.assign(use) if len(use) else pd.Series([], dtype=object)
    rows = []
    for R3 in R3S:
        for T0 in T0S:
            for A in AS:
                if len(use):
                    sel = (np.isclose(column(use, "R3"), R3)
                           & np.isclose(column(use, "T0"), T0)
                           & np.isclose(column(use, "A"), A))
                else:
                    sel = np.zeros(0, dtype=bool)
                n = int(sel.sum())
                yd = column(use, "y_dist")[sel] if n else np.array([])
                yd = yd[np.isfinite(yd)]
                fl = _groups.flipped(groups[sel]).to_numpy() if n else np.array([])
                rows.append(dict(R3=R3, T0=T0, A=A, n_runs=n,
                                 mean_y_dist=float(yd.mean()) if yd.size else math.nan,
                                 pct_flipped=100.0 * fl.mean() if n else math.nan))
    return pd.DataFrame(rows)


def views_of(df):
    """The rows of VIEW_ROWS that df can give (a strain view needs its compression column)."""
    return [v for v in VIEW_ROWS
            if v[3] is None or _groups.COMPRESSED_COLUMN.format(strain=v[3]) in df.columns]


def view_frame(df, row):
    """runs.csv in one of VIEW_ROWS."""
    return _groups.view(df, row[2], strain=row[3])


def compute_views(df, t_min=_groups.T_MIN):
    """`compute` in every view of `views_of(df)`: a `view` column, then one row per cell."""
    parts = []
    for row in views_of(df):
        t = compute(view_frame(df, row) if len(df) else df, t_min)
        t.insert(0, "view", row[0])
        parts.append(t)
    return pd.concat(parts, ignore_index=True)


def implied(pct, n_max=N_CELL):
    """Every (k, n), 1 <= n <= n_max, whose 100 k / n the paper would print as `pct` (two
    decimals): the runs flipped and the runs of a cell that a percentage allows."""
    return [(k, n) for n in range(1, n_max + 1) for k in range(n + 1)
            if round(100.0 * k / n, 2) == round(float(pct), 2)]


def _k_of(row):
    return int(round(row.pct_flipped * row.n_runs / 100.0)) if row.n_runs else 0


def hypothesis(df, table, ref):
    """The paper-comparable rule cell by cell: one dict per cell with the paper's % flipped,
    the (k, n) it allows (`implied`; for 0 % and 100 % any n), ours (k, n) in the views
    'all' and 'paper', whether each is among them, and the runs behind a difference: the
    cell's runs that the paper-comparable view leaves out (with their time of
    compression), and its flipped runs."""
    pct = ref["table1"]["pct_flipped"]
    paper_df = _groups.view(df, "paper") if len(df) else df
    out = []
    for R3 in R3S:
        for T0 in T0S:
            for A in AS:
                p = _ref_cell(pct, R3, T0, A)
                allowed = implied(p) if p is not None else []
                rows = {v: table[(table.view == v) & (table.R3 == R3) & np.isclose(table.T0, T0)
                                 & (table.A == A)].iloc[0] for v in ("all", "paper")}
                kn = {v: (_k_of(r), int(r.n_runs)) for v, r in rows.items()}
                sel = _cell_rows(df, R3, T0, A)
                use_all = _groups.usable_sweep(df[sel]) if len(df) else df
                use_paper = _groups.usable_sweep(paper_df[sel]) if len(df) else df
                left_out = use_all.loc[~use_all.index.isin(use_paper.index)]
                tc = _groups.compressed_at(left_out) if len(left_out) else np.zeros(0)
                fl = use_all[_groups.flipped(_groups.assign(use_all)).to_numpy()] \
                    if len(use_all) else use_all
                out.append(dict(R3=R3, T0=T0, A=A, paper_pct=p, allowed=allowed,
                                all=kn["all"], paper=kn["paper"],
                                all_fits=kn["all"] in allowed, paper_fits=kn["paper"] in allowed,
                                left_out=[(_run_label(r), t) for (_, r), t in
                                          zip(left_out.iterrows(), tc)],
                                flipped=[(_run_label(r), r.name in use_paper.index)
                                         for _, r in fl.iterrows()]))
    return out


def _cell_rows(df, R3, T0, A):
    if not len(df):
        return np.zeros(0, dtype=bool)
    return (np.isclose(column(df, "R3"), R3) & np.isclose(column(df, "T0"), T0)
            & np.isclose(column(df, "A"), A))


def _run_label(r):
    """(R1, tack time, xi) of a run inside its cell."""
    return f"({float(r['R1']):g}, {float(r['tack_time']):g}, {float(r['xi']):g})"


def _agree_mean(ours, theirs, tol):
    if not (np.isfinite(ours) and theirs is not None):
        return ""
    small, f = tol["small"], tol["mean_factor"]
    if theirs < small:
        return "agree" if ours < small else "differ"
    return "agree" if theirs / f <= ours <= theirs * f else "differ"


def _agree_pct(ours, theirs, tol):
    if not (np.isfinite(ours) and theirs is not None):
        return ""
    return "agree" if abs(ours - theirs) <= tol["pct_abs"] else "differ"


def with_reference(ours, ref):
    """Add the paper's value, the difference and agree/differ beside each of our cells."""
    t1 = ref["table1"]
    tol = t1["tolerance"]
    out = ours.copy()
    pm, pp, lt = [], [], []
    for _, r in ours.iterrows():
        pm.append(_ref_cell(t1["mean_y_dist"], r.R3, r.T0, r.A))
        pp.append(_ref_cell(t1["pct_flipped"], r.R3, r.T0, r.A))
        lt.append(_ref_cell(t1.get("letters", {}), r.R3, r.T0, r.A) or "")
    out["paper_mean_y_dist"] = pd.to_numeric(pd.Series(pm, dtype=object), errors="coerce")
    out["diff_mean_y_dist"] = out["mean_y_dist"] - out["paper_mean_y_dist"]
    out["agree_mean_y_dist"] = [_agree_mean(o, t, tol) for o, t in zip(out["mean_y_dist"], pm)]
    out["paper_pct_flipped"] = pd.to_numeric(pd.Series(pp, dtype=object), errors="coerce")
    out["diff_pct_flipped"] = out["pct_flipped"] - out["paper_pct_flipped"]
    out["agree_pct_flipped"] = [_agree_pct(o, t, tol) for o, t in zip(out["pct_flipped"], pp)]
    out["letter"] = lt
    return out


def fmt_mean(v):
    if v is None or not np.isfinite(v):
        return "–"
    return f"{v:.2e}" if abs(v) < 0.1 else f"{v:.3g}"


def fmt_pct(v):
    if v is None or not np.isfinite(v):
        return "–"
    return f"{v:.2f}%"


def _cell(row, q, tex=False):
    f = fmt_mean if q == "mean_y_dist" else fmt_pct
    ours, theirs, d = row[q], row[f"paper_{q}"], row[f"diff_{q}"]
    letter = f" ({row['letter']})" if (q == "mean_y_dist" and row["letter"]) else ""
    s = f"{f(ours)} / {f(theirs)}{letter}"
    if np.isfinite(d):
        s += f" (Δ {d:+.2g})" if not tex else f" ($\\Delta$ {d:+.2g})"
    return s.replace("%", "\\%") if tex else s


def _mark(verdict):
    return {"agree": "✓", "differ": "✗"}.get(verdict, "")


def _views_cell(rows, q):
    """One md cell: ours in each view (with its n and a mark for agreement), then the paper's."""
    f = fmt_mean if q == "mean_y_dist" else fmt_pct
    first = next(iter(rows.values()))
    letter = f" ({first['letter']})" if (q == "mean_y_dist" and first["letter"]) else ""
    ours = " · ".join(f"{f(r[q])}{_mark(r[f'agree_{q}'])} [{int(r.n_runs)}]"
                      for r in rows.values())
    return f"{ours} / {f(first[f'paper_{q}'])}{letter}"


SUBTABLES = (("a", "mean_y_dist", 10), ("b", "pct_flipped", 10),
             ("c", "mean_y_dist", 100), ("d", "pct_flipped", 100))
TITLES = {"mean_y_dist": "mean(y_dist)", "pct_flipped": "% flipped (groups I and J)"}


def _row_at(table, view, R3, T0, A):
    return table[(table.view == view) & (table.R3 == R3) & np.isclose(table.T0, T0)
                 & (table.A == A)].iloc[0]


def _counts_md(counts, ref):
    """Counts of every view beside the paper's (PAPER_COUNTS)."""
    paper = {c["id"]: c["paper"] for c in ref["claims"]}
    labels = {"sweep": "sweep runs", "out": "not analysed (stopped or compressed before t = 150)",
              "usable": "analysed", "flipped": "flipped (groups I and J)"}
    views = [v for v in VIEW_ROWS if v[0] in counts]
    lines = ["| | " + " | ".join(v[1] for v in views) + " | paper |",
             "|---|" + "---|" * (len(views) + 1)]
    for k, lab in labels.items():
        lines.append(f"| {lab} | " + " | ".join(str(counts[v[0]][k]) for v in views)
                     + f" | {paper.get(PAPER_COUNTS[k], '–')} |")
    return lines


def _kn(kn):
    return f"{kn[0]} of {kn[1]}"


def _allowed_text(allowed, pct):
    if pct is None:
        return "–"
    if pct in (0, 0.0):
        return "0 of any n"
    if pct == 100:
        return "n of any n"
    return ", ".join(_kn(a) for a in allowed) or "none"


def _hypothesis_md(hyp):
    lines = ["| cell (R3, T0, A) | paper % | paper: k of n | all runs | paper-comparable | "
             "left out: (R1, tack time, xi) compressed at t | flipped: (R1, tack time, xi) |",
             "|---|---|---|---|---|---|---|"]
    for h in hyp:
        left = ", ".join(f"{lab} {t:.4g}" if np.isfinite(t) else f"{lab} failed"
                         for lab, t in h["left_out"]) or "–"
        fl = ", ".join(lab + ("" if kept else " (left out)") for lab, kept in h["flipped"])
        if len(h["flipped"]) == h["all"][1] and h["all"][1]:
            fl = "all"
        lines.append(
            f"| ({h['R3']:g}, {h['T0']:g}, {h['A']:g}°) | {fmt_pct(h['paper_pct'])} | "
            f"{_allowed_text(h['allowed'], h['paper_pct'])} | {_kn(h['all'])}"
            f" {'fits' if h['all_fits'] else 'does not fit'} | {_kn(h['paper'])}"
            f" {'fits' if h['paper_fits'] else 'does not fit'} | {left} | {fl or '–'} |")
    n_fit = {v: sum(h[f"{v}_fits"] for h in hyp) for v in ("all", "paper")}
    lines += ["", f"Cells whose (k, n) the paper's percentage allows: {n_fit['all']} of "
              f"{len(hyp)} with all runs, {n_fit['paper']} of {len(hyp)} paper-comparable "
              f"(n at most {N_CELL}; 0 % and 100 % allow any n)."]
    return lines


def render_md(table, note="", counts=None, hyp=None, ref=None):
    """table1.md: counts per view, the four sub-tables with every view side by side, and
    the hypothesis test."""
    views = [v for v in VIEW_ROWS if v[0] in ("all", "paper")]
    lines = ["# Table I: ours / paper", ""]
    if note:
        lines += [note, ""]
    lines += ["Each cell: ours in the views " + ", ".join(f"{v[1]}" for v in views)
              + " (separated by ·; ✓/✗ agreement with the paper's value, [n] usable runs), "
              "then the paper's value. Paper-comparable: a sweep run whose membrane is "
              "compressed before t = 150 (t_bend, or at the stated threshold) counts as one "
              "the paper could not compute. Each cell's range over changed numerics: "
              "tables/uncertainty/table1_ranges.md, from `snakemake -j2 uncertainty`.", ""]
    if counts and ref is not None:
        lines += ["## Counts", ""] + _counts_md(counts, ref) + [""]
    for lab, q, R3 in SUBTABLES:
        lines += [f"## ({lab}) {TITLES[q]}, R3 = {R3}", "",
                  "| T0 \\ A | " + " | ".join(f"{A}°" for A in AS) + " |",
                  "|---|" + "---|" * len(AS)]
        for T0 in T0S:
            cells = [_views_cell({v[0]: _row_at(table, v[0], R3, T0, A) for v in views}, q)
                     for A in AS]
            lines.append(f"| {T0:g} | " + " | ".join(cells) + " |")
        lines.append("")
    strain_views = [v for v in VIEW_ROWS if v[3] is not None and v[0] in set(table["view"])]
    if strain_views:
        lines += ["## The compression threshold", "",
                  "The paper-comparable view with the first saved frame whose smallest tension "
                  "is below -1e-3 R3 or -1e-2 R3 in place of t_bend (-1e-9 R3 at any step); "
                  "the cells that change (n, % flipped, mean y_dist):", ""]
        for v in strain_views:
            diffs = []
            for R3 in R3S:
                for T0 in T0S:
                    for A in AS:
                        a, b = _row_at(table, "paper", R3, T0, A), _row_at(table, v[0], R3, T0, A)
                        if (a.n_runs, a.pct_flipped) != (b.n_runs, b.pct_flipped) and not (
                                a.n_runs == b.n_runs == 0):
                            diffs.append(f"({R3:g}, {T0:g}, {A:g}°): n {int(a.n_runs)} -> "
                                         f"{int(b.n_runs)}, {fmt_pct(a.pct_flipped)} -> "
                                         f"{fmt_pct(b.pct_flipped)}, {fmt_mean(a.mean_y_dist)} -> "
                                         f"{fmt_mean(b.mean_y_dist)}")
            lines += [f"- {v[1]}: " + ("; ".join(diffs) if diffs else "no cell changes"), ""]
    if hyp:
        lines += ["## The paper-comparable rule, cell by cell", "",
                  "k of n: flipped runs of the cell's usable runs. The paper's percentage "
                  "allows only some (k, n).", ""] + _hypothesis_md(hyp) + [""]
    return "\n".join(lines)


def render_tex(table, views=("all", "paper")):
    """The four sub-tables of the paper, ours / paper (difference), once per view."""
    out = ["% Table I: ours / paper (difference); generated by solver/tables/table1.py"]
    for v in [r for r in VIEW_ROWS if r[0] in views and r[0] in set(table["view"])]:
        for lab, q, R3 in SUBTABLES:
            out += [f"% ({lab}) {TITLES[q]}, R3 = {R3}; view: {v[1]}",
                    "\\begin{tabular}{c||c|c|c}",
                    "$T_0 \\backslash A$ & " + " & ".join(f"${A}^\\circ$" for A in AS)
                    + " \\\\ \\hline\\hline"]
            for T0 in T0S:
                cells = [_cell(_row_at(table, v[0], R3, T0, A), q, tex=True) for A in AS]
                e = round(math.log10(T0))
                out.append(f"$10^{{{e}}}$ & " + " & ".join(cells) + " \\\\")
            out += ["\\end{tabular}", ""]
    return "\n".join(out)


def make(runs_csv, out_csv, out_md, out_tex, reference=REFERENCE, t_min=_groups.T_MIN,
         compression=None):
    """Compute Table I from runs.csv (with the compression table's columns, when given) in
    every view and write it as CSV, markdown and LaTeX."""
    df = read_table(runs_csv)
    if compression is not None:
        df = merged(df, compression)
    ref = load_reference(reference)
    table = with_reference(compute_views(df, t_min), ref)
    ours = table[table.view == "all"]
    n_use = int(ours["n_runs"].sum())
    note = (f"{n_use} usable sweep runs (t_reached >= {t_min:g}) of {len(df)} rows in runs.csv."
            + (" No usable run: every cell of ours is empty (short runs, e.g. the quick preset)."
               if n_use == 0 else ""))
    counts = {v[0]: _groups.counts(view_frame(df, v) if len(df) else df, t_min)
              for v in views_of(df)}
    hyp = hypothesis(df, table, ref) if n_use else None
    with atomic_path(out_csv) as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")
    with atomic_path(out_md) as tmp:
        tmp.write_text(render_md(table, note, counts, hyp, ref) + "\n")
    with atomic_path(out_tex) as tmp:
        tmp.write_text(render_tex(table) + "\n")
    return table
