"""Fig. 10: effect of R3 and T0: snapshots in R3-T0 space.

Panels (a) A = 5, (b) 10, (c) 20 deg; in each a 2 x 2 grid with R3 = 10, 100 (columns)
and T0 = 1, 0.1 (rows); R1 = 0.01, tack_time 80, xi 0. Snapshots from t_i to
t_i + 1.5 tack_time in gray shades darkening with time, drawn in place; the dotted cyan
line is the shape at the final time t_f.
"""
import matplotlib.pyplot as plt

from . import _common, style

PANELS = "abc"


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    fig = plt.figure(figsize=(11, 4.6))
    outer = fig.add_gridspec(1, 3, wspace=0.15, left=0.06, right=0.98, top=0.86, bottom=0.08)
    for p, key in enumerate(PANELS):
        cell = outer[0, p].subgridspec(2, 2, hspace=0.1, wspace=0.05)
        row = _common.panel_runs(runs, key, 4)
        for k, run in enumerate(row):
            i, j = divmod(k, 2)
            ax = fig.add_subplot(cell[i, j])
            if run is None or not run.ok:
                style.placeholder(ax, "run not built" if run is None else "missing")
            else:
                ta, tb = run.tack_window()
                idx = sorted({run.index_at(v) for v in
                              [ta + f * 1.5 * (tb - ta) for f in (0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1)]})
                for c, kk in zip(style.shades(len(idx), "0.85", "0.0"), idx):
                    ax.plot(run.x[kk], run.y[kk], color=c, lw=0.8)
                ax.plot(run.x[-1], run.y[-1], color=style.CYAN, ls=":", lw=1.4)
                ax.set_aspect("equal", adjustable="datalim")
                ax.set_xticks([])
                ax.set_yticks([])
                style.flip_mark(ax, run.flip, size=9)
            if i == 0:
                ax.set_title(f"$R_3$ = {_common.fmt_num((10, 100)[j])}", fontsize=7)
            if j == 0:
                ax.set_ylabel(f"$T_0$ = {_common.fmt_num((1, 0.1)[i])}")
        fig.text(fig.axes[-4].get_position().x0, 0.93, f"({key}) $A$ = {(5, 10, 20)[p]}°",
                 fontweight="bold", fontsize=9)
    return style.save(fig, output)
