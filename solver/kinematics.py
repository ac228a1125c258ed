"""Prescribed trailing-edge kinematics: the steady ramp and the tacking manoeuvre.

The leading edge is fixed at zeta(-1, t) = -1; the trailing edge sits at
zeta(1, t) = -1 + C(t) exp(i Theta(t))  (eqs. (11)-(12), eq:bc_LE/eq:bc_TE and, for the
slack sail, eqs. (17)-(20), eq:slackBC-eq:bc_TE_endshort).

* `Ramp`: Theta(t) = -(1 - exp(-(t/eta)^3)) A, chord 2 (eq. (13), eq:transientVartheta).
* `Tack`: Theta = -A before the tack, +A after it, and during it the smoothed MATLAB
  `spaps` profile of appendix A (eqs. (A1)-(A5): eq:xLCR, eq:yXi, the delta_B blend (A4)
  and eq:shiftyhatB), optionally with the overshoot sigma (A6) and a slack chord C < 2
  (section 7, eq. (18), eq:slackChord).

A is given in DEGREES at the API (as in the HDF5 attribute and the CLI); every angle
returned (Theta, Theta', Theta'') is in RADIANS. All evaluation methods are vectorised
over t and also accept scalars (a scalar in gives a float out). Definitions, and the
reading of the appendix where it is ambiguous, are in docs/diagnostics.md ("Kinematics").
"""
from functools import lru_cache
import math

import numpy as np

from .ranges import DEFAULTS, PARAMETERS

#: Appendix A constants.
SPAPS_TOL = 3e-3          # spaps tolerance: sum_j w_j (y_j - f(x_j))^2 = tol
DELTA_B = 0.02            # width of the exp(-(t/delta_B)^3) blend
W_ENDS, W_CENTRE = 10.0, 1.0
#: Section 7 (slack sail): chord shortening time and the rest before the tack.
T_S = 10.0
T_REST = 1.0

_T_L = np.linspace(-0.02, 0.02, 21)
_T_C = np.array([-0.05, 0.0, 0.05])
_T_R = np.linspace(0.98, 1.02, 21)


def _checked(name, value):
    """`value` as a float, or ValueError('NAME must be ...') outside its range in
    `solver.ranges.PARAMETERS`."""
    return float(PARAMETERS[name].check(name, value))


def _out(t, v):
    """Return a float for scalar input, an array otherwise."""
    return float(v) if np.ndim(t) == 0 else v


def spline_targets(xi=0.0, sigma=0.0):
    """The 45 spaps data points (t_hat_j, Theta_hat_j) and weights w_j (appendix A).

    t_hat_j = {t_L, t_C + (0.5 - xi), t_R} (eqs. (A1)-(A2), eq:xLCR); Theta_hat_j = {0..0,
    t_C + (0.5 + xi), 1..1} (eq. (A3), eq:yXi) for sigma = 0, and {0..0, 1 + sigma + t_C,
    1..1} for sigma > 0 (overshoot: the text says the centre points sit sigma above 1, so
    eq. (A6)'s t_C + sigma is read as 1 + sigma + t_C; the centre abscissae keep the xi
    offset). Weights 10 (21 left), 1 (3 centre), 10 (21 right).
    """
    x = np.concatenate([_T_L, _T_C + (0.5 - xi), _T_R])
    if sigma > 0.0:
        centre = 1.0 + sigma + _T_C
    else:
        centre = _T_C + (0.5 + xi)
    y = np.concatenate([np.zeros(_T_L.size), centre, np.ones(_T_R.size)])
    w = np.concatenate([np.full(_T_L.size, W_ENDS), np.full(_T_C.size, W_CENTRE),
                        np.full(_T_R.size, W_ENDS)])
    return x, y, w


def _reinsch_matrices(x):
    """Q (n x n-2) and R (n-2 x n-2) of the natural cubic spline (Green & Silverman 1994).

    A natural cubic spline with values g and interior second derivatives gamma satisfies
    Q^T g = R gamma, and int f''^2 = gamma^T R gamma.
    """
    h = np.diff(x)
    n = x.size
    Q = np.zeros((n, n - 2))
    R = np.zeros((n - 2, n - 2))
    for j in range(1, n - 1):
        Q[j - 1, j - 1] = 1.0 / h[j - 1]
        Q[j, j - 1] = -1.0 / h[j - 1] - 1.0 / h[j]
        Q[j + 1, j - 1] = 1.0 / h[j]
        R[j - 1, j - 1] = (h[j - 1] + h[j]) / 3.0
        if j < n - 2:
            R[j - 1, j] = R[j, j - 1] = h[j] / 6.0
    return Q, R


def penalised_spline(x, y, w, lam):
    """Natural cubic spline minimising sum_j w_j (y_j - f(x_j))^2 + lam int f''^2.

    Reinsch's algorithm: (R + lam Q^T W^-1 Q) gamma = Q^T y, g = y - lam W^-1 Q gamma
    (the same functional and lam as scipy's `make_smoothing_spline`). Returns the knot
    values g and the second derivatives at all knots (zero at both ends).
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    w = np.asarray(w, float)
    Q, R = _reinsch_matrices(x)
    gamma_in = np.linalg.solve(R + lam * (Q.T / w) @ Q, Q.T @ y)
    g = y - lam * (Q @ gamma_in) / w
    gamma = np.concatenate([[0.0], gamma_in, [0.0]])
    return g, gamma


def weighted_error(x, y, w, lam):
    """E(lam) = sum_j w_j (y_j - f_lam(x_j))^2 for the penalised spline f_lam."""
    g, _ = penalised_spline(x, y, w, lam)
    return float(np.sum(np.asarray(w) * (np.asarray(y) - g) ** 2))


def _spline_ppoly(x, g, gamma):
    """Breakpoints and (4, n-1) power-basis coefficients (c0 d^3 + c1 d^2 + c2 d + c3)."""
    h = np.diff(x)
    b = np.diff(g) / h - h * (2.0 * gamma[:-1] + gamma[1:]) / 6.0
    c = np.vstack([np.diff(gamma) / (6.0 * h), gamma[:-1] / 2.0, b, g[:-1]])
    return np.asarray(x, float).copy(), c


def spaps(x, y, w, tol):
    """Cubic smoothing spline of MATLAB `spaps(x, y, tol, w, 2)` (Reinsch 1967).

    The smoothest cubic spline (minimal int f''^2) with sum_j w_j (y_j - f(x_j))^2 = tol.
    It is the minimiser of sum_j w_j (y_j - f(x_j))^2 + lam int f''^2 for the lam at
    which the weighted error equals tol; E(lam) increases monotonically from 0, so lam
    is found by a root-find in log(lam). Returns (breaks, coeffs, lam) of the
    piecewise cubic on [x_0, x_{n-1}] (coefficients as in `_spline_ppoly`).
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    w = np.asarray(w, float)

    def g(s):
        return weighted_error(x, y, w, 10.0 ** s) / tol - 1.0

    lo, hi = -12.0, 6.0
    if g(hi) <= 0.0:
        raise ValueError(f"tol={tol} exceeds the weighted least-squares line error: "
                         "the spline would be a straight line")
    if g(lo) >= 0.0:
        raise ValueError(f"tol={tol} too small for a smoothing spline")
    from scipy.optimize import brentq  # here: most processes never need it, and it is slow to import
    s = brentq(g, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)
    lam = 10.0 ** s
    gv, gamma = penalised_spline(x, y, w, lam)
    breaks, coeffs = _spline_ppoly(x, gv, gamma)
    return breaks, coeffs, lam


@lru_cache(maxsize=64)
def _tack_spline(xi, sigma):
    """Piecewise-cubic coefficients of Theta_hat_B (cached per (xi, sigma))."""
    x, y, w = spline_targets(xi, sigma)
    breaks, coeffs, lam = spaps(x, y, w, SPAPS_TOL)
    for a in (breaks, coeffs, x, y, w):
        a.setflags(write=False)
    return breaks, coeffs, lam, x, y, w


def _pp_eval(breaks, coeffs, u):
    """Theta_hat_B and its first two derivatives at u (Horner on the cached pieces)."""
    k = np.clip(np.searchsorted(breaks, u, side="right") - 1, 0, coeffs.shape[1] - 1)
    d = u - breaks[k]
    c0, c1, c2, c3 = coeffs[0, k], coeffs[1, k], coeffs[2, k], coeffs[3, k]
    f = ((c0 * d + c1) * d + c2) * d + c3
    f1 = (3.0 * c0 * d + 2.0 * c1) * d + c2
    f2 = 6.0 * c0 * d + 2.0 * c1
    return f, f1, f2


def _theta_hat(breaks, coeffs, u):
    """Blended profile Theta_hat(u), u in [0, 1], and d/du, d2/du2 (appendix A).

    Theta_hat = B (1 - E0) + (1 - B) E1, E0 = exp(-(u/delta_B)^3),
    E1 = exp(-((1-u)/delta_B)^3), B = spline. Exactly 0 at u = 0 and 1 at u = 1
    (E0(1) = E1(0) = exp(-125000) = 0 in floating point), with zero first and second
    derivatives there, so Theta is C^2 across the junctions.
    """
    B, B1, B2 = _pp_eval(breaks, coeffs, u)
    d3 = DELTA_B ** 3
    v = 1.0 - u
    E0 = np.exp(-(u ** 3) / d3)
    E1 = np.exp(-(v ** 3) / d3)
    E0_1 = -3.0 * u ** 2 / d3 * E0
    E0_2 = (-6.0 * u / d3 + 9.0 * u ** 4 / d3 ** 2) * E0
    E1_1 = 3.0 * v ** 2 / d3 * E1
    E1_2 = (-6.0 * v / d3 + 9.0 * v ** 4 / d3 ** 2) * E1
    f = B * (1.0 - E0) + (1.0 - B) * E1
    f1 = B1 * (1.0 - E0) - B * E0_1 - B1 * E1 + (1.0 - B) * E1_1
    f2 = (B2 * (1.0 - E0) - 2.0 * B1 * E0_1 - B * E0_2
          - B2 * E1 - 2.0 * B1 * E1_1 + (1.0 - B) * E1_2)
    return f, f1, f2


class _Kinematics:
    """Common evaluation: the trailing edge at -1 + C(t) exp(i Theta(t))."""

    def state(self, t):
        """(Theta, Theta', Theta'', C, C', C'') at t in one call (radians, half-chords)."""
        raise NotImplementedError

    def breakpoints(self):
        """Times where Theta or C is not smooth (adaptive steps land on them)."""
        return []

    def theta(self, t):
        """Trailing-edge angle Theta(t) in radians."""
        return self.state(t)[0]

    def theta_dot(self, t):
        """dTheta/dt (radians per time unit), exact derivative of `theta`."""
        return self.state(t)[1]

    def theta_ddot(self, t):
        """d2Theta/dt2, exact derivative of `theta_dot`."""
        return self.state(t)[2]

    def chord(self, t):
        """Distance C(t) between the membrane ends."""
        return self.state(t)[3]

    def chord_dot(self, t):
        """dC/dt."""
        return self.state(t)[4]

    def chord_ddot(self, t):
        """d2C/dt2 (zero wherever it exists: the chord schedule is piecewise linear)."""
        return self.state(t)[5]

    def at_rest_from(self, t):
        """True when Theta and C are at their final values from time t on, so that
        `te_position` returns one and the same number for every time >= t (the same
        floating-point expressions as `state`, which are monotone in t)."""
        return False

    def te_position_at_rest(self, t):
        """`te_position(t)` for a t where `at_rest_from(t)` holds: the one position of the
        rest of the run, evaluated once."""
        z = getattr(self, "_te_rest", None)
        if z is None:
            z = self._te_rest = complex(self.te_position(float(t)))
        return z

    def te_position(self, t):
        """Trailing-edge position zeta(1, t) = -1 + C(t) exp(i Theta(t)) (complex)."""
        th, _, _, c, _, _ = self.state(t)
        z = -1.0 + c * np.exp(1j * np.asarray(th))
        return complex(z) if np.ndim(t) == 0 else z


class Ramp(_Kinematics):
    """Steady-state ramp, eq. (13), eq:transientVartheta: Theta(t) = -(1 - exp(-(t/eta)^3)) A.

    Chord 2, A in degrees; Theta = 0 for t <= 0.
    """

    def __init__(self, A, eta=DEFAULTS.eta):
        self.A = _checked("A", A)
        self.eta = _checked("eta", eta)
        self._A_rad = math.radians(self.A)

    def state(self, t):
        tt = np.asarray(t, dtype=float)
        # exp(-(t/eta)^3) is exactly 0 beyond 50 eta; clipping keeps t^4 finite.
        s = np.clip(tt, 0.0, 50.0 * self.eta) / self.eta
        E = np.exp(-(s ** 3))
        A = self._A_rad
        th = -(1.0 - E) * A
        th1 = -A * 3.0 * s ** 2 * E / self.eta
        th2 = -A * (6.0 * s - 9.0 * s ** 4) * E / self.eta ** 2
        c = np.full_like(s, 2.0)
        z = np.zeros_like(s)
        return tuple(_out(t, v) for v in (th, th1, th2, c, z, z.copy()))

    def at_rest_from(self, t):
        return float(t) >= 50.0 * self.eta

    def attrs(self):
        """Parameters for the HDF5 file (A in degrees)."""
        return {"A": self.A, "eta": self.eta}


class Tack(_Kinematics):
    """Tacking manoeuvre of appendix A, with optional overshoot sigma and slack chord C.

    Parameters (A in degrees):
      tack_time (Delta t > 0), xi (offset, |xi| < 0.43), sigma (overshoot >= 0),
      t_i (>= 0; start of the tack, or of the chord shortening when chord < 2),
      chord (final distance C between the ends, 0.1 <= C <= 2); ranges: solver.ranges.

    Theta(t) = -A for t <= tack_start, +A for t >= tack_end, and in between
    Theta = 2 A Theta_hat(t_hat) - A (eq. (A5), eq:shiftyhatB), t = tack_start + t_hat tack_time.
    Without slack tack_start = t_i. With chord < 2 the chord goes 2 -> C linearly over
    t_s = 10 from t_I = t_i, rests 1 time unit, and the tack starts at t_i + t_s + 1
    (section 7, eqs. (18)-(20), eq:slackChord-eq:bc_TE_endshort).
    """

    def __init__(self, A, tack_time, xi=0.0, sigma=0.0, t_i=DEFAULTS.t_i, chord=2.0):
        self.A = _checked("A", A)
        self.tack_time = _checked("tack_time", tack_time)
        self.xi = _checked("xi", xi)           # |xi| < 0.43: the centre points stay between the end clusters
        self.sigma = _checked("sigma", sigma)
        self.t_i = _checked("t_i", t_i)
        self.C = _checked("chord", chord)
        self.slack = self.C < 2.0
        self.t_s = T_S if self.slack else 0.0
        self.tack_start = self.t_i + (T_S + T_REST if self.slack else 0.0)
        self.tack_end = self.tack_start + self.tack_time
        self._A_rad = math.radians(self.A)
        (self._breaks, self._coeffs, self.lam,
         self.spline_x, self.spline_y, self.spline_w) = _tack_spline(self.xi, self.sigma)

    @property
    def spline_pieces(self):
        """(breaks, coeffs) of Theta_hat_B: on [breaks[k], breaks[k+1]], with d = t_hat -
        breaks[k], Theta_hat_B = ((c0 d + c1) d + c2) d + c3, (c0..c3) = coeffs[:, k]
        (read-only arrays, e.g. for a compiled kernel)."""
        return self._breaks, self._coeffs

    def theta_hat_B(self, t_hat):
        """The raw spaps spline Theta_hat_B(t_hat) (before the blend), for checks/figures."""
        return _out(t_hat, _pp_eval(self._breaks, self._coeffs,
                                    np.asarray(t_hat, dtype=float))[0])

    def theta_hat(self, t_hat):
        """Normalised profile Theta_hat(t_hat): 0 for t_hat < 0, blend, 1 for t_hat > 1."""
        u = np.asarray(t_hat, dtype=float)
        f = _theta_hat(self._breaks, self._coeffs, np.clip(u, 0.0, 1.0))[0]
        f = np.where(u <= 0.0, 0.0, np.where(u >= 1.0, 1.0, f))
        return _out(t_hat, f)

    def state(self, t):
        tt = np.asarray(t, dtype=float)
        with np.errstate(over="ignore"):        # |u| -> inf far from the tack is harmless
            u = (tt - self.tack_start) / self.tack_time
        inside = (u > 0.0) & (u < 1.0)
        f, f1, f2 = _theta_hat(self._breaks, self._coeffs, np.clip(u, 0.0, 1.0))
        f = np.where(u <= 0.0, 0.0, np.where(u >= 1.0, 1.0, f))
        f1 = np.where(inside, f1, 0.0)
        f2 = np.where(inside, f2, 0.0)
        A = self._A_rad
        th = 2.0 * A * f - A
        th1 = 2.0 * A * f1 / self.tack_time
        th2 = 2.0 * A * f2 / self.tack_time ** 2
        if self.slack:
            s = np.clip((tt - self.t_i) / self.t_s, 0.0, 1.0)
            c = 2.0 + (self.C - 2.0) * s
            c1 = np.where((tt > self.t_i) & (tt < self.t_i + self.t_s),
                          (self.C - 2.0) / self.t_s, 0.0)
        else:
            c = np.full_like(u, 2.0)
            c1 = np.zeros_like(u)
        c2 = np.zeros_like(u)
        return tuple(_out(t, v) for v in (th, th1, th2, c, c1, c2))

    def at_rest_from(self, t):
        t = float(t)
        if not (t - self.tack_start) / self.tack_time >= 1.0:
            return False
        return not self.slack or (t - self.t_i) / self.t_s >= 1.0

    def breakpoints(self):
        """Start and end of the tack and, for the slack sail, of the chord shortening."""
        b = {self.tack_start, self.tack_end}
        if self.slack:
            b |= {self.t_i, self.t_i + self.t_s}
        return sorted(b)

    def attrs(self):
        """Parameters for the HDF5 file (A in degrees)."""
        return {"A": self.A, "tack_time": self.tack_time, "xi": self.xi,
                "sigma": self.sigma, "chord": self.C, "t_i": self.t_i, "t_s": self.t_s,
                "tack_start": self.tack_start, "tack_end": self.tack_end}


def tack_problem(A, tack_time, xi=0.0, sigma=0.0, t_i=DEFAULTS.t_i, chord=2.0,
                 t_f=DEFAULTS.tack_t_f):
    """Why no usable Theta(t) profile exists for these tack parameters (the appendix-A
    spline fails, or the motion overflows on [0, t_f]), or None. Values outside
    `solver.ranges.PARAMETERS` give their 'NAME must be ...' message."""
    import warnings

    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            kin = Tack(A, tack_time, xi=xi, sigma=sigma, t_i=t_i, chord=chord)
            tt = np.linspace(0.0, t_f, 257)
            if not (np.all(np.isfinite(kin.te_position(tt)))
                    and np.all(np.isfinite(kin.theta_ddot(tt)))
                    and np.all(np.isfinite(kin.chord_ddot(tt)))):
                return "non-finite trailing-edge motion"
    except (ValueError, ArithmeticError) as exc:
        return " ".join(str(exc).split())
    return None
