"""Dense output (`Numerics.dense`, the default): its interpolation error, and steps, wall time
and accuracy against landing on every save time (dense off, dt_max = save_dt).

    python benchmarks/dense_output.py [--parts interpolation calm sample] [--tf 500]
        [--dt-max 0.1 0.3 1.0] [--write]

1. interpolation: the calm and marginal tacks of benchmarks/step_profile.py to t = 60 with
   dense output. Before each accepted step that passes save times, the scheme's own step from
   the same state to each of them is taken and thrown away (`landing_references`): the frame
   the run would have saved there had it landed. The interpolated frames are compared with
   them: zeta in the norm of the step's error test (max over nodes of |difference| /
   (atol + rtol |zeta|): 1 is the local error tolerance), the lift relative to its largest
   magnitude in the run. The run itself is unchanged by the references (checked: the same
   frames as without them).
2. calm: the calm tack to t_f = 500: steps, wall time, y_dist, flip time t1, lift and y_defl
   of the last frame, by mode (landing; dense at each dt_max), with the relative differences
   from landing; the wall time is the least of REPEATS runs.
   A last mode runs dense output at the largest dt_max without the free sheet's step bound
   (`stepsize.SHEET_SPACING` = inf), to show what the bound costs and what it saves.
3. sample: the 24 tacks of benchmarks/sample_speed.py to t_f, same columns summarised: median
   wall, total steps, and the largest relative differences of y_dist, y_defl, lift and t1 from
   landing (runs that flip or oscillate in one mode and not in the other are named).
4. criteria: by mode, the work-precision cases of benchmarks/work_precision.py (its
   functions and references): (a) Wagner's start, the largest error at t >= 2; (c) the
   marginal flip time against fixed steps dt = 0.00125; (d) the heavy run's y_dist and lift
   against dt = 0.0025; and Kelvin's theorem in a dense tack (the calm one to t = 100, the
   largest dt_max): |Gamma_b + the free sheet's total| at every free-sheet snapshot (where
   the steps land), over the largest |Gamma_b|.
With --write, each part's table goes into docs/performance.md (block dense_output_<part>).
"""
import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402
import work_precision as wp  # noqa: E402
from sample_speed import sample  # noqa: E402
from step_profile import RUNS  # noqa: E402

from solver.api import simulate_steady, simulate_tack  # noqa: E402
from solver.io import unpack_snapshots  # noqa: E402
from solver.diagnostics import summarize  # noqa: E402
from solver.forces import forces  # noqa: E402
from solver.numerics import Numerics  # noqa: E402
from solver import stepsize  # noqa: E402
from solver.simulation import Simulation  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
#: The calm tack's wall time is the least of this many runs (other processes only add).
REPEATS = 3


#: A reference step shorter than this fraction of the accepted step is not taken: BDF2's
#: variable-step derivative over a sliver (a step ratio of 1e-3 and below) makes the
#: pressure, and so the lift, of that step no reference for the frame.
SLIVER = 0.1


def landing_references(save_dt):
    """A context that, before every commit of a step t_n -> t_n + h that passes save times
    T = k save_dt, attempts the step t_n -> T from the same state (no commit) and records its
    zeta and lift in the returned dict {T: (zeta, lift)}, unless T - t_n < SLIVER h; the
    committed attempt is then tried again (the same operations: the state is untouched), so
    that the run goes on as without."""
    refs = {}
    real = Simulation.commit

    def commit(self, att, t=None):
        t0 = self.t
        k0 = int(np.floor(t0 / save_dt + 1e-9)) + 1
        Ts = [k * save_dt for k in range(k0, int(np.ceil(att.t1 / save_dt)) + 1)
              if t0 < k * save_dt < att.t1 - 1e-9 * save_dt]
        for T in Ts:
            if T - t0 < SLIVER * att.h:
                continue    # a sliver step: its d_t Gamma, and so its lift, is no reference
            a = self.attempt(T - t0)
            if a.solved:
                w = self.work
                F, _ = forces(w.ps, w.nhat, w.shat, w.sa, self.ops.wcheb, w.q)
                refs[round(T / save_dt)] = (w.Z.copy(), float(F.imag))
        if Ts:
            again = self.attempt(att.h, estimate=True)
            assert again.err == att.err and again.gnew == att.gnew
            att = again
        return real(self, att, t)

    class Context:
        def __enter__(self):
            Simulation.commit = commit
            return refs

        def __exit__(self, *exc):
            Simulation.commit = real

    return Context()


def interpolation_errors(result, refs, num):
    """(largest scaled zeta error, largest lift error / largest |lift|, frames compared)."""
    S = result.series
    t, Z, lift = S["t"], S["x"] + 1j * S["y"], S["lift"]
    ez = el = 0.0
    n = 0
    for i, ti in enumerate(t):
        k = round(ti / num.save_dt)
        if k not in refs or abs(ti - k * num.save_dt) > 1e-9:
            continue
        Zr, lr = refs[k]
        ez = max(ez, float(np.max(np.abs(Z[i] - Zr) / (num.atol + num.rtol * np.abs(Zr)))))
        el = max(el, abs(lift[i] - lr))
        n += 1
    return ez, el / float(np.max(np.abs(lift))), n


def steady_of(p):
    return simulate_steady(p["R3"], p["T0"], p["A"], progress=False)


def tack(steady, p, tf, num, spacing=stepsize.SHEET_SPACING):
    """One tack and its wall time; `spacing`: the free sheet's step bound in blob radii
    (`stepsize.SHEET_SPACING`; inf: none)."""
    t0 = time.perf_counter()
    kept, stepsize.SHEET_SPACING = stepsize.SHEET_SPACING, spacing
    try:
        r = simulate_tack(steady, R1=p["R1"], tack_time=p["tack_time"], xi=p["xi"], tf=tf,
                          numerics=num, progress=False)
    finally:
        stepsize.SHEET_SPACING = kept
    return r, time.perf_counter() - t0


LANDING = "landing (dense off)"


def modes(dt_maxes):
    """{label: (numerics, free-sheet bound)}: landing on every save time, dense at each dt_max,
    and dense at the largest dt_max without the free sheet's bound (the default tolerances)."""
    out = {LANDING: (wp.landing(), stepsize.SHEET_SPACING)}
    out.update({f"dense, dt_max {d:g}": (Numerics(dense=True, dt_max=d), stepsize.SHEET_SPACING)
                for d in dt_maxes})
    d = max(dt_maxes)
    out[f"dense, dt_max {d:g}, no free-sheet bound"] = (Numerics(dense=True, dt_max=d), np.inf)
    return out


def rel(a, b):
    if a is None or b is None:
        return np.nan
    return abs(a / b - 1.0) if b else abs(a - b)


def part_interpolation(dt_maxes, tf=60.0):
    lines = ["| run | dt_max | frames compared | zeta error / tolerance | lift error / max lift |",
             "|---|---|---|---|---|"]
    for name in ("calm", "marginal"):
        p = RUNS[name]
        st = steady_of(p)
        for d in dt_maxes:
            num = Numerics(dense=True, dt_max=d)
            with landing_references(num.save_dt) as refs:
                r, _ = tack(st, p, tf, num)
            plain, _ = tack(st, p, tf, num)
            same = all(np.array_equal(r.series[k], plain.series[k], equal_nan=True)
                       for k in ("x", "y", "lift", "p"))
            ez, el, n = interpolation_errors(r, refs, num)
            row = (f"| {name} | {d:g} | {n} | {ez:.3g} | {el:.2e} |"
                   + ("" if same else " (the references changed the run)"))
            lines.append(row)
            print(row, flush=True)
    return lines


def summary_row(r, wall):
    s = summarize(r)
    return dict(wall=wall, steps=r.attrs["n_steps"], y_dist=s["y_dist"], t1=s["t1"],
                lift=s["lift"], y_defl=s["y_defl"], flip=s["flip"], osc=s["oscillating"])


def part_calm(dt_maxes, tf):
    p = RUNS["calm"]
    st = steady_of(p)
    lines = [f"calm tack ({', '.join(f'{k} = {v:g}' for k, v in p.items())}) to t_f = {tf:g}:",
             "",
             "| mode | steps | wall s | y_dist | t1 | lift | y_defl | rel. diff. y_dist, t1, "
             "lift, y_defl |", "|---|---|---|---|---|---|---|---|"]
    rows = {}
    for mode, (num, spacing) in modes(dt_maxes).items():
        tack(st, p, 2.0, num)      # kernels loaded
        r, wall = tack(st, p, tf, num, spacing)
        for _ in range(REPEATS - 1):
            wall = min(wall, tack(st, p, tf, num, spacing)[1])
        rows[mode] = s = summary_row(r, wall)
        b = rows[LANDING]
        diffs = ", ".join(f"{rel(s[k], b[k]):.1e}" for k in ("y_dist", "t1", "lift", "y_defl"))
        row = (f"| {mode} | {s['steps']} | {wall:.2f} | {s['y_dist']:.6f} | "
               f"{_f(s['t1'])} | {s['lift']:.6f} | {s['y_defl']:.6f} | {diffs} |")
        lines.append(row)
        print(row, flush=True)
    return lines


def _f(x, fmt=".4f"):
    return "—" if x is None else format(x, fmt)


#: The sample's reference: landing at a tolerance ten times tighter than the default's.
REFERENCE = f"landing at rtol = {Numerics().rtol / 10:g}, atol = {Numerics().atol / 10:g}"
KEYS = ("y_dist", "y_defl", "lift", "t1")


def part_sample(dt_maxes, tf):
    ms = modes(dt_maxes)
    ms[REFERENCE] = (wp.landing(rtol=Numerics().rtol / 10, atol=Numerics().atol / 10),
                     stepsize.SHEET_SPACING)
    out = {m: [] for m in ms}
    steadies = {}
    for p in sample():
        key = (p["R3"], p["T0"], p["A"])
        if key not in steadies:
            steadies[key] = steady_of(p)
        for mode, (num, spacing) in ms.items():
            r, wall = tack(steadies[key], p, tf, num, spacing)
            out[mode].append(summary_row(r, wall))
        print(len(out[REFERENCE]) - 1, p, " | ".join(
            f"{m}: {o[-1]['wall']:.2f} s {o[-1]['steps']} {o[-1]['flip']} "
            f"y_dist {o[-1]['y_dist']:.6f} t1 {_f(o[-1]['t1'])}" for m, o in out.items()),
            flush=True)
    base, ref = out[LANDING], out[REFERENCE]

    def worst(rows, against):
        d = {k: [rel(r[k], b[k]) for r, b in zip(rows, against)] for k in KEYS}
        return {k: (np.nanmax(v), int(np.nanargmax(v))) for k, v in d.items()}

    lines = [f"24-run sample of benchmarks/sample_speed.py to t_f = {tf:g} (runs numbered 0-23 "
             "in its order); the largest relative difference over the runs (and the run), "
             "against landing and against the reference "
             f"({REFERENCE}):",
             "",
             "| mode | median wall s | total steps | against landing: y_dist, y_defl, lift, t1 "
             "| against the reference: y_dist, y_defl, lift, t1 | runs of another class or "
             "oscillation flag than landing |", "|---|---|---|---|---|---|"]
    for mode, rows in out.items():
        wd, wr = worst(rows, base), worst(rows, ref)
        other = [i for i, (r, b) in enumerate(zip(rows, base))
                 if r["flip"] != b["flip"] or r["osc"] != b["osc"]]
        cells = [", ".join(f"{w[k][0]:.1e} ({w[k][1]})" for k in KEYS) for w in (wd, wr)]
        lines.append(f"| {mode} | {np.median([r['wall'] for r in rows]):.2f} | "
                     f"{sum(r['steps'] for r in rows)} | {cells[0]} | {cells[1]} | "
                     f"{', '.join(map(str, other)) or 'none'} |")
        print(lines[-1], flush=True)
    return lines


#: The work-precision cases (c) and (d) of benchmarks/work_precision.py and the steps of their
#: fixed-step references there.
REFERENCE_DT = {"c": 0.00125, "d": 0.0025}


def part_criteria(dt_maxes):
    cases = {}
    for case, dt in REFERENCE_DT.items():
        q = wp.TACKS[case]
        steady = simulate_steady(q["R3"], q["T0"], q["A"], progress=False)
        cases[case] = (steady, wp.tack(case, wp.reference_numerics(dt, Numerics().R2), steady))
    lines = ["| mode | (a) Wagner, largest error at t >= 2 | (c) marginal flip time | "
             "(d) heavy: y_dist, lift |", "|---|---|---|---|"]
    for mode, (num, spacing) in modes(dt_maxes).items():
        kept, stepsize.SHEET_SPACING = stepsize.SHEET_SPACING, spacing
        try:
            a = wp.wagner(num)["err"]
            err = {case: (wp.error(case, wp.tack(case, num, steady), ref), ref)
                   for case, (steady, ref) in cases.items()}
        finally:
            stepsize.SHEET_SPACING = kept
        lines.append(f"| {mode} | {100 * a:.2f} % | {100 * err['c'][0]:.3f} % | "
                     f"{100 * err['d'][0]:.3f} % |")
        print(lines[-1], flush=True)
    lines += ["", "References (benchmarks/work_precision.py): fixed segment steps, (c) dt = "
              f"{REFERENCE_DT['c']:g}, t_cross = {cases['c'][1]['t_cross']:.4f}; (d) dt = "
              f"{REFERENCE_DT['d']:g}; the steady shapes and runs at the default R2."]
    p = RUNS["calm"]
    r, _ = tack(steady_of(p), p, 100.0, Numerics(dense=True, dt_max=max(dt_maxes)))
    S = r.series
    worst = 0.0
    for snap in unpack_snapshots(r.wake_snapshots):
        i = int(np.argmin(np.abs(S["t"] - snap["t"])))
        assert S["t"][i] == snap["t"]
        worst = max(worst, abs(S["gamma_bound"][i] + snap["gamma"].sum()))
    lines += ["", f"Kelvin, dense tack (calm, t_f = 100, dt_max = {max(dt_maxes):g}), at its "
              f"{len(unpack_snapshots(r.wake_snapshots))} free-sheet snapshots: largest "
              f"|Gamma_b + sum Gamma_wake| / max |Gamma_b| = "
              f"{worst / np.abs(S['gamma_bound']).max():.1e}"]
    print(lines[-1], flush=True)
    return lines


PARTS = {"interpolation": part_interpolation, "calm": part_calm, "sample": part_sample,
         "criteria": part_criteria}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", nargs="+", choices=tuple(PARTS), default=list(PARTS))
    ap.add_argument("--tf", type=float, default=500.0,
                    help="final time of the calm tack and of the sample's (default 500)")
    ap.add_argument("--dt-max", type=float, nargs="+", default=[0.1, 0.3, 1.0])
    ap.add_argument("--write", action="store_true",
                    help="put each part's table into docs/performance.md")
    args = ap.parse_args()
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    head = f"machine: {machine()}"
    print(head, flush=True)
    for name in args.parts:
        f = PARTS[name]
        lines = f(args.dt_max, args.tf) if name in ("calm", "sample") else f(args.dt_max)
        if args.write:
            write_block(ROOT / "docs" / "performance.md", f"dense_output_{name}",
                        "\n".join([head, ""] + lines))


if __name__ == "__main__":
    main()
