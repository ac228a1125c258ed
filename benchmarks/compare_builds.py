"""Two builds of the paper preset side by side: Table I, the counts, and every changed run.

    python benchmarks/compare_builds.py OLD_RESULTS NEW_RESULTS [--labels OLD NEW]

Each argument is a results folder with tables/runs.csv (e.g. the results/ of two numerics
settings). Prints markdown: Table I (mean y_dist, % flipped, n) old / new per cell, with the
cells whose 0 % or 100 % changed marked; the failure, usable and flipped counts over the
sweep; and every sweep run whose flip class or status changed, with both y_dist values.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from solver.tables import groups, table1
from solver.tables.frame import read_table
from solver.tables.runs import TACK_PARAMS

KEY = tuple(k for k in TACK_PARAMS if k not in ("t_i", "t_f"))


def load(folder):
    df = read_table(Path(folder) / "tables" / "runs.csv")
    return groups.sweep(df)


def cls(t_reached, flip):
    """Flip class of a sweep run, or 'failed' if it ended before the usable time (the rule of
    groups.usable_sweep)."""
    return str(flip) if t_reached >= groups.T_MIN else "failed"


def counts(df):
    use = groups.usable_sweep(df)
    return dict(rows=len(df), failed=len(df) - len(use), usable=len(use),
                flipped=int((use["flip"] == "flipped").sum()))


def _cell(x, pct=False):
    if x is None or not np.isfinite(x):
        return "-"
    return f"{x:.1f}" if pct else f"{x:.3g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="results folder of the first build (tables/runs.csv)")
    ap.add_argument("new", help="results folder of the second build")
    ap.add_argument("--labels", nargs=2, default=("old", "new"), metavar=("OLD", "NEW"),
                    help="names of the two builds in the output (default: old new)")
    args = ap.parse_args()
    a, b = load(args.old), load(args.new)
    la, lb = args.labels
    ta, tb = (table1.compute(d).set_index(["R3", "T0", "A"]) for d in (a, b))
    print(f"| R3 | T0 | A | mean y_dist: {la} / {lb} | % flipped: {la} / {lb} | n: {la} / {lb} |")
    print("|---|---|---|---|---|---|")
    changed_ends = 0
    for key in ta.index:
        ra, rb = ta.loc[key], tb.loc[key]
        pa, pb = ra["pct_flipped"], rb["pct_flipped"]
        end_moved = pa in (0.0, 100.0) and pb != pa
        changed_ends += end_moved
        mark = " **(changed)**" if end_moved else ""
        print(f"| {key[0]:g} | {key[1]:g} | {key[2]:g} | {_cell(ra['mean_y_dist'])} / "
              f"{_cell(rb['mean_y_dist'])} | {_cell(pa, True)} / {_cell(pb, True)}{mark} | "
              f"{int(ra['n_runs'])} / {int(rb['n_runs'])} |")
    print(f"\n{changed_ends} cells that are 0 % or 100 % flipped in {la} are not in {lb}.\n")
    ca, cb = counts(a), counts(b)
    print(f"| sweep runs | {la} | {lb} |\n|---|---|---|")
    for k in ca:
        print(f"| {k} | {ca[k]} | {cb[k]} |")
    m = a.merge(b, on=list(KEY), suffixes=("_a", "_b"))
    rows = []
    for _, r in m.iterrows():
        ka, kb = cls(r["t_reached_a"], r["flip_a"]), cls(r["t_reached_b"], r["flip_b"])
        if ka != kb:
            rows.append((r, ka, kb))
    print(f"\n{len(rows)} of {len(m)} sweep runs changed class:\n")
    print("| R1 | R3 | T0 | A | tack_time | xi | " + f"{la}: class, y_dist, t_reached | "
          f"{lb}: class, y_dist, t_reached |")
    print("|---|---|---|---|---|---|---|---|")
    for r, ka, kb in rows:
        print(f"| {r['R1']:g} | {r['R3']:g} | {r['T0']:g} | {r['A']:g} | {r['tack_time']:g} | "
              f"{r['xi']:g} | {ka}, {r['y_dist_a']:.4g}, {r['t_reached_a']:.1f} | "
              f"{kb}, {r['y_dist_b']:.4g}, {r['t_reached_b']:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
