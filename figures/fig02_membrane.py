"""Fig. 2: schematic of the sail membrane, drawn around one computed steady shape.

The membrane (solid) at its last saved step, the chord of length 2L (dotted) between the
leading edge (-1, 0) and the trailing edge, the oncoming wind U (arrows), the angle
Theta(t) between the horizontal and the chord, one material point (x(alpha,t), y(alpha,t)),
and the free vortex-sheet wake (dashed): the saved wake elements when the file has them,
else a sketch leaving the trailing edge.
"""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Arc

from . import _common, _draw, style


def make(inputs, tables, output):
    run = _common.panel_runs(_common.load_panels(inputs), "shape", 1)[0]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    why = _draw.run_problem(run)
    if why:
        a = np.linspace(-1, 1, 33)
        th = -np.radians(10)
        z = (-1 + (a + 1) * np.exp(1j * th)) + 1j * np.exp(1j * th) * 0.25 * (1 - a * a)
        x, y = z.real, z.imag
        ax.text(0.5, 0.02, f"(no computed shape: {why.splitlines()[0]})", transform=ax.transAxes,
                ha="center", fontsize=6, color="0.4")
        wake = None
    else:
        x, y = run.x[-1], run.y[-1]
        wake = run.result.wake if run.result.wake.get("x") is not None else None
    ax.plot(x, y, color=style.BLUE, lw=2.2)
    ax.plot([x[0], x[-1]], [y[0], y[-1]], color="0.3", ls=":", lw=1)
    ax.plot([x[0], x[0] + 2.4], [y[0], y[0]], color="0.6", lw=0.6)
    th = np.degrees(np.arctan2(y[-1] - y[0], x[-1] - x[0]))
    ax.add_patch(Arc((x[0], y[0]), 2.0, 2.0, theta1=min(0, th), theta2=max(0, th), color="k",
                     lw=0.9))
    mid = np.radians(0.5 * th)
    ax.text(x[0] + 1.12 * np.cos(mid), y[0] + 1.12 * np.sin(mid), r"$\Theta(t)$", fontsize=9,
            va="center")
    if wake is not None and len(wake["x"]) > 1:
        wx, wy = np.asarray(wake["x"]), np.asarray(wake["y"])
        keep = wx < x[-1] + 4.0
        order = np.argsort(wx[keep])
        wx, wy = np.r_[x[-1], wx[keep][order]], np.r_[y[-1], wy[keep][order]]
    else:
        s = np.linspace(0, 3.5, 50)
        wx, wy = x[-1] + s, y[-1] + 0.12 * np.sin(2.2 * s) * s / 3.5
    ax.plot(wx, wy, "k--", lw=0.9)
    j = int(np.argmin(np.abs(wx - 0.5 * (wx.min() + wx.max()))))
    ax.text(wx[j], wy[j] + 0.2, "free vortex sheet", fontsize=7, ha="center")
    k = len(x) * 2 // 3
    ax.plot(x[k], y[k], "ko", ms=3)
    ax.annotate(r"$(x(\alpha,t),\,y(\alpha,t))$", (x[k], y[k]), (x[k] - 0.2, y[k] + 0.45),
                fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.5))
    for yy in np.linspace(-0.6, 0.6, 4):
        ax.annotate("", (-1.6, yy), (-2.4, yy), arrowprops=dict(arrowstyle="->", lw=0.9))
    ax.text(-2.3, 0.75, "$U$", fontsize=10)
    mx, my = 0.5 * (x[0] + x[-1]), 0.5 * (y[0] + y[-1])
    ax.text(mx, my - 0.3, "$2L$", fontsize=9, ha="center")
    ax.text(x[0] - 0.05, y[0] + 0.1, "LE", fontsize=7, ha="right")
    ax.text(x[-1] + 0.05, y[-1] + 0.08, "TE", fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlim(-2.6, 4.8)
    ax.axis("off")
    return style.save(fig, output)
