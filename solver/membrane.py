"""Membrane residual (eq. (4), eq:membrane) coupled to the bound sheet, and its Newton solve.

Unknowns of one implicit step: the interior node positions u = (x_1..x_{m-2}, y_1..y_{m-2}).
For a given u the flow is linear: `evaluate` solves the bound-sheet system for q and the
shed circulation, computes [p] and returns the residual of
    R1 d_tt zeta - d_alpha(T shat) + [p] ds/dalpha nhat = 0,   T = T0 + R3 (ds/dalpha - 1)
at the interior nodes (with `Phys.T_floor`: T = max(T0 + R3 (ds/dalpha - 1), T_floor); with
`Phys.R2` > 0 the internal force T shat gains the bending shear -d_s(R2 kappa) nhat).
Time derivatives are variable-step BDF2:
    d_t y^{n+1} = a0 y^{n+1} + a1 y^n + a2 y^{n-1}.
Argument bundles are namedtuples (numba compiles them like tuples, Python reads fields by name):
    Ops        operators of the node grid, from `operators(m)`
    History    BDF2 coefficients and the time history of zeta, d_t zeta and Gamma(alpha)
    FreeSheet  free sheet at t^{n+1} (d2w: squared blob radii) and the shedding model
    Phys       membrane parameters (R1, R3, T0) and the tension floor
    Work       preallocated arrays that `evaluate` fills, from `make_work(m)`
The free-sheet velocity at the nodes, `Work.W`, is an input: the time step evaluates it
once per step at the predicted node positions (the free sheet is explicit anyway; the
difference from evaluating it at the converged positions is O(h^3) per step).
"""
from collections import namedtuple

import numpy as np

from . import chebyshev as ch
from ._jit import jit
from .bound_sheet import assemble, mean_tangential_velocity, remainder_matrix
from .forces import pressure_jump
from .wake import INV_2PI_I, blob


@jit
def matvec(D, x, out):
    """out = D @ x for a real matrix and a complex vector, without allocation."""
    for i in range(x.size):
        acc = 0j
        for j in range(x.size):
            acc += D[i, j] * x[j]
        out[i] = acc


@jit
def matvec_real(M, x, out):
    """out = M @ x for a real matrix and a real vector, without allocation."""
    for i in range(x.size):
        acc = 0.0
        for j in range(x.size):
            acc += M[i, j] * x[j]
        out[i] = acc


Ops = namedtuple("Ops", "alpha sq D P G wcheb top inv_da")
Ops.__doc__ = """Node grid alpha_j, sqrt(1 - alpha^2) (0 at the ends), differentiation matrix D,
principal-value matrix P, circulation matrix G (Gamma(alpha_i) = G q), Gauss-Chebyshev-Lobatto
weights, top-mode row, and inv_da[i, j] = 1/(alpha_i - alpha_j) (0 on the diagonal)."""

History = namedtuple("History", "a0 a1 a2 Z1 Z2 V1 V2 Gam1 Gam2")
History.__doc__ = """d_t y^{n+1} = a0 y^{n+1} + a1 y^n + a2 y^{n-1}, with zeta (Z), d_t zeta (V)
and Gamma(alpha) (Gam) at steps n (1) and n-1 (2)."""

FreeSheet = namedtuple("FreeSheet", "zw gw d2w nw d2new place dt segment")
FreeSheet.__doc__ = """First nw elements of the free sheet (positions, circulations, squared blob
radii), the squared radius and placement of the element shed this step (point model), the
step dt, and segment = True for the segment model of the newest vorticity (docs/method.md)."""

Phys = namedtuple("Phys", "R1 R3 T0 T_floor R2", defaults=(-np.inf, 0.0))
Phys.__doc__ = """Membrane parameters (eq. (4), eq:membrane), the smallest tension the membrane
carries: -inf (the elastic law everywhere) or 0 (wrinkling: no compressive tension,
`Numerics.wrinkling`), and the bending rigidity R2 that regularises a slack membrane
(0: none, the paper's membrane; `Numerics.R2`); docs/method.md."""


#: A membrane is compressed where its tension is below -this R3, a strain this far short of
#: the tension-free one (a straight membrane's computed stretch is off by rounding, ~1e-15).
COMPRESSION_STRAIN = 1e-9


def compressed(sa, T0, R3):
    """Whether some node is compressed: tension T0 + R3 (ds/dalpha - 1) below
    -COMPRESSION_STRAIN R3 (eq. (4), eq:membrane)."""
    return tension_min(sa, T0, R3) < -COMPRESSION_STRAIN * R3


def bending_acts(numerics, was_compressed):
    """Whether the bending rigidity R2 acts: R2 > 0 and, with `Numerics.bend_latch`, only
    once the membrane has been compressed (docs/method.md); without the latch, always."""
    return numerics.R2 > 0.0 and (was_compressed or not numerics.bend_latch)


def membrane_phys(R1, R3, T0, numerics, was_compressed=False):
    """`Phys` of a membrane (R1, R3, T0) under the membrane settings of `numerics`, with
    the bending rigidity where `bending_acts`."""
    return Phys(float(R1), float(R3), float(T0), 0.0 if numerics.wrinkling else -np.inf,
                float(numerics.R2) if bending_acts(numerics, was_compressed) else 0.0)

Work = namedtuple("Work", "Z Za Zaa sa shat nhat Zt Ztt R W Kn A b q mu tau Gam Gt p ps Ts dTs M dM")
Work.__doc__ = """Arrays filled by `evaluate`: geometry (Z, d_alpha Z, d_alpha^2 Z, stretch sa,
tangent shat, normal nhat), velocity and acceleration (Zt, Ztt), remainder matrix R, free-sheet
velocity W (input), kernel of the newest element Kn, flow system A x = b, bound sheet q,
mean tangential velocity mu, tangential membrane velocity tau, Gamma(alpha) and its rate,
[p] and [p] sqrt(1 - alpha^2), internal force (tension and bending shear) and its derivative,
bending moment R2 kappa and its derivative."""


def operators(m):
    """The `Ops` of the m-node Chebyshev-Lobatto grid."""
    a = ch.nodes(m)
    sq = np.sqrt(np.clip(1.0 - a * a, 0.0, None))
    sq[0] = sq[-1] = 0.0
    da = a[:, None] - a[None, :]
    np.fill_diagonal(da, 1.0)
    inv_da = 1.0 / da
    np.fill_diagonal(inv_da, 0.0)
    return Ops(a, sq, ch.diff_matrix(m), ch.pv_matrix(m), ch.circulation_matrix(m),
               ch.weights_cheb(m), ch.top_mode_row(m), inv_da)


def make_work(m):
    """Preallocated `Work` for `evaluate` (allocation stays out of the time step)."""
    c = lambda: np.zeros(m, dtype=np.complex128)  # noqa: E731
    r = lambda: np.zeros(m)  # noqa: E731
    return Work(c(), c(), c(), r(), c(), c(), c(), c(),
                np.zeros((m, m), dtype=np.complex128), c(), c(),
                np.zeros((m + 1, m + 1)), np.zeros(m + 1),
                r(), r(), r(), r(), r(), r(), r(), c(), c(), r(), r())


def no_free_sheet(d2new=1.0):
    """`FreeSheet` with no elements (steady and flow-only solves)."""
    return FreeSheet(np.zeros(1, dtype=np.complex128), np.zeros(1), np.zeros(1), 0, d2new, 0.0,
                     1.0, False)


def rest_history(Z):
    """`History` of a membrane at rest in shape Z (no time derivatives)."""
    m = Z.size
    Z = np.asarray(Z, dtype=np.complex128)
    zc = np.zeros(m, dtype=np.complex128)
    return History(0.0, 0.0, 0.0, Z, Z, zc, zc, np.zeros(m), np.zeros(m))


@jit
def add_bending_shear(D, Za, Zaa, sa, nhat, R2, M, dM, Ts):
    """Ts += -d_s(M) nhat: the shear force of the bending moment M = R2 kappa (Kirchhoff rod,
    kappa = Im(conj(z_alpha) z_alphaalpha) / |z_alpha|^3), with hinged ends (M = 0 there).
    At small slopes its d_alpha is -R2 d_alpha^4 y in y. Fills M and dM = d_alpha M."""
    m = M.size
    for i in range(m):
        M[i] = R2 * (np.conj(Za[i]) * Zaa[i]).imag / sa[i] ** 3
    M[0] = 0.0
    M[m - 1] = 0.0
    matvec_real(D, M, dM)
    for i in range(m):
        Ts[i] -= dM[i] / sa[i] * nhat[i]


@jit
def evaluate(u, zte, ops, hist, wake, phys, unsteady, work, F):
    """Residual F(u) (length 2(m-2)); fills `work`. Returns (Gamma_new, z_new)."""
    alpha, sq, D, P, G, wcheb, top, inv_da = ops
    a0, a1, a2, Z1, Z2, V1, V2, Gam1, Gam2 = hist
    zw, gw, d2w, nw, d2new, place, dt, segment = wake
    R1, R3, T0, T_floor, R2 = phys
    Z, Za, Zaa, sa, shat, nhat, Zt, Ztt, R, W, Kn, A, b, q, mu, tau, Gam, Gt, p, ps, Ts, dTs, M, dM = work
    m = alpha.size
    ni = m - 2
    Z[0] = -1.0 + 0j
    Z[m - 1] = zte
    for k in range(ni):
        Z[k + 1] = u[k] + 1j * u[ni + k]
    # geometry
    matvec(D, Z, Za)
    matvec(D, Za, Zaa)
    for i in range(m):
        sa[i] = abs(Za[i])
        shat[i] = Za[i] / sa[i]
        nhat[i] = 1j * shat[i]
    # kinematics of the membrane (BDF2)
    for i in range(m):
        if unsteady:
            Zt[i] = a0 * Z[i] + a1 * Z1[i] + a2 * Z2[i]
            Ztt[i] = a0 * Zt[i] + a1 * V1[i] + a2 * V2[i]
        else:
            Zt[i] = 0j
            Ztt[i] = 0j
        tau[i] = (Zt[i] * np.conj(shat[i])).real
    # flow; W (free-sheet velocity at the nodes) is set by the caller once per step
    remainder_matrix(Z, Za, Zaa, inv_da, R)
    if segment:
        # vorticity shed during the step: uniform on [zte, zte + dt shat_TE] (convected at
        # the free-stream speed); velocity of a unit segment log((z-a)/(z-b))/(2 pi i (b-a)).
        # Its tangential part vanishes at the TE node (the normal part is log-singular but
        # is not used there). It is stored as one element at the segment's midpoint.
        seg = dt * shat[m - 1]
        znew = zte + 0.5 * seg
        for i in range(m - 1):
            Kn[i] = np.log((Z[i] - zte) / (Z[i] - zte - seg)) / seg * INV_2PI_I if unsteady else 0j
        Kn[m - 1] = 0j
    else:
        znew = zte + place * dt * shat[m - 1]
        for i in range(m):
            Kn[i] = blob(Z[i] - znew, d2new) * INV_2PI_I if unsteady else 0j
    gsum = 0.0
    for k in range(nw):
        gsum += gw[k]
    assemble(sa, nhat, R, P, wcheb, top, Zt, W, Kn, -gsum, unsteady, A, b)
    n = m + 1 if unsteady else m
    x = np.linalg.solve(A[:n, :n], b[:n])
    for j in range(m):
        q[j] = x[j]
    gnew = x[m] if unsteady else 0.0
    mean_tangential_velocity(shat, R, wcheb, q, W, Kn, gnew, mu)
    for i in range(m):
        acc = 0.0
        for j in range(m):
            acc += G[i, j] * q[j]
        Gam[i] = acc
        Gt[i] = a0 * acc + a1 * Gam1[i] + a2 * Gam2[i] if unsteady else 0.0
    pressure_jump(Gt, mu, tau, q, sq, sa, p, ps)
    # membrane equation (eq. (4)) at interior nodes
    for i in range(m):
        Ts[i] = max(T0 + R3 * (sa[i] - 1.0), T_floor) * shat[i]
    if R2 > 0.0:
        add_bending_shear(D, Za, Zaa, sa, nhat, R2, M, dM, Ts)
    matvec(D, Ts, dTs)
    for k in range(ni):
        i = k + 1
        r = R1 * Ztt[i] - dTs[i] + p[i] * sa[i] * nhat[i]
        F[k] = r.real
        F[ni + k] = r.imag
    return gnew, znew


#: Relative step of the forward-difference Jacobian: about sqrt(machine epsilon), which
#: balances truncation against the round-off of F.
FD_STEP = 1e-7


@jit
def jacobian(u, zte, ops, hist, wake, phys, unsteady, work, F0, J):
    """Forward-difference Jacobian of `evaluate` at u (F0 = F(u) on entry)."""
    n = u.size
    F1 = np.empty(n)
    for c in range(n):
        h = FD_STEP * max(1.0, abs(u[c]))
        old = u[c]
        u[c] = old + h
        evaluate(u, zte, ops, hist, wake, phys, unsteady, work, F1)
        u[c] = old
        for r in range(n):
            J[r, c] = (F1[r] - F0[r]) / h


#: Error-norm Newton (`newton` with `weighted`): the convergence rate above which the
#: iteration is given up.
RATE_MAX = 0.9


@jit
def correction_norm(du, winv, weighted):
    """Size of a Newton correction: with `weighted`, the max over nodes of |du_j| winv_j
    (du_j the complex correction of node j, winv_j = 1 / (atol + rtol |zeta_j|)); else
    max_k |du_k|. NaN propagates, like np.max."""
    n = du.size
    ni = n // 2
    step = 0.0
    if weighted:
        for j in range(ni):
            v = np.hypot(du[j], du[ni + j]) * winv[j]
            if not v <= step:
                step = v
    else:
        for k in range(n):
            if not abs(du[k]) <= step:
                step = abs(du[k])
    return step


@jit
def newton(u, zte, ops, hist, wake, phys, unsteady, work, Jinv, have_jac, weighted, rtol,
           atol, tol, maxit, dU):
    """Quasi-Newton solve: stored inverse Jacobian with Broyden ("good") rank-one updates,
    rebuilt by finite differences when none is stored or when the stored one fails.

    Iterates u <- u - Jinv F(u) and accepts an iterate u_k, not the corrected one, so that the
    work arrays hold the evaluation at the accepted u. Stopping rule:
    - `weighted` (error-controlled steps, as in CVODE and scipy's BDF): the correction is
      measured in the step's error norm, the max over nodes of |du_j| / (atol + rtol |zeta_j|)
      (zeta at the initial guess). With the rate r = |du_k| / |du_(k-1)|, u_k (k >= 1) is
      accepted when its estimated error |du_k| / (1 - r) = r / (1 - r) |du_(k-1)| is below
      tol, a fraction of the local error tolerance. The initial guess itself is never
      accepted: it is the step's predictor, and the error estimate (corrector - predictor)
      needs a corrected solution. The iteration is given up when r > RATE_MAX or
      r^(maxit - k) / (1 - r) |du_k| > tol (it cannot converge within maxit).
    - otherwise (fixed steps, no error tolerance): u_k is accepted when max|du_k| <
      tol max(1, max|u|), and given up when after 3 iterations a correction is more than
      half the previous one.
    A given-up iteration with the stored Jacobian restarts from the initial guess with a
    Jacobian rebuilt there; one with a Jacobian built in this call fails (status 1), so the
    step controller retries a smaller step. Jinv is updated in place and carries over to the
    next step. dU receives the correction not applied to the accepted u (the step's error
    estimate adds it). The iteration itself allocates nothing.
    Returns (status, iterations, n_jacobians, residual evaluations (the finite-difference
    columns of a Jacobian not counted), Gamma_new, z_new); status 0 = converged.
    """
    n = u.size
    ni = n // 2
    F = np.empty(n)
    Fold = np.empty(n)
    du = np.empty(n)
    Jy = np.empty(n)
    sJ = np.empty(n)
    u0 = u.copy()
    winv = np.zeros(ni)
    if weighted:
        for j in range(ni):
            winv[j] = 1.0 / (atol + rtol * np.hypot(u[j], u[ni + j]))
    njac = 0
    total = 0
    nev = 0
    for attempt in range(2):
        if attempt == 1:
            if njac > 0:
                break       # the Jacobian was fresh: rebuilding it at u0 would repeat the solve
            for k in range(n):
                u[k] = u0[k]
        if not have_jac or attempt == 1:
            J = np.empty((n, n))
            evaluate(u, zte, ops, hist, wake, phys, unsteady, work, F)
            nev += 1
            jacobian(u, zte, ops, hist, wake, phys, unsteady, work, F, J)
            Jinv[:, :] = np.linalg.inv(J)
            njac += 1
            have_jac = True
        prev = np.inf
        scale = 1.0 if weighted else max(1.0, np.max(np.abs(u)))
        # (re-)evaluate at u: jacobian() leaves the work arrays at a perturbed point
        gnew, znew = evaluate(u, zte, ops, hist, wake, phys, unsteady, work, F)
        nev += 1
        for it in range(maxit):
            finite = True
            for k in range(n):
                if not np.isfinite(F[k]):
                    finite = False
            if not finite:
                break
            matvec_real(Jinv, F, du)
            if weighted:
                step = correction_norm(du, winv, True)
                if it == 0:
                    if not step < np.inf:     # NaN or infinite correction
                        break
                else:
                    rate = step / prev
                    if not rate <= RATE_MAX:
                        break
                    if step < tol * (1.0 - rate):
                        for k in range(n):
                            dU[k] = du[k]
                        return 0, total, njac, nev, gnew, znew
                    if rate ** (maxit - it) * step > tol * (1.0 - rate):
                        break
            else:
                step = correction_norm(du, winv, False)
                if step < tol * scale:
                    for k in range(n):
                        dU[k] = du[k]
                    return 0, total, njac, nev, gnew, znew
                if it >= 3 and step > 0.5 * prev:
                    break
            prev = step
            for k in range(n):
                u[k] -= du[k]
                Fold[k] = F[k]
            total += 1
            gnew, znew = evaluate(u, zte, ops, hist, wake, phys, unsteady, work, F)
            nev += 1
            # Broyden update of the inverse with s = -du, y = F - Fold (kept in Fold):
            # Jinv += (s - Jinv y) (s^T Jinv) / (s^T Jinv y)
            for k in range(n):
                Fold[k] = F[k] - Fold[k]
            matvec_real(Jinv, Fold, Jy)
            sJy = 0.0
            for r in range(n):
                sJy -= du[r] * Jy[r]
            if sJy != 0.0:
                for c in range(n):
                    sJ[c] = 0.0
                for r in range(n):
                    d = du[r]
                    for c in range(n):
                        sJ[c] -= d * Jinv[r, c]
                for r in range(n):
                    corr = (-du[r] - Jy[r]) / sJy
                    for c in range(n):
                        Jinv[r, c] += corr * sJ[c]
    return 1, total, njac, nev, 0.0, 0j


@jit
def tension_min(sa, T0, R3):
    """The smallest tension T0 + R3 (sa - 1) over the nodes (eq. (4), eq:membrane; < 0:
    compressed)."""
    tmin = np.inf
    for i in range(sa.size):
        tmin = min(tmin, T0 + R3 * (sa[i] - 1.0))
    return tmin
