"""Flip-boundary map: the value of the varied parameter at which the flip class changes.

One panel per value of `plot.panels`, the boundary against `plot.x`, one curve per
combination of the other fixed parameters. Every transition of results/tables/flipmap
is drawn at its bracket's midpoint with the bracket as error bar: filled circles
not_flipped -> flipped, open squares flipped -> not_flipped, crosses for a bracket with an
oscillating, indeterminate or failed end. The line joins, per curve, the lowest
transition into flipped (the onset of flipping, directly or after a band of oscillating or
indeterminate runs, whose crosses lie below it). A point without transition
gets a triangle at the end of the range: pointing down when it flips everywhere (the
boundary lies below), up when it never flips. For a map of A against T0 with panels in
R3, the paper's Table I cells are squares behind the curves, coloured by its % flipped
(config/paper_reference.yaml), so that map and table read together.
"""
import math

import matplotlib.pyplot as plt
import numpy as np
import yaml

from . import style
from ._common import PARAM_LABELS, TACK_KEYS, read_table

CURVE_COLORS = (style.BLUE_DARK, style.ORANGE, style.GREEN, style.MAGENTA, style.PURPLE,
                style.CYAN, style.GOLD, style.RED)
CURVE_STYLES = ("-", "--", ":", "-.")
FLIPPED = "flipped"
ONSET = "not_flipped->flipped"
RELEASE = "flipped->not_flipped"


def _axes_keys(fmap, df):
    """(x, panels, curve keys): from `plot`, else the fixed parameters with several values."""
    vary = fmap["vary"]
    multi = [k for k in TACK_KEYS if k != vary and k in df and df[k].nunique() > 1]
    plot = fmap.get("plot") or {}
    x = plot.get("x") or (multi[0] if multi else None)
    rest = [k for k in multi if k != x]
    panels = plot.get("panels") or (rest[0] if rest else None)
    curves = [k for k in rest if k != panels]
    return x, panels, curves


def _label(keys, values):
    return ", ".join(f"${PARAM_LABELS.get(k, k)} = {v:g}$" for k, v in zip(keys, values))


def _table1(reference, vary, x, panels):
    """{R3: [(T0, A, pct)]} of the paper's Table I, when the map is A against T0 per R3."""
    if not reference or (vary, x, panels) != ("A", "T0", "R3"):
        return {}
    with open(reference) as fh:
        pct = yaml.safe_load(fh)["table1"]["pct_flipped"]
    return {float(R3): [(float(T0), float(A), float(p)) for T0, row in by.items()
                        for A, p in row.items()] for R3, by in pct.items()}


def make(fmap, transitions_csv, trials_csv, reference, output):
    df = read_table(transitions_csv)
    trials = read_table(trials_csv)
    vary = fmap["vary"]
    lo, hi = fmap["range"]
    x, panels, curves = _axes_keys(fmap, df if len(df) else trials)
    panel_values = sorted(df[panels].unique()) if panels and len(df) else [None]
    cells = _table1(reference, vary, x, panels)
    fig, axes = plt.subplots(1, len(panel_values), figsize=(3.3 * len(panel_values) + 0.9, 3.0),
                             squeeze=False, sharey=True, layout="constrained")
    sc = None
    for ax, pv in zip(axes[0], panel_values):
        sub = df if pv is None else df[df[panels] == pv]
        if pv is not None and float(pv) in cells:
            tx, ty, tp = np.array(cells[float(pv)]).T
            sc = ax.scatter(tx, ty, c=tp, s=120, marker="s", cmap="RdYlBu_r", vmin=0, vmax=100,
                            alpha=0.55, edgecolors="none", zorder=1)
        groups = sub.groupby(curves, sort=True) if curves else [((), sub)]
        for j, (key, g) in enumerate(groups):
            key = key if isinstance(key, tuple) else (key,)
            color = CURVE_COLORS[j % len(CURVE_COLORS)]
            onset = []
            for xv, gp in g.groupby(x, sort=True) if x else [(0.0, g)]:
                for r in gp.itertuples():
                    if r.direction == "none":
                        flips = r.class_lo == "flipped"
                        ax.plot(xv, lo if flips else hi, "v" if flips else "^", color=color,
                                ms=5, zorder=3)
                        continue
                    mark, face = (("o", color) if r.direction == ONSET else
                                  ("s", "white") if r.direction == RELEASE else ("x", color))
                    ax.errorbar(xv, r.mid, yerr=[[r.mid - r.lo], [r.hi - r.mid]], fmt=mark,
                                color=color, mfc=face, ms=4, capsize=2, lw=0.8, zorder=3)
                first = gp[gp["class_hi"] == FLIPPED]
                if len(first):
                    onset.append((xv, float(first["mid"].min())))
            if onset:
                ox, oy = np.array(sorted(onset)).T
                ax.plot(ox, oy, CURVE_STYLES[j % len(CURVE_STYLES)], color=color, lw=1.0,
                        zorder=2, label=_label(curves, key) if curves else "onset of flipping")
        if x and len(sub) and sub[x].min() > 0 and sub[x].max() / sub[x].min() >= 10:
            ax.set_xscale("log")
        ax.set_xlabel(f"${PARAM_LABELS.get(x, x)}$" if x else "")
        if pv is not None:
            ax.set_title(_label([panels], [pv]))
        ax.set_ylim(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo))
        if not len(sub):
            style.placeholder(ax, "no transitions in the table")
    axes[0][0].set_ylabel(f"${PARAM_LABELS.get(vary, vary)}$" + (" (deg)" if vary == "A" else ""))
    handles, labels = [], []
    for ax in axes[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    k = dict(ls="none", color="0.3", ms=4)
    keys = [plt.Line2D([], [], marker="o", label="not flipped \u2192 flipped", **k),
            plt.Line2D([], [], marker="s", mfc="white", label="flipped \u2192 not flipped", **k),
            plt.Line2D([], [], marker="x", label="oscillating, ? or failed end", **k),
            plt.Line2D([], [], marker="v", label="flips over the whole range", **k),
            plt.Line2D([], [], marker="^", label="never flips in the range", **k)]
    axes[0][0].add_artist(axes[0][0].legend(handles=keys, loc="lower left", frameon=False,
                                            fontsize=5.5))
    if handles:
        axes[0][-1].legend(handles, labels, loc="upper right", frameon=False)
    if sc is not None:
        cb = fig.colorbar(sc, ax=list(axes[0]), fraction=0.04, pad=0.02)
        cb.set_label("paper Table I: % flipped")
    n_trials = len(trials)
    wide = int((~df["within_tol"].astype(bool)).sum()) if len(df) else 0
    fig.suptitle(f"flip boundary of map {fmap['name']}: {len(df)} rows, {n_trials} trials, "
                 f"t_f = {fmap['t_f']:g}" + (f", {wide} brackets wider than tol" if wide else ""),
                 fontsize=7)
    return style.save(fig, output)
