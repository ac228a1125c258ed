"""Fig. 16: effect of chord shortening (slack sail), chord 2 vs C = 1.9.

Panels (a)-(d): (R1, T0) = (1, 0.1), (10, 0.1), (1, 0.01), (10, 0.01); R3 = 100,
A = 20 deg, tack_time 10, xi 0. Each panel: snapshots over [t_tack, t_tack + 4 tack_time]
arrayed downward, gray to black without shortening (left) and blue to purple with it
(right); (a1)-(d1): y(alpha,t) maps without (gray time axis) and with (purple time axis)
shortening. t_tack is where Theta(t) leaves -A (after the shortening for C < 2). Panel
C15 (C = 1.5, "never flips" in the text) is listed as flip classes in a box.
"""
import matplotlib.pyplot as plt

from . import _common, _draw, style

PANELS = "abcd"


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    rows = [_common.panel_runs(runs, k, 2) for k in PANELS]
    fig = plt.figure(figsize=(11, 9))
    outer = fig.add_gridspec(2, 2, hspace=0.3, wspace=0.2, right=0.9, top=0.95, bottom=0.1)
    vals = []
    for row in rows:
        for r in row:
            if r is not None and r.ok:
                ta, tb = r.tack_window()
                vals.append(r.y[r.window(0, tb + 8 * (tb - ta))])
    vlim = style.y_limits(vals)
    qm, map_axes = None, []
    for i, (key, row) in enumerate(zip(PANELS, rows)):
        cell = outer[i // 2, i % 2].subgridspec(2, 2, height_ratios=[1.6, 1], hspace=0.35,
                                                 wspace=0.15)
        for j, (run, (c0, c1)) in enumerate(zip(row, (("0.8", "0.0"), ("#9ecae1", "#54278f")))):
            ax = fig.add_subplot(cell[0, j])
            ta, tb = run.tack_window() if (run is not None and run.ok) else (5.0, 15.0)
            _draw.snapshot_stack(ax, run, ta, ta + 4 * (tb - ta), n=10, start=c0, end=c1)
            ax.set_title("C = 2" if j == 0 else "C = 1.9", fontsize=7)
            if j == 0:
                first = next((r for r in row if r is not None and r.ok), None)
                params = first.label(("R1", "T0", "R3")) if first is not None else ""
                style.panel_label(ax, f"({key})", x=0.0, y=1.1)
                ax.text(0.02, 1.1, params, transform=ax.transAxes, fontsize=6.5,
                        color="0.25", va="bottom")
            axm = fig.add_subplot(cell[1, j])
            q = _draw.ymap(axm, run, (0.0, tb + 8 * (tb - ta)), vlim, ylabel=(j == 0),
                           axis_color="0.5" if j == 0 else style.PURPLE)
            qm = qm or q
            map_axes.append(axm)
            if j == 0:
                style.panel_label(axm, f"({key}1)")
    _draw.add_colorbar(fig, qm, map_axes)
    c15 = _common.load_panels(inputs).get("C15", [])
    lines = [f"{r.label(('R1', 'T0'))}: {r.flip or r.status}" for r in c15 if r.ok]
    lines = lines or ["no C = 1.5 runs built"]
    fig.text(0.1, 0.02, "C = 1.5 (text: never flips): " + "; ".join(lines), fontsize=7,
             bbox=dict(boxstyle="round", fc="0.95", ec="0.6"))
    return style.save(fig, output)

