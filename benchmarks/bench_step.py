"""Benchmark: time per step against m and the number of live wake elements, and the wall
time of one full tack (t_f = 500) at the default resolution.

    python benchmarks/bench_step.py [--full] [--m 17 33 65] [--write-docs]

Prints the machine and plain numbers (no assertions); --write-docs also rewrites the
`bench_step` table of docs/performance.md with them.
"""
import argparse
import time
from pathlib import Path

from _machine import machine, print_machine, write_block

from solver.api import simulate_steady, simulate_tack
from solver.kinematics import Tack
from solver.numerics import Numerics
from solver.simulation import Simulation
from solver.stepsize import advance


def steady_shape(m):
    r = simulate_steady(10.0, 1.0, 10.0, tf=20.0, numerics=Numerics(m=m), progress=False)
    return r


def per_step(m, t_run=30.0, dt=0.01):
    st = steady_shape(m)
    Z0 = st.series["x"][-1] + 1j * st.series["y"][-1]
    num = Numerics(m=m, dt=dt, fixed_step=True)   # the cost of one step at a known step
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, t_i=5.0), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    advance(sim, dt)  # compile / warm
    rows = []
    n_chunk = int(round(5.0 / dt))
    while sim.t < t_run - 1e-9:
        t0 = time.perf_counter()
        it0 = sim.n_iter
        for _ in range(n_chunk):
            advance(sim, dt)
        el = time.perf_counter() - t0
        rows.append((sim.t, sim.nw, 1e3 * el / n_chunk, (sim.n_iter - it0) / n_chunk))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--m", type=int, nargs="+", default=[17, 33, 49])
    p.add_argument("--full", action="store_true", help="also time one full t_f = 500 tack")
    p.add_argument("--t-run", type=float, default=30.0, help="simulated time per m (default 30)")
    p.add_argument("--write-docs", action="store_true",
                   help="rewrite the bench_step table in docs/performance.md")
    args = p.parse_args()
    print_machine()
    print("# m   t      live_wake  ms/step  newton_its/step")
    table = [f"`python benchmarks/bench_step.py --m {' '.join(map(str, args.m))} "
             f"--t-run {args.t_run:g}{' --full' if args.full else ''}` on {machine()}:", "",
             f"| m | live wake at t = {args.t_run:g} | ms/step | Newton iterations/step |",
             "|---|---|---|---|"]
    for m in args.m:
        for t, nw, ms, its in per_step(m, args.t_run):
            print(f"{m:4d} {t:6.1f} {nw:8d} {ms:9.3f} {its:8.2f}")
        table.append(f"| {m} | {nw} | {ms:.2f} | {its:.2f} |")
    if args.full:
        num = Numerics()
        st = steady_shape(num.m)
        t0 = time.perf_counter()
        r = simulate_tack(st, R1=1.0, tack_time=10.0, xi=0.0, tf=500.0, numerics=num,
                          progress=False)
        wall = time.perf_counter() - t0
        print(f"# full tack t_f=500 (m={num.m}, dt={num.dt}): status {r.attrs['status']}, "
              f"wall {wall:.1f} s, final live wake {int(r.series['n_wake'][-1])}, "
              f"{r.attrs['n_steps'] / wall:.0f} steps/s")
        table += ["", f"One full tack to t_f = 500 (m = {num.m}, dt = {num.dt}, "
                  f"{r.attrs['n_steps']} steps, status {r.attrs['status']}): wall {wall:.1f} s, "
                  f"{r.attrs['n_steps'] / wall:.0f} steps/s, live wake at t = 500: "
                  f"{int(r.series['n_wake'][-1])}."]
    if args.write_docs:
        write_block(Path(__file__).resolve().parents[1] / "docs" / "performance.md",
                    "bench_step", "\n".join(table))


if __name__ == "__main__":
    main()
