"""Fig. 5: steady shapes and pressure jumps for A = 5, 10, 20 deg and seven T0.

(a) R3 = 10, (b) R3 = 100: for each A (one column), the steady shapes at
T0 = 10^-2, 10^-1.5, ..., 10^1 stacked downward with increasing T0, in the A colours of
fig. 6. (c), (d): the corresponding [p](alpha) (last saved step) stacked the same way,
each with its own orange hash mark at [p] = 0 and purple hash mark at [p] = -5.4
(both at the right end, where the Kutta condition makes [p](1) = 0). The LE singularity
[p] ~ (1+alpha)^(-1/2) is drawn clipped at [p] = -6.5.
"""
import matplotlib.pyplot as plt
import numpy as np

from . import _common, _draw, style

AS = (5, 10, 20)
P_HASH = -5.4
N_T0 = 7  # T0 = 10^-2 ... 10^1: the [p] panels keep room for all of them
P_CLIP = -6.5  # [p] ~ (1+alpha)^(-1/2) at the LE: drawn clipped so the stacked curves do not overlap


def _sorted(runs):
    rs = [r for r in runs if r is not None and r.ok]
    return sorted(rs, key=lambda r: r.param("T0"))


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    fig = plt.figure(figsize=(11, 9))
    outer = fig.add_gridspec(2, 2, hspace=0.16, wspace=0.12, top=0.93, bottom=0.03,
                             left=0.04, right=0.98)
    for b, (R3, what) in enumerate([(10, "shape"), (100, "shape"), (10, "p"), (100, "p")]):
        cell = outer[b // 2, b % 2].subgridspec(1, 3, wspace=0.05)
        for j, A in enumerate(AS):
            ax = fig.add_subplot(cell[0, j])
            rs = _sorted(runs.get(f"R3_{R3}_A{A}", []))
            if not rs:
                style.placeholder(ax, "no runs")
                continue
            col = style.A_COLORS[A]
            if what == "shape":
                ext = max(np.ptp(r.y[-1]) for r in rs)
                step = 1.2 * max(ext, 0.1)
                for k, r in enumerate(rs):
                    ax.plot(r.x[-1], r.y[-1] - k * step, color=col, lw=1.0)
                    ax.text(-1.1, r.y[-1][0] - k * step, _common.fmt_num(r.param("T0")),
                            ha="right", va="center", fontsize=5.5, color="0.3")
                ax.set_aspect("equal", adjustable="datalim")
            else:
                step = 7.0
                for k, r in enumerate(rs):
                    off = -k * step
                    ax.plot(r.alpha, np.clip(r.p[-1], P_CLIP, None) + off, color=col, lw=1.0)
                    for v, c in ((0.0, style.ORANGE), (P_HASH, style.PURPLE)):
                        ax.plot([1.02, 1.1], [v + off, v + off], color=c, lw=1.5,
                                clip_on=False)
                ax.set_xlim(-1.05, 1.12)
                ax.set_ylim(-(N_T0 - 1) * step + P_CLIP - 0.5, 1.0)
            ax.axis("off")
            ax.set_title(f"$A$ = {A}°", fontsize=7, color=col)
            if any(r.failed for r in rs):
                _draw.status_note(ax, next(r for r in rs if r.failed))
        lab = "abcd"[b]
        fig.text(outer[b // 2, b % 2].get_position(fig).x0, outer[b // 2, b % 2].get_position(fig).y1 + 0.03,
                 f"({lab}) " + ("shapes" if what == "shape" else "[p]") + f", $R_3$ = {R3}",
                 fontweight="bold", fontsize=9)
    return style.save(fig, output)
