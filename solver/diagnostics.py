"""Diagnostics of a run: the paper's measures as functions of arrays, and `summarize`.

Arrays follow docs/hdf5.md: t (nt,), x, y (nt, m) or one frame (m,), on the
Chebyshev-Lobatto nodes alpha_j = -cos(pi j/(m-1)) (node 0 = leading edge at (-1, 0)).
Integrals over alpha use Clenshaw-Curtis weights, derivatives in alpha the spectral
differentiation matrix, values between nodes the spectral (barycentric) interpolant,
all from solver.chebyshev. Definitions, equation numbers, the flip rule and the
handling of failed or short runs: docs/diagnostics.md.

Angles A are in DEGREES (as in the HDF5 attributes); the tangent angle theta and the
arc formulas' internal angles are radians.
"""
from functools import lru_cache
import math

import numpy as np

from . import chebyshev
from .files import plain
from .geometry import CROSSED_REASON
from .numerics import model_text

#: Runs that stopped before this time are excluded from statistics (paper sec. 4).
T_MIN_USABLE = 150.0
#: Flip-time thresholds of t2 and t3 (paper, after eq. (16), eq:flipTimeRatio).
UPSILON_T2, UPSILON_T3 = 1e-2, 1e-3
FLIPPED, NOT_FLIPPED, INDETERMINATE = "flipped", "not_flipped", "indeterminate"
#: A tack run whose `oscillation` exceeds this still vibrates at the end (docs/diagnostics.md,
#: "Oscillation flag"; chosen from the sweep by benchmarks/oscillation_threshold.py).
OSCILLATION_THRESHOLD = 0.025
#: Degree of the polynomial trend that `oscillation` removes before measuring the swing.
OSCILLATION_TREND_DEGREE = 3

_N_FINE = 2001
# A distance (half-chords) below which a point is on the chord line to round-off.
_ON_CHORD = 1e-12


@lru_cache(maxsize=16)
def _ops(m):
    D = chebyshev.diff_matrix(m)
    w = chebyshev.weights_cc(m)
    fine = np.linspace(-1.0, 1.0, _N_FINE)
    E = chebyshev.interp_matrix(m, fine)
    for a in (D, w, E):
        a.setflags(write=False)
    return D, w, fine, E


def _m(arr):
    m = np.shape(arr)[-1]
    if m < 3:
        raise ValueError(f"need at least 3 nodes along alpha, got {m}")
    return m


def _one_frame(x, y, name):
    """(x, y) as float arrays of one frame (m,), and the operators of _ops(m)."""
    m = _m(x)
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"{name} takes one frame (m,)")
    return x, y, _ops(m)


# ----------------------------------------------------------------------------- geometry

def chord_frame(x, y):
    """Coordinates along and across the chord line from the LE to the TE.

    Returns (X, Y, c): X the distance along the chord from the leading edge, Y the
    signed distance from the chord line (positive on the left of LE -> TE, i.e. above
    the chord for a chord pointing downstream: the side of the initial hump at
    Theta = -A), c the chord length |zeta(1) - zeta(-1)|. Shapes as x, c per frame.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    z = x + 1j * y
    dz = z - z[..., :1]
    chord = z[..., -1:] - z[..., :1]
    c = np.abs(chord)
    e = chord / np.where(c > 0.0, c, 1.0)
    r = dz * np.conj(e)
    return r.real, r.imag, c[..., 0]


def deflection(x, y):
    """Signed distance Y(alpha) of the membrane from its chord line (see `chord_frame`)."""
    return chord_frame(x, y)[1]


def y_defl(x, y):
    """Maximum distance from the chord line, y_defl (paper sec. 3, fig. 4).

    The maximum of |Y| over alpha, taken on the spectral interpolant (2001 equispaced
    points plus the nodes), per frame: (m,) -> float, (nt, m) -> (nt,).
    """
    m = _m(x)
    Y = deflection(x, y)
    E = _ops(m)[3]
    v = np.maximum(np.max(np.abs(Y @ E.T), axis=-1), np.max(np.abs(Y), axis=-1))
    return float(v) if np.ndim(v) == 0 else v


def stretch(x, y):
    """Arc-length density ds/dalpha = |d zeta/d alpha| (spectral derivative)."""
    D = _ops(_m(x))[0]
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    return np.hypot(x @ D.T, y @ D.T)


def tangent_angle(x, y):
    """Tangent angle theta(alpha, t) = arg(d zeta/d alpha) in radians, unwrapped in alpha."""
    D = _ops(_m(x))[0]
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    return np.unwrap(np.arctan2(y @ D.T, x @ D.T), axis=-1)


def tangent_extremum(x, y):
    """Interior extremum of theta(alpha) for one frame: the inflection point (fig. 8's dot).

    Critical points are sign changes of d theta/d alpha = (x' y'' - y' x'')/|zeta'|^2
    on the spectral interpolant (2001 points), located by linear interpolation. Among
    them the one with the largest |theta - Theta_chord| (Theta_chord = angle of the
    chord line) is returned as (alpha*, theta*); (nan, nan) when theta is monotone.
    """
    x, y, (D, _, fine, E) = _one_frame(x, y, "tangent_extremum")
    x1, y1 = D @ x, D @ y
    x2, y2 = D @ x1, D @ y1
    X1, Y1, X2, Y2 = E @ x1, E @ y1, E @ x2, E @ y2
    speed2 = X1 ** 2 + Y1 ** 2
    if np.any(speed2 == 0.0):
        return math.nan, math.nan
    dth = (X1 * Y2 - Y1 * X2) / speed2
    dth = np.where(dth == 0.0, np.finfo(float).tiny, dth)   # a zero on the grid still counts
    th = np.unwrap(np.arctan2(Y1, X1))
    k = np.nonzero(np.sign(dth[1:-2]) * np.sign(dth[2:-1]) < 0.0)[0] + 1
    if k.size == 0:
        return math.nan, math.nan
    frac = dth[k] / (dth[k] - dth[k + 1])
    a_star = fine[k] + frac * (fine[k + 1] - fine[k])
    th_star = th[k] + frac * (th[k + 1] - th[k])
    chord_angle = math.atan2(y[-1] - y[0], x[-1] - x[0])
    best = int(np.argmax(np.abs(th_star - chord_angle)))
    return float(a_star[best]), float(th_star[best])


def y_at(y, a):
    """y(a, t) at material coordinate a by spectral interpolation (not the nearest node)."""
    v = chebyshev.interp(np.asarray(y, dtype=float), a)
    v = v[..., 0] if np.ndim(a) == 0 else v
    return float(v) if np.ndim(v) == 0 else v


def y_quarter(y):
    """y_1/4(t) = y(-1/2, t) (paper sec. 6.1, fig. 11)."""
    return y_at(y, -0.5)


def y_mid(y):
    """y_mid(t) = y(0, t) (paper fig. 15)."""
    return y_at(y, 0.0)


def mean_deflection(x, y):
    """(1/2) int_{-1}^{1} Y(alpha, t) d alpha: the mean signed distance from the chord."""
    w = _ops(_m(x))[1]
    return 0.5 * (deflection(x, y) @ w)


# ----------------------------------------------------------------------- circular arcs

def _arc_Y(X, k, h):
    """Minor arc with signed curvature k through (0, 0) and (2h, 0), as Y(X), X in [0, 2h].

    Y = k (h^2 - u^2) / (sqrt(1 - k^2 u^2) + sqrt(1 - k^2 h^2)), u = X - h
    (the sagitta form, smooth through k = 0; k > 0 bulges to Y > 0).
    """
    u = np.clip(X, 0.0, 2.0 * h) - h
    q = h * h - u * u
    a = np.sqrt(np.maximum(1.0 - k * k * u * u, 0.0))
    b = np.sqrt(np.maximum(1.0 - k * k * h * h, 0.0))
    s = a + b                      # zero only at the ends of a semicircle, where q = 0
    return k * q / np.where(s > 0.0, s, 1.0), q, a, b, u


def _arc_dY(X, k, h):
    Y, q, a, b, u = _arc_Y(X, k, h)
    s = a + b
    return q / s + k * q * (k * u * u / a + k * h * h / b) / (s * s)


def closest_arc(x, y):
    """Closest circular arc through both ends (appendix B): (kappa_bar, side) of one frame.

    kappa_bar = argmin_{0 < k <= 2/c} int (Y_arc(X) - Y(X))^2 dX over the chord, with
    the minor arc (less than a semicircle) on either side of the chord; side = +1 when
    the best arc bulges to the left of LE -> TE (above: the initial side), -1 to the
    right, 0 for a flat membrane. The integral is the appendix's least squares in x,
    written in the chord-aligned abscissa X (identical when the chord is horizontal;
    the minor arc is a graph over its chord only in that frame) and evaluated as
    sum_j w_j |X'(alpha_j)| (...)^2 with Clenshaw-Curtis weights. For chord 2,
    0 <= kappa_bar <= 1. The minimum is bracketed on a grid of 401 curvatures and
    polished by a root-find of dJ/dk, so an exact arc returns its curvature to round-off.
    """
    x, y, (D, w, _, _) = _one_frame(x, y, "closest_arc")
    X, Y, c = chord_frame(x, y)
    if not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))) or c <= 0.0:
        return math.nan, 0
    h = 0.5 * float(c)
    wx = w * np.abs(D @ X)
    kmax = 1.0 / h

    def J(k):
        return np.sum(wx * (_arc_Y(X, k, h)[0] - Y) ** 2)

    def dJ(k):
        return 2.0 * np.sum(wx * (_arc_Y(X, k, h)[0] - Y) * _arc_dY(X, k, h))

    grid = np.linspace(-kmax, kmax, 401)
    vals = np.array([J(k) for k in grid])
    i = int(np.argmin(vals))
    inner = kmax * (1.0 - 1e-12)
    lo = max(grid[max(i - 1, 0)], -inner)
    hi = min(grid[min(i + 1, grid.size - 1)], inner)
    k_star = float(grid[i])
    if dJ(lo) < 0.0 < dJ(hi):
        from scipy.optimize import brentq  # here: most processes never need it, and it is slow to import
        k_star = brentq(dJ, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)
    side = 0 if k_star == 0.0 else (1 if k_star > 0.0 else -1)
    return float(abs(k_star)), side


def kappa_bar(x, y):
    """Curvature of the closest circular arc (appendix B); see `closest_arc`."""
    return closest_arc(x, y)[0]


def arc_lift(kappa_bar, A):
    """Exact lift of a circular-arc airfoil, eq. (B2), eq:liftBatchelor.

    L = 2 pi [ ((1 - sqrt(1-k^2)) / (1 + sqrt(1-k^2)))^(1/2) cos A + sin A ],
    evaluated as 2 pi (h cos A + sin A) with h = k / (1 + sqrt(1-k^2)) (the same number,
    stable as k -> 0). A in degrees; chord 2.
    """
    k = np.asarray(kappa_bar, dtype=float)
    if np.any((k < 0.0) | (k > 1.0)):
        raise ValueError("kappa_bar must be in [0, 1]")
    Ar = np.radians(A)
    hh = k / (1.0 + np.sqrt(1.0 - k * k))
    v = 2.0 * np.pi * (hh * np.cos(Ar) + np.sin(Ar))
    return float(v) if np.ndim(v) == 0 else v


def linear_arc_lift(kappa_bar, A):
    """Linearised arc lift L_l = pi (kappa_bar + 2A), eq. (14), eq:linearLiftBatchelor.

    A in degrees (converted to radians inside the formula).
    """
    v = np.pi * (np.asarray(kappa_bar, dtype=float) + 2.0 * np.radians(A))
    return float(v) if np.ndim(v) == 0 else v


# ----------------------------------------------------------------- histories (tacking)

def _window_mean(t, f, t_start):
    """(1/(t_f - t_start)) int_{t_start}^{t_f} f dt, trapezoid, f linear between steps."""
    t = np.asarray(t, dtype=float)
    f = np.asarray(f, dtype=float)
    t_start = max(t_start, t[0])
    if t[-1] <= t_start:
        return float(f[-1])
    keep = t > t_start
    f0 = np.interp(t_start, t, f)
    tt = np.concatenate([[t_start], t[keep]])
    ff = np.concatenate([[f0], f[keep]])
    return float(np.trapezoid(ff, tt) / (tt[-1] - tt[0]))


def y_dist_integrand(x, y, y0):
    """(1/2) int |y(alpha, t) + y(alpha, t0)| ds/dalpha d alpha per frame (eq. (15), eq:ydist)."""
    w = _ops(_m(x))[1]
    return 0.5 * ((np.abs(np.asarray(y, float) + np.asarray(y0, float)) * stretch(x, y)) @ w)


def y_dist(t, x, y):
    """Distance from the flipped state, eq. (15), eq:ydist.

    y_dist = (1/(t_f/2)) int_{t_f/2}^{t_f} (1/2) int |y(alpha,t) + y(alpha,t0)| ds/dalpha
    d alpha dt / |y(1, t0)|, with t0 = t[0], t_f = t[-1] (the run's own last time), the
    inner integral by Clenshaw-Curtis with the spectral ds/dalpha, the outer one by the
    trapezoid rule over the saved steps in [t_f/2, t_f] (the integrand interpolated
    linearly at t_f/2). NaN when |y(1, t0)| = 0 (A = 0).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    norm = abs(y[0, -1])
    if norm == 0.0:
        return math.nan
    g = y_dist_integrand(x, y, y[0])
    return _window_mean(t, g, 0.5 * t[-1]) / norm


def upsilon(y):
    """Upsilon(t), eq. (16), eq:flipTimeRatio, relative to the last frame.

    Upsilon = int (y(a,t_f) - y(a,t))^2 da / int (2 y(a,t_f))^2 da (Clenshaw-Curtis).
    NaN everywhere when y(., t_f) = 0.
    """
    y = np.asarray(y, dtype=float)
    w = _ops(_m(y))[1]
    yf = y[-1]
    den = 4.0 * float((yf * yf) @ w)
    if den == 0.0:
        return np.full(y.shape[0], math.nan)
    return (((yf - y) ** 2) @ w) / den


def last_crossing(t, f, threshold):
    """Last time at which f(t) > threshold (t2, t3 of sec. 6).

    The crossing between the last saved step above the threshold and the next one is
    located by linear interpolation; t[-1] when f is above the threshold at the end;
    NaN when f never exceeds it.
    """
    t = np.asarray(t, dtype=float)
    f = np.asarray(f, dtype=float)
    above = np.nonzero(f > threshold)[0]
    if above.size == 0:
        return math.nan
    k = int(above[-1])
    if k == t.size - 1:
        return float(t[-1])
    return float(t[k] + (f[k] - threshold) / (f[k] - f[k + 1]) * (t[k + 1] - t[k]))


def first_down_crossing(t, f, after=0.0):
    """First time after `after` at which f(t) goes from > 0 to <= 0, by linear
    interpolation between saved steps; NaN if it never does. The flip time t_cross of a
    snap-through is that of y_mid (docs/convergence.md)."""
    t = np.asarray(t, dtype=float)
    f = np.asarray(f, dtype=float)
    i = np.nonzero((f[:-1] > 0) & (f[1:] <= 0) & (t[:-1] > after))[0]
    if i.size == 0:
        return math.nan
    k = int(i[0])
    return float(t[k] + (t[k + 1] - t[k]) * f[k] / (f[k] - f[k + 1]))


def flip_times(t, y):
    """(t1, t2, t3) of sec. 6: t1 = int Upsilon dt (trapezoid from t[0] to t_f),
    t2 / t3 = last times with Upsilon > 0.01 / 0.001 (`last_crossing`)."""
    t = np.asarray(t, dtype=float)
    ups = upsilon(y)
    if not np.all(np.isfinite(ups)):
        return math.nan, math.nan, math.nan
    t1 = float(np.trapezoid(ups, t)) if t.size > 1 else 0.0
    return t1, last_crossing(t, ups, UPSILON_T2), last_crossing(t, ups, UPSILON_T3)


def classify_flip(t, x, y, t_min=T_MIN_USABLE):
    """Flip classification (docs/diagnostics.md, "Flip rule").

    s(t) = mean_deflection(t) * sign(mean_deflection(t0)): positive on the side of the
    initial hump, negative on the mirrored side. Over the saved steps with
    t >= t_f/2 (the window of y_dist):
      'flipped'        if s < 0 at every step (stays on the mirror side),
      'not_flipped'    if s > 0 at every step,
      'indeterminate'  otherwise (it crosses the chord: oscillates between the sides),
    and also 'indeterminate' when the run ends before t_min, the data are not finite,
    or the initial shape has zero mean deflection.
    """
    t = np.asarray(t, dtype=float)
    if t.size == 0 or t[-1] < t_min:
        return INDETERMINATE
    d = mean_deflection(x, y)
    if not np.all(np.isfinite(d)) or d[0] == 0.0:
        return INDETERMINATE
    s = d[t >= 0.5 * t[-1]] * np.sign(d[0])
    if np.all(s < 0.0):
        return FLIPPED
    if np.all(s > 0.0):
        return NOT_FLIPPED
    return INDETERMINATE


def oscillation(t, x, y, t_min=T_MIN_USABLE):
    """Sustained oscillation in the window of y_dist, eq. (15), eq:ydist (docs/diagnostics.md,
    "Oscillation flag").

    f(t) = Y(0, t), the chord-frame deflection at mid-chord (`deflection`, `y_at`). Over
    the saved steps with t >= t_f/2: the r.m.s. amplitude sqrt(2) rms(f - p) of f about
    its least-squares cubic p(t), divided by |mean of f| over [t_f/2, t_f] (as in y_dist).
    The cubic takes out the slow creep of a settled membrane; an oscillation with a few
    periods in the window passes through it (for a sinusoid the amplitude comes back).
    NaN when the run ends before t_min, the frames are not finite or the window holds
    too few steps or f stays on the chord line; inf when only its mean is 0.
    """
    t = np.asarray(t, dtype=float)
    if t.size == 0 or t[-1] < t_min:
        return math.nan
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if not _finite_frames(x, y):
        return math.nan
    keep = t >= 0.5 * t[-1]
    if np.count_nonzero(keep) < OSCILLATION_TREND_DEGREE + 2:
        return math.nan
    f = np.asarray(y_at(deflection(x, y), 0.0), dtype=float).reshape(-1)
    tw, fw = t[keep], f[keep]
    swing = fw - np.polynomial.Polynomial.fit(tw, fw, OSCILLATION_TREND_DEGREE)(tw)
    # r.m.s. rather than peak-to-peak: it counts the whole window (a swing that dies out
    # after t_f/2 weighs little) and is not inflated by the cubic's misfit at the ends
    amp = math.sqrt(2.0 * float(np.mean(swing * swing)))
    mean = abs(_window_mean(t, f, 0.5 * t[-1]))
    if mean <= _ON_CHORD:
        return math.inf if amp > _ON_CHORD else math.nan
    return amp / mean


def is_oscillating(value):
    """The oscillation flag: value > OSCILLATION_THRESHOLD; None when value is NaN or None."""
    if value is None or math.isnan(value):
        return None
    return bool(value > OSCILLATION_THRESHOLD)


def usable(summary, t_min=T_MIN_USABLE):
    """Whether a run enters the statistics (paper sec. 4: runs that stopped before
    t = 150 are excluded). Tack runs: t_reached >= t_min (a run that failed later
    is kept, with its own t_f). Steady runs: status 'completed'."""
    if summary.get("kind") == "steady":
        return summary.get("status") == "completed"
    tr = summary.get("t_reached")
    return tr is not None and math.isfinite(tr) and tr >= t_min


# -------------------------------------------------------------------------- summary

def _last(series, name):
    a = series.get(name)
    if a is None or np.size(a) == 0:
        return None
    return plain(float(np.asarray(a, dtype=float).reshape(-1)[-1]))


def _finite_frames(x, y):
    return bool(np.all(np.isfinite(x)) and np.all(np.isfinite(y)))


#: A turning angle above this between adjacent membrane panels (radians) is a fold.
FOLD_TURN = math.pi / 2
#: Free-sheet contact: an element closer than this fraction of the nearest panel's length.
CONTACT_PANELS = 0.5
#: How far back from the stop `failure_mechanism` looks (time units).
FAILURE_WINDOW = 2.0


def _panel_length(x, y, alpha, a):
    j = int(np.clip(np.searchsorted(alpha, a) - 1, 0, alpha.size - 2))
    return float(np.hypot(x[j + 1] - x[j], y[j + 1] - y[j]))


def failure_mechanism(series, alpha, reason="", window=FAILURE_WINDOW):
    """What happened before a run stopped: (mechanism, time of the event), from the saved
    fold and proximity records (docs/hdf5.md) of the last `window` time units.

    The first of two events decides: a fold, the membrane turning by more than FOLD_TURN
    between two adjacent panels ('fold, leading edge' at alpha < -0.9, 'fold, trailing edge'
    at alpha > 0.9, else 'fold, interior'), or a free-sheet element closer to the membrane
    than CONTACT_PANELS times the nearest panel's length ('sheet contact'). Without either:
    'self-crossing' or 'runaway stretch' when that is the solver's reason (the membrane
    crosses itself, `SolveStatus.CROSSED`; a runaway stretch), at the stop, else
    'unclassified'; a file without the records gives ('', nan).
    """
    if "turn_max" not in series or "prox_dist" not in series:
        return "", math.nan
    t = np.asarray(series["t"])
    alpha = np.asarray(alpha)
    for i in np.flatnonzero(t >= t[-1] - window):
        if series["turn_max"][i] > FOLD_TURN:
            a = series["turn_alpha"][i]
            where = "leading edge" if a < -0.9 else "trailing edge" if a > 0.9 else "interior"
            return f"fold, {where}", float(t[i])
        d = series["prox_dist"][i]
        if np.isfinite(d) and d < CONTACT_PANELS * _panel_length(
                series["x"][i], series["y"][i], alpha, series["prox_alpha"][i]):
            return "sheet contact", float(t[i])
    if reason.startswith(CROSSED_REASON):
        return "self-crossing", float(t[-1])
    if "runaway stretch" in reason:
        return "runaway stretch", float(t[-1])
    return "unclassified", math.nan


def contact_summary(series):
    """Extremes over the saved steps of the free-sheet proximity and fold records
    (docs/hdf5.md): prox_min (smallest distance of the free sheet to the membrane away from
    the trailing edge; None if no element ever came beside it), tension_min, turn_max,
    self_gap_min (0: the membrane crossed itself). None for files without these records."""
    out = {}
    for key, name, fn in (("prox_min", "prox_dist", np.nanmin),
                          ("tension_min", "tension_min", np.nanmin),
                          ("turn_max", "turn_max", np.nanmax),
                          ("self_gap_min", "self_gap", np.nanmin)):
        v = np.asarray(series.get(name, np.zeros(0)), dtype=float)
        out[key] = plain(float(fn(v))) if v.size and np.isfinite(v).any() else None
    return out


#: The series `summarize` reads (besides t): what a table needs to load of a file.
SUMMARY_SERIES = ("x", "y", "lift", "drag", "lift_noLES", "drag_noLES", "prox_dist",
                  "tension_min", "turn_max", "self_gap")


def summarize(result):
    """One run as a flat dict of plain Python values (docs/interfaces.md).

    Keys: every attribute of the file, then model (the membrane model in words,
    `solver.numerics.model_text`), status, t_reached, y_defl, lift, drag,
    lift_noLES, drag_noLES, kappa_bar (last saved step) and, for kind == 'tack',
    y_dist, t1, t2, t3, flip, oscillation and oscillating, and the extremes of the
    membrane and free-sheet records (`contact_summary`). Whatever cannot be computed
    (no saved step, non-finite data, A = 0, a run that ended before t = 150 for
    oscillation) is None; flip is 'indeterminate' for runs that ended before t = 150.
    """
    attrs = {k: plain(v) for k, v in result.attrs.items()}
    series = result.series
    out = dict(attrs)
    t_bend = attrs.get("t_bend")
    out["model"] = model_text(attrs.get("R2", 0.0), attrs.get("bend_latch", False),
                              attrs.get("wrinkling", False),
                              math.nan if t_bend is None else t_bend)
    t = np.asarray(series.get("t", np.zeros(0)), dtype=float).reshape(-1)
    nt = t.size
    out["status"] = attrs.get("status", "unknown")
    out["t_reached"] = plain(float(t[-1])) if nt else plain(attrs.get("t_reached"))
    for name in ("lift", "drag", "lift_noLES", "drag_noLES"):
        out[name] = _last(series, name)
    x = series.get("x")
    y = series.get("y")
    have = (x is not None and y is not None and nt > 0 and np.ndim(x) == 2
            and np.shape(x)[0] == nt and np.shape(x)[1] >= 3)
    out["y_defl"] = None
    out["kappa_bar"] = None
    if have:
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        xl, yl = x[-1], y[-1]
        if _finite_frames(xl, yl):
            out["y_defl"] = plain(y_defl(xl, yl))
            out["kappa_bar"] = plain(closest_arc(xl, yl)[0])
    out.update(contact_summary(series))
    if attrs.get("kind") == "tack":
        out.update({"y_dist": None, "t1": None, "t2": None, "t3": None,
                    "flip": INDETERMINATE, "oscillation": None, "oscillating": None})
        if have and _finite_frames(x, y):
            with np.errstate(divide="ignore", invalid="ignore"):
                out["y_dist"] = plain(y_dist(t, x, y))
                t1, t2, t3 = flip_times(t, y)
                osc = oscillation(t, x, y)
            out["t1"], out["t2"], out["t3"] = plain(t1), plain(t2), plain(t3)
            out["flip"] = classify_flip(t, x, y)
            out["oscillation"] = plain(osc)
            out["oscillating"] = is_oscillating(osc)
    return out
