"""Fig. 6: lift of the steady membranes and of the closest circular arcs.

(a) R3 = 10, (b) R3 = 100: lift versus T0 with leading-edge suction (solid lines with dots:
green, light blue, dark blue for A = 5, 10, 20 deg) and without it (dashed lines with
squares: yellow, orange, red); superposed in grayscale, the final lifts of the tack runs
that did not flip (DNF, runs.csv: flip == 'not_flipped', usable runs only), circles with
suction and squares without, gray for A = 5 deg, black for 10 deg, dark gray for 20 deg.
(c) R3 = 10, (d) R3 = 100: lift (with suction) versus the curvature kappa_bar of the
closest circular arc (dots), the exact arc lift of eq. (B2), eq:liftBatchelor (dashed, up to
kappa_bar = 1) and its linearisation pi (kappa_bar + 2A) of eq. (14), eq:linearLiftBatchelor
(solid), per A.
"""
import matplotlib.pyplot as plt
import numpy as np

from solver.diagnostics import T_MIN_USABLE, arc_lift, linear_arc_lift

from . import _common, style

AS = (5, 10, 20)
DNF_GRAY = {5: "0.6", 10: "0.0", 20: "0.35"}


def _steady_points(runs):
    rs = sorted([r for r in runs if r is not None and r.ok], key=lambda r: r.param("T0"))
    return (np.array([r.param("T0") for r in rs]), np.array([r.value("lift") for r in rs]),
            np.array([r.value("lift_noLES") for r in rs]),
            np.array([r.value("kappa_bar") for r in rs]))


def _dnf(df, R3):
    if df.empty or "flip" not in df.columns:
        return df.iloc[0:0]
    sel = (df["flip"] == "not_flipped") & np.isclose(_common.column(df, "R3"), R3)
    if "t_reached" in df.columns:
        sel &= _common.column(df, "t_reached") >= T_MIN_USABLE
    if "sweep" in df.columns:
        sel &= df["sweep"].astype(str).str.lower().isin(["true", "1"])
    return df[sel]


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    df = _common.read_table((tables or {}).get("runs"))
    fig, axs = plt.subplots(2, 2, figsize=(9, 7.5))
    kk = np.linspace(1e-4, 1.0, 300)
    for col, R3 in enumerate((10, 100)):
        ax, axk = axs[0, col], axs[1, col]
        for A in AS:
            T0, L, L0, kap = _steady_points(runs.get(f"R3_{R3}_A{A}", []))
            if T0.size:
                ax.plot(T0, L, "-o", color=style.A_COLORS[A], label=f"$A$={A}°")
                ax.plot(T0, L0, "--s", color=style.A_COLORS_ALT[A], mfc="none",
                        label=f"$A$={A}°, no LES")
                axk.plot(kap, L, "o", color=style.A_COLORS[A], label=f"$A$={A}°")
            axk.plot(kk, arc_lift(kk, A), "--", color=style.A_COLORS[A], lw=0.9)
            axk.plot(kk, linear_arc_lift(kk, A), "-", color=style.A_COLORS[A], lw=0.9)
        d = _dnf(df, R3)
        for A in AS:
            dA = d[np.isclose(_common.column(d, "A"), A)]
            if len(dA):
                ax.plot(_common.column(dA, "T0"), _common.column(dA, "lift"), "o", mfc="none",
                        mec=DNF_GRAY[A], ms=5, label=f"DNF $A$={A}°")
                ax.plot(_common.column(dA, "T0"), _common.column(dA, "lift_noLES"), "s",
                        mfc="none", mec=DNF_GRAY[A], ms=4)
        ax.set_xscale("log")
        ax.set_xlim(0.007, 14)
        ax.set_xlabel("$T_0$")
        ax.set_ylabel("lift")
        ax.set_title(f"$R_3$ = {R3}")
        ax.legend(fontsize=5.5, ncol=2, loc="best")
        axk.set_xlabel(r"$\bar\kappa$")
        axk.set_ylabel("lift")
        axk.set_xlim(0, 1.02)
        axk.set_title(f"$R_3$ = {R3}: dashed eq. (B2), solid eq. (14) $\\pi(\\bar\\kappa+2A)$", fontsize=7)
        axk.legend(fontsize=6)
    for ax, lab in zip(axs.ravel(), "abcd"):
        style.panel_label(ax, f"({lab})")
    fig.tight_layout()
    return style.save(fig, output)
