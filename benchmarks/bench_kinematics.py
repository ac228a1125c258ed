"""Benchmark: wall time of the vectorised tack angle theta(t) over 100 000 times.

    python benchmarks/bench_kinematics.py [--n 100000] [--repeat 5]

Prints plain numbers (no assertions): the best and the median of `--repeat` calls.
"""
import argparse
import os
import platform
import time

import numpy as np

from solver.kinematics import Tack


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=100_000)
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    print(f"# machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}")
    tack = Tack(10.0, 80.0, xi=-0.2)
    t = np.linspace(0.0, 200.0, args.n)
    times = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        tack.theta(t)
        times.append(time.perf_counter() - t0)
    print(f"# Tack.theta on {args.n} times, {args.repeat} calls")
    print(f"best_ms {1e3 * min(times):.2f}  median_ms {1e3 * float(np.median(times)):.2f}")


if __name__ == "__main__":
    main()
