"""Tacks that fail at R2 = 0, run with the bending rigidity R2: its own parameter, the step, m.

Four runs that stop without bending rigidity (R2 = 0): fig. 7(c)'s, fig. 9(d)'s R1 = 100
run, and two of the sweep (a leading-edge and a trailing-edge fold). Each runs with R2, latched as the
presets have it (R2 acts from the first compressed step on; --no-bend-latch: throughout),
from its own steady shape to t_f = 500, at the base setting (R2, m = 49, default numerics)
and with one thing changed: R2 halved, R2 doubled, other steps (the local error tolerance
rtol divided by 3; rtol and atol divided by 10 and multiplied by 8, which for the O(h^3)
local error of BDF2 are about half and twice the step), and m = 97 (--m97; a few minutes a
run on one core). Prints status, y_dist, the flip class, t1, the lift at t_f and the
mean lift over the last fifth of the run of each, then the spread of y_dist and of the
lifts over the R2 variations, over the step variations and over m. Result files go to
FOLDER and are reused when present; the missing ones are computed in J worker processes.

    python benchmarks/bending_convergence.py [--R2 1e-4] [--no-bend-latch] [--m97]
                                             [--folder bending_runs] [-j 2] [--doc FILE]
"""
import argparse
import os
import sys
from multiprocessing import Pool
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")       # one core per worker process
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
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
_DEFAULT = Numerics()
BASE_RTOL, BASE_ATOL = _DEFAULT.rtol, _DEFAULT.atol


def bending(R2, latch):
    """Numerics settings of R2, latched or not (both named: the result files' names state
    the model whatever the solver's defaults, `result`)."""
    return dict(R2=R2, bend_latch=latch)


def variations(R2, m97, latch=True):
    """(label, group, Numerics settings): the base, then one change each."""
    base = dict(m=49) | bending(R2, latch)
    out = [("base", "base", base),
           ("R2 / 2", "R2", base | dict(R2=R2 / 2)),
           ("R2 x 2", "R2", base | dict(R2=R2 * 2)),
           ("rtol / 3", "step", base | dict(rtol=BASE_RTOL / 3)),
           ("tolerances / 10", "step", base | dict(rtol=BASE_RTOL / 10, atol=BASE_ATOL / 10)),
           ("tolerances x 8", "step", base | dict(rtol=BASE_RTOL * 8, atol=BASE_ATOL * 8))]
    if m97:
        out.append(("m = 97", "m", base | dict(m=97)))
    return out


#: Tack settings a run may name besides R1, R3, T0, A, tack_time, xi (simulate_tack's names).
TACK_OPTIONS = ("sigma", "chord", "t_i", "tf")


def result(folder, run, settings):
    """The result of `run` (a dict of R1, R3, T0, A, tack_time, xi and any TACK_OPTIONS)
    with the Numerics `settings`, from its steady shape: read from FOLDER when computed
    before, else computed and written there."""
    num = Numerics(**settings)
    # the tolerances are named even when they are the defaults, which have changed before
    named = {**run, **settings, "rtol": num.rtol, "atol": num.atol}
    stem = "_".join(f"{k}={v:g}" for k, v in named.items())
    path = Path(folder) / f"{stem}.h5"
    if not path.exists():
        steady = simulate_steady(run["R3"], run["T0"], run["A"], numerics=num, progress=False)
        res = simulate_tack(steady, run["R1"], run["tack_time"], xi=run["xi"], numerics=num,
                            progress=False, **{k: run[k] for k in TACK_OPTIONS if k in run})
        path.parent.mkdir(parents=True, exist_ok=True)
        write_result(path, res)
    return load(path)


def compute(job):
    """`row` of `result(folder, run, settings)` for job = (folder, run, settings): the unit
    of work of a worker process."""
    return row(result(*job))


#: The mean lift is taken over the last this fraction of the run: an oscillating run's
#: lift at t_f is one phase of its oscillation.
LIFT_MEAN_FRACTION = 0.2


def row(res):
    s = summarize(res)
    t, lift = res.series["t"], res.series["lift"]
    late = t >= t[-1] * (1 - LIFT_MEAN_FRACTION)
    return dict(status=s["status"], t=s["t_reached"], y_dist=s["y_dist"], flip=s["flip"],
                t1=s["t1"], lift=s["lift"], lift_mean=float(lift[late].mean()))


def spread(rows, key):
    vals = [r[key] for r in rows]
    return max(vals) - min(vals)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--R2", type=float, default=1e-4, help="base bending rigidity (default 1e-4)")
    p.add_argument("--bend-latch", action=argparse.BooleanOptionalAction, default=True,
                   help="R2 acts from the first compressed step on, as in the presets "
                        "(default; --no-bend-latch: throughout)")
    p.add_argument("--m97", action="store_true", help="also run every case at m = 97 (slow)")
    p.add_argument("--folder", default="bending_runs", help="result files (default bending_runs)")
    p.add_argument("-j", "--jobs", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--doc", help="markdown file whose block 'bending_convergence' gets the tables")
    args = p.parse_args(argv)
    var = variations(args.R2, args.m97, args.bend_latch)
    jobs = [(args.folder, run, settings) for run in RUNS.values() for _, _, settings in var]
    with Pool(args.jobs) as pool:
        rows_all = iter(pool.map(compute, jobs, chunksize=1))
    lines = [f"machine: {machine()}", "",
             f"base: R2 = {args.R2:g}{' from the first compressed step on' if args.bend_latch else ''}"
             f", m = 49, rtol = {BASE_RTOL:g}; t_f = 500", "",
             "| run | setting | status | y_dist | flip | t1 | lift at t_f | mean lift, last fifth |",
             "|---|---|---|---|---|---|---|---|"]
    summary = ["", "Spread (largest minus smallest) against the base, by what changed:", "",
               "| run | changed | flip class | y_dist spread | lift spread | mean lift spread |",
               "|---|---|---|---|---|---|"]
    for name in RUNS:
        rows = {}
        for label, group, settings in var:
            rows[label] = r = next(rows_all)
            lines.append(f"| {name} | {label} | {r['status']} (t = {r['t']:g}) | "
                         f"{r['y_dist']:.4f} | {r['flip']} | {r['t1']:.2f} | {r['lift']:.3f} | "
                         f"{r['lift_mean']:.3f} |")
        for group in dict.fromkeys(g for _, g, _ in var[1:]):
            sel = [rows["base"]] + [rows[lb] for lb, g, _ in var if g == group]
            same = len({r["flip"] for r in sel}) == 1
            summary.append(f"| {name} | {group} | {'same' if same else 'differs'} | "
                           f"{spread(sel, 'y_dist'):.1e} | {spread(sel, 'lift'):.1e} | "
                           f"{spread(sel, 'lift_mean'):.1e} |")
    text = "\n".join(lines + summary)
    print(text)
    if args.doc:
        write_block(args.doc, "bending_convergence", text)


if __name__ == "__main__":
    main()
