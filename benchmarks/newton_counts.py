"""Work counts of the adaptive default on the 24-run sample of sample_speed.py.

Per run: accepted steps, steps rejected by the error test, residual evaluations per step
(`n_residuals / n_steps`: every evaluation of the solves, a Jacobian's finite-difference
columns not counted), Jacobian builds, y_dist, flip class and t1 (sec. 6). Counts do not
depend on the machine; wall time is indicative only. --save writes the rows as JSON;
--compare BEFORE.json prints (and with --write puts into docs/performance.md) the two side by
side with the relative changes of y_dist and t1.

    python benchmarks/newton_counts.py [--tf 500] [--save after.json | --load after.json]
                                       [--compare before.json] [--write]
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
from sample_speed import sample  # noqa: E402

from solver import scheme  # noqa: E402
from solver.api import simulate_steady, simulate_tack  # noqa: E402
from solver.diagnostics import classify_flip, flip_times, y_dist  # noqa: E402
from solver.numerics import Numerics  # noqa: E402

KEYS = ("R1", "R3", "T0", "A", "tack_time", "xi")


def measure(tf):
    rows, steadies = [], {}
    for p in sample():
        key = (p["R3"], p["T0"], p["A"])
        if key not in steadies:
            steadies[key] = simulate_steady(*key, progress=False)
        t0 = time.perf_counter()
        r = simulate_tack(steadies[key], R1=p["R1"], tack_time=p["tack_time"], xi=p["xi"],
                          tf=tf, numerics=Numerics(), progress=False)
        wall = time.perf_counter() - t0
        a, S = r.attrs, r.series
        ok = a["status"] == "completed"
        row = dict(p, wall=wall, steps=int(a["n_steps"]), rejected=int(a["n_rejected"]),
                   resid=int(a["n_residuals"]), jac=int(a["n_jacobians"]),
                   cls=classify_flip(S["t"], S["x"], S["y"]) if ok else "failed",
                   y_dist=y_dist(S["t"], S["x"], S["y"]) if ok else float("nan"),
                   t1=flip_times(S["t"], S["y"])[0] if ok else float("nan"))
        rows.append(row)
        print(" ".join(f"{k}={row[k]:.6g}" if isinstance(row[k], float) else f"{k}={row[k]}"
                       for k in row), flush=True)
    return rows


def _cells(r):
    return (f"{r['steps']}, {r['rejected']}, {r['resid'] / r['steps']:.2f}, {r['jac']}, "
            f"{r['cls']}, {r['y_dist']:.5f}, {r['t1']:.4f}")


def _summary(rows):
    steps = sum(r["steps"] for r in rows)
    return (f"{np.mean([r['resid'] / r['steps'] for r in rows]):.2f} residuals/step "
            f"(mean over runs; {sum(r['resid'] for r in rows) / steps:.2f} over all steps), "
            f"{steps} steps, {sum(r['rejected'] for r in rows)} rejected, "
            f"{sum(r['jac'] for r in rows)} Jacobians, wall {sum(r['wall'] for r in rows):.0f} s")


def table(before, after, tf, where):
    head = "steps, rejected, residuals/step, Jacobians, class, y_dist, t1"
    lines = [f"machine: {where}; t_f = {tf:g}", "",
             "| R1 | R3 | T0 | A | tack_time | xi | before: " + head + " | after: " + head
             + " | y_dist change | t1 change |", "|---|---|---|---|---|---|---|---|---|---|"]
    for b, a in zip(before, after):
        if any(b[k] != a[k] for k in KEYS):
            raise SystemExit("before and after are not the same sample")
        dy = (a["y_dist"] / b["y_dist"] - 1) * 100
        dt1 = (a["t1"] / b["t1"] - 1) * 100
        lines.append("| " + " | ".join(f"{b[k]:g}" for k in KEYS) + f" | {_cells(b)} | "
                     f"{_cells(a)} | {dy:+.3f} % | {dt1:+.3f} % |")
    lines += ["", f"- before: {_summary(before)}", f"- after: {_summary(after)}"]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tf", type=float, default=500.0, help="final time of each tack (default 500)")
    ap.add_argument("--fraction", type=float,
                    help="Newton's fraction of the local error tolerance (default: the solver's)")
    ap.add_argument("--save", help="write the rows to this JSON file")
    ap.add_argument("--load", help="take the rows from this JSON file (--save) instead of running")
    ap.add_argument("--compare", help="JSON rows of an earlier measurement (the 'before')")
    ap.add_argument("--write", action="store_true",
                    help="with --compare: write the table into docs/performance.md")
    args = ap.parse_args()
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    if args.fraction is not None:
        scheme.NEWTON_FRACTION = args.fraction
    if args.load:
        saved = json.loads(Path(args.load).read_text())
        args.tf, rows = saved["tf"], saved["rows"]
        print(f"machine: {saved['machine']}; t_f = {args.tf:g} (rows of {args.load})")
    else:
        print(f"machine: {machine()}; t_f = {args.tf:g}; Newton fraction "
              f"{scheme.NEWTON_FRACTION:g}", flush=True)
        rows = measure(args.tf)
    print(_summary(rows))
    if args.save:
        Path(args.save).write_text(json.dumps(dict(tf=args.tf, machine=machine(), rows=rows)))
    if args.compare:
        before = json.loads(Path(args.compare).read_text())
        if before["tf"] != args.tf:
            raise SystemExit(f"--compare was measured at t_f = {before['tf']:g}")
        text = table(before["rows"], rows, args.tf, before["machine"])
        print(text)
        if args.write:
            write_block(Path(__file__).resolve().parents[1] / "docs" / "performance.md",
                        "newton_counts", text)


if __name__ == "__main__":
    main()
