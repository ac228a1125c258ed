"""Time-step convergence of a marginal snap-through tack, set beside its physical sensitivity
(docs/convergence.md, "Marginal snap-through").

The case (R3 = 10, T0 = 1, A = 10 deg, R1 = 1, tack_time = 10, xi = 0, t_f = 50) flips at
t ~ 34 through a slow instability, so a small change in the forcing moves the flip time.
The script runs it at dt = 0.02 ... 0.0025 (the finest is the reference), at m = 65 and 97,
and, at the default dt, with T0 and A perturbed by 0.5 %, and prints per run: the flip time t_cross
(first downward zero of y_mid after t = 15, linearly interpolated), y_mid(t_f), and the
max over t of |y_mid - y_mid_ref| / max|y_mid_ref| before the flip (t < 30) and over the
whole history. Takes ~2 min on one core.

    python benchmarks/marginal_dt.py [--shedding segment]
"""
import argparse
import time
from dataclasses import replace

import numpy as np

from _machine import print_machine
from solver import diagnostics as dg
from solver.api import simulate_steady, simulate_tack
from solver.numerics import SHEDDING, Numerics

CASE = dict(R3=10.0, T0=1.0, A=10.0)
TACK = dict(R1=1.0, tack_time=10.0, xi=0.0)


def run(num, tf, **change):
    p = dict(CASE, **change)
    st = simulate_steady(p["R3"], p["T0"], p["A"], tf=40.0, numerics=num, progress=False)
    t0 = time.perf_counter()
    r = simulate_tack(st, tf=tf, numerics=num, progress=False, **TACK)
    return r.series["t"], dg.y_mid(r.series["y"]), time.perf_counter() - t0


def flip_time(t, ym, after=15.0):
    """t_cross: the first downward zero of y_mid after t = 15 (the snap-through)."""
    return dg.first_down_crossing(t, ym, after)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tf", type=float, default=50.0, help="tack final time (default 50)")
    p.add_argument("--shedding", choices=SHEDDING, default="point",
                   help="model of the newest shed vorticity (default %(default)s)")
    args = p.parse_args()
    print_machine()
    base = Numerics(shedding=args.shedding, fixed_step=True)
    runs = {f"dt = {dt:g}": run(replace(base, dt=dt), args.tf) for dt in (0.02, 0.01, 0.005, 0.0025)}
    for m in (65, 97):
        runs[f"m = {m}"] = run(replace(base, m=m), args.tf)
    runs["T0 + 0.5 %"] = run(base, args.tf, T0=CASE["T0"] * 1.005)
    runs["T0 - 0.5 %"] = run(base, args.tf, T0=CASE["T0"] * 0.995)
    runs["A + 0.5 %"] = run(base, args.tf, A=CASE["A"] * 1.005)
    tr, yr, _ = runs["dt = 0.0025"]
    scale = np.max(np.abs(yr))
    print(f"Marginal snap-through {CASE}, {TACK}, t_f = {args.tf:g}; reference: dt = 0.0025; "
          f"shedding = {base.shedding}; other knobs at their defaults (m = {base.m}, dt = {base.dt}, "
          + (f"delta0 = {base.delta0_ratio} dt)\n" if base.shedding == "point"
             else f"delta0 = {base.delta0:g})\n"))
    print("| run | wall s | t_cross | y_mid(t_f) | max diff t < 30 | max diff, whole history |")
    print("|---|---|---|---|---|---|")
    for name, (t, ym, wall) in runs.items():
        d = np.abs(np.interp(tr, t, ym) - yr) / scale
        print(f"| {name} | {wall:.1f} | {flip_time(t, ym):.3f} | {ym[-1]:.5f} "
              f"| {d[tr < 30].max():.2e} | {d.max():.2e} |", flush=True)


if __name__ == "__main__":
    main()
