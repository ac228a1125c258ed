"""Table I: mean(y_dist) and the percentage of flipped cases in (T0, A) for R3 = 10, 100.

Ours is computed from runs.csv over the usable sweep runs (t_reached >= 150, the paper's
rule; sweep runs only, no overshoot or slack runs): for every (R3, T0, A), the mean of
y_dist and the percentage of runs in groups I and J (`solver.tables.groups`: the paper's
"flipped"). The paper's 36 numbers come from config/paper_reference.yaml. Outputs:
table1.csv (one row per (R3, T0, A): ours, theirs, differences, agreement), table1.md
and table1.tex (the four sub-tables of the paper with ours beside theirs).
"""
import math
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import yaml

from ..files import atomic_path
from . import groups as _groups
from .frame import column, read_table

REFERENCE = Path(__file__).resolve().parents[2] / "config" / "paper_reference.yaml"
REFERENCE_SCHEMA = (Path(__file__).resolve().parents[2] / "workflow" / "schemas"
                    / "paper_reference.schema.yaml")
R3S = (10, 100)
T0S = (1.0, 0.1, 0.01)  # rows top to bottom, as in the paper
AS = (5, 10, 20)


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


SUBTABLES = (("a", "mean_y_dist", 10), ("b", "pct_flipped", 10),
             ("c", "mean_y_dist", 100), ("d", "pct_flipped", 100))
TITLES = {"mean_y_dist": "mean(y_dist)", "pct_flipped": "% flipped (groups I and J)"}


def render_md(table, note=""):
    lines = ["# Table I: ours / paper (difference)", ""]
    if note:
        lines += [note, ""]
    for lab, q, R3 in SUBTABLES:
        lines += [f"## ({lab}) {TITLES[q]}, R3 = {R3}", "",
                  "| T0 \\ A | " + " | ".join(f"{A}°" for A in AS) + " |",
                  "|---|" + "---|" * len(AS)]
        for T0 in T0S:
            cells = []
            for A in AS:
                r = table[(table.R3 == R3) & np.isclose(table.T0, T0) & (table.A == A)].iloc[0]
                cells.append(_cell(r, q) + f" [n={int(r.n_runs)}]")
            lines.append(f"| {T0:g} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def render_tex(table):
    out = ["% Table I: ours / paper (difference); generated by solver/tables/table1.py"]
    for lab, q, R3 in SUBTABLES:
        out += [f"% ({lab}) {TITLES[q]}, R3 = {R3}",
                "\\begin{tabular}{c||c|c|c}",
                "$T_0 \\backslash A$ & " + " & ".join(f"${A}^\\circ$" for A in AS)
                + " \\\\ \\hline\\hline"]
        for T0 in T0S:
            cells = []
            for A in AS:
                r = table[(table.R3 == R3) & np.isclose(table.T0, T0) & (table.A == A)].iloc[0]
                cells.append(_cell(r, q, tex=True))
            e = round(math.log10(T0))
            out.append(f"$10^{{{e}}}$ & " + " & ".join(cells) + " \\\\")
        out += ["\\end{tabular}", ""]
    return "\n".join(out)


def make(runs_csv, out_csv, out_md, out_tex, reference=REFERENCE, t_min=_groups.T_MIN):
    """Compute Table I from runs.csv and write it as CSV, markdown and LaTeX."""
    df = read_table(runs_csv)
    ours = compute(df, t_min)
    table = with_reference(ours, load_reference(reference))
    n_use = int(ours["n_runs"].sum())
    note = (f"{n_use} usable sweep runs (t_reached >= {t_min:g}) of {len(df)} rows in runs.csv."
            + (" No usable run: every cell of ours is empty (short runs, e.g. the quick preset)."
               if n_use == 0 else ""))
    with atomic_path(out_csv) as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")
    with atomic_path(out_md) as tmp:
        tmp.write_text(render_md(table, note) + "\n")
    with atomic_path(out_tex) as tmp:
        tmp.write_text(render_tex(table) + "\n")
    return table
