"""Fig. 4: steady deflection y_defl versus T0 for A = 0, 1, 2, 5 deg (R1 = 0.1, R3 = 10).

y_defl (maximum distance from the chord line, solver.diagnostics) at the 11 values of T0
of the caption, dark blue (A = 0) to light green (A = 5 deg), log T0 axis, with the
linear-theory threshold T0* ~ 1.7 marked. Circled cases carry snapshots: five for A = 0
in a row above the axes, seven for A = 5 deg in a row below.
"""
import matplotlib.pyplot as plt
import numpy as np

from . import _common, _draw, style

PANELS = ("A0", "A1", "A2", "A5")
SNAP_T0 = {"A0": (0.01, 0.1, 1.0, 1.5, 1.7), "A5": (0.01, 0.1, 1.0, 1.5, 1.75, 3.0, 5.0)}
T0_STAR = 1.7275


def _points(runs):
    pts = [(r.param("T0"), r.value("y_defl"), r) for r in runs if r is not None and r.ok]
    pts.sort(key=lambda p: p[0])
    return pts


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    fig = plt.figure(figsize=(8, 5.6))
    gs = fig.add_gridspec(3, 7, height_ratios=[0.7, 3, 0.7], hspace=0.5, wspace=0.1)
    ax = fig.add_subplot(gs[1, :])
    for key, c in zip(PANELS, style.YDEFL_COLORS):
        pts = _points(runs.get(key, []))
        if not pts:
            continue
        T0, yd = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])
        ax.plot(T0, yd, "-o", color=c, label=f"$A$ = {key[1:]}°")
        for T, v, _ in pts:
            if key in SNAP_T0 and any(np.isclose(T, s) for s in SNAP_T0[key]):
                ax.plot(T, v, "o", mfc="none", mec=c, ms=9, mew=1.2)
    ax.axvline(T0_STAR, color="0.5", ls=":", lw=0.8)
    ax.text(T0_STAR, 1.0, r" $T_0^*\approx1.7$", transform=ax.get_xaxis_transform(),
            va="top", fontsize=7, color="0.4")
    ax.set_xscale("log")
    ax.set_xlim(0.007, 7)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("$T_0$")
    ax.set_ylabel(r"$y_{\mathrm{defl}}$")
    ax.legend(loc="upper right")
    for row, key in ((0, "A0"), (2, "A5")):
        pts = [p for p in _points(runs.get(key, []))
               if any(np.isclose(p[0], s) for s in SNAP_T0[key])]
        for j, (T, _, r) in enumerate(pts[:7]):
            axs = fig.add_subplot(gs[row, j])
            axs.plot(r.x[-1], r.y[-1], color=style.YDEFL_COLORS[PANELS.index(key)])
            axs.plot([r.x[-1][0], r.x[-1][-1]], [r.y[-1][0], r.y[-1][-1]], color="0.7",
                     lw=0.5, ls="--")
            axs.set_aspect("equal", adjustable="datalim")
            axs.axis("off")
            axs.set_title(f"$T_0$={T:g}", fontsize=6)
            _draw.status_note(axs, r)
    return style.save(fig, output)
