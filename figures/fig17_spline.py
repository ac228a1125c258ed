"""Fig. 17 (appendix A): construction of the tack profile (solver.kinematics only).

(a) spaps data points (t_hat_j, Theta_hat_j) (gray crosses) and the spline
Theta_hat_B (thin) with the blended Theta_hat (thick) for xi = -0.2, 0, 0.2;
(b), (c) zooms on the left and right end groups t_hat_L, t_hat_R, showing the
delta_B = 0.02 blend that makes Theta_hat exactly 0 and 1 at the ends;
(d) the overshoot variant with centre points at 1 + sigma + t_hat_C for sigma = 0.1, 0.3, 0.5
(xi = 0.2).
"""
import matplotlib.pyplot as plt
import numpy as np

from solver.kinematics import Tack, spline_targets

from . import style

COLORS = {-0.2: style.BLUE_DARK, 0.0: style.BLUE, 0.2: style.GREEN}


def _curves(ax, xi, sigma, th, color, ls="-"):
    k = Tack(10.0, 1.0, xi=xi, sigma=sigma, t_i=0.0)
    ax.plot(th, k.theta_hat_B(th), color=color, lw=0.6, ls=ls, alpha=0.8)
    ax.plot(th, k.theta_hat(th), color=color, lw=1.3, ls=ls,
            label=rf"$\xi$={xi:g}" + (rf", $\sigma$={sigma:g}" if sigma else ""))
    tx, ty = spline_targets(xi, sigma)[:2]
    ax.plot(tx, ty, "x", color="0.5", ms=3.5, mew=0.7)


def make(inputs, tables, output):
    fig, axs = plt.subplots(2, 2, figsize=(9, 6.5))
    th = np.linspace(-0.03, 1.03, 2121)
    for xi, c in COLORS.items():
        for ax in (axs[0, 0], axs[0, 1], axs[1, 0]):
            _curves(ax, xi, 0.0, th, c)
    axs[0, 1].set_xlim(-0.025, 0.06)
    axs[0, 1].set_ylim(-0.01, 0.1)
    axs[1, 0].set_xlim(0.94, 1.025)
    axs[1, 0].set_ylim(0.9, 1.01)
    for sg, ls in ((0.1, "-"), (0.3, "--"), (0.5, ":")):
        _curves(axs[1, 1], 0.2, sg, th, style.GREEN, ls)
    titles = [r"targets (x), spline $\hat\Theta_B$ (thin), blended $\hat\Theta$ (thick)", r"left end ($\hat t_L$)",
              r"right end ($\hat t_R$)", r"overshoot $\sigma$ ($\xi$ = 0.2)"]
    for ax, lab, ttl in zip(axs.ravel(), "abcd", titles):
        ax.set_xlabel(r"$\hat t$")
        ax.set_ylabel(r"$\hat\Theta$")
        ax.set_title(ttl)
        ax.legend(fontsize=6, loc="lower right" if lab != "c" else "lower left")
        style.panel_label(ax, f"({lab})")
    fig.tight_layout()
    return style.save(fig, output)
