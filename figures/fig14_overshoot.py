"""Fig. 14: effect of the overshoot sigma at T0 = 10^-2.

Rows (a)-(d): R1 = 0.01, 0.1, 1, 10; columns sigma = 0, 0.2, 0.4, 0.6 (R3 = 100, A = 5 deg,
tack_time 10, xi 0). y(alpha,t) maps over t in [2, 70]. Bottom: six snapshot sequences,
numbered as on the maps: 1 (R1, sigma) = (0.1, 0), 2 (0.1, 0.2) (the caption's "1.2" is
the height 1 + sigma of the centre spline points), 3-6 R1 = 0.01, 0.1, 1, 10 with sigma = 0.4.
"""
import matplotlib.pyplot as plt

from . import _common, _draw, style

T_RANGE = (2.0, 70.0)
PANELS = "abcd"
SIGMAS = (0, 0.2, 0.4, 0.6)
R1S = (0.01, 0.1, 1, 10)
# number -> (row, column) of the map it belongs to
NUMBERED = {1: (1, 0), 2: (1, 1), 3: (0, 2), 4: (1, 2), 5: (2, 2), 6: (3, 2)}


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    rows = [_common.panel_runs(runs, k, 4) for k in PANELS]
    fig = plt.figure(figsize=(10, 11))
    outer = fig.add_gridspec(2, 1, height_ratios=[4, 1.9], hspace=0.15, right=0.9,
                             top=0.95, bottom=0.03)
    top = outer[0].subgridspec(4, 4, hspace=0.45, wspace=0.12)
    vlim = _draw.y_window_limits([r for row in rows for r in row], T_RANGE)
    qm, all_axes = None, []
    for i, (key, row) in enumerate(zip(PANELS, rows)):
        nums = {c: str(n) for n, (r, c) in NUMBERED.items() if r == i}
        axes, q = _draw.maps_row(fig, [top[i, j] for j in range(4)], row, [T_RANGE] * 4,
                                 vlim, label=f"({key})", numbers=nums)
        qm = qm or q
        all_axes += axes
        axes[0].text(-0.35, 0.5, f"$R_1$ = {_common.fmt_num(R1S[i])}", rotation=90,
                     transform=axes[0].transAxes, va="center", ha="center")
        if i == 0:
            for ax, s in zip(axes, SIGMAS):
                ax.set_title(rf"$\sigma$ = {s:g}")
    _draw.add_colorbar(fig, qm, all_axes)
    bottom = outer[1].subgridspec(1, 6, wspace=0.1)
    for n, (r, c) in NUMBERED.items():
        ax = fig.add_subplot(bottom[0, n - 1])
        run = rows[r][c]
        t0 = run.tack_window()[0] if (run is not None and run.ok) else 5.0
        _draw.snapshot_stack(ax, run, t0, T_RANGE[1], n=12)
        ax.text(0.02, 1.0, f"{n}. ({_common.fmt_num(R1S[r])}, {SIGMAS[c]:g})",
                transform=ax.transAxes, fontsize=7, va="bottom")
    return style.save(fig, output)
