"""Reading results for the figures: runs that may be missing, failed or short.

Figures never call the solver. A result file is read once with `solver.io.load`
(read-only); its scalar diagnostics (y_defl, y_dist, t1, t2, t3, flip class, lift,
kappa_bar ...) come from `solver.diagnostics.summarize`, so that every figure, table and
report uses the same definitions; so do values at a given alpha, the tangent angle of
a snapshot and the arc lift. What is computed here is only what a plot needs beyond
that: time windows, the tack interval and labels. Tables are computed by `solver.tables`
and read back with `read_table` / `column` (`solver.tables.frame`).
"""
import logging
import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from solver import diagnostics
from solver import io as sio
from solver.ranges import TACK_KEYS
from solver.tables.frame import column, read_table  # noqa: F401  (the figures' table access)
from solver.tables.groups import SWEEP_KEYS

log = logging.getLogger("figures")

PARAM_LABELS = {"R1": "R_1", "R3": "R_3", "T0": "T_0", "A": "A", "tack_time": "\\Delta t",
                "xi": "\\xi", "sigma": "\\sigma", "chord": "C"}


@dataclass
class Run:
    """One result file as the figures see it. `result` is None when it could not be read."""
    path: str
    result: object = None
    attrs: dict = field(default_factory=dict)
    error: str = ""
    _summary: dict = None

    # --- state -------------------------------------------------------------------------
    @property
    def ok(self):
        """True when there is data to draw (a failed run still has data up to t_reached)."""
        return self.result is not None and self.t.size > 0

    @property
    def status(self):
        if self.result is None:
            return "missing"
        return str(self.attrs.get("status", "completed"))

    @property
    def failed(self):
        return self.status == "failed"

    def __getitem__(self, key):
        return self.attrs.get(key, float("nan"))

    def param(self, key, default=float("nan")):
        v = self.attrs.get(key, default)
        try:
            return float(v)
        except (TypeError, ValueError):
            return default

    # --- series --------------------------------------------------------------------------
    def _series(self, name):
        if self.result is None or name not in self.result.series:
            return np.empty((0,))
        return np.asarray(self.result.series[name])

    @property
    def t(self):
        return self._series("t")

    @property
    def alpha(self):
        if self.result is None:
            return np.empty((0,))
        return np.asarray(self.result.alpha, dtype=float)

    @property
    def x(self):
        return self._series("x")

    @property
    def y(self):
        return self._series("y")

    @property
    def p(self):
        return self._series("p")

    @property
    def theta_te(self):
        return self._series("theta")

    @property
    def t_end(self):
        t = self.t
        return float(t[-1]) if t.size else float("nan")

    # --- diagnostics ------------------------------------------------------------------
    @property
    def summary(self):
        """`solver.diagnostics.summarize` of this run (NaNs where it cannot be computed)."""
        if self._summary is None:
            self._summary = {k: self.attrs.get(k) for k in TACK_KEYS if k in self.attrs}
            self._summary.update(status=self.status, t_reached=self.attrs.get("t_reached"))
            if self.result is not None:
                try:
                    with np.errstate(all="ignore"), warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        self._summary.update(diagnostics.summarize(self.result))
                except Exception as exc:  # a figure must still render a bad run
                    log.warning("summarize(%s) failed: %s", self.path, exc)
        return self._summary

    def value(self, key):
        v = self.summary.get(key)
        try:
            return float(v)
        except (TypeError, ValueError):
            return float("nan")

    @property
    def flip(self):
        f = self.summary.get("flip")
        return f if isinstance(f, str) else None

    @property
    def oscillating(self):
        """The summary's oscillation flag: True, False, or None when it was not computed."""
        v = self.summary.get("oscillating")
        return v if isinstance(v, bool) else None

    @property
    def settled_flip(self):
        """Fig. 7's mark class, `settled_flip(flip, oscillating)` of this run."""
        return settled_flip(self.flip, self.oscillating)

    # --- helpers for plots ---------------------------------------------------------------
    def index_at(self, time):
        """Index of the saved step nearest to `time` (clipped to the saved range)."""
        t = self.t
        return int(np.clip(np.searchsorted(t, time), 0, t.size - 1)) if t.size else 0

    def window(self, t0=None, t1=None):
        """Boolean mask of the saved steps with t0 <= t <= t1."""
        t = self.t
        lo = -np.inf if t0 is None else t0
        hi = np.inf if t1 is None else t1
        return (t >= lo - 1e-12) & (t <= hi + 1e-12)

    def y_at(self, a0):
        """y(a0, t) for all saved t, spectrally interpolated in alpha (e.g. a0 = -1/2: y_1/4)."""
        if not self.ok:
            return np.empty((0,))
        return np.asarray(diagnostics.y_at(self.y, float(a0)), dtype=float).reshape(-1)

    def tangent_angle(self, k):
        """Local tangent angle theta(alpha) (radians) of snapshot k, from d zeta / d alpha."""
        return np.asarray(diagnostics.tangent_angle(self.x[k], self.y[k]), dtype=float)

    def tangent_extremum(self, k):
        """(alpha*, theta*) of the interior extremum of theta(alpha) (fig. 8's orange dot)."""
        return diagnostics.tangent_extremum(self.x[k], self.y[k])

    def tack_window(self):
        """(start, end) of the tack: where Theta(t) leaves -A, plus tack_time.

        Read from the saved Theta(t) so that the slack sail (whose tack starts after the
        chord shortening) is handled like any other run; falls back to t_i.
        """
        dt = self.param("tack_time")
        ti = self.param("t_i", 5.0)
        th, t, A = self.theta_te, self.t, math.radians(self.param("A", 0.0))
        if th.size and A > 0:
            moved = np.nonzero(np.abs(th + A) > 1e-4 * A)[0]
            if moved.size and moved[0] > 0:
                ti = float(t[moved[0] - 1])
        return ti, ti + (dt if np.isfinite(dt) else 0.0)

    def label(self, keys=SWEEP_KEYS):
        parts = []
        for k in keys:
            v = self.attrs.get(k)
            if v is None:
                continue
            parts.append(f"${PARAM_LABELS[k]}$={fmt_num(v)}{'°' if k == 'A' else ''}")
        return ", ".join(parts)


def fmt_num(v):
    """Short label for a parameter value: 0.01 -> 10^-2, 0.5 -> 0.5, 80 -> 80."""
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v)
    if v > 0:
        e = math.log10(v)
        if abs(e - round(e)) < 1e-9 and (v < 0.1 or v >= 100):
            return f"$10^{{{int(round(e))}}}$"
    return f"{v:g}"


def settled_flip(flip, oscillating):
    """The flip class of a run that has settled, 'indeterminate' for one that has not.

    'flipped' / 'not_flipped' only when the run is not oscillating (oscillating is False);
    a run that keeps oscillating, whose flag could not be computed (ended before t = 150)
    or whose flip class is already indeterminate gives 'indeterminate' (fig. 7's "?").
    None when there is no flip class.
    """
    if flip is None:
        return None
    if oscillating is False and flip in (diagnostics.FLIPPED, diagnostics.NOT_FLIPPED):
        return flip
    return diagnostics.INDETERMINATE


def load_run(path):
    """Read one result file; never raises (a missing or broken file gives an empty Run)."""
    path = str(path)
    try:
        res = sio.load(path)
    except sio.ResultFileError as exc:
        return Run(path=path, error=str(exc))
    return Run(path=path, result=res, attrs=dict(res.attrs))


def load_panels(inputs):
    """{panel: [paths]} -> {panel: [Run]} in the same order."""
    return {k: [load_run(p) for p in (v or [])] for k, v in (inputs or {}).items()}


def panel_runs(runs, key, n):
    """The runs of panel `key` padded with None to length n (quick preset: only run 1)."""
    lst = list(runs.get(key, []))[:n]
    return lst + [None] * (n - len(lst))


def fliptimes_text(run):
    """'[t1, t2, t3]' with '>=t_f' where a measure reaches the end of the run."""
    if run is None or not run.ok:
        return ""
    tf = run.t_end
    out = []
    for k in ("t1", "t2", "t3"):
        v = run.value(k)
        if not np.isfinite(v):
            out.append("–")
        elif k != "t1" and v >= tf - 1e-9:
            out.append(f"≥{tf:g}")
        else:
            out.append(f"{v:.1f}")
    return "[" + ", ".join(out) + "]"


def arc_shape(kappa, theta, side=1.0, n=101, chord=2.0):
    """Minor circular arc of curvature `kappa` (appendix B) between -1 and -1 + chord e^{i theta}.

    `side` = +1 puts the arc to the left of the chord (above it for theta = 0). Returns (x, y).
    """
    h = chord / 2.0
    u = np.linspace(-h, h, n)
    if kappa <= 1e-12:
        v = np.zeros_like(u)
    else:
        R = max(1.0 / kappa, h)
        v = np.sqrt(R * R - u * u) - np.sqrt(R * R - h * h)
    z = (u + 1j * side * v) * np.exp(1j * theta) + (-1.0 + h * np.exp(1j * theta))
    return z.real, z.imag


def major_arc_shape(kappa, theta, side=1.0, n=201, chord=2.0):
    """The other arc of the same curvature through the same ends (more than half a circle)."""
    h = chord / 2.0
    R = max(1.0 / max(kappa, 1e-12), h)
    phi0 = math.asin(min(h / R, 1.0))
    phi = np.linspace(-(math.pi - phi0), math.pi - phi0, n)
    c = math.sqrt(max(R * R - h * h, 0.0))
    w = R * np.sin(phi) + 1j * side * (R * np.cos(phi) + c)
    w = -w.real + 1j * w.imag
    z = w * np.exp(1j * theta) + (-1.0 + h * np.exp(1j * theta))
    return z.real, z.imag
