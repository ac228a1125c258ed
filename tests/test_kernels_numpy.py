"""The numba kernels of one implicit step against plain numpy versions, to round-off.

The references are written from the equations, in vector form: the node-grid operators
from numpy's Chebyshev module (D = V' V^-1 with V the Chebyshev-Vandermonde matrix,
P from U_{k-1} = T_k'/k, G from the integral of T_k(cos theta)); the kinematic condition
(eq. (6), eq:kinematic) as the normal part of the conjugate velocity
    w_i = 1 + W_i + i (P q)_i / (2 zeta_a,i) + sum_j w_j R_ij q_j / (2 pi i) + Gamma_new Kn_i
with Kutta, top-mode and Kelvin rows; mu of eq. (8), eq:mu; the pressure jump
[p] = d_t Gamma + (mu - tau) gamma (eq. (7), eq:pressure, integrated from the leading edge
as `solver.forces` explains); the force of eq. (C5), eq:ftot, with the suction of eq. (C4),
eq:FLES; and the residual of eq. (4), eq:membrane, at the interior nodes,
    R1 zeta_tt - d_alpha((T0 + R3 (s_alpha - 1)) shat) + [p] s_alpha nhat.
The Jacobian is checked against central differences of the reference and one Newton solve
against scipy.optimize.root on the reference residual.
"""
import numpy as np
import pytest
from numpy.polynomial import chebyshev as npc
from scipy.optimize import root

from solver import chebyshev as ch
from solver.bound_sheet import assemble
from solver.forces import forces, pressure_jump
from solver.membrane import (FreeSheet, History, Phys, evaluate, jacobian, make_work, newton,
                             operators)

M = 11
NI = M - 2
H = 0.01                                   # time step of the BDF2 history
A0, A1, A2 = 1.5 / H, -2.0 / H, 0.5 / H    # BDF2 with equal steps
# Round-off allowance relative to the largest entry: differentiating twice amplifies the
# last bit (measured differences up to 2e-13 at m = 11).
ROUND = 1e-12


# --- reference operators -----------------------------------------------------------------

def ref_operators(m):
    """(alpha, D, P, G, w, top) from numpy's Chebyshev series on the Lobatto nodes."""
    a = -np.cos(np.pi * np.arange(m) / (m - 1))
    V = npc.chebvander(a, m - 1)
    Vinv = np.linalg.inv(V)
    Vd = np.column_stack([npc.chebval(a, npc.chebder(np.eye(m)[k])) for k in range(m)])
    D = Vd @ Vinv
    k = np.arange(m)
    U = np.zeros((m, m))
    U[:, 1:] = Vd[:, 1:] / k[1:]           # U_{k-1} = T_k' / k
    P = U @ Vinv
    # int_{-1}^{x} T_k(a) / sqrt(1-a^2) da = int_{theta_x}^{pi} cos(k theta) d theta
    th = np.arccos(np.clip(a, -1, 1))
    S = np.empty((m, m))
    S[:, 0] = np.pi - th
    S[:, 1:] = -np.sin(np.outer(th, k[1:])) / k[1:]
    G = S @ Vinv
    w = np.full(m, np.pi / (m - 1))
    w[[0, -1]] *= 0.5
    return a, D, P, G, w, Vinv[m - 1]


def test_reference_operators_are_the_solvers():
    a, D, P, G, w, top = ref_operators(M)
    ops = operators(M)
    np.testing.assert_allclose(ops.alpha, a, rtol=0, atol=1e-15)
    for mine, theirs in ((D, ops.D), (P, ops.P), (G, ops.G), (w, ops.wcheb), (top, ops.top)):
        np.testing.assert_allclose(theirs, mine, rtol=0, atol=1e-13 * np.abs(mine).max())
    np.testing.assert_allclose(ops.sq, np.sqrt(1 - a * a) * (np.abs(a) < 1), rtol=0, atol=1e-15)


# --- reference kernels -------------------------------------------------------------------

def ref_remainder(Z, Za, Zaa, a):
    da = a[:, None] - a[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        R = 1.0 / (Z[:, None] - Z[None, :]) - 1.0 / (Za[:, None] * da)
    R[np.diag_indices_from(R)] = Zaa / (2.0 * Za ** 2)
    return R


def ref_system(sa, nhat, R, P, w, top, Zt, W, Kn, kelvin_rhs, unsteady):
    """A, b of eq. (6) at the interior nodes, Kutta, top mode and Kelvin."""
    m = sa.size
    Za = -1j * nhat * sa                    # zeta_alpha = s_alpha shat, nhat = i shat
    B = 1j * P / (2.0 * Za[:, None]) + w[None, :] * R / (2j * np.pi)
    A = np.zeros((m + 1, m + 1))
    b = np.zeros(m + 1)
    inner = slice(1, m - 1)
    A[:m - 2, :m] = (nhat[inner, None] * B[inner]).real
    A[:m - 2, m] = (nhat * Kn)[inner].real
    b[:m - 2] = (nhat * np.conj(Zt)).real[inner] - (nhat * (1.0 + W)).real[inner]
    A[m - 2, m - 1] = 1.0
    A[m - 1, :m] = top
    A[m, :m] = w
    A[m, m] = 1.0
    b[m] = kelvin_rhs
    n = m + 1 if unsteady else m
    if not unsteady:
        A[:, m] = 0.0
        A[m] = 0.0
        b[m] = 0.0
    return A, b, n


def ref_pressure(Gt, mu, tau, q, sq, sa):
    with np.errstate(divide="ignore", invalid="ignore"):
        gamma = q / (sq * sa)
    p = Gt + (mu - tau) * gamma
    p[0] = np.nan                            # [p] ~ (1 + alpha)^(-1/2)
    p[-1] = Gt[-1]                           # q(1) = 0 (Kutta)
    ps = Gt * sq + (mu - tau) * q / sa
    return p, ps


def ref_forces(ps, nhat, shat, sa, w, q):
    F = np.dot(w, -ps * nhat * sa)
    les = -(np.pi / 8.0) * q[0] ** 2 / sa[0] * shat[0]
    return F + les, F


def ref_evaluate(u, zte, c, unsteady):
    """Everything `evaluate` computes, from the equations in vector form (on the solver's
    operators, which test_reference_operators_are_the_solvers checks)."""
    ops = operators(M)
    a, D, P, G, w, top, sq = ops.alpha, ops.D, ops.P, ops.G, ops.wcheb, ops.top, ops.sq
    h, fs, ph = c["hist"], c["wake"], c["phys"]
    Z = np.r_[-1.0 + 0j, u[:NI] + 1j * u[NI:], zte]
    Za, Zaa = D @ Z, D @ (D @ Z)
    sa = np.abs(Za)
    shat = Za / sa
    nhat = 1j * shat
    zero = np.zeros(M, dtype=complex)
    Zt = h.a0 * Z + h.a1 * h.Z1 + h.a2 * h.Z2 if unsteady else zero
    Ztt = h.a0 * Zt + h.a1 * h.V1 + h.a2 * h.V2 if unsteady else zero
    tau = (Zt * np.conj(shat)).real
    R = ref_remainder(Z, Za, Zaa, a)
    if fs.segment:
        seg = fs.dt * shat[-1]
        znew = zte + 0.5 * seg
        with np.errstate(divide="ignore", invalid="ignore"):
            Kn = np.log((Z - zte) / (Z - zte - seg)) / seg / (2j * np.pi)
        Kn[-1] = 0.0
    else:
        znew = zte + fs.place * fs.dt * shat[-1]
        d = Z - znew
        Kn = np.conj(d) / (np.abs(d) ** 2 + fs.d2new) / (2j * np.pi)
    if not unsteady:
        Kn = zero
    W = c["W"]
    A, b, n = ref_system(sa, nhat, R, P, w, top, Zt, W, Kn, -fs.gw[:fs.nw].sum(), unsteady)
    x = np.linalg.solve(A[:n, :n], b[:n])
    q, gnew = x[:M], (x[M] if unsteady else 0.0)
    mu = (shat * (1.0 + R @ (w * q) / (2j * np.pi) + W + gnew * Kn)).real
    Gam = G @ q
    Gt = h.a0 * Gam + h.a1 * h.Gam1 + h.a2 * h.Gam2 if unsteady else np.zeros(M)
    p, ps = ref_pressure(Gt, mu, tau, q, sq, sa)
    T = ph.T0 + ph.R3 * (sa - 1.0)
    r = (ph.R1 * Ztt - D @ (T * shat) + p * sa * nhat)[1:-1]
    return dict(Z=Z, Za=Za, Zaa=Zaa, sa=sa, shat=shat, nhat=nhat, Zt=Zt, Ztt=Ztt, R=R, Kn=Kn,
                q=q, mu=mu, tau=tau, Gam=Gam, Gt=Gt, p=p, ps=ps, gnew=gnew, znew=znew,
                A=A[:n, :n], b=b[:n], F=np.r_[r.real, r.imag])


# --- one step's state ----------------------------------------------------------------------

def _shape(a, theta, hump):
    e = np.exp(1j * theta)
    return -1.0 + (a + 1.0) * e + 1j * e * hump * (1 - a * a) * (1 + 0.3 * a)


def make_case(segment, rng):
    """A cambered membrane at -10 deg moving slowly, with five free-sheet elements."""
    a = ch.nodes(M)
    th = np.radians(-10.0)
    Z1 = _shape(a, th, 0.15)
    Z2 = _shape(a, th - 0.002, 0.149)
    zte = complex(-1.0 + 2.0 * np.exp(1j * (th + 0.002)))
    bump = (1 - a * a) * (rng.normal(size=M) + 1j * rng.normal(size=M))
    hist = History(A0, A1, A2, Z1, Z2, 0.1 * bump, 0.1 * bump, 0.01 * rng.normal(size=M),
                   0.01 * rng.normal(size=M))
    nw = 5
    zw = np.zeros(8, dtype=complex)
    zw[:nw] = zte + 0.15 * np.arange(nw, 0, -1) + 0.02j * rng.normal(size=nw)
    gw = np.zeros(8)
    gw[:nw] = 0.05 * rng.normal(size=nw)
    wake = FreeSheet(zw, gw, np.full(8, 0.04), nw, 1e-4, 0.5, H, segment)
    guess = Z1 + 0.001 * bump
    u = np.r_[guess[1:-1].real, guess[1:-1].imag]
    W = 0.02 * (rng.normal(size=M) + 1j * rng.normal(size=M))
    return dict(u=u, zte=zte, hist=hist, wake=wake, phys=Phys(1.0, 10.0, 0.1), W=W)


@pytest.fixture(params=[False, True], ids=["point", "segment"])
def case(request, rng):
    return make_case(request.param, rng)


def _work(c):
    work = make_work(M)
    work.W[:] = c["W"]
    return work


def _evaluate(u, c, unsteady):
    work = _work(c)
    F = np.empty(2 * NI)
    gnew, znew = evaluate(u, c["zte"], operators(M), c["hist"], c["wake"], c["phys"], unsteady,
                          work, F)
    return F, gnew, znew, work


def _close(mine, ref, rel=ROUND, name=""):
    mine, ref = np.asarray(mine), np.asarray(ref)
    scale = max(1.0, np.nanmax(np.abs(ref)))
    np.testing.assert_allclose(mine, ref, rtol=0, atol=rel * scale, equal_nan=True, err_msg=name)


# --- the tests ---------------------------------------------------------------------------

@pytest.mark.parametrize("unsteady", [True, False], ids=["unsteady", "steady"])
def test_evaluate_matches_numpy(case, unsteady):
    F, gnew, znew, work = _evaluate(case["u"].copy(), case, unsteady)
    ref = ref_evaluate(case["u"], case["zte"], case, unsteady)
    for name in ("Z", "Za", "Zaa", "sa", "shat", "nhat", "Zt", "Ztt", "R", "Kn", "tau"):
        _close(getattr(work, name), ref[name], name=name)
    n = ref["b"].size
    _close(work.A[:n, :n], ref["A"], name="A")
    _close(work.b[:n], ref["b"], name="b")
    for name in ("q", "mu", "Gam", "Gt", "p", "ps"):
        _close(getattr(work, name), ref[name], name=name)
    _close(gnew, ref["gnew"], name="Gamma_new")
    _close(znew, ref["znew"], name="z_new")
    _close(F, ref["F"], name="F")
    assert np.isnan(work.p[0]) and work.q[-1] == pytest.approx(0.0, abs=1e-14)
    if unsteady:           # Kelvin: bound + shed + free circulation = 0
        total = ch.weights_cheb(M) @ work.q + gnew + case["wake"].gw.sum()
        assert abs(total) < 1e-13


@pytest.mark.parametrize("unsteady", [True, False], ids=["unsteady", "steady"])
def test_assemble_matches_numpy(unsteady, rng):
    m = M
    ops = operators(m)
    sa = rng.uniform(0.8, 1.2, size=m)
    nhat = np.exp(1j * rng.uniform(0, 2 * np.pi, size=m))
    cplx = lambda: rng.normal(size=m) + 1j * rng.normal(size=m)  # noqa: E731
    R = rng.normal(size=(m, m)) + 1j * rng.normal(size=(m, m))
    Zt, W, Kn = cplx(), cplx(), cplx()
    A = np.full((m + 1, m + 1), np.nan)     # stale contents must be overwritten
    b = np.full(m + 1, np.nan)
    assemble(sa, nhat, R, ops.P, ops.wcheb, ops.top, Zt, W, Kn, -0.3, unsteady, A, b)
    Ar, br, n = ref_system(sa, nhat, R, ops.P, ops.wcheb, ops.top, Zt, W, Kn, -0.3, unsteady)
    _close(A[:n, :n], Ar[:n, :n], name="A")
    _close(b[:n], br[:n], name="b")


def test_pressure_jump_and_forces_match_numpy(rng):
    ops = operators(M)
    Gt, mu, tau = rng.normal(size=M), rng.normal(size=M), rng.normal(size=M)
    q = rng.normal(size=M)
    q[-1] = 0.0
    sa = rng.uniform(0.8, 1.2, size=M)
    p, ps = np.empty(M), np.empty(M)
    pressure_jump(Gt, mu, tau, q, ops.sq, sa, p, ps)
    pr, psr = ref_pressure(Gt, mu, tau, q, ops.sq, sa)
    _close(p, pr, name="p")
    _close(ps, psr, name="ps")
    shat = np.exp(1j * rng.uniform(-0.5, 0.5, size=M))
    F, F0 = forces(ps, 1j * shat, shat, sa, ops.wcheb, q)
    Fr, F0r = ref_forces(ps, 1j * shat, shat, sa, ops.wcheb, q)
    _close(F, Fr, name="F")
    _close(F0, F0r, name="F_noLES")


def test_jacobian_matches_numpy_central_differences(case):
    u = case["u"].copy()
    F0, _, _, work = _evaluate(u, case, True)
    J = np.empty((u.size, u.size))
    jacobian(u, case["zte"], operators(M), case["hist"], case["wake"], case["phys"], True, work,
             F0, J)
    np.testing.assert_array_equal(u, case["u"])          # u is restored
    Jr = np.empty_like(J)
    for k in range(u.size):
        h = 1e-5 * max(1.0, abs(u[k]))
        up, um = u.copy(), u.copy()
        up[k] += h
        um[k] -= h
        Jr[:, k] = (ref_evaluate(up, case["zte"], case, True)["F"]
                    - ref_evaluate(um, case["zte"], case, True)["F"]) / (2 * h)
    # forward differences with h = 1e-7: truncation O(h) relative to the largest entry
    np.testing.assert_allclose(J, Jr, rtol=0, atol=1e-5 * np.abs(Jr).max())


def test_newton_solve_matches_scipy_root(case):
    u = case["u"].copy()
    work = _work(case)
    Jinv = np.empty((u.size, u.size))
    tol = 1e-12
    status, its, njac, nev, gnew, znew = newton(u, case["zte"], operators(M), case["hist"],
                                           case["wake"], case["phys"], True, work, Jinv, False,
                                           False, 0.0, 0.0, tol, 20, np.empty(u.size))
    assert status == 0 and njac == 1 and its >= 2

    def resid(v):
        return ref_evaluate(v, case["zte"], case, True)["F"]

    sol = root(resid, case["u"], method="hybr", options=dict(xtol=1e-14))
    assert sol.success, sol.message
    scale = max(1.0, np.abs(sol.x).max())
    np.testing.assert_allclose(u, sol.x, rtol=0, atol=10 * tol * scale)
    ref = ref_evaluate(u, case["zte"], case, True)
    res0 = np.abs(ref_evaluate(case["u"], case["zte"], case, True)["F"]).max()
    assert np.abs(ref["F"]).max() < 1e-10 * res0
    # the work arrays and the returned shed element belong to the accepted u
    _close(gnew, ref["gnew"])
    _close(znew, ref["znew"])
    _close(work.q, ref["q"])
    _close(work.p, ref["p"])


def _newton(u, c, Jinv, have_jac, weighted, tol, maxit=12, rtol=3e-5, atol=3e-6):
    dU = np.zeros(u.size)
    out = newton(u, c["zte"], operators(M), c["hist"], c["wake"], c["phys"], True, _work(c),
                 Jinv, have_jac, weighted, rtol, atol, tol, maxit, dU)
    return out[:4], dU


def _weighted_error(u, ustar, rtol=3e-5, atol=3e-6):
    """The step's error norm of u - ustar: max over nodes of |dzeta| / (atol + rtol |zeta|)."""
    d = u - ustar
    return np.max(np.hypot(d[:NI], d[NI:]) / (atol + rtol * np.hypot(ustar[:NI], ustar[NI:])))


def test_weighted_newton_stops_at_the_first_iterate_within_the_fraction(case):
    ustar = case["u"].copy()
    status, *_ = _newton(ustar, case, np.empty((2 * NI, 2 * NI)), False, False, 1e-14, 30)[0]
    assert status == 0

    def iterate(k):     # the k-th quasi-Newton iterate (the same sequence whatever the rule)
        u = case["u"].copy()
        _newton(u, case, np.empty((2 * NI, 2 * NI)), False, False, 1e-30, k)
        return u

    for frac in (0.2, 0.02, 1e-3):
        u = case["u"].copy()
        (status, its, njac, nev), dU = _newton(u, case, np.empty((2 * NI, 2 * NI)), False,
                                               True, frac)
        assert status == 0 and njac == 1 and nev == its + 2
        assert _weighted_error(u, ustar) < frac                   # error within the fraction
        assert _weighted_error(iterate(its - 1), ustar) > frac    # and not one iteration more
        # the correction left unapplied brings u closer still (the error estimate adds it)
        assert _weighted_error(u - dU, ustar) < 0.1 * _weighted_error(u, ustar)


def test_weighted_newton_gives_up_a_diverging_iteration_promptly(case):
    Jinv = np.empty((2 * NI, 2 * NI))
    u = case["u"].copy()
    assert _newton(u, case, Jinv, False, True, 0.2)[0][0] == 0
    # a stale inverse Jacobian of the wrong sign: given up and rebuilt at once, where the
    # absolute rule iterates on it first
    its = {}
    for weighted in (True, False):
        (status, its[weighted], njac, nev), _ = _newton(case["u"].copy(), case, -Jinv, True,
                                                        weighted, 0.2 if weighted else 1e-10)
        assert status == 0 and njac == 1
    assert its[True] <= 3 < its[False]
    # a guess from which the iteration diverges with a fresh Jacobian: a failed solve after
    # one correction (the absolute rule needs three to see it)
    u0 = case["u"].copy()
    u0[NI:] += 0.3 * np.sin(np.linspace(0.0, np.pi, NI))
    (status, its, njac, nev), _ = _newton(u0.copy(), case, np.empty_like(Jinv), False, True, 0.2)
    assert status == 1 and its == 1 and njac == 1
    assert _newton(u0.copy(), case, np.empty_like(Jinv), False, False, 1e-10)[0][0] == 1
