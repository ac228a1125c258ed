"""Fig. 8: ranking of y_dist over the sweep, groups A-J and their representatives.

Top left: y_dist (log axis) of every usable sweep run of runs.csv (t_reached >= 150) in
descending order, coloured by group; each letter is joined to its representative's
(rank, y_dist) by vertical and horizontal hash marks. A circle marks a run the paper could
not compute by the paper-comparable rule (`solver.tables.groups.as_paper_could`: its
membrane is compressed before t = 150).

Groups follow the rule of `solver.tables.groups` (flip class and y_dist for E, I, J; the
(R3, A, T0) families of the paper's text for A-D, F-H). Each letter's representative is
the run listed under that letter in config/figures.yaml (fixed so that the workflow
knows which result files to read): a member of the letter's family with R1 = 0.01,
tack_time 80, xi 0 for A-D, F-H, and the caption/text runs with R1 = 100 for E (fig. 9a,
column 3) and I (fig. 7c), fig. 7e for J. Its place in the ranking is found by its
parameters in runs.csv, or from its own y_dist when runs.csv lacks it.

Top right, A-J: shape at t_i (green), at t_f (black) and the mirror image of the initial
shape (red dashed); E and I (still oscillating) show four late snapshots instead of one.
Bottom, for A-D and F-H: snapshots arrayed downward over [t_i, t_i + 2 tack_time], gray to
black; [p](alpha) at t_i (blue) and t_f (magenta) with solid hash marks at [p] = 2, -4 and
dashed at 0; theta(alpha, t_f) (purple) with its interior extremum (orange dot), solid
hash marks at +-50 deg and dashed at 0.
"""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib import transforms

from solver.tables import groups as _groups

from . import _common, _draw, style

BOTTOM = "ABCDFGH"
OSCILLATING = "EI"
GROUP_COLORS = dict(zip(_groups.LETTERS, plt.get_cmap("tab10")(np.arange(10))))


def _rank_position(df_sorted, yd_sorted, run):
    """(rank, y_dist) of a representative run inside the sorted ranking."""
    if run is None or not run.ok:
        return None
    if len(df_sorted):
        sel = np.ones(len(df_sorted), dtype=bool)
        for k in _groups.SWEEP_KEYS:
            v = run.param(k)
            if np.isfinite(v):
                sel &= np.isclose(_common.column(df_sorted, k), v)
        hit = np.nonzero(sel)[0]
        if hit.size:
            return hit[0] + 1, yd_sorted[hit[0]]
    v = run.value("y_dist")
    if not np.isfinite(v) or v <= 0:
        return None
    return int(np.searchsorted(-yd_sorted, -v)) + 1, v


def _ranking(ax, df, reps):
    use = _groups.usable_sweep(df)
    yd = _common.column(use, "y_dist")
    ok = np.isfinite(yd) & (yd > 0)
    use, yd = use[ok], yd[ok]
    order = np.argsort(-yd, kind="stable")
    use, yd = use.iloc[order], yd[order]
    groups = _groups.assign(use).to_numpy()
    ranks = np.arange(1, len(yd) + 1)
    for L in _groups.LETTERS:
        m = groups == L
        if m.any():
            ax.plot(ranks[m], yd[m], ".", ms=3, color=GROUP_COLORS[L], label=L)
    out = _groups.compressed_at(use) < _groups.T_MIN if len(use) else np.zeros(0, bool)
    if out.any():
        ax.plot(ranks[out], yd[out], "o", ms=4.5, mfc="none", mec="k", mew=0.5,
                label="compressed\nbefore t = 150")
    ax.set_yscale("log")
    ax.set_xlabel("rank")
    ax.set_ylabel(r"$y_{\mathrm{dist}}$")
    ax.set_title(f"{len(yd)} usable sweep runs ($t_{{reached}}\\geq${_groups.T_MIN:g}); "
                 f"circled: {int(out.sum())} the paper could not compute (paper-comparable "
                 f"view: {len(yd) - int(out.sum())})", fontsize=7)
    if not len(yd):
        ax.text(0.5, 0.5, "runs.csv has no usable sweep runs", transform=ax.transAxes,
                ha="center", fontsize=7, color="0.4")
    xmax = len(yd)
    for L, run in reps.items():
        pos = _rank_position(use, yd, run)
        if pos is None:
            continue
        x, y = pos
        ax.plot([x, x], [y, ax.get_ylim()[0]], color="0.3", lw=0.5, ls=":")
        ax.plot([0, x], [y, y], color="0.3", lw=0.5, ls=":")
        xmax = max(xmax, x)
        ax.text(x, y, f" {L}", fontsize=8, fontweight="bold", color=GROUP_COLORS[L],
                va="bottom")
    ax.set_xlim(0, xmax + 1)
    if len(yd):
        ax.legend(fontsize=5.5, ncol=5, loc="lower left", markerscale=2)


def _shape_panel(ax, run, letter):
    why = _draw.run_problem(run)
    if why:
        style.placeholder(ax, why)
        ax.set_title(letter, fontweight="bold")
        return
    ti = run.tack_window()[0]
    k0 = run.index_at(ti)
    ax.plot(run.x[k0], run.y[k0], color=style.SHAPE_INITIAL, lw=1)
    ax.plot(run.x[0], -run.y[0], color=style.SHAPE_MIRROR, ls="--", lw=1)
    if letter in OSCILLATING:
        idx = [run.index_at(run.t_end - f * 0.2 * (run.t_end - ti)) for f in (3, 2, 1, 0)]
        for c, k in zip(style.shades(4, "0.7", "0.0"), idx):
            ax.plot(run.x[k], run.y[k], color=c, lw=0.9)
    else:
        ax.plot(run.x[-1], run.y[-1], color=style.SHAPE_FINAL, lw=1)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(letter, fontweight="bold")
    _draw.status_note(ax, run)


def _hline_marks(ax, values, styles):
    tr = transforms.blended_transform_factory(ax.transAxes, ax.transData)
    for v, ls in zip(values, styles):
        for x0, x1 in ((0.0, 0.08), (0.92, 1.0)):
            ax.plot([x0, x1], [v, v], color="k", lw=1, ls=ls, transform=tr, clip_on=False)


def _pressure(ax, run):
    why = _draw.run_problem(run)
    if why:
        style.placeholder(ax, why)
        return
    k0 = run.index_at(run.tack_window()[0])
    ax.plot(run.alpha, np.clip(run.p[k0], -8, 4), color=style.P_INITIAL, lw=0.9)
    ax.plot(run.alpha, np.clip(run.p[-1], -8, 4), color=style.P_FINAL, lw=0.9)
    _hline_marks(ax, (2, -4, 0), ("-", "-", "--"))
    ax.set_ylim(-8, 4)
    ax.axis("off")


def _theta(ax, run):
    why = _draw.run_problem(run)
    if why:
        style.placeholder(ax, why)
        return
    th = np.degrees(run.tangent_angle(-1))
    ax.plot(run.alpha, th, color=style.THETA_LINE, lw=0.9)
    a_star, th_star = run.tangent_extremum(-1)
    if np.isfinite(a_star):
        ax.plot(a_star, np.degrees(th_star), "o", color=style.THETA_DOT, ms=4)
    _hline_marks(ax, (50, -50, 0), ("-", "-", "--"))
    ax.set_ylim(-90, 90)
    ax.axis("off")


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    reps = {L: _common.panel_runs(runs, L, 1)[0] for L in _groups.LETTERS}
    df = _common.read_table((tables or {}).get("runs"))
    fig = plt.figure(figsize=(13, 10))
    outer = fig.add_gridspec(2, 1, height_ratios=[1, 1.5], hspace=0.12, top=0.95,
                             bottom=0.03, left=0.06, right=0.98)
    top = outer[0].subgridspec(1, 2, width_ratios=[1, 1.6], wspace=0.15)
    _ranking(fig.add_subplot(top[0, 0]), df, reps)
    shapes = top[0, 1].subgridspec(2, 5, hspace=0.3, wspace=0.1)
    for i, L in enumerate(_groups.LETTERS):
        _shape_panel(fig.add_subplot(shapes[i // 5, i % 5]), reps[L], L)
    bottom = outer[1].subgridspec(3, len(BOTTOM), height_ratios=[3, 1, 1], hspace=0.08,
                                  wspace=0.1)
    for j, L in enumerate(BOTTOM):
        run = reps[L]
        ax = fig.add_subplot(bottom[0, j])
        if run is not None and run.ok:
            ta, tb = run.tack_window()
            _draw.snapshot_stack(ax, run, ta, tb + (tb - ta), n=10)
        else:
            _draw.snapshot_stack(ax, run, 0, 0)
        ax.set_title(L, fontweight="bold")
        _pressure(fig.add_subplot(bottom[1, j]), run)
        _theta(fig.add_subplot(bottom[2, j]), run)
    return style.save(fig, output)
