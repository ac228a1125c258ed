"""Dense output (`Numerics.dense`): its interpolation error, and steps, wall time and accuracy
against the default, which lands on every save time.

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
   of the last frame, by mode (default; dense at each dt_max), with the relative differences
   from the default; the wall time is the least of REPEATS runs.
   A last mode runs dense output at the largest dt_max without the free sheet's step bound
   (`stepsize.SHEET_SPACING` = inf), to show what the bound costs and what it saves.
3. sample: the 24 tacks of benchmarks/sample_speed.py to t_f, same columns summarised: median
   wall, total steps, and the largest relative differences of y_dist, y_defl, lift and t1 from
   the default (runs that flip or oscillate in one mode and not in the other are named).
4. wagner: Wagner's impulsive start (benchmarks/wagner_table.py's case) by mode: the largest
   error of L(t)/(2 pi sin A) against Phi(t) at the tabulated t >= 2; and Kelvin's theorem in
   a dense tack (the calm one to t = 100, dt_max = 1): |Gamma_b + the free sheet's total| at
   every free-sheet snapshot (where the steps land), over the largest |Gamma_b|.
With --write, the tables of parts 1-3 go into docs/performance.md (block dense_output), part
4's into block dense_output_wagner.
"""
import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402
from sample_speed import sample  # noqa: E402
from step_profile import RUNS  # noqa: E402

from solver.api import WAGNER_PHI, simulate_impulsive_plate, simulate_steady, simulate_tack  # noqa: E402,E501
from solver.io import unpack_snapshots  # noqa: E402
from solver.diagnostics import summarize  # noqa: E402
from solver.forces import forces  # noqa: E402
from solver.numerics import Numerics  # noqa: E402
from solver import stepsize  # noqa: E402
from solver.simulation import Simulation  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
#: The calm tack's wall time is the least of this many runs (other processes only add).
REPEATS = 3


def landing_references(save_dt):
    """A context that, before every commit of a step t_n -> t_n + h that passes save times
    T = k save_dt, attempts the step t_n -> T from the same state (no commit) and records its
    zeta and lift in the returned dict {T: (zeta, lift)}; the committed attempt is then tried
    again (the same operations: the state is untouched), so that the run goes on as without."""
    refs = {}
    real = Simulation.commit

    def commit(self, att, t=None):
        t0 = self.t
        k0 = int(np.floor(t0 / save_dt + 1e-9)) + 1
        Ts = [k * save_dt for k in range(k0, int(np.ceil(att.t1 / save_dt)) + 1)
              if t0 < k * save_dt < att.t1 - 1e-9 * save_dt]
        for T in Ts:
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


def modes(dt_maxes):
    """{label: (numerics, free-sheet bound)}: the default, dense at each dt_max, and dense at
    the largest dt_max without the free sheet's bound."""
    out = {"default (landing)": (Numerics(), stepsize.SHEET_SPACING)}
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
            row = f"| {name} | {d:g} | {n} | {ez:.3g} | {el:.2e} |" + ("" if same else " (run changed!)")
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
        b = rows["default (landing)"]
        diffs = ", ".join(f"{rel(s[k], b[k]):.1e}" for k in ("y_dist", "t1", "lift", "y_defl"))
        row = (f"| {mode} | {s['steps']} | {wall:.2f} | {s['y_dist']:.6f} | "
               f"{_f(s['t1'])} | {s['lift']:.6f} | {s['y_defl']:.6f} | {diffs} |")
        lines.append(row)
        print(row, flush=True)
    return lines


def _f(x, fmt=".4f"):
    return "—" if x is None else format(x, fmt)


def part_sample(dt_maxes, tf):
    ms = modes(dt_maxes)
    out = {m: [] for m in ms}
    steadies = {}
    for p in sample():
        key = (p["R3"], p["T0"], p["A"])
        if key not in steadies:
            steadies[key] = steady_of(p)
        for mode, (num, spacing) in ms.items():
            r, wall = tack(steadies[key], p, tf, num, spacing)
            out[mode].append(summary_row(r, wall))
        print(p, " | ".join(f"{m}: {out[m][-1]['wall']:.2f} s {out[m][-1]['steps']} "
                            f"{out[m][-1]['flip']}" for m in ms), flush=True)
    base = out["default (landing)"]
    lines = [f"24-run sample of benchmarks/sample_speed.py to t_f = {tf:g}:", "",
             "| mode | median wall s | total steps | max rel. diff. y_dist | y_defl | lift "
             "| t1 | runs of another class or oscillation flag |",
             "|---|---|---|---|---|---|---|---|"]
    for mode, rows in out.items():
        d = {k: max(rel(r[k], b[k]) for r, b in zip(rows, base)) for k in
             ("y_dist", "y_defl", "lift", "t1")}
        other = [i for i, (r, b) in enumerate(zip(rows, base))
                 if r["flip"] != b["flip"] or r["osc"] != b["osc"]]
        lines.append(f"| {mode} | {np.median([r['wall'] for r in rows]):.2f} | "
                     f"{sum(r['steps'] for r in rows)} | {d['y_dist']:.1e} | {d['y_defl']:.1e} "
                     f"| {d['lift']:.1e} | {d['t1']:.1e} | "
                     f"{', '.join(map(str, other)) or 'none'} |")
        print(lines[-1], flush=True)
    return lines


def part_wagner(dt_maxes):
    lines = ["| mode | largest Wagner error at t >= 2 | at t = 1 |", "|---|---|---|"]
    for mode, (num, spacing) in modes(dt_maxes).items():
        kept, stepsize.SHEET_SPACING = stepsize.SHEET_SPACING, spacing
        try:
            t, p, _, _ = simulate_impulsive_plate(2.0, 20.0, num)
        finally:
            stepsize.SHEET_SPACING = kept
        errs = {tt: np.interp(tt, t, p) / phi - 1 for tt, phi in WAGNER_PHI.items()}
        late = max(abs(e) for tt, e in errs.items() if tt >= 2.0)
        lines.append(f"| {mode} | {100 * late:.2f} % | {100 * errs[1.0]:+.2f} % |")
        print(lines[-1], flush=True)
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", nargs="+", choices=("interpolation", "calm", "sample", "wagner"),
                    default=["interpolation", "calm", "sample", "wagner"])
    ap.add_argument("--tf", type=float, default=500.0)
    ap.add_argument("--dt-max", type=float, nargs="+", default=[0.1, 0.3, 1.0])
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    lines = [f"machine: {machine()}", ""]
    print(lines[0], flush=True)
    if "interpolation" in args.parts:
        lines += part_interpolation(args.dt_max) + [""]
    if "calm" in args.parts:
        lines += part_calm(args.dt_max, args.tf) + [""]
    if "sample" in args.parts:
        lines += part_sample(args.dt_max, args.tf) + [""]
    if args.write and len(lines) > 2:
        write_block(ROOT / "docs" / "performance.md", "dense_output", "\n".join(lines).rstrip())
    if "wagner" in args.parts:
        wagner = [lines[0], ""] + part_wagner(args.dt_max)
        if args.write:
            write_block(ROOT / "docs" / "performance.md", "dense_output_wagner",
                        "\n".join(wagner))


if __name__ == "__main__":
    main()
