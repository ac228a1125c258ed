"""Wall time per tack, adaptive default against fixed steps, on a fixed sample of 24 tacks.

Sample: the 18 (R3, T0, A) cells of Table I at R1 = 1, tack_time = 10, xi = 0, and the 6 runs
R1 = 100, tack_time = 80, xi = 0.2, T0 = 0.1, A in {5, 10, 20}, R3 in {10, 100}. Every tack runs
to t_f = 500 on one core, from the same steady shape, with the default numerics (`adaptive`;
with --rtols, once per tolerance), with dense output off (`landing`: the steps land on every
save time, dt_max = save_dt) and with fixed steps (`fixed`: dt = 0.01, point shedding). Prints
one row per run, then the median and mean wall time of each mode; with --write, puts the
table into docs/performance.md.

    python benchmarks/sample_speed.py [--tf 500] [--modes adaptive landing fixed]
        [--rtols 3e-5 1e-4] [--write] [--json FILE]
"""
import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402

from solver.api import simulate_steady, simulate_tack  # noqa: E402
from solver.diagnostics import summarize  # noqa: E402
from solver.numerics import Numerics  # noqa: E402
from work_precision import landing  # noqa: E402

MODES = {"adaptive (default)": Numerics(),
         "landing (dense off)": landing(),
         "fixed dt = 0.01, point": Numerics(fixed_step=True, dt=0.01, shedding="point")}


def sample():
    cells = [(R3, T0, A) for R3 in (10.0, 100.0) for T0 in (0.01, 0.1, 1.0) for A in (5.0, 10.0, 20.0)]
    runs = [dict(R3=R3, T0=T0, A=A, R1=1.0, tack_time=10.0, xi=0.0) for R3, T0, A in cells]
    runs += [dict(R3=R3, T0=0.1, A=A, R1=100.0, tack_time=80.0, xi=0.2)
             for R3 in (10.0, 100.0) for A in (5.0, 10.0, 20.0)]
    return runs


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tf", type=float, default=500.0, help="final time of each tack (default 500)")
    ap.add_argument("--modes", nargs="+", choices=("adaptive", "landing", "fixed"),
                    default=["adaptive", "landing", "fixed"],
                    help="which modes to run (default: all three)")
    ap.add_argument("--rtols", nargs="+", type=float,
                    help="the adaptive mode once per local error tolerance rtol (atol = rtol / 10; "
                         "default: the default rtol only)")
    ap.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    ap.add_argument("--json", help="also write every mode's numerics and wall times to this JSON "
                                   "file (benchmarks/headline.py reads the default's from it)")
    args = ap.parse_args()
    modes = {m: num for m, num in MODES.items() if m.split()[0] in args.modes}
    if args.rtols and "adaptive" in args.modes:
        del modes["adaptive (default)"]
        modes = {**{f"adaptive, rtol = {r:g}": Numerics(rtol=r, atol=0.1 * r)
                    for r in args.rtols}, **modes}
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    lines = [f"machine: {machine()}; t_f = {args.tf:g}", "",
             "| R1 | R3 | T0 | A | tack_time | xi | " + " | ".join(
                 f"{m}: wall s, steps, class, y_dist" for m in modes) + " |",
             "|---|---|---|---|---|---|" + "---|" * len(modes)]
    print(lines[0], flush=True)
    steadies, walls = {}, {m: [] for m in modes}
    for p in sample():
        cells = []
        for mode, num in modes.items():
            # a steady shape of the same membrane
            key = (p["R3"], p["T0"], p["A"], num.R2, num.bend_latch)
            if key not in steadies:
                steadies[key] = simulate_steady(
                    *key[:3], numerics=Numerics(R2=num.R2, bend_latch=num.bend_latch),
                    progress=False)
            t0 = time.perf_counter()
            r = simulate_tack(steadies[key], R1=p["R1"], tack_time=p["tack_time"], xi=p["xi"],
                              tf=args.tf, numerics=num, progress=False)
            wall = time.perf_counter() - t0
            walls[mode].append(wall)
            s = summarize(r)
            cells.append(f"{wall:.2f}, {r.attrs['n_steps']}, {s['flip']}, {s['y_dist']:.4f}")
        row = (f"| {p['R1']:g} | {p['R3']:g} | {p['T0']:g} | {p['A']:g} | {p['tack_time']:g} "
               f"| {p['xi']:g} | " + " | ".join(cells) + " |")
        lines.append(row)
        print(row, flush=True)
    lines.append("")
    for mode, w in walls.items():
        lines.append(f"- {mode}: median {np.median(w):.2f} s, mean {np.mean(w):.2f} s, "
                     f"total {np.sum(w):.0f} s over {len(w)} runs")
    print("\n".join(lines[-len(walls):]))
    if args.json:
        Path(args.json).write_text(json.dumps(dict(machine=machine(), tf=args.tf, modes=[
            dict(name=mode, numerics=dict(R2=num.R2, bend_latch=num.bend_latch, rtol=num.rtol,
                                          dense=num.dense, fixed_step=num.fixed_step),
                 walls=walls[mode]) for mode, num in modes.items()]), indent=1))
    if args.write:
        write_block(Path(__file__).resolve().parents[1] / "docs" / "performance.md",
                    "sample_speed", "\n".join(lines))


if __name__ == "__main__":
    main()
