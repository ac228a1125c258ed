"""Formerly failing tacks with the bending rigidity R2, at two resolutions.

Four runs that stop at the default (R2 = 0): fig. 7(c)'s, fig. 9(d)'s R1 = 100 run, and two
of the sweep (a leading-edge and a trailing-edge fold). Each runs with R2 from its own steady
shape (computed with the same R2) to t_f = 500 at m = 49 and m = 97, default numerics
otherwise; prints status, y_dist, the flip class, t1 and the lift at t_f, and the change
from m = 49 to m = 97. Result files go to FOLDER and are reused when present (the m = 97
runs take up to an hour each on one core).

    python benchmarks/bending_convergence.py [--R2 1e-4] [--folder bending_runs] [--doc FILE]
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402

from solver.api import simulate_steady, simulate_tack  # noqa: E402
from solver.diagnostics import summarize  # noqa: E402
from solver.io import load, write_result  # noqa: E402
from solver.numerics import Numerics  # noqa: E402

RUNS = {
    "fig. 7(c)": dict(R1=100.0, R3=100.0, T0=0.01, A=5.0, tack_time=10.0, xi=-0.2),
    "fig. 9(d), R1 = 100": dict(R1=100.0, R3=10.0, T0=1.0, A=10.0, tack_time=10.0, xi=0.0),
    "sweep, leading-edge fold": dict(R1=100.0, R3=10.0, T0=0.01, A=5.0, tack_time=10.0, xi=0.2),
    "sweep, trailing-edge fold": dict(R1=10.0, R3=100.0, T0=0.1, A=20.0, tack_time=10.0, xi=0.2),
}
RESOLUTIONS = (49, 97)


def result(folder, name, run, m, R2):
    stem = "_".join(f"{k}={v:g}" for k, v in run.items())
    path = Path(folder) / f"{stem}_m{m}_R2={R2:g}.h5"
    if not path.exists():
        num = Numerics(m=m, R2=R2)
        steady = simulate_steady(run["R3"], run["T0"], run["A"], numerics=num, progress=False)
        res = simulate_tack(steady, run["R1"], run["tack_time"], xi=run["xi"], numerics=num,
                            progress=False)
        path.parent.mkdir(parents=True, exist_ok=True)
        write_result(path, res)
    return load(path)


def row(res):
    s = summarize(res)
    return dict(status=s["status"], t=s["t_reached"], y_dist=s["y_dist"], flip=s["flip"],
                t1=s["t1"], lift=s["lift"])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--R2", type=float, default=1e-4, help="bending rigidity (default 1e-4)")
    p.add_argument("--folder", default="bending_runs", help="result files (default bending_runs)")
    p.add_argument("--doc", help="markdown file whose block 'bending_convergence' gets the table")
    args = p.parse_args(argv)
    lines = [f"machine: {machine()}", "", f"R2 = {args.R2:g}, t_f = 500", "",
             "| run | m | status | y_dist | flip | t1 | lift at t_f |", "|---|---|---|---|---|---|---|"]
    for name, run in RUNS.items():
        rows = {}
        for m in RESOLUTIONS:
            rows[m] = r = row(result(args.folder, name, run, m, args.R2))
            lines.append(f"| {name} | {m} | {r['status']} (t = {r['t']:g}) | {r['y_dist']:.4f} | "
                         f"{r['flip']} | {r['t1']:.2f} | {r['lift']:.3f} |")
        a, b = rows[RESOLUTIONS[0]], rows[RESOLUTIONS[1]]
        lines.append(f"| {name} | change | | {abs(b['y_dist'] - a['y_dist']):.1e} | "
                     f"{'same' if a['flip'] == b['flip'] else 'differs'} | "
                     f"{abs(b['t1'] / a['t1'] - 1):.1%} | {abs(b['lift'] / a['lift'] - 1):.1%} |")
    text = "\n".join(lines)
    print(text)
    if args.doc:
        write_block(args.doc, "bending_convergence", text)


if __name__ == "__main__":
    main()
