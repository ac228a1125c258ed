"""Fig. 9: effect of R1.

Rows (a)-(d): {R3, T0, A, xi} of the caption; columns R1 = 1, 10, 100 (tack_time 10).
Each column: a y(alpha,t) colour map (t in [2, 70] in columns 1-2, [2, 250] in column 3),
hash marks at the tack, check / ? / x, and beside it the snapshot at t_f (black) with
-y(alpha, t0) (red dashed).
"""
import matplotlib.pyplot as plt

from . import _common, _draw, style

T_RANGES = ((2.0, 70.0), (2.0, 70.0), (2.0, 250.0))
PANELS = "abcd"


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    rows = [_common.panel_runs(runs, k, 3) for k in PANELS]
    fig = plt.figure(figsize=(11, 8.5))
    gs = fig.add_gridspec(4, 6, right=0.88, width_ratios=[3, 0.9, 3, 0.9, 4.2, 0.9], hspace=0.55,
                          wspace=0.25)
    vlim = _draw.y_window_limits([r for row in rows for r in row], (2.0, 250.0))
    qm, all_axes = None, []
    for i, (key, row) in enumerate(zip(PANELS, rows)):
        axes, q = _draw.maps_row(fig, [gs[i, 2 * j] for j in range(3)], row, T_RANGES, vlim,
                                 label=f"({key})")
        qm = qm or q
        all_axes += axes
        for j, run in enumerate(row):
            axs = fig.add_subplot(gs[i, 2 * j + 1])
            _draw.final_vs_mirror(axs, run)
            all_axes.append(axs)
            if i == 0:
                axes[j].set_title(f"$R_1$ = {_common.fmt_num((1, 10, 100)[j])}", pad=14)
        first = next((r for r in row if r is not None and r.ok), None)
        _draw.row_title(axes[0], first, ("R3", "T0", "A", "xi"))
    _draw.add_colorbar(fig, qm, all_axes)
    return style.save(fig, output)
