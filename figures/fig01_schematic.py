"""Fig. 1: tacking schematic (left) and force diagram (right), drawn (no runs).

Left: a zig-zag of three tacks from the start (orange circle) to the destination upwind
(red star), wind from the top; on each leg a boat with its sail membrane (blue solid)
and chord (blue dashed), the angle phi between the heading and the wind, and the sail
angle A (-A before a tack, +A after). Right: the force diagram (after Kimball, fig. 3.4):
boat velocity V, apparent wind, lift and drag of the wind and of the water, and
F_wind = -F_water at constant speed.
"""
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Arc, FancyArrowPatch, Polygon

from . import style


def _arrow(ax, p0, p1, color="k", lw=1.2, **kw):
    ax.add_patch(FancyArrowPatch(p0, p1, arrowstyle="-|>", mutation_scale=10, color=color,
                                 lw=lw, **kw))


def _boat(ax, c, heading, sail_angle, scale=0.35):
    """Hull (gray) pointing along `heading` (rad from +x) with a cambered sail at sail_angle."""
    u = np.array([np.cos(heading), np.sin(heading)])
    n = np.array([-u[1], u[0]])
    hull = [c + scale * (1.0 * u), c + scale * (-0.8 * u + 0.3 * n),
            c + scale * (-0.8 * u - 0.3 * n)]
    ax.add_patch(Polygon(hull, closed=True, fc="0.85", ec="0.4", lw=0.6))
    a = np.linspace(-1, 1, 30)
    z = (a + 1j * 0.25 * np.sign(sail_angle) * (1 - a * a)) * np.exp(1j * (sail_angle - np.pi / 2))
    z = z * 0.35 * scale + complex(*(c + 0.35 * scale * u))
    ax.plot(z.real, z.imag, color=style.BLUE, lw=1.2)
    ax.plot([z.real[0], z.real[-1]], [z.imag[0], z.imag[-1]], color=style.BLUE, ls="--", lw=0.7)


def make(inputs, tables, output):
    fig, (ax, axf) = plt.subplots(1, 2, figsize=(10, 5), gridspec_kw=dict(width_ratios=[1, 1]))
    phi = np.radians(40)
    pts = [np.array([0.0, 0.0])]
    for k in range(4):
        s = 1 if k % 2 == 0 else -1
        pts.append(pts[-1] + 1.6 * np.array([s * np.sin(phi), np.cos(phi)]))
    pts = np.array(pts)
    pts[-1, 0] = 0.0
    ax.plot(pts[:, 0], pts[:, 1], color="0.4", lw=1, ls="-")
    ax.plot(*pts[0], "o", color=style.ORANGE, ms=10)
    ax.plot(*pts[-1], "*", color=style.RED, ms=16)
    for k in range(len(pts) - 1):
        mid = 0.5 * (pts[k] + pts[k + 1])
        d = pts[k + 1] - pts[k]
        _boat(ax, mid, np.arctan2(d[1], d[0]), np.radians(25) * (1 if k % 2 else -1))
    ax.add_patch(Arc(pts[0], 1.2, 1.2, theta1=90 - np.degrees(phi), theta2=90, lw=0.8))
    ax.plot([0, 0], [0, 0.9], color="0.5", lw=0.6, ls=":")
    ax.text(0.12, 0.65, r"$\phi$", fontsize=10)
    for x in (-1.6, -1.0, 1.0, 1.6):
        _arrow(ax, (x, 5.6), (x, 4.8), color="0.3")
    ax.text(-1.75, 5.75, "wind", fontsize=8)
    ax.text(0.9, 0.9, r"sail chord at $-A$ / $A$", fontsize=7, color=style.BLUE)
    ax.set_xlim(-2.2, 2.2)
    ax.set_ylim(-0.4, 6.0)
    ax.set_aspect("equal")
    ax.axis("off")
    style.panel_label(ax, "tacking", x=0.05, y=0.98)
    o = np.array([0.0, 0.0])
    heading = np.radians(50)
    V = 1.4 * np.array([np.cos(heading), np.sin(heading)])
    Aw = np.array([-0.6, -1.4])
    Lw = 1.8 * np.array([-Aw[1], Aw[0]]) / np.linalg.norm(Aw)  # lift: normal to the apparent wind
    Dw = 0.4 * Aw / np.linalg.norm(Aw)
    Fw = Lw + Dw
    Fwat = -Fw
    Vhat = V / np.linalg.norm(V)
    Dwat = (Fwat @ Vhat) * Vhat  # water drag: the part of F_water opposite to V
    Lwat = Fwat - Dwat
    _boat(axf, o, heading, np.radians(-20), scale=0.9)
    for vec, col, lab, off in ((V, "k", "$V$", (0.05, 0.05)),
                               (Aw, "0.5", "apparent wind", (0.05, -0.1)),
                               (Lw, style.BLUE, "lift (wind)", (0.05, 0.05)),
                               (Dw, style.BLUE_LIGHT, "drag (wind)", (0.1, -0.05)),
                               (Fw, style.BLUE_DARK, r"$\mathrm{F}_{\mathrm{wind}}$", (0.05, 0.05)),
                               (Fwat, style.GREEN, r"$\mathrm{F}_{\mathrm{water}}$", (0.05, -0.1)),
                               (Lwat, style.GREEN_LIGHT, "lift (water)", (0.05, -0.1)),
                               (Dwat, "#74c476", "drag (water)", (-0.75, -0.2))):
        _arrow(axf, o, o + vec, color=col)
        axf.text(*(o + vec + np.array(off)), lab, fontsize=7, color=col)
    axf.plot([Lw[0], Fw[0]], [Lw[1], Fw[1]], color="0.6", ls=":", lw=0.6)
    axf.set_xlim(-2.2, 2.2)
    axf.set_ylim(-2.2, 2.2)
    axf.set_aspect("equal")
    axf.axis("off")
    axf.text(-2.1, -2.1, r"constant $V$: $\mathrm{F}_{\mathrm{wind}} = -\mathrm{F}_{\mathrm{water}}$",
             fontsize=7)
    style.panel_label(axf, "forces", x=0.12, y=0.98)
    return style.save(fig, output)
