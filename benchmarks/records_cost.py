"""What the per-frame records and the absorption check cost, against one time step.

    python benchmarks/records_cost.py [--doc docs/failures.md]

A tack (R1 = 1, R3 = 10, T0 = 1, A = 10, tack time 10) is run to t = 30 at the default;
then one step (from the same state each time), the proximity and fold records of a saved
frame (the fold record includes the membrane's distance to itself), a free-sheet snapshot,
the self-crossing check of every step and the absorption check of a step are timed.
Prints microseconds per call.
"""
import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402

from solver.api import STARTING_VORTEX_DISTANCE, initial_state, simulate_steady  # noqa: E402
from solver.kinematics import Tack  # noqa: E402
from solver.geometry import crosses_itself  # noqa: E402
from solver.numerics import Numerics  # noqa: E402
from solver.runner import run, wake_snapshot  # noqa: E402
from solver.simulation import Simulation  # noqa: E402


def per_call(f, n):
    f()
    t0 = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t0) / n * 1e6


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--doc", help="markdown file whose block 'records_cost' gets the output")
    args = p.parse_args(argv)
    lines = [f"machine: {machine()}"]
    print(lines[0])
    num = Numerics()
    steady = simulate_steady(10.0, 1.0, 10.0, numerics=num, progress=False)
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, t_i=5.0), num, initial_state(steady))
    sim.add_starting_vortex(1.0 + STARTING_VORTEX_DISTANCE)
    run(sim, 30.0, num.save_dt, progress=False)
    state, h = sim.get_state(), sim.h_prev

    def step():
        sim.set_state(state)
        sim.commit(sim.attempt(h, estimate=True))

    rows = [f"{sim.nw} free-sheet elements, m = {num.m}",
            f"one time step (with a state reset): {per_call(step, 100):8.0f} us",
            f"proximity record (per saved frame): {per_call(sim.proximity, 300):8.0f} us",
            f"fold record (per saved frame):      {per_call(sim.fold, 300):8.0f} us",
            f"free-sheet snapshot:                {per_call(lambda: wake_snapshot(sim), 300):8.1f} us",
            f"self-crossing check (per step):     {per_call(lambda: crosses_itself(sim.Z1), 3000):8.1f} us"]
    sim.num = replace(num, absorb=0.5)
    rows.append(f"absorption check (per step, absorb > 0): "
                f"{per_call(lambda: sim._absorb(sim.Z1, sim.zw, sim.d2w), 300):4.0f} us")
    for r in rows:
        print(r)
    if args.doc:
        write_block(args.doc, "records_cost", "```\n" + "\n".join(lines + rows) + "\n```")


if __name__ == "__main__":
    main()
