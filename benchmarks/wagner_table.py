"""Wagner impulsive start: L(t)/(2 pi sin A) against the exact Phi(t) of Theodorsen's function,
for several regularisations and time steps of the point-shedding model, then for segment
shedding against m and dt and at the adaptive default. Prints two markdown tables
(docs/validation.md).

    python benchmarks/wagner_table.py
"""
from dataclasses import replace

import numpy as np

from _machine import print_machine
from solver.api import WAGNER_PHI as WAGNER
from solver.api import simulate_impulsive_plate
from solver.numerics import Numerics


def phi(num, A_deg=2.0, t_end=20.0):
    t, p, _, _ = simulate_impulsive_plate(A_deg, t_end, num)
    return t, p


def main():
    print_machine()
    base = Numerics(save_dt=0.1, fixed_step=True, shedding="point")
    cases = [
        ("point, dt = 0.01", base),
        ("no taper (uniform delta = 0.2)", replace(base, taper=0.0, delta0_ratio=0.0)),
        ("delta0 = dt", replace(base, delta0_ratio=1.0)),
        ("delta0 = dt/5", replace(base, delta0_ratio=0.2)),
        ("dt = 0.02", replace(base, dt=0.02)),
        ("dt = 0.005", replace(base, dt=0.005)),
        ("delta = 0.1", replace(base, delta=0.1)),
        ("m = 97", replace(base, m=97)),
        ("m = 33", replace(base, m=33)),
        ("wake_eps = 0.025", replace(base, wake_eps=0.025)),
    ]
    table("case", cases)
    seg = Numerics(save_dt=0.1, fixed_step=True, shedding="segment")
    segment = [(f"m = {m}, dt = {dt:g}", replace(seg, m=m, dt=dt))
               for m, dt in ((49, 0.02), (49, 0.01), (49, 0.005), (49, 0.0025), (33, 0.01),
                             (65, 0.01), (97, 0.01), (129, 0.01))]
    segment.append(("adaptive (the default)", Numerics(save_dt=0.1)))
    print()
    table(f"shedding segment, delta0 = {seg.delta0:g}", segment)


def table(title, cases):
    ts = list(WAGNER)
    print(f"| {title} | " + " | ".join(f"err t={t:g}" for t in ts) + " |")
    print("|---|" + "---|" * len(ts))
    for name, num in cases:
        t, p = phi(num)
        errs = [np.interp(tt, t, p) / WAGNER[tt] - 1 for tt in ts]
        print(f"| {name} | " + " | ".join(f"{100 * e:+.2f}%" for e in errs) + " |", flush=True)


if __name__ == "__main__":
    main()
