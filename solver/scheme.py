"""The time-integration scheme: variable-step BDF2 for the membrane, Adams-Bashforth 2 for the
free sheet, the predictor, Milne's local error estimate and the rule for reusing the Jacobian.

One step t -> t + h of `solver.simulation.Simulation` takes from here:
  * `ab2_weights`: the free sheet advected explicitly, y^{n+1} = y^n + h (c1 f^n - c2 f^{n-1});
  * `bdf2_coefficients`: the membrane's time derivatives, implicit,
    d_t y^{n+1} = a0 y^{n+1} + a1 y^n + a2 y^{n-1} (BDF1 on the first step);
  * `BDF2.predict`: zeta and d_t zeta extrapolated to t + h, Newton's initial guess;
  * `BDF2.local_error`: the corrector-predictor difference, scaled to the tolerance;
  * `BDF2.reuse_jacobian`: whether the stored inverse Jacobian still fits the step;
  * `hermite`, `lagrange_weights`: the interpolants of dense output between accepted steps.
The state the scheme works on (zeta, d_t zeta at the last two steps, the last step h_prev)
belongs to the simulation and its checkpoint; a `BDF2` holds only fixed operators and
scratch. Which steps are accepted is `solver.stepsize`'s business.
"""
import numpy as np

from . import chebyshev as ch
from ._jit import jit

#: Milne's constant for BDF2 with a quadratic predictor at constant steps: local error
#: = (2/9) / (2/9 + 5/12) |corrector - predictor| = 8/23 |corrector - predictor|.
ERROR_CONSTANT = 8.0 / 23.0

#: An error-controlled step's Newton iteration stops when its estimated error, in the norm
#: of the step's error test, is below this fraction of the local error tolerance. CVODE and
#: scipy's BDF use 0.1-0.3; here the iterate's error enters the next steps' error estimates
#: through d_t zeta and d_tt zeta, and 0.1-0.2 took markedly more steps than 0.02 on a calm
#: tack (docs/performance.md).
NEWTON_FRACTION = 0.02

#: An adaptive step keeps the stored inverse Jacobian (with its Broyden updates) while the
#: BDF2 coefficient a0 ~ 1/h stays within this relative change of the one it was built at.
JACOBIAN_A0_CHANGE = 0.5


@jit
def milne_difference(P, Zc, Ztc, du, a0, h, Zpred, Vpred, atol, rtol, dz, dv, sz):
    """max over nodes of |P (Z - Zpred)| and h |P (Zt - Vpred)|, each over atol + rtol |Z|,
    where Z, Zt are the solve's iterate Zc, Ztc less the unapplied correction du (interior
    nodes: real parts, then imaginary parts) and P is the low-pass projection. dz, dv and sz
    are scratch of length m (the two differences and the weights)."""
    m = Zc.size
    ni = m - 2
    for k in range(m):
        d = du[k - 1] + 1j * du[ni + k - 1] if 0 < k < m - 1 else 0j
        z = Zc[k] - d
        dz[k] = z - Zpred[k]
        dv[k] = Ztc[k] - a0 * d - Vpred[k]
        sz[k] = atol + rtol * abs(z)
    e = 0.0
    for i in range(m):
        pz = 0j
        pv = 0j
        for k in range(m):
            pz += P[i, k] * dz[k]
            pv += P[i, k] * dv[k]
        e = max(e, abs(pz) / sz[i], h * abs(pv) / sz[i])
    return e


@jit
def extrapolate(Z1, V1, V2, h, h_prev, Zp, Vp):
    """Zp = Z1 + h V1 + h^2/2 (V1 - V2)/h_prev and Vp = V1 + h (V1 - V2)/h_prev: zeta and
    d_t zeta extrapolated by a step h (V = d_t zeta at the last two steps, h_prev apart)."""
    s = 0.5 * h * h
    w = h / h_prev
    inv = 1.0 / h_prev      # as numpy divides a complex by a real: times the reciprocal
    for i in range(Z1.size):
        dV = V1[i] - V2[i]
        Zp[i] = Z1[i] + h * V1[i] + s * (dV * inv)
        Vp[i] = V1[i] + w * dV


def bdf2_coefficients(h, h_prev):
    """d_t y^{n+1} = a0 y^{n+1} + a1 y^n + a2 y^{n-1}; BDF1 when there is no history."""
    if h_prev is None:
        return 1.0 / h, -1.0 / h, 0.0
    w = h / h_prev
    return (1 + 2 * w) / ((1 + w) * h), -(1 + w) / h, w * w / ((1 + w) * h)


def ab2_weights(h, h_prev):
    """Variable-step Adams-Bashforth 2: y^{n+1} = y^n + h (c1 f^n - c2 f^{n-1}).

    With w = h / h_prev, c1 = 1 + w/2 and c2 = w/2; the first step (no history) uses
    f^{n-1} = f^n, i.e. Euler."""
    w = 1.0 if h_prev is None else h / h_prev
    return 1 + 0.5 * w, 0.5 * w


class BDF2:
    """The scheme on an m-node membrane: its low-pass projection and scratch arrays."""

    coefficients = staticmethod(bdf2_coefficients)
    advect_weights = staticmethod(ab2_weights)

    def __init__(self, m):
        self.m = m
        self.lowpass = ch.lowpass_matrix(m, (m + 1) // 2)
        self._milne = (np.empty(m, dtype=np.complex128), np.empty(m, dtype=np.complex128),
                       np.empty(m))

    def predict(self, Z1, V1, V2, h, h_prev):
        """Second-order extrapolations of zeta and d_t zeta to t + h (first order on the
        first step, `h_prev` None): Newton's initial guess and the predictor of
        `local_error`."""
        if h_prev is None:
            return Z1 + h * V1, V1
        Zp = np.empty(self.m, dtype=np.complex128)
        Vp = np.empty(self.m, dtype=np.complex128)
        extrapolate(Z1, V1, V2, h, h_prev, Zp, Vp)
        return Zp, Vp

    def local_error(self, Z, Zt, du, a0, h, Zpred, Vpred, atol, rtol):
        """Scaled estimate of the step's local error (1 = at tolerance), by Milne's device.

        Predictor: the second-order extrapolations of zeta (all nodes, so the prescribed
        trailing edge counts: fast kinematics shrink the step) and of h d_t zeta; corrector:
        the BDF2 solution Z, Zt, as the accepted Newton iterate less the correction du the
        solve did not apply (`membrane.newton`; zero for a prescribed shape). Both are O(h^3)
        accurate, so their difference estimates the local error; ERROR_CONSTANT is its
        constant-step ratio to BDF2's own. Max norm over nodes of |difference| /
        (atol + rtol |zeta|). The bound circulation is left out: the discrete shedding gives
        it a step-to-step ripple that does not shrink with h.
        The difference is first projected onto the lower half of its Chebyshev modes: the
        grid-scale modes (a light membrane's stiff oscillation of the nodes next to the
        leading edge) are below the spatial resolution, and BDF2 damps them; resolving
        them in time would only drive the step towards dt_min.
        """
        e = milne_difference(self.lowpass, Z, Zt, du, a0, h, Zpred, Vpred, atol, rtol,
                             *self._milne)
        return ERROR_CONSTANT * e

    @staticmethod
    def reuse_jacobian(have_jac, jac_a0, a0, fixed_step):
        """Whether the stored inverse Jacobian, built at BDF2 coefficient jac_a0, serves a
        step with coefficient a0: fixed steps need the same a0, adaptive ones a0 within
        JACOBIAN_A0_CHANGE of it."""
        if not have_jac or jac_a0 is None:
            return False
        if fixed_step:
            return jac_a0 == a0
        return not abs(a0 / jac_a0 - 1.0) > JACOBIAN_A0_CHANGE

    @staticmethod
    def newton_tolerance(numerics):
        """(weighted, tolerance) of the step's Newton solve: adaptive steps stop at
        NEWTON_FRACTION of the local error tolerance, in its norm; fixed steps, which have no
        error tolerance, at the absolute step tolerance `Numerics.newton_tol`."""
        weighted = not numerics.fixed_step
        return weighted, NEWTON_FRACTION if weighted else numerics.newton_tol


@jit
def hermite(Z0, V0, Z1, V1, h, s):
    """Cubic Hermite interpolant of zeta at t0 + s h, 0 <= s <= 1, from zeta and d_t zeta at
    the accepted steps t0 (Z0, V0) and t0 + h (Z1, V1): exact for a cubic motion; with the
    BDF2 derivatives (second-order accurate) its error is O(h^3), the step's local error."""
    r = 1.0 - s
    return ((1.0 + 2.0 * s) * r * r * Z0 + s * r * r * h * V0 + s * s * (3.0 - 2.0 * s) * Z1
            - s * s * r * h * V1)


def lagrange_weights(ts, t):
    """Weights w_i with sum_i w_i y(ts[i]) the polynomial through the points (ts[i], y_i)
    (two: linear, three: quadratic) at t."""
    w = []
    for i, ti in enumerate(ts):
        c = 1.0
        for j, tj in enumerate(ts):
            if j != i:
                c *= (t - tj) / (ti - tj)
        w.append(c)
    return w
