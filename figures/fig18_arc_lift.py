"""Fig. 18 (appendix B): steady lift compared with the lift of the closest circular arc.

(a) R3 = 10, (b) R3 = 100: computed total lift versus T0 (green, light blue, dark blue
lines with dots for A = 5, 10, 20 deg) and the arc lift of eq. (B2), eq:liftBatchelor, at each
membrane's kappa_bar (yellow, orange, red lines with triangles). Below each: membranes (dark blue)
versus their closest arcs (red) at T0 = 10^-2, 10^-1, 10^0 (A = 10 deg), whose points are
circled above. In (a) the minor and major arcs of the same curvature at T0 = 1 are
sketched (the minor one is used).
"""
import matplotlib.pyplot as plt
import numpy as np

from solver.diagnostics import arc_lift

from . import _common, style

AS = (5, 10, 20)
SHOW_T0 = (0.01, 0.1, 1.0)
SHOW_A = 10


def _side(run):
    """+1 when the membrane bulges to the left of LE -> TE, -1 to the right."""
    x, y = run.x[-1], run.y[-1]
    cx, cy = x[-1] - x[0], y[-1] - y[0]
    cross = cx * (y - y[0]) - cy * (x - x[0])
    return 1.0 if np.nansum(cross) >= 0 else -1.0


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    fig = plt.figure(figsize=(10, 7))
    outer = fig.add_gridspec(2, 2, height_ratios=[2.2, 1], hspace=0.3, wspace=0.25)
    for col, R3 in enumerate((10, 100)):
        ax = fig.add_subplot(outer[0, col])
        shapes = {}
        for A in AS:
            rs = sorted([r for r in runs.get(f"R3_{R3}_A{A}", []) if r is not None and r.ok],
                        key=lambda r: r.param("T0"))
            if not rs:
                continue
            T0 = np.array([r.param("T0") for r in rs])
            L = np.array([r.value("lift") for r in rs])
            kap = np.array([r.value("kappa_bar") for r in rs])
            La = np.array([arc_lift(k, A) if np.isfinite(k) else np.nan for k in kap])
            ax.plot(T0, L, "-o", color=style.A_COLORS[A], label=f"membrane $A$={A}°")
            ax.plot(T0, La, "-^", color=style.A_COLORS_ALT[A], label=f"arc $A$={A}°")
            if A == SHOW_A:
                for T, l, la, r in zip(T0, L, La, rs):
                    if any(np.isclose(T, s) for s in SHOW_T0):
                        ax.plot(T, l, "o", mfc="none", mec=style.BLUE_DARK, ms=10)
                        ax.plot(T, la, "o", mfc="none", mec=style.RED, ms=10)
                        shapes.setdefault(T, r)
        ax.set_xscale("log")
        ax.set_xlim(0.007, 14)
        ax.set_xlabel("$T_0$")
        ax.set_ylabel("lift")
        ax.set_title(f"$R_3$ = {R3}")
        ax.legend(fontsize=6, ncol=2, loc="best")
        style.panel_label(ax, f"({'ab'[col]})")
        cell = outer[1, col].subgridspec(1, 4 if col == 0 else 3, wspace=0.05)
        for j, T in enumerate(SHOW_T0):
            axs = fig.add_subplot(cell[0, j])
            r = next((v for k, v in shapes.items() if np.isclose(k, T)), None)
            if r is None:
                style.placeholder(axs, f"$T_0$={T:g}: no run")
                continue
            k = r.value("kappa_bar")
            th = np.arctan2(r.y[-1][-1] - r.y[-1][0], r.x[-1][-1] - r.x[-1][0])
            axs.plot(r.x[-1], r.y[-1], color=style.BLUE_DARK)
            if np.isfinite(k):
                axs.plot(*_common.arc_shape(k, th, _side(r)), color=style.RED, lw=0.9)
            axs.set_aspect("equal", adjustable="datalim")
            axs.axis("off")
            axs.set_title(rf"$T_0$={T:g}, $\bar\kappa$={k:.3g}", fontsize=6)
            if col == 0 and np.isclose(T, 1.0) and np.isfinite(k) and k > 0:
                axa = fig.add_subplot(cell[0, 3])
                axa.plot(*_common.arc_shape(k, th, _side(r)), color=style.RED, label="minor")
                axa.plot(*_common.major_arc_shape(k, th, _side(r)), color=style.RED, ls=":",
                         label="major")
                axa.set_aspect("equal", adjustable="datalim")
                axa.axis("off")
                axa.legend(fontsize=5.5, loc="lower center")
                axa.set_title(r"arcs of the same $\bar\kappa$", fontsize=6)
    return style.save(fig, output)
