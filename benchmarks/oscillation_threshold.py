"""Distribution of the oscillation measure over the paper's sweep, and the threshold of the flag.

Reads tables/runs.csv of a results folder, computes `solver.diagnostics.summarize` of every
sweep run (its `oscillation` and `oscillating`), prints the distribution (quantiles, counts per
decade and per R1, the widest gaps in log10), the runs flagged per flip class at
OSCILLATION_THRESHOLD, and how the runs of fig. 7 (config/figures.yaml) are classified and
marked. Writes a log-x histogram (stacked by flip class, and by R1) with the threshold line and
the fig. 7 runs; with --write, puts the summary into docs/diagnostics.md. Runs that ended before
t = 150 have no measure and are only counted.

    python benchmarks/oscillation_threshold.py [--results results] [--plot PNG] [--write]
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import write_block  # noqa: E402

from figures._common import settled_flip  # noqa: E402
from figures.style import FLIP_MARKS  # noqa: E402
from solver import diagnostics as dg  # noqa: E402
from solver.io import load  # noqa: E402
from solver.ranges import TACK_KEYS  # noqa: E402
from solver.tables.groups import SWEEP_KEYS  # noqa: E402
from solver.tables.frame import read_table  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CLASSES = (dg.FLIPPED, dg.NOT_FLIPPED, dg.INDETERMINATE)


def sweep_summaries(results):
    """(runs.csv row, summary) of every sweep run of the results folder."""
    df = read_table(results / "tables" / "runs.csv")
    if df.empty:
        raise SystemExit(f"{results}/tables/runs.csv: missing or empty")
    df = df[df["sweep"].astype(str) == "True"]
    out = []
    for _, row in df.iterrows():
        path = Path(row["path"])
        # runs.csv paths are relative to the workflow folder that holds results/
        path = path if path.is_absolute() else results.parent / path
        out.append((row, dg.summarize(load(path))))
    return out


def gaps(values, n=3):
    """The n widest gaps between sorted values, in log10: (width, below, above, n_above)."""
    v = np.sort(values)
    g = np.diff(np.log10(v))
    return [(float(g[j]), float(v[j]), float(v[j + 1]), int(v.size - j - 1))
            for j in np.argsort(g)[::-1][:n]]


def fig07_rows(runs):
    """(panel, spec, summary or None) of each fig. 7 panel, found in the sweep by its parameters."""
    spec = yaml.safe_load((ROOT / "config" / "figures.yaml").read_text())["fig07"]["panels"]
    rows = []
    for panel, specs in spec.items():
        want = {"sigma": 0.0, "chord": 2.0, **specs[0]}
        hit = [s for _, s in runs
               if all(math.isclose(float(s.get(k, math.nan)), float(want[k])) for k in TACK_KEYS)]
        rows.append((panel, want, hit[0] if hit else None))
    return rows


def plot(values, flips, R1, fig07, path):
    """Two stacked log-x histograms of the same values: by flip class and by R1, with the
    threshold line and the fig. 7 runs marked by their panel letters."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from figures.style import FLIP_COLORS

    lo = math.floor(np.log10(values.min()))
    hi = math.ceil(np.log10(values.max()))
    bins = np.logspace(lo, hi, 12 * (hi - lo) + 1)
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 5.4), sharex=True)
    groups = [c for c in CLASSES if np.any(flips == c)]
    r1s = np.unique(R1)
    cmap = plt.get_cmap("viridis")
    stacks = [([values[flips == c] for c in groups], [FLIP_COLORS[c] for c in groups],
               [f"{c.replace('_', ' ')} ({np.sum(flips == c)})" for c in groups]),
              ([values[R1 == r] for r in r1s], [cmap(j / max(len(r1s) - 1, 1)) for j in
                                                range(len(r1s))],
               [f"$R_1$ = {r:g} ({np.sum(R1 == r)})" for r in r1s])]
    for ax, (data, colors, labels), tag in zip(axes, stacks, "ab"):
        ax.hist(data, bins=bins, stacked=True, color=colors, label=labels)
        ax.axvline(dg.OSCILLATION_THRESHOLD, color="k", ls="--", lw=1.0)
        ax.text(dg.OSCILLATION_THRESHOLD * 1.08, 0.97, f"threshold {dg.OSCILLATION_THRESHOLD:g}",
                transform=ax.get_xaxis_transform(), va="top", ha="left", fontsize=8)
        ax.set_xscale("log")
        ax.set_ylabel("sweep runs")
        ax.legend(fontsize=7, frameon=False, loc="upper center")
        ax.text(0.01, 0.97, f"({tag})", transform=ax.transAxes, va="top", fontsize=9)
    marks = sorted((s["oscillation"], panel) for panel, _, s in fig07
                   if s is not None and s["oscillation"] is not None)
    while marks:                     # panels within a factor 2 of each other share a label
        near = [m for m in marks if m[0] < 2.0 * marks[0][0]]
        marks = marks[len(near):]
        x = math.sqrt(near[0][0] * near[-1][0])
        axes[0].annotate("fig. 7(" + ",".join(p for _, p in sorted(near, key=lambda m: m[1]))
                         + ")", (x, 1.0), xycoords=axes[0].get_xaxis_transform(),
                         xytext=(0, 3), textcoords="offset points", ha="center", va="bottom",
                         fontsize=7)
    missing = [f"fig. 7({panel}): no measure" + (f", failed at t = {s['t_reached']:.4g}"
                                                   if s and s["status"] == "failed" else "")
               for panel, _, s in fig07 if s is None or s["oscillation"] is None]
    if missing:
        axes[0].text(0.5, 0.72, "\n".join(missing), transform=axes[0].transAxes, va="top",
                     ha="center", fontsize=7)
    axes[1].set_xlabel("oscillation: r.m.s. amplitude of detrended $Y(0,t)$ / |mean|, "
                       "$t \\in [t_f/2, t_f]$", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120, metadata={"Software": None})
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=ROOT / "results",
                    help="results folder of a paper-preset run, with tables/runs.csv and runs/ "
                         "(default: results/ in the repository)")
    ap.add_argument("--plot", type=Path, default=ROOT / "docs" / "oscillation.png",
                    help="histogram PNG to write (default docs/oscillation.png)")
    ap.add_argument("--write", action="store_true",
                    help="write the summary block into docs/diagnostics.md")
    args = ap.parse_args()
    runs = sweep_summaries(args.results.resolve())
    # a summary holds None for an infinite measure (zero mean), with its flag set
    osc = np.array([math.nan if s["oscillation"] is None and s["oscillating"] is None
                    else (math.inf if s["oscillation"] is None else s["oscillation"])
                    for _, s in runs])
    flips = np.array([s["flip"] for _, s in runs])
    R1 = np.array([float(s["R1"]) for _, s in runs])
    have = np.isfinite(osc)
    v = osc[have]
    thr = dg.OSCILLATION_THRESHOLD
    folders = sorted({Path(str(row["path"])).parts[-3] for row, _ in runs})
    lines = [f"results: {', '.join(folders)}", "",
             f"{len(runs)} sweep runs; {have.sum()} with a measure, "
             f"{np.sum(np.isinf(osc))} infinite (zero mean at mid-chord), "
             f"{np.sum(np.isnan(osc))} without one (ended before t = {dg.T_MIN_USABLE:g}).", ""]
    q = np.quantile(v, [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0])
    lines.append("quantiles (min, 10, 25, 50, 75, 90 %, max): "
                 + ", ".join(f"{x:.2g}" for x in q))
    lines.append("")
    lines.append("| R1 | runs | min | median | max | flagged |")
    lines.append("|---|---|---|---|---|---|")
    for r in np.unique(R1[have]):
        w = v[R1[have] == r]
        lines.append(f"| {r:g} | {w.size} | {w.min():.2g} | {np.median(w):.2g} | {w.max():.2g} "
                     f"| {np.sum(w > thr)} |")
    lines.append("")
    edges = 10.0 ** np.arange(math.floor(np.log10(v.min())), math.ceil(np.log10(v.max())) + 1)
    counts = np.histogram(v, edges)[0]
    lines.append("runs per decade: " + ", ".join(
        f"[{a:.0e}, {b:.0e}) {c}" for a, b, c in zip(edges[:-1], edges[1:], counts)))
    lines.append("")
    near = v[(v > thr / 3.0) & (v < thr * 3.0)]
    lines.append("widest gaps in log10 (decades: below .. above, runs above): " + "; ".join(
        f"{w:.2f}: {a:.3g} .. {b:.3g}, {n}" for w, a, b, n in gaps(v)))
    lines.append("")
    lines.append("widest gaps within a factor 3 of the threshold: " + "; ".join(
        f"{w:.2f}: {a:.3g} .. {b:.3g}, {n + np.sum(v >= thr * 3.0)}"
        for w, a, b, n in gaps(near)))
    lines.append("")
    lines.append("runs flagged at half, once and twice the threshold: " + ", ".join(
        f"{np.sum(v > f * thr)} (> {f * thr:g})" for f in (0.5, 1.0, 2.0)))
    lines.append("")
    lines.append(f"threshold OSCILLATION_THRESHOLD = {thr:g}; flagged per flip class:")
    lines.append("")
    lines.append("| flip | runs | with a measure | oscillating |")
    lines.append("|---|---|---|---|")
    for c in CLASSES:
        k = flips == c
        lines.append(f"| {c} | {k.sum()} | {np.sum(k & have)} | {np.sum(k & (osc > thr))} |")
    lines.append("")
    lines.append("fig. 7 (config/figures.yaml fig07):")
    lines.append("")
    lines.append("| panel | R1 | R3 | T0 | A | tack_time | xi | status, t_reached | flip "
                 "| oscillation | oscillating | mark |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    fig07 = fig07_rows(runs)
    for panel, p, s in fig07:
        if s is None:
            lines.append(f"| ({panel}) | " + " | ".join(f"{p[k]:g}" for k in SWEEP_KEYS)
                         + " | not in the sweep | | | | |")
            continue
        o = s["oscillation"]
        mark = FLIP_MARKS.get(settled_flip(s["flip"], s["oscillating"]), "")
        if s["status"] == "failed":
            mark += f", failed at t = {s['t_reached']:.4g} ({s.get('status_reason') or '?'})"
        lines.append(f"| ({panel}) | " + " | ".join(f"{p[k]:g}" for k in SWEEP_KEYS)
                     + f" | {s['status']}, {s['t_reached']:.4g} | {s['flip']} "
                     f"| {'–' if o is None else f'{o:.3g}'} | {s['oscillating']} | {mark} |")
    text = "\n".join(lines)
    print(text)
    plot(v, flips[have], R1[have], fig07, args.plot)
    print(f"wrote {args.plot}")
    if args.write:
        write_block(ROOT / "docs" / "diagnostics.md", "oscillation_threshold", text)


if __name__ == "__main__":
    main()
