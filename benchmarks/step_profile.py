"""Where an adaptive tack's time goes, per part of a step, for a calm, a marginal and a heavy run.

    python benchmarks/step_profile.py [--tf 500] [--runs calm marginal heavy] [--no-dense] [--write-docs]

Each run is a tack at the default numerics from its steady shape, computed three times after
a short warm-up run has loaded (or compiled) every numba kernel:
1. uninstrumented: the wall time of `simulate_tack` and of `solver.io.write_result`;
2. under cProfile: tottime/cumtime of the step's functions. Every numba kernel called from
   Python is one profiled call, so its time is its own; Python functions pay the profiler
   per call and are inflated;
3. unit costs, on states of the run's own solves (the arguments of three `membrane.newton`
   calls, a quarter, half and three quarters into the run, copied under cProfile): one
   residual evaluation (`membrane.evaluate`) and one Jacobian build (`membrane.jacobian`, the finite-difference
   columns, and its inversion), each timed in a compiled loop, so that their cost is the
   one inside `newton`; and one call from Python of a compiled function that does nothing
   with `newton`'s arguments, the unboxing every call of `newton` pays. Each is the least of
   25 or 50 repeats at each of the three states: what other processes on the machine add
   goes to the rest of `newton`.
`newton` is one compiled function: its residual evaluations, Jacobian builds and calls are
the run's counts (n_residuals, n_jacobians, calls under cProfile) times those unit costs,
and the rest of its time is "linear solves and updates" (the inverse Jacobian's products,
Broyden updates, the iteration's small allocations).
The table gives, per run, each part's share and microseconds per accepted step under
cProfile, and the same scaled to the uninstrumented wall time: the kernels' times are kept,
the Python parts are scaled by one factor so that the parts add up to the uninstrumented
`simulate_tack` wall, and the I/O row is the uninstrumented write. Counts (steps, residual
evaluations, Jacobians) do not depend on the machine; the times are indicative.
"""
import argparse
import cProfile
import os
import pstats
import sys
import tempfile
import time
from pathlib import Path
from unittest import mock

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, write_block  # noqa: E402

from solver import simulation  # noqa: E402
from solver._jit import jit  # noqa: E402
from solver.api import simulate_steady, simulate_tack  # noqa: E402
from solver.diagnostics import classify_flip  # noqa: E402
from solver.io import write_result  # noqa: E402
from solver.membrane import evaluate, jacobian  # noqa: E402
from solver.numerics import Numerics  # noqa: E402
from work_precision import landing  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

RUNS = {
    "calm": dict(R1=1.0, R3=10.0, T0=0.1, A=5.0, tack_time=10.0, xi=0.0),
    "marginal": dict(R1=1.0, R3=10.0, T0=1.0, A=10.0, tack_time=10.0, xi=0.0),
    "heavy": dict(R1=100.0, R3=100.0, T0=0.1, A=10.0, tack_time=80.0, xi=0.2),
}

#: (file, function) of the profiled functions; a third entry restricts a function to the
#: calls from the named callers (the trailing edge off a step grid, `Simulation._te`).
NEWTON = ("membrane.py", "newton")
FREE_SHEET = [("bound_sheet.py", "free_sheet_velocities")]
NODES = [("wake.py", "wake_velocity_at")]
UPKEEP = [("wake.py", "coarsen"), ("wake.py", "absorbed_elements"), ("wake.py", "advect"),
          ("wake.py", "absorbed_history_offset")]
LOCAL_ERROR = [("scheme.py", "local_error")]
TE_KINEMATICS = [("simulation.py", "set_grid"), ("kinematics.py", "te_position", ("_te",))]
FRAMES = [("runner.py", "save_frame"), ("dense.py", "frame_at"), ("dense.py", "accepted")]
STEP = [("stepsize.py", "step")]
TACK = [("api.py", "simulate_tack")]
WRITE = [("io.py", "write_result")]

#: Rows of the table: label, and whether the part is compiled (kept when scaling).
PARTS = (("quasi-Newton solve (`membrane.newton`)", True),
         ("- residual evaluations", True),
         ("- Jacobian builds", True),
         ("- the call from Python (unboxing its arguments)", True),
         ("- linear solves and updates (the rest)", True),
         ("free-sheet velocities (`free_sheet_velocities`: Birkhoff-Rott, bound sheet, blob radii)", True),
         ("free sheet on the nodes (`wake_velocity_at`)", True),
         ("free-sheet upkeep (advection, coarsening, blob radii, absorption kernels)", True),
         ("local error (`scheme.BDF2.local_error`)", False),
         ("trailing-edge kinematics (`set_grid`, `te_position`)", False),
         ("saving frames (`save_frame`, `Simulation.frame`; dense output's `frame_at`, `accepted`)", False),
         ("Python glue (rest of `Stepper.step`, `attempt`, `commit`)", False),
         ("run set-up, loop and result assembly (rest of `simulate_tack`)", False),
         ("I/O (`solver.io.write_result`)", False))


@jit
def _repeat_evaluate(n, u, zte, ops, hist, wake, phys, work, F):
    for _ in range(n):
        evaluate(u, zte, ops, hist, wake, phys, True, work, F)


@jit
def _no_op(u, zte, ops, hist, wake, phys, unsteady, work, Jinv, have_jac, weighted, rtol, atol,
           tol, maxit, dU):
    return 0


@jit
def _repeat_jacobian(n, u, zte, ops, hist, wake, phys, work, F0, J):
    for _ in range(n):
        jacobian(u, zte, ops, hist, wake, phys, True, work, F0, J)
        np.linalg.inv(J)


def _copied(x):
    """A deep copy of an argument of `newton` (arrays, and namedtuples of them)."""
    if isinstance(x, np.ndarray):
        return x.copy()
    if isinstance(x, tuple) and hasattr(x, "_fields"):
        return type(x)(*map(_copied, x))
    return x


class _Capture:
    """Stands in for `simulation.newton`: copies the arguments of every `every`-th call."""

    def __init__(self, every=256):
        self.every, self.calls, self.states = every, 0, []
        self.newton = simulation.newton

    def __call__(self, *args):
        if self.calls % self.every == 0:
            self.states.append(_copied(args))
        self.calls += 1
        return self.newton(*args)


def _best_time(f, n, repeats=25):
    """Least over `repeats` of the time per call of f(n) (n calls in one compiled loop): on
    a shared machine the other processes only add to a repeat's time, and short repeats
    find the gaps between them."""
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        f(n)
        best = min(best, (time.perf_counter() - t0) / n)
    return best


def unit_costs(args, n_eval=20, n_jac=1, n_call=200):
    """Seconds per residual evaluation, per Jacobian build (finite differences and
    inversion) at the arguments of one `newton` call, and per call from Python with those
    arguments (their unboxing: some fifty arrays, most in namedtuples)."""
    u, zte, ops, hist, wake, phys, _, work = _copied(args[:8])
    F = np.empty(u.size)
    J = np.empty((u.size, u.size))
    evaluate(u, zte, ops, hist, wake, phys, True, work, F)
    t_eval = _best_time(lambda n: _repeat_evaluate(n, u, zte, ops, hist, wake, phys, work, F),
                          n_eval)
    evaluate(u, zte, ops, hist, wake, phys, True, work, F)
    t_jac = _best_time(lambda n: _repeat_jacobian(n, u, zte, ops, hist, wake, phys, work, F, J),
                       n_jac, repeats=50)
    call_args = _copied(args)

    def calls(n):
        for _ in range(n):
            _no_op(*call_args)
    t_call = _best_time(calls, n_call)
    return t_eval, t_jac, t_call


def _matches(key, file, name):
    return key[0].replace(os.sep, "/").endswith("solver/" + file) and key[2] == name


def cumtime(stats, funcs):
    """Summed cumtime of the profiled functions `funcs` ((file, name[, callers]))."""
    total = 0.0
    for f in funcs:
        for key, (_, _, _, ct, callers) in stats.items():
            if not _matches(key, f[0], f[1]):
                continue
            if len(f) == 2:
                total += ct
            else:
                total += sum(c[3] for k, c in callers.items() if k[2] in f[2])
    return total


def ncalls(stats, func):
    """Calls of one profiled function (file, name)."""
    return sum(v[1] for k, v in stats.items() if _matches(k, *func))


def _capture_time(stats):
    """tottime of `_Capture.__call__` (the profile's own stand-in, not the solver's)."""
    return sum(v[2] for k, v in stats.items()
               if k[2] == "__call__" and k[0].endswith("step_profile.py"))


def profile_run(params, tf, steady=None, numerics=None):
    """Measure one tack (the three passes of the module docstring) at `numerics` (default:
    the default); returns a dict with the run's attrs, flip class, walls, cProfile times and
    unit costs."""
    if steady is None:
        steady = steady_of(params)
    kw = dict(R1=params["R1"], tack_time=params["tack_time"], xi=params["xi"], tf=tf,
              numerics=numerics or Numerics(), progress=False)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "tack.h5"
        t0 = time.perf_counter()
        res = simulate_tack(steady, **kw)
        wall_tack = time.perf_counter() - t0
        t0 = time.perf_counter()
        write_result(path, res)
        wall_write = time.perf_counter() - t0

        capture = _Capture()
        prof = cProfile.Profile()
        with mock.patch.object(simulation, "newton", capture):
            t0 = time.perf_counter()
            prof.enable()
            res_p = simulate_tack(steady, **kw)
            write_result(path, res_p)
            prof.disable()
            wall_prof = time.perf_counter() - t0
    a = res.attrs
    if a["n_steps"] == 0:
        raise SystemExit(f"the tack took no step: {a['status_reason']}")
    if a["n_steps"] != res_p.attrs["n_steps"] or a["n_residuals"] != res_p.attrs["n_residuals"]:
        raise SystemExit("the profiled run took other steps than the uninstrumented one")
    stats = pstats.Stats(prof).stats
    n = len(capture.states)
    # the least over three states of the run: bursts of other work rarely cover all three
    t_eval, t_jac, t_call = np.min([unit_costs(capture.states[k * n // 4]) for k in (1, 2, 3)],
                                   axis=0)
    S = res.series
    return dict(params=params, tf=tf, attrs=dict(a), wall_tack=wall_tack, wall_write=wall_write,
                wall_prof=wall_prof, t_eval=t_eval, t_jac=t_jac, t_call=t_call, stats=stats,
                capture_s=_capture_time(stats),
                cls=(classify_flip(S["t"], S["x"], S["y"]) if a["status"] == "completed"
                     else "failed"))


def parts(run):
    """[(label, seconds under cProfile, seconds scaled to the uninstrumented wall)] in the
    order of PARTS; the rows other than the newton split add up to the whole."""
    st, a = run["stats"], run["attrs"]
    newton = cumtime(st, [NEWTON])
    resid = a["n_residuals"] * run["t_eval"]
    jac = a["n_jacobians"] * run["t_jac"]
    call = ncalls(st, NEWTON) * run["t_call"]
    kernels = [cumtime(st, FREE_SHEET), cumtime(st, NODES), cumtime(st, UPKEEP)]
    python = [cumtime(st, LOCAL_ERROR), cumtime(st, TE_KINEMATICS), cumtime(st, FRAMES)]
    step = cumtime(st, STEP)
    # the stand-in that copies newton's arguments runs inside Stepper.step: not glue
    glue = step - newton - sum(kernels) - python[0] - python[1] - run["capture_s"]
    python += [glue, cumtime(st, TACK) - step - python[2]]
    prof = ([newton, resid, jac, call, newton - resid - jac - call] + kernels + python
            + [cumtime(st, WRITE)])
    factor = max(run["wall_tack"] - newton - sum(kernels), 0.0) / sum(python)
    n_kernel = len(prof) - len(python) - 1
    scaled = prof[:n_kernel] + [p * factor for p in python] + [run["wall_write"]]
    return [(label, p, s) for (label, _), p, s in zip(PARTS, prof, scaled)]


def _cell(seconds, total, steps):
    return f"{100 * seconds / total:.1f} %, {1e6 * seconds / steps:.0f}"


def _describe(name, run):
    p, a = run["params"], run["attrs"]
    steps = a["n_steps"]
    return (f"- {name} (R1 = {p['R1']:g}, R3 = {p['R3']:g}, T0 = {p['T0']:g}, A = {p['A']:g}, "
            f"tack_time = {p['tack_time']:g}, xi = {p['xi']:g}): {a['status']}, {run['cls']}; "
            f"{steps} steps ({a['n_rejected']} rejected), "
            f"{a['n_residuals'] / steps:.2f} residual evaluations and "
            f"{a['n_newton'] / steps:.2f} Newton iterations per step, {a['n_jacobians']} Jacobians; "
            f"wall {run['wall_tack']:.2f} s + {run['wall_write']:.2f} s writing "
            f"(under cProfile {run['wall_prof']:.2f} s); one residual evaluation "
            f"{1e6 * run['t_eval']:.0f} us, one Jacobian build (finite differences, inversion) "
            f"{1e3 * run['t_jac']:.2f} ms, one call of `newton` from Python "
            f"{1e6 * run['t_call']:.0f} us")


def table(runs, tf, landing=False):
    """Markdown: the header lines, one table with two columns per run, one line per run."""
    names = list(runs)
    head = " | ".join(f"{n}: cProfile share, us/step | {n}: scaled share, us/step" for n in names)
    flag, mode = ((" --no-dense", "default numerics with dense output off, dt_max = save_dt")
                  if landing else ("", "default numerics"))
    lines = [f"`python benchmarks/step_profile.py --tf {tf:g} --runs {' '.join(names)}{flag}` "
             f"on {machine()} ({mode}, t_f = {tf:g}):", "",
             f"| part | {head} |", "|---|" + "---|---|" * len(names)]
    rows = {n: parts(r) for n, r in runs.items()}
    for i, (label, _) in enumerate(PARTS):
        cells = []
        for n, r in runs.items():
            steps = r["attrs"]["n_steps"]
            _, p, s = rows[n][i]
            cells += [_cell(p, r["wall_prof"], steps),
                      _cell(s, r["wall_tack"] + r["wall_write"], steps)]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    cells = []
    for n, r in runs.items():
        steps = r["attrs"]["n_steps"]
        cells += [f"{r['wall_prof']:.2f} s, {1e6 * r['wall_prof'] / steps:.0f}",
                  f"{r['wall_tack'] + r['wall_write']:.2f} s, "
                  f"{1e6 * (r['wall_tack'] + r['wall_write']) / steps:.0f}"]
    lines += ["| whole run (tack and write) | " + " | ".join(cells) + " |", ""]
    lines += [_describe(n, r) for n, r in runs.items()]
    lines += ["", "cProfile inflates the Python parts (a cost per call); the scaled columns keep "
              "the compiled kernels' times and scale the Python rows to the uninstrumented wall. "
              "The residual evaluations and Jacobian builds inside `newton` "
              "and the unboxing of its arguments are the run's counts times unit costs timed on "
              "states of the run."]
    return "\n".join(lines)


def steady_of(params):
    """The steady shape a run starts from (not measured)."""
    return simulate_steady(params["R3"], params["T0"], params["A"], progress=False)


def warm_up(params, steady, numerics):
    """Load or compile every kernel a tack and the unit-cost loops use (not measured)."""
    profile_run(params, 1.0, steady, numerics)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tf", type=float, default=500.0, help="final time of each tack (default 500)")
    ap.add_argument("--runs", nargs="+", choices=list(RUNS), default=list(RUNS),
                    help="which runs to profile (default all three: " + ", ".join(
                        f"{n}: " + " ".join(f"{k}={v:g}" for k, v in p.items())
                        for n, p in RUNS.items()) + ")")
    ap.add_argument("--no-dense", action="store_true",
                    help="dense output off: the steps land on every save time, dt_max = save_dt")
    ap.add_argument("--write-docs", action="store_true",
                    help="write the table into docs/performance.md (block BLOCK)")
    ap.add_argument("--block", default="step_profile",
                    help="name of the docs/performance.md block --write-docs fills "
                         "(default step_profile)")
    args = ap.parse_args()
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    print(f"# machine: {machine()}", flush=True)
    num = landing() if args.no_dense else Numerics()
    first = RUNS[args.runs[0]]
    steady = steady_of(first)
    warm_up(first, steady, num)
    runs = {}
    for name in args.runs:
        runs[name] = profile_run(RUNS[name], args.tf, steady if RUNS[name] is first else None,
                                 num)
        print(_describe(name, runs[name]), flush=True)
    text = table(runs, args.tf, args.no_dense)
    print(text)
    if args.write_docs:
        write_block(ROOT / "docs" / "performance.md", args.block, text)


if __name__ == "__main__":
    main()
