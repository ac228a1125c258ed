"""Convergence study for the default resolution (docs/convergence.md).

Steady cases: y_defl and lift at m, 2m (the polished steady state does not depend on dt).
Short tack (t_f = 50): y_mid(t) and lift(t) at the default resolution and with each knob
refined once: 2m, dt/2, delta/2, wake_eps/2. Prints a markdown table of relative
differences against the default (max over t of |diff| / max |y_mid|).

    python benchmarks/convergence.py > docs/convergence_table.md
"""
import argparse
import time
from dataclasses import replace

import numpy as np

from _machine import print_machine
from solver import diagnostics as dg
from solver.api import simulate_steady, simulate_tack
from solver.numerics import Numerics

STEADY_CASES = [(10.0, 0.1, 5.0), (100.0, 1.0, 10.0), (10.0, 0.01, 20.0)]
# (R1, tack_time, xi), (R3, T0, A): a marginal snap-through (flips at t ~ 35-45) and a
# non-flipping case of group B
TACKS = [(dict(R1=1.0, tack_time=10.0, xi=0.0), (10.0, 1.0, 10.0)),
         (dict(R1=1.0, tack_time=10.0, xi=0.0), (10.0, 0.1, 5.0))]


def steady_row(R3, T0, A, num):
    r = simulate_steady(R3, T0, A, tf=40.0, numerics=num, progress=False)
    x, y = r.series["x"][-1], r.series["y"][-1]
    return dg.y_defl(x, y), r.series["lift"][-1], r.series["lift_noLES"][-1], r


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tf", type=float, default=50.0, help="tack final time (default 50)")
    args = p.parse_args()
    print_machine()
    base = Numerics(fixed_step=True, shedding="point")   # the dt study is of fixed steps
    print(f"Default resolution: m = {base.m}, dt = {base.dt}, delta = {base.delta}, "
          f"wake_eps = {base.wake_eps}, taper = {base.taper}, delta0 = {base.delta0_ratio} dt\n")
    print("## Steady states (direct solve after the ramp)\n")
    print("| R3 | T0 | A | m | y_defl | lift | lift_noLES | rel. diff y_defl | rel. diff lift |")
    print("|---|---|---|---|---|---|---|---|---|")
    for R3, T0, A in STEADY_CASES:
        ref = None
        for m in (base.m, 2 * base.m - 1):
            yd, L, L0, _ = steady_row(R3, T0, A, replace(base, m=m))
            if ref is None:
                ref = (yd, L)
                dy = dl = ""
            else:
                dy = f"{abs(yd / ref[0] - 1):.1e}"
                dl = f"{abs(L / ref[1] - 1):.1e}"
            print(f"| {R3:g} | {T0:g} | {A:g} | {m} | {yd:.6f} | {L:.6f} | {L0:.6f} | {dy} | {dl} |",
                  flush=True)
    for TACK, TACK_STEADY in TACKS:
        tack_table(base, TACK, TACK_STEADY, args.tf)


def tack_table(base, TACK, TACK_STEADY, tf):
    print(f"\n## Short tack (R1 = {TACK['R1']:g}, (R3, T0, A) = {TACK_STEADY}, "
          f"tack_time = {TACK['tack_time']:g}, xi = 0, t_f = {tf:g})\n")
    variants = [("default", base), ("2m", replace(base, m=2 * base.m - 1)),
                ("dt/2 (delta0 = dt/2 halves too)", replace(base, dt=base.dt / 2)),
                ("delta/2", replace(base, delta=base.delta / 2)),
                ("wake_eps/2", replace(base, wake_eps=base.wake_eps / 2)),
                ("dt*2", replace(base, dt=base.dt * 2))]
    runs = {}
    for name, num in variants:
        st = simulate_steady(*TACK_STEADY, tf=40.0, numerics=num, progress=False)
        t0 = time.perf_counter()
        r = simulate_tack(st, tf=tf, numerics=num, progress=False, **TACK)
        runs[name] = (r, time.perf_counter() - t0)
    r0 = runs["default"][0]
    t = r0.series["t"]
    ym0 = dg.y_mid(r0.series["y"])
    L0 = r0.series["lift"]
    print("| variant | status | wall s | max_t diff y_mid / max abs y_mid | max_t diff lift / max abs lift "
          "| y_mid(t_f) | rel. diff y_mid(t_f) | lift(t_f) | rel. diff lift(t_f) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, (r, wall) in runs.items():
        ym = np.interp(t, r.series["t"], dg.y_mid(r.series["y"]))
        L = np.interp(t, r.series["t"], r.series["lift"])
        dy = np.max(np.abs(ym - ym0)) / np.max(np.abs(ym0))
        dl = np.max(np.abs(L - L0)) / np.max(np.abs(L0))
        print(f"| {name} | {r.attrs['status']} | {wall:.1f} | {dy:.2e} | {dl:.2e} | {ym[-1]:.6f} "
              f"| {abs(ym[-1] / ym0[-1] - 1):.1e} | {L[-1]:.6f} | {abs(L[-1] / L0[-1] - 1):.1e} |",
              flush=True)


if __name__ == "__main__":
    main()
