"""Flip-boundary search: where along one parameter a tack's flip class changes.

A boundary point fixes every tack parameter but one, the varied one v in [lo, hi]. The
search (docs/diagnostics.md, "Flip-boundary maps"):

1. a coarse scan at `scan` values of v, equispaced in v (linear) or in log v (log);
2. every pair of neighbouring scan values whose classes differ is a bracket; each is
   bisected (arithmetic or geometric midpoint) until it is at most `tol` wide: tol in the
   units of v (linear) or as a fraction of v, hi/lo - 1 (log);
3. a midpoint whose class is that of neither end splits the bracket in two, and both
   halves are bisected: every transition the trials meet is reported, not only the first.

Classes (`trial_class`): the flip rule of `solver.diagnostics.classify_flip` (flipped,
not_flipped, indeterminate), with 'oscillating' (the diagnostics' oscillation flag) and
'failed' (a run that did not complete) as classes of their own, so that a bracket
holding one is never resolved silently.

`search` only sees `evaluate(v) -> class`; running or reusing the trial runs is the
caller's job (workflow/scripts/flipmap_point.py), so the search is tested on analytic
boundaries (tests/test_flipmap.py).
"""
from dataclasses import asdict, dataclass
import math
from pathlib import Path
import time

from .diagnostics import FLIPPED, INDETERMINATE, NOT_FLIPPED, summarize
from .ranges import DEFAULTS

OSCILLATING = "oscillating"
FAILED = "failed"
CLASSES = (NOT_FLIPPED, FLIPPED, OSCILLATING, INDETERMINATE, FAILED)
SCALES = ("linear", "log")
MIN_SCAN = 6
#: Trial values are rounded to this many significant digits, so that run names stay short
#: and a value is the same run whichever bracket asks for it.
SIGNIFICANT = 6


def trial_class(summary):
    """Class of one trial from its summary (`solver.diagnostics.summarize`)."""
    if summary.get("status") != "completed":
        return FAILED
    if summary.get("oscillating"):
        return OSCILLATING
    return summary.get("flip") or INDETERMINATE


def rounded(v):
    """v to SIGNIFICANT significant digits."""
    return float(f"{float(v):.{SIGNIFICANT}g}")


def scan_values(lo, hi, n, scale):
    """n values from lo to hi (both included), equispaced in v or in log v."""
    if n < 2:
        raise ValueError(f"scan needs at least 2 values, got {n}")
    if scale == "log":
        a, b = math.log(lo), math.log(hi)
        return [rounded(math.exp(a + (b - a) * k / (n - 1))) for k in range(n)]
    return [rounded(lo + (hi - lo) * k / (n - 1)) for k in range(n)]


def width(lo, hi, scale):
    """Bracket width in the units of tol: hi - lo (linear) or hi/lo - 1 (log)."""
    return hi / lo - 1.0 if scale == "log" else hi - lo


def midpoint(lo, hi, scale):
    return rounded(math.sqrt(lo * hi) if scale == "log" else 0.5 * (lo + hi))


@dataclass
class Transition:
    """One change of class between two neighbouring trials lo < hi of a boundary point."""
    lo: float
    hi: float
    class_lo: str
    class_hi: str
    n_bisect: int = 0     # trials spent inside the bracket of the coarse scan it came from
    reason: str = ""      # why the bracket is wider than tol ('' when it is not)

    @property
    def direction(self):
        return f"{self.class_lo}->{self.class_hi}"

    def flags(self):
        ends = (self.class_lo, self.class_hi)
        return {"with_indeterminate": INDETERMINATE in ends, "with_oscillating": OSCILLATING in ends,
                "with_failed": FAILED in ends}

    def row(self, scale, tol):
        w = width(self.lo, self.hi, scale)
        out = asdict(self)
        out.update(mid=midpoint(self.lo, self.hi, scale), width=w, within_tol=w <= tol * (1 + 1e-9),
                   direction=self.direction, **self.flags())
        return out


def search(evaluate, lo, hi, scan, tol, scale="linear", max_trials=60, log=None):
    """Coarse scan + bisection of every class change; returns (transitions, trials).

    evaluate(v) -> class (one of CLASSES) runs or reuses the trial at v; each value is
    evaluated once. trials is the list of (v, class, stage) in the order run, stage
    'scan' or 'bisect'. A bracket left wider than tol (trial budget `max_trials` spent, or
    neighbours that round to the same value) keeps its reason in Transition.reason.
    """
    if scale not in SCALES:
        raise ValueError(f"scale must be one of {SCALES}, got {scale!r}")
    if not (lo < hi) or (scale == "log" and lo <= 0.0):
        raise ValueError(f"range [{lo:g}, {hi:g}] must have lo < hi (and lo > 0 on a log scale)")
    if scan < MIN_SCAN:
        raise ValueError(f"scan must be at least {MIN_SCAN}, got {scan}")
    if not tol > 0.0:
        raise ValueError(f"tol must be > 0, got {tol:g}")
    classes, trials = {}, []

    def run(v, stage):
        if v not in classes:
            c = evaluate(v)
            if c not in CLASSES:
                raise ValueError(f"evaluate({v:g}) returned {c!r}, not one of {CLASSES}")
            classes[v] = c
            trials.append((v, c, stage))
            if log:
                log(f"{stage:6s} {v:<12g} {c}")
        return classes[v]

    values = scan_values(lo, hi, scan, scale)
    for v in values:
        run(v, "scan")
    todo = [(a, b) for a, b in zip(values, values[1:]) if classes[a] != classes[b]]
    done = []
    spent = {}           # coarse bracket -> bisection trials in it
    origin = {b: b for b in todo}
    while todo:
        a, b = todo.pop(0)
        root = origin[(a, b)]
        if width(a, b, scale) <= tol * (1 + 1e-9):
            done.append(Transition(a, b, classes[a], classes[b], spent.get(root, 0)))
            continue
        m = midpoint(a, b, scale)
        if not a < m < b:
            done.append(Transition(a, b, classes[a], classes[b], spent.get(root, 0),
                                   f"values closer than {SIGNIFICANT} significant digits"))
            continue
        if len(trials) >= max_trials:
            done.append(Transition(a, b, classes[a], classes[b], spent.get(root, 0),
                                   f"trial budget of {max_trials} spent"))
            continue
        c = run(m, "bisect")
        spent[root] = spent.get(root, 0) + 1
        halves = [(a, m)] if c == classes[b] else [(m, b)] if c == classes[a] else [(a, m), (m, b)]
        for h in halves:
            origin[h] = root
        todo[:0] = halves
    done.sort(key=lambda tr: tr.lo)
    return done, trials


def class_at(v, trials, brackets):
    """Class the map gives at v, from the trials [(v, class), ...] and brackets [(lo, hi), ...]
    of one boundary point: that of the trials around v; None inside a bracket or outside
    the scanned range."""
    ordered = sorted((float(tv), c) for tv, c in trials)
    if not ordered or v < ordered[0][0] or v > ordered[-1][0]:
        return None
    if any(lo < v < hi for lo, hi in brackets):
        return None
    return [c for tv, c in ordered if tv <= v][-1]


class Trials:
    """Runs or reuses the trial runs of one boundary point, and records them.

    steady_run(A, R3, T0) gives the path and the `solver.api.prepare` parameters of a
    trial's steady run, tack_path(spec) the usual result path of a trial; a result that
    exists is read, not recomputed, so an interrupted search repeats no finished trial.
    New runs take the command line's path (`api.prepare`, then `api.run`: bad input raises
    `solver.ranges.InputError` before anything runs) and are written atomically.
    `__call__` is the `evaluate` of `search`; `rows` holds one dict per trial.
    """

    def __init__(self, point, vary, numerics, steady_run, tack_path, t_i=DEFAULTS.t_i,
                 t_f=DEFAULTS.tack_t_f, log=print):
        self.point, self.vary, self.numerics = dict(point), vary, numerics
        self.steady_run, self.tack_path = steady_run, tack_path
        self.t_i, self.t_f, self.log = t_i, t_f, log
        self.rows = []

    def spec(self, v):
        out = dict(self.point)
        out[self.vary] = float(v)
        return out

    def _initial(self, spec):
        from . import api, io    # here, not above: the workflow imports this module at DAG time
        path, params = self.steady_run(spec["A"], spec["R3"], spec["T0"])
        if not Path(path).exists():
            res = api.run(api.prepare("steady", self.numerics, **params), progress=False)
            io.write_result(path, res)
            self.log(f"  wrote steady shape {path} ({res.attrs['status']})")
        return path

    def prepare(self, v):
        """The checked tack run of the trial at v (`solver.api.prepare`; the steady shape it
        starts from is computed first when it is new)."""
        from . import api
        spec = self.spec(v)
        return api.prepare("tack", self.numerics, initial=self._initial(spec), R1=spec["R1"],
                           tack_time=spec["tack_time"], xi=spec["xi"], sigma=spec["sigma"],
                           chord=spec["chord"], t_i=self.t_i, tf=self.t_f)

    def __call__(self, v):
        from . import api, io
        spec = self.spec(v)
        path = self.tack_path(spec)
        reused = Path(path).exists()
        t0 = time.perf_counter()
        if not reused:
            io.write_result(path, api.run(self.prepare(v), progress=False))
        summary = summarize(io.load(path))
        c = trial_class(summary)
        self.rows.append(dict(value=float(v), **spec, status=summary.get("status"),
                              t_reached=summary.get("t_reached"), y_dist=summary.get("y_dist"),
                              flip=summary.get("flip"), oscillating=summary.get("oscillating"),
                              **{"class": c}, reused=reused, wall_s=time.perf_counter() - t0,
                              path=str(path)))
        return c
