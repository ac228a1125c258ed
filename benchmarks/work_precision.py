"""Work-precision study of the time integration: error against wall time on one core.

Methods: fixed-step point shedding, fixed-step segment shedding (dt = 0.02, 0.01, 0.005),
adaptive steps (segment shedding, dense output) at several tolerances rtol (atol = rtol / 10),
the default among them, and "landing": adaptive steps without dense output (steps land on every
save time, dt_max = save_dt) at the same tolerances. Cases:

  (a) Wagner: impulsive start of a flat plate at A = 2 deg; error = max over t = 2, 5, 10, 20
      of |L / (2 pi sin A) / Phi(t) - 1| (exact Phi(t) from Theodorsen's function);
  (b) non-flipping tack R3 = 10, T0 = 0.1, A = 5, R1 = 1, tack_time = 10, xi = 0, t_f = 500;
      error = max relative error of y_dist, final y_defl and final lift;
  (c) marginal snap-through R3 = 10, T0 = 1, A = 10, R1 = 1, tack_time = 10, xi = 0,
      t_f = 60; error = relative error of the flip time t_cross (first downward zero of
      y_mid after t = 15);
  (d) heavy oscillating membrane R1 = 100, R3 = 10, T0 = 1, A = 5, tack_time = 80, xi = 0.2,
      t_f = 500; error = max relative error of y_dist and final lift;
  (e) a physics failure, R1 = 100, R3 = 10, T0 = 0.01, A = 20, tack_time = 10, xi = -0.2,
      t_f = 500: status and the time reached.

The reference of (b)-(e) is a fixed-step segment run at dt = 0.00125 for (c) and 0.0025 for the
cases to t_f = 500 (the finest affordable there); its own uncertainty is estimated by the
difference to the run at twice its step (printed). Every run starts from the same steady
shape (computed once at the default numerics, with the bending rigidity --R2). Writes
docs/work_precision.png (error against wall time, and against accepted steps) and prints
markdown tables (docs/convergence.md).

    python benchmarks/work_precision.py [--cases abcde] [--quick] [--R2 1e-4] [--bend-latch]
        [--methods adaptive landing] [--rtols 1e-3 3e-4 1e-4] [--json FILE]
    python benchmarks/work_precision.py --replot FILE [--plot docs/work_precision.png]
"""
import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, print_machine  # noqa: E402
from marginal_dt import flip_time  # noqa: E402

from solver import diagnostics as dg  # noqa: E402
from solver.api import WAGNER_PHI, simulate_impulsive_plate, simulate_steady, simulate_tack  # noqa: E402
from solver.numerics import Numerics  # noqa: E402

WAGNER = {t: v for t, v in WAGNER_PHI.items() if t >= 2.0}   # the criterion is for t >= 2
TACKS = {
    "b": dict(R3=10.0, T0=0.1, A=5.0, R1=1.0, tack_time=10.0, xi=0.0, tf=500.0),
    "c": dict(R3=10.0, T0=1.0, A=10.0, R1=1.0, tack_time=10.0, xi=0.0, tf=60.0),
    "d": dict(R3=10.0, T0=1.0, A=5.0, R1=100.0, tack_time=80.0, xi=0.2, tf=500.0),
    "e": dict(R3=10.0, T0=0.01, A=20.0, R1=100.0, tack_time=10.0, xi=-0.2, tf=500.0),
}
TITLES = {"a": "(a) Wagner", "b": "(b) non-flipping tack", "c": "(c) marginal snap-through",
          "d": "(d) heavy membrane R1 = 100", "e": "(e) physics failure"}
DT_REF = {"b": 0.0025, "c": 0.00125, "d": 0.0025, "e": 0.0025}


KINDS = ("fixed point", "fixed segment", "adaptive", "landing")


def fixed(dt, shedding, **kw):
    return Numerics(fixed_step=True, dt=dt, shedding=shedding, **kw)


def landing(**kw):
    """Adaptive steps with dense output off: they land on every save time, dt_max = save_dt."""
    save_dt = kw.get("save_dt", Numerics().save_dt)
    return Numerics(dense=False, dt_max=save_dt, **kw)


def methods(quick, R2=0.0, kinds=KINDS, rtols=None, latch=False):
    """(kind, label, Numerics) of every method of the study, with bending rigidity R2 (acting
    from the first compressed step on if `latch`)."""
    dts = (0.02, 0.01) if quick else (0.02, 0.01, 0.005)
    if rtols is None:
        rtols = (1e-3, 1e-4) if quick else (1e-3, 1e-4, Numerics().rtol, 1e-5, 3e-6, 1e-6)
    rtols = sorted(set(rtols), reverse=True)
    model = dict(R2=R2, bend_latch=latch)
    out = [("fixed point", f"dt={dt:g}", fixed(dt, "point", **model)) for dt in dts]
    out += [("fixed segment", f"dt={dt:g}", fixed(dt, "segment", **model)) for dt in dts]
    out += [("adaptive", f"rtol={r:g}", Numerics(rtol=r, atol=0.1 * r, **model)) for r in rtols]
    out += [("landing", f"rtol={r:g}", landing(rtol=r, atol=0.1 * r, **model)) for r in rtols]
    return [row for row in out if row[0] in kinds]


def reference_numerics(dt, R2=0.0, latch=False):
    return fixed(dt, "segment", R2=R2, bend_latch=latch)


def wagner(num, A_deg=2.0, t_end=20.0):
    t0 = time.perf_counter()
    t, phi, sim, status = simulate_impulsive_plate(A_deg, t_end, num)
    wall = time.perf_counter() - t0
    err = max(abs(np.interp(tt, t, phi) / WAGNER[tt] - 1) for tt in WAGNER)
    return dict(wall=wall, err=err, steps=sim.n_steps, status=status)


def tack(case, num, steady):
    p = TACKS[case]
    t0 = time.perf_counter()
    r = simulate_tack(steady, R1=p["R1"], tack_time=p["tack_time"], xi=p["xi"], tf=p["tf"],
                      numerics=num, progress=False)
    wall = time.perf_counter() - t0
    S = r.series
    t, x, y = S["t"], S["x"], S["y"]
    q = dict(wall=wall, steps=r.attrs["n_steps"], status=r.attrs["status"],
             t_reached=r.attrs["t_reached"], lift=S["lift"][-1],
             y_defl=dg.y_defl(x[-1], y[-1]), t_cross=flip_time(t, dg.y_mid(y)))
    q["y_dist"] = dg.y_dist(t, x, y) if r.attrs["status"] == "completed" else np.nan
    return q


def error(case, q, ref):
    rel = lambda k: abs(q[k] / ref[k] - 1)  # noqa: E731
    if case == "b":
        return max(rel("y_dist"), rel("y_defl"), rel("lift"))
    if case == "c":
        return rel("t_cross")
    if case == "d":
        return max(rel("y_dist"), rel("lift"))
    return abs(q["t_reached"] - ref["t_reached"]) / ref["t_reached"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="abcde", help="which cases to run (default abcde)")
    ap.add_argument("--quick", action="store_true", help="fewer methods, for a smoke test")
    ap.add_argument("--plot", default="docs/work_precision.png", help="output figure")
    ap.add_argument("--R2", type=float, default=0.0,
                    help="bending rigidity of every run and steady shape (default 0, the paper's "
                         "membrane; the presets use 1e-4)")
    ap.add_argument("--methods", nargs="+", choices=("point", "segment", "adaptive", "landing"),
                    default=["point", "segment", "adaptive", "landing"],
                    help="which methods to run (default all: fixed point, fixed segment, adaptive "
                         "with dense output, adaptive landing on every save time)")
    ap.add_argument("--rtols", nargs="+", type=float,
                    help="tolerances of the adaptive runs (default 1e-3 1e-4 3e-5 1e-5 3e-6 1e-6)")
    ap.add_argument("--bend-latch", action="store_true",
                    help="R2 acts from a run's first compressed step on (the default), "
                         "not throughout")
    ap.add_argument("--json", help="also write the rows to this JSON file (benchmarks/headline.py "
                                   "reads the flip-time error of case (c) from it)")
    ap.add_argument("--replot", metavar="JSON",
                    help="only draw --plot from the JSON file of an earlier run")
    args = ap.parse_args()
    if args.replot:
        return replot(args.replot, args.plot)
    kinds = [k for k in KINDS if k.split()[-1] in args.methods]
    study = methods(args.quick, args.R2, kinds, args.rtols, args.bend_latch)
    print_machine()
    print(f"bending rigidity R2 = {args.R2:g}" + (", latched" if args.bend_latch else ""))
    results = {}
    for case in args.cases:
        print(f"\n### {TITLES[case]}\n", flush=True)
        rows = []
        if case == "a":
            for kind, label, num in study:
                q = wagner(num)
                q["rtol"] = None if kind.startswith("fixed") else num.rtol
                rows.append((kind, label, q["wall"], q["err"], q))
        else:
            p = TACKS[case]
            steady = simulate_steady(p["R3"], p["T0"], p["A"], progress=False,
                                     numerics=Numerics(R2=args.R2, bend_latch=args.bend_latch))
            dt_ref = DT_REF[case]
            ref = tack(case, reference_numerics(dt_ref, args.R2, args.bend_latch), steady)
            ref2 = tack(case, reference_numerics(2 * dt_ref, args.R2, args.bend_latch), steady)
            print(f"reference dt = {dt_ref:g}: wall {ref['wall']:.1f} s, status {ref['status']}, "
                  f"t_reached {ref['t_reached']:.2f}, y_dist {ref['y_dist']:.6g}, t_cross "
                  f"{ref['t_cross']:.4f}, lift(t_f) {ref['lift']:.6g}; its uncertainty "
                  f"(difference to dt = {2 * dt_ref:g}): {error(case, ref2, ref):.2e}\n",
                  flush=True)
            for kind, label, num in study:
                q = tack(case, num, steady)
                q["rtol"] = None if kind.startswith("fixed") else num.rtol
                rows.append((kind, label, q["wall"], error(case, q, ref), q))
        print("| method | setting | wall s | steps | error | status |")
        print("|---|---|---|---|---|---|")
        for kind, label, wall, err, q in rows:
            print(f"| {kind} | {label} | {wall:.2f} | {q['steps']} | {err:.2e} | {q['status']} |",
                  flush=True)
        results[case] = rows
    if args.json:
        cases = {c: [dict(kind=k, label=lab, rtol=q["rtol"],
                          wall=w, error=e, steps=int(q["steps"]), status=q["status"])
                     for k, lab, w, e, q in rows] for c, rows in results.items()}
        Path(args.json).write_text(json.dumps(dict(
            machine=machine(), model=dict(R2=args.R2, bend_latch=args.bend_latch),
            cases=cases), indent=1))
    plot(results, args.plot)


def plot(results, path):
    """Error against wall time (top) and against accepted steps (bottom, which do not depend on
    the machine or its load), one panel per case; results: {case: [(kind, label, wall,
    error, {"steps": ...}), ...]}."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from matplotlib.ticker import NullFormatter

    cases = sorted(c for c in results if c != "e")
    fig, axes = plt.subplots(2, len(cases), figsize=(3.6 * len(cases), 6.4), squeeze=False)
    style = {"fixed point": "o-", "fixed segment": "s-", "adaptive": "^-",
             "landing": "v--"}
    for col, case in enumerate(cases):
        for row, (xlabel, x_of) in enumerate((("wall time (s, one core)", lambda w, q: w),
                                              ("accepted steps", lambda w, q: q["steps"]))):
            ax = axes[row][col]
            for kind, mk in style.items():
                pts = [(x_of(w, q), max(e, 1e-8)) for k, _, w, e, q in results[case]
                       if k == kind]      # in the study's order: step or tolerance falling
                if pts:
                    x, e = zip(*pts)
                    ax.loglog(x, e, mk, label=kind, ms=4)
            ax.set_title(TITLES[case], fontsize=9)
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.set_xlabel(xlabel)
            ax.grid(True, which="both", lw=0.3)
        axes[0][col].sharey(axes[1][col])
    for row in axes:
        row[0].set_ylabel("relative error")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=120)
    print(f"\nwrote {path}")


def replot(json_path, path):
    """The figure of a run's --json file, without running anything."""
    data = json.loads(Path(json_path).read_text())
    plot({c: [(r["kind"], r["label"], r["wall"], r["error"], r) for r in rows]
          for c, rows in data["cases"].items()}, path)


if __name__ == "__main__":
    main()
