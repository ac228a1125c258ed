"""What one flip map's trials cost with the adaptive default and with fixed steps.

Reruns a sample of a map's trials (from its flipmap_trials.csv: every k-th trial, spread over
the points) on one core, from their own steady shapes, once with the default numerics and once
with fixed steps (dt = 0.01, point shedding), to the map's t_f. Prints one row per trial and the
sums with their ratio; with --write, puts the table into docs/performance.md.

    python benchmarks/flipmap_cost.py --trials results/tables/flipmap_trials.csv [--n 8] [--write]
"""
import argparse
import os
import sys
import time
from pathlib import Path

import h5py
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402

from solver import io  # noqa: E402
from solver.api import simulate_tack  # noqa: E402
from solver.diagnostics import summarize  # noqa: E402
from solver.flipmap import trial_class  # noqa: E402
from solver.numerics import Numerics  # noqa: E402

MODES = {"adaptive (default)": Numerics(),
         "fixed dt = 0.01, point": Numerics(fixed_step=True, dt=0.01, shedding="point")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", required=True, help="a map's trial table (flipmap_trials.csv)")
    ap.add_argument("--n", type=int, default=8, help="trials to rerun (default 8)")
    ap.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    args = ap.parse_args()
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    trials = pd.read_csv(args.trials)
    step = max(1, len(trials) // args.n)
    sample = trials.iloc[::step].head(args.n)
    lines = [f"machine: {machine()}; {len(sample)} of the {len(trials)} trials of "
             f"{Path(args.trials).name}", "",
             "| point | value | " + " | ".join(f"{m}: wall s, class" for m in MODES) + " |",
             "|---|---|" + "---|" * len(MODES)]
    print(lines[0], flush=True)
    sums = {m: 0.0 for m in MODES}
    for r in sample.itertuples():
        with h5py.File(r.path, "r") as h:
            initial = h.attrs["initial"]
            initial = initial.decode() if isinstance(initial, bytes) else str(initial)
        steady = io.load(initial)
        cells = []
        for mode, num in MODES.items():
            t0 = time.perf_counter()
            res = simulate_tack(steady, R1=r.R1, tack_time=r.tack_time, xi=r.xi, sigma=r.sigma,
                                chord=r.chord, tf=float(r.t_f), numerics=num, progress=False)
            wall = time.perf_counter() - t0
            sums[mode] += wall
            cells.append(f"{wall:.1f}, {trial_class(summarize(res))}")
        lines.append(f"| {r.point} | {r.value:g} | " + " | ".join(cells) + " |")
        print(lines[-1], flush=True)
    ratio = sums[list(MODES)[1]] / sums[list(MODES)[0]]
    lines += ["", "sum: " + ", ".join(f"{m} {s:.0f} s" for m, s in sums.items())
              + f"; fixed / adaptive = {ratio:.2f}"]
    print(lines[-1])
    if args.write:
        write_block(Path(__file__).resolve().parents[1] / "docs" / "performance.md", "flipmap_cost",
                    "\n".join(lines))


if __name__ == "__main__":
    main()
