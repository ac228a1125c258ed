"""Every failed tack of a build, with what the run recorded before it stopped.

    python benchmarks/failures.py [RESULTS ...] [--window 2] [--figure PNG] [--doc FILE [--block NAME]]
    python benchmarks/failures.py --compare LABEL=FOLDER LABEL=FOLDER ... [--doc FILE]

RESULTS are results folders (default: results/, the paper preset); every tack file below
them (runs/**/*.h5) is read, and each failed one is listed with its failure time and reason,
and, over the last `--window` time units before it stopped: the smallest distance of the
free sheet to the membrane away from the trailing edge (prox), the largest turning angle
between adjacent membrane panels (turn, pi = folded back), the smallest tension and the
smallest distance of the membrane to itself in panel lengths (self gap; files written
before the record have none). A run whose membrane passes through itself stops with the
reason "the membrane crosses itself".

The mechanism is the first of these events in that window
(`solver.diagnostics.failure_mechanism`): a fold of the membrane between two adjacent
panels at the leading edge, the trailing edge or inside, or free-sheet contact (an element
closer than half the nearest panel's length); else self-crossing or runaway stretch when
that is the solver's reason, or unclassified.
With --figure, the membrane's last shapes and the three records of the first few failures
of each mechanism are drawn.

--compare reads the same runs computed with other settings (matched by their parameters)
and prints, per setting, how many complete, how many of the first setting's failures it
rescues, how many of the runs both complete change flip class (solver.diagnostics), and the
largest change of y_dist among those.
"""
import argparse
import sys
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402
from pipeline import build_tacks  # noqa: E402

from solver.diagnostics import (CROSSED_REASON, FAILURE_WINDOW, FOLD_TURN,  # noqa: E402
                                failure_mechanism, summarize)
from solver.io import ResultFileError, load, wake_at  # noqa: E402
from solver.ranges import TACK_KEYS  # noqa: E402


def classify(res, window):
    """(mechanism, time of the event, dict of records over the window) of a failed run."""
    S = res.series
    t = S["t"]
    sel = np.flatnonzero(t >= t[-1] - window)
    rec = dict(prox=np.nan, prox_alpha=np.nan, turn=np.nan, turn_alpha=np.nan,
               tension=np.nan, gap=np.nan)
    mech, t_ev = failure_mechanism(S, res.alpha, str(res.attrs.get("status_reason", "")),
                                   window)
    if not mech:
        return "no records (old file)", np.nan, rec
    if np.isfinite(S["prox_dist"][sel]).any():
        k = sel[np.nanargmin(S["prox_dist"][sel])]
        rec.update(prox=float(S["prox_dist"][k]), prox_alpha=float(S["prox_alpha"][k]))
    k = sel[np.argmax(S["turn_max"][sel])]
    rec.update(turn=float(S["turn_max"][k]), turn_alpha=float(S["turn_alpha"][k]),
               tension=float(np.min(S["tension_min"][sel])))
    if "self_gap" in S:
        rec.update(gap=float(np.min(S["self_gap"][sel])))
    return mech, t_ev, rec


def tack_runs(folder):
    """(path, Result) of every tack of a build (a results folder: the files its runs.csv
    names; other runs under it, such as the uncertainty study's, are not the build's) or of
    every tack file below a folder (runs/**/*.h5, or **/*.h5)."""
    folder = Path(folder)
    paths = build_tacks(folder)
    if paths is None:
        paths = sorted(folder.glob("runs/**/*.h5")) or sorted(folder.glob("**/*.h5"))
    for path in paths:
        try:
            res = load(path)
        except ResultFileError as exc:
            print(f"skipping {exc}", file=sys.stderr)
            continue
        if res.attrs.get("kind") == "tack":
            yield path, res


def failed_runs(folders):
    for folder in folders:
        for path, res in tack_runs(folder):
            if res.attrs.get("status") == "failed":
                yield path, res


def compare(settings):
    """Markdown table: the runs of each (label, folder) against those of the first."""
    runs = {}
    for label, folder in settings:
        runs[label] = {}
        for _, res in tack_runs(folder):
            s = summarize(res)
            if s["status"] == "failed" and not s.get("failure_mechanism"):
                s["failure_mechanism"] = classify(res, FAILURE_WINDOW)[0]
            runs[label][tuple(float(res.attrs[k]) for k in TACK_KEYS)] = s
    base_label = settings[0][0]
    base = runs[base_label]
    lines = [f"{len(base)} runs in `{base_label}`; the other settings against it, run by run.", "",
             "| setting | runs | completed | failed | rescued | newly failed | flip class changed "
             "(of both completed) | largest y_dist change | mechanisms of its failures |",
             "|" + "---|" * 9]
    for label, _ in settings:
        cur = runs[label]
        common = [k for k in cur if k in base]
        done = [k for k in common if cur[k]["status"] == "completed"]
        both = [k for k in done if base[k]["status"] == "completed"]
        rescued = sum(base[k]["status"] == "failed" for k in done)
        newly = sum(cur[k]["status"] == "failed" and base[k]["status"] == "completed"
                    for k in common)
        changed = sum(cur[k]["flip"] != base[k]["flip"] for k in both)
        dy = [abs(cur[k]["y_dist"] - base[k]["y_dist"]) for k in both
              if cur[k]["y_dist"] is not None and base[k]["y_dist"] is not None]
        mech = Counter(cur[k].get("failure_mechanism") or "?" for k in cur
                       if cur[k]["status"] == "failed")
        lines.append(f"| {label} | {len(cur)} | {sum(cur[k]['status'] == 'completed' for k in cur)} | "
                     f"{sum(cur[k]['status'] == 'failed' for k in cur)} | {rescued} | {newly} | "
                     f"{changed} of {len(both)} | {max(dy) if dy else 0:.3g} | "
                     + ", ".join(f"{m} {n}" for m, n in sorted(mech.items())) + " |")
    return "\n".join(lines)


def table(rows):
    head = ("| R1 | R3 | T0 | A | tack time | xi | stops at | mechanism (at t) | prox (alpha) | "
            "turn (alpha) | T_min | self gap | reason |")
    lines = [head, "|" + "---|" * 13]
    for path, res, mech, t_ev, rec in rows:
        a = res.attrs
        reason = str(a.get("status_reason", "")).split(" at t =")[0]
        lines.append(
            f"| {a['R1']:g} | {a['R3']:g} | {a['T0']:g} | {a['A']:g} | {a['tack_time']:g} | "
            f"{a['xi']:g} | {a['t_reached']:.2f} | {mech} ({t_ev:.2f}) | "
            f"{rec['prox']:.2g} ({rec['prox_alpha']:.3f}) | {rec['turn']:.2f} "
            f"({rec['turn_alpha']:.3f}) | {rec['tension']:.2g} | {rec['gap']:.2g} | {reason} |")
    return "\n".join(lines)


#: Most failed runs the figure draws.
MAX_PANELS = 8
#: The figure closes in on a membrane that ends closer to itself than this (panel lengths).
CLOSE_GAP = 0.5


def _crossed(res):
    return str(res.attrs.get("status_reason", "")).startswith(CROSSED_REASON)


def drawn(rows, per_class=2):
    """The rows (path, result, mechanism, ...) the figure draws: every failed run with
    records, or with more than MAX_PANELS of them up to `per_class` of each mechanism, the
    runs that did not stop by crossing themselves first."""
    chosen = [r for r in rows if "turn_max" in r[1].series]
    if len(chosen) <= MAX_PANELS:
        return chosen
    seen, some = Counter(), []
    for r in sorted(chosen, key=lambda r: _crossed(r[1])):
        if seen[r[2]] < per_class:
            some.append(r)
            seen[r[2]] += 1
    return some[:MAX_PANELS]


def figure(rows, path):
    """The last shapes, closed in on the fold or crossing, and the records of the `drawn`
    rows."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = drawn(rows)
    fig, axs = plt.subplots(len(chosen), 2, figsize=(10, 2.6 * len(chosen)), squeeze=False)
    for (p, res, mech, t_ev, rec), (a0, a1) in zip(chosen, axs):
        S, a = res.series, res.attrs
        t = S["t"]
        for i, k in enumerate(range(max(0, t.size - 6), t.size)):
            a0.plot(S["x"][k], S["y"][k], "-", color=plt.cm.viridis(i / 5), lw=1,
                    label=f"t = {t[k]:.2f}" if k in (t.size - 6, t.size - 1) else None)
        if res.wake_snapshots:
            w = wake_at(res, -1)
            a0.scatter(w["x"], w["y"], s=4, c=np.sign(w["gamma"]), cmap="coolwarm",
                       vmin=-1, vmax=1, lw=0, label=f"free sheet, t = {w['t']:.2f}")
        crossed = _crossed(res)
        edge = rec["prox_alpha"] if mech == "sheet contact" else rec["turn_alpha"]
        # where the membrane meets itself, or comes within CLOSE_GAP panels of it
        close = "self_gap" in S and (crossed or S["self_gap"][-1] < CLOSE_GAP)
        if close:
            edge = S["self_gap_alpha"][-1]
        j = int(np.argmin(np.abs(res.alpha - edge))) if np.isfinite(edge) else 0
        xc, yc = S["x"][-1][j], S["y"][-1][j]
        half = 0.25
        if close:          # close in on it: 15 panels of the membrane there
            k = min(j, res.alpha.size - 2)
            half = min(half, max(0.03, 15 * np.hypot(S["x"][-1][k + 1] - S["x"][-1][k],
                                                      S["y"][-1][k + 1] - S["y"][-1][k])))
            a0.plot(xc, yc, "o", mfc="none", mec="r", ms=12,
                    label=f"crosses itself, t = {t[-1]:.2f}" if crossed else
                    f"{S['self_gap'][-1]:.2f} panels from itself, t = {t[-1]:.2f}")
        a0.set_xlim(xc - half, xc + half)
        a0.set_ylim(yc - 0.8 * half, yc + 0.8 * half)
        a0.set_aspect("equal")
        a0.legend(fontsize=7, loc="best")
        a0.set_title(f"R1={a['R1']:g} R3={a['R3']:g} T0={a['T0']:g} A={a['A']:g} "
                     f"xi={a['xi']:g}: {mech}" + (", then crosses itself"
                                                  if crossed and mech != "self-crossing" else ""),
                     fontsize=8)
        sel = t >= t[-1] - 5
        a1.plot(t[sel], S["turn_max"][sel], label="turn_max (rad)")
        a1.plot(t[sel], S["tension_min"][sel], label="tension_min")
        a1.plot(t[sel], 10 * S["prox_dist"][sel], label="10 x prox_dist")
        if "self_gap" in S:
            a1.plot(t[sel], S["self_gap"][sel], label="self_gap (panels)")
        a1.axhline(FOLD_TURN, color="k", lw=0.5, ls=":")
        a1.axhline(0, color="k", lw=0.5)
        a1.set_ylim(-5, 5)
        a1.set_xlabel("t")
        a1.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("results", nargs="*", default=["results"], help="results folders (default results)")
    p.add_argument("--window", type=float, default=FAILURE_WINDOW,
                   help=f"time units before the stop that are searched (default {FAILURE_WINDOW:g})")
    p.add_argument("--figure", help=f"write a PNG of the failures (at most {MAX_PANELS}: then up "
                                    "to two of each mechanism)")
    p.add_argument("--doc", help="markdown file whose block 'failures' (with --compare: "
                                 "'failures_compare') gets the output")
    p.add_argument("--block", help="name of the block of --doc that gets the output (default "
                                   "'failures', with --compare 'failures_compare')")
    p.add_argument("--compare", nargs="+", metavar="LABEL=FOLDER",
                   help="compare the runs of several folders, the first the reference")
    args = p.parse_args(argv)
    if args.compare:
        settings = [tuple(c.split("=", 1)) for c in args.compare]
        text = f"machine: {machine()}\n\n" + compare(settings)
        print(text)
        if args.doc:
            write_block(args.doc, args.block or "failures_compare", text)
        return
    rows = []
    for path, res in failed_runs(args.results):
        mech, t_ev, rec = classify(res, args.window)
        rows.append((path, res, mech, t_ev, rec))
    rows.sort(key=lambda r: (r[2], -r[1].attrs["R1"], r[1].attrs["R3"], r[1].attrs["T0"],
                             r[1].attrs["A"], r[1].attrs["xi"]))
    counts = Counter(r[2] for r in rows)
    names = ", ".join(Path(r).name for r in args.results)
    out = [f"machine: {machine()}", "",
           f"{len(rows)} failed tacks in {names}; by mechanism: "
           + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())), "", table(rows)]
    text = "\n".join(out)
    print(text)
    if args.figure and rows:
        figure(rows, args.figure)
    if args.doc:
        write_block(args.doc, args.block or "failures", text)


if __name__ == "__main__":
    main()
