"""Fig. 3: angle-of-attack profiles of the tack (solver.kinematics only, no runs).

(a) Theta(t) for xi = -0.2 (dark blue), 0 (blue), 0.2 (green); (b) Theta(t) with overshoot
sigma = 0.1 (solid), 0.3 (dashed), 0.5 (dotted) for xi = -0.2 (dark blue) and 0.2
(green); (c), (d) the normalised splines Theta_hat(t_hat) behind (a) and (b) with the
spline target points as gray plusses. Drawn for A = 10 deg, tack_time 10, t_i 5.
"""
import matplotlib.pyplot as plt
import numpy as np

from solver.kinematics import Tack, spline_targets

from . import style

A, DT, TI = 10.0, 10.0, 5.0
XI_COLORS = {-0.2: style.BLUE_DARK, 0.0: style.BLUE, 0.2: style.GREEN}
SIGMA_STYLES = {0.1: "-", 0.3: "--", 0.5: ":"}


def _targets(ax, xi, sigma=0.0):
    tx, ty = spline_targets(xi, sigma)[:2]
    ax.plot(tx, ty, "+", color="0.5", ms=5, mew=0.8, zorder=1)


def make(inputs, tables, output):
    fig, axs = plt.subplots(2, 2, figsize=(9, 6.5))
    t = np.linspace(0.0, TI + DT + 5.0, 1201)
    th = np.linspace(-0.05, 1.05, 1101)
    for xi, c in XI_COLORS.items():
        k = Tack(A, DT, xi=xi, t_i=TI)
        axs[0, 0].plot(t, np.degrees(k.theta(t)), color=c, label=rf"$\xi$ = {xi:g}")
        axs[1, 0].plot(th, k.theta_hat(th), color=c)
        _targets(axs[1, 0], xi)
    for xi in (-0.2, 0.2):
        for sg, ls in SIGMA_STYLES.items():
            k = Tack(A, DT, xi=xi, sigma=sg, t_i=TI)
            axs[0, 1].plot(t, np.degrees(k.theta(t)), color=XI_COLORS[xi], ls=ls,
                           label=rf"$\xi$ = {xi:g}, $\sigma$ = {sg:g}")
            axs[1, 1].plot(th, k.theta_hat(th), color=XI_COLORS[xi], ls=ls)
            _targets(axs[1, 1], xi, sg)
    for ax in axs[0]:
        ax.axhline(A, color="0.6", lw=0.5, ls="--")
        ax.axhline(-A, color="0.6", lw=0.5, ls="--")
        for tt in (TI, TI + DT):
            ax.axvline(tt, color="0.6", lw=0.5, ls=":")
        ax.set_xlabel("$t$")
        ax.set_ylabel(r"$\Theta(t)$ (deg)")
        ax.legend(loc="upper left", fontsize=6)
    for ax in axs[1]:
        ax.set_xlabel(r"$\hat t$")
        ax.set_ylabel(r"$\hat\Theta(\hat t)$")
    for ax, lab in zip(axs.ravel(), "abcd"):
        style.panel_label(ax, f"({lab})")
    fig.tight_layout()
    return style.save(fig, output)
