"""Time stepping: implicit BDF2 for membrane + bound sheet, explicit AB2 for the free sheet.

One step t -> t + h:
  1. advect the free sheet to t + h (Adams-Bashforth 2 on the Birkhoff-Rott velocities),
  2. impose the trailing-edge position from the kinematics (eqs. 14-17),
  3. solve the membrane + bound-sheet equations at t + h by chord-Newton (membrane.newton),
     shedding one new element whose circulation is fixed by Kelvin's theorem,
  4. append it, update velocities, coarsen the far wake (wake.coarsen).
A step that fails (after a fresh Jacobian) is retried as two half steps, down to h/8;
a run that still cannot go on ends with status 'failed' and keeps its data.
"""
import json
import os
import sys
import time
from dataclasses import asdict, dataclass

import numpy as np

from . import chebyshev as ch
from .bound_sheet import sheet_velocity_at
from .forces import forces
from .membrane import evaluate, jacobian, make_work, newton
from .wake import blob_radii, coarsen, wake_self_velocity, wake_velocity_at

STARTING_VORTEX_DISTANCE = 1.0e4
SHEDDING = ("point", "segment")


@dataclass
class Numerics:
    """Resolution and solver settings (chosen by the convergence study, docs/convergence.md)."""
    m: int = 49                 # Chebyshev-Lobatto nodes
    dt: float = 0.01            # time step
    delta: float = 0.2          # blob radius of the free sheet (far from the TE)
    taper: float = 2.0          # blob radius tapers to delta0 within ~taper of the TE (0: none)
    delta0_ratio: float = 0.5   # blob radius at the trailing edge, in units of dt
    save_dt: float = 0.1        # saving interval
    newton_tol: float = 1e-10   # relative step tolerance of the Newton solve
    newton_maxit: int = 12
    place: float = 0.0          # new element at z_TE + place*dt*shat_TE
    wake_dmin: float = 1.0      # no coarsening within this distance of the TE
    wake_eps: float = 0.05      # merge neighbours closer than wake_eps * distance to TE
    max_halvings: int = 3
    shedding: str = "point"     # newest vorticity: "point" (blob at the TE) or "segment"

    def validate(self):
        if int(self.m) != self.m or self.m < 9:
            raise ValueError(f"m must be an integer >= 9, got {self.m}")
        for name in ("dt", "delta", "save_dt", "newton_tol", "wake_eps"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise ValueError(f"{name} must be > 0, got {v}")
        if self.shedding not in SHEDDING:
            raise ValueError(f"shedding must be one of {', '.join(SHEDDING)}, got {self.shedding!r}")
        if self.save_dt < self.dt * (1 - 1e-12):
            raise ValueError(f"save_dt ({self.save_dt}) must be >= dt ({self.dt})")
        n = self.save_dt / self.dt
        if abs(n - round(n)) > 1e-9 * n:
            raise ValueError(f"save_dt ({self.save_dt}) must be a multiple of dt ({self.dt})")
        return self

    @property
    def delta0(self):
        return self.delta0_ratio * self.dt


class PhysicsFailure(Exception):
    """The solve cannot proceed (Newton divergence, non-finite values, runaway stretch)."""


def no_free_sheet(d2new=1.0):
    """Wake tuple of `membrane.evaluate` with no free sheet (steady and flow-only solves)."""
    return (np.zeros(1, dtype=np.complex128), np.zeros(1), np.zeros(1), 0, d2new, 0.0, 1.0, False)


def operators(m):
    a = ch.nodes(m)
    sq = np.sqrt(np.clip(1.0 - a * a, 0.0, None))
    sq[0] = sq[-1] = 0.0
    da = a[:, None] - a[None, :]
    np.fill_diagonal(da, 1.0)
    inv_da = 1.0 / da
    np.fill_diagonal(inv_da, 0.0)
    return (a, sq, ch.diff_matrix(m), ch.pv_matrix(m), ch.circulation_matrix(m),
            ch.weights_cheb(m), ch.top_mode_row(m), inv_da)


def bdf2_coefficients(h, h_prev):
    """d_t y^{n+1} = a0 y^{n+1} + a1 y^n + a2 y^{n-1}; BDF1 when there is no history."""
    if h_prev is None:
        return 1.0 / h, -1.0 / h, 0.0
    w = h / h_prev
    return (1 + 2 * w) / ((1 + w) * h), -(1 + w) / h, w * w / ((1 + w) * h)


class Membrane:
    """State of one simulation (membrane history, free sheet, Jacobian) and its stepping."""

    def __init__(self, R1, R3, T0, kinematics, numerics, Z0, t0=0.0, wake=None, shape=None):
        self.R1, self.R3, self.T0 = float(R1), float(R3), float(T0)
        self.shape = shape  # optional callable t -> zeta(alpha_j, t): prescribed body, flow only
        self.kin = kinematics
        self.num = numerics
        m = numerics.m
        self.m = m
        self.ops = operators(m)
        self.alpha = self.ops[0]
        self.work = make_work(m)
        self.t = float(t0)
        self.h_prev = None
        self.Z1 = np.asarray(Z0, dtype=np.complex128).copy()
        self.Z2 = self.Z1.copy()
        self.V1 = np.zeros(m, dtype=np.complex128)
        self.V2 = self.V1.copy()
        cap = 4096
        self.zw = np.zeros(cap, dtype=np.complex128)
        self.gw = np.zeros(cap)
        self.uw = np.zeros(cap, dtype=np.complex128)
        self.uw_prev = np.zeros(cap, dtype=np.complex128)
        self.d2w = np.zeros(cap)
        self.nw = 0
        if wake is not None:
            zw, gw = wake
            self.nw = len(gw)
            self.zw[:self.nw] = zw
            self.gw[:self.nw] = gw
            self.uw[:self.nw] = 1.0
            self.uw_prev[:self.nw] = 1.0
        self.Jinv = np.zeros((2 * (m - 2), 2 * (m - 2)))
        self.have_jac = False
        self.jac_h = None
        self.n_jac = 0
        self.n_iter = 0
        self.n_steps = 0
        self.dipole_lost = 0.0      # first moment changed by opposite-sign merges (wake.coarsen)
        # bound-sheet state of the initial shape (steady flow solve: membrane at rest)
        u = self._unknowns(self.Z1)
        F = np.empty(u.size)
        hist = (0.0, 0.0, 0.0, self.Z1, self.Z2, self.V1, self.V2, np.zeros(m), np.zeros(m))
        evaluate(u, self.Z1[-1], self.ops, hist, self._wake_tuple(1.0), self._phys(), False,
                 self.work, F)
        self.Gam1 = self.work[16].copy()
        self.Gam2 = self.Gam1.copy()
        self.q = self.work[13].copy()
        self._accept_work()
        self._velocities_of_wake()

    def _accept_work(self):
        """Copy what frame() needs from the work arrays of the accepted solve."""
        w = self.work
        self.acc_sa, self.acc_shat, self.acc_nhat = w[3].copy(), w[4].copy(), w[5].copy()
        self.acc_p, self.acc_ps = w[18].copy(), w[19].copy()

    def add_starting_vortex(self, z):
        """One far element carrying -Gamma_b, so that total circulation is zero (Kelvin)."""
        self._ensure_capacity()
        self.zw[self.nw] = z
        self.gw[self.nw] = -self.gamma_bound
        self.nw += 1
        self._velocities_of_wake()
        self.uw_prev[:self.nw] = self.uw[:self.nw]

    # ---- small helpers -------------------------------------------------------------
    def _unknowns(self, Z):
        return np.concatenate([Z[1:-1].real, Z[1:-1].imag])

    def _phys(self):
        return (self.R1, self.R3, self.T0)

    def set_grid(self, t0, dt, n):
        """Precompute the trailing-edge positions on the step grid t0 + k dt, k = 0..n."""
        if self.shape is None:
            tg = t0 + dt * np.arange(n + 1)
            self._grid = (t0, dt, np.asarray(self.kin.te_position(tg), dtype=np.complex128))

    def _te(self, t):
        if self.shape is not None:
            return complex(self.shape(t)[-1])
        g = getattr(self, "_grid", None)
        if g is not None:
            k = (t - g[0]) / g[1]
            kr = int(round(k))
            if abs(k - kr) < 1e-7 and 0 <= kr < g[2].size:
                return complex(g[2][kr])
        return complex(self.kin.te_position(t))

    def _radii(self, zte):
        n = self.num
        blob_radii(self.zw, self.nw, zte, n.delta, n.taper, n.delta0, self.d2w)

    def _wake_tuple(self, h):
        n = self.num
        d2new = n.delta0 ** 2 + (n.delta ** 2 if n.taper <= 0 else
                                 n.delta ** 2 * (1 - np.exp(-(n.place * h / n.taper) ** 2)))
        return (self.zw, self.gw, self.d2w, self.nw, d2new, n.place, h, n.shedding == "segment")

    def _ensure_capacity(self):
        if self.nw + 2 > self.zw.size:
            for name in ("zw", "gw", "uw", "uw_prev", "d2w"):
                old = getattr(self, name)
                new = np.zeros(2 * old.size, dtype=old.dtype)
                new[:old.size] = old
                setattr(self, name, new)

    def _velocities_of_wake(self):
        """Physical velocities u + i v of the free-sheet elements at the current time."""
        nw = self.nw
        if nw == 0:
            return
        zs = self.zw[:nw]
        vb = np.empty(nw, dtype=np.complex128)
        vw = np.empty(nw, dtype=np.complex128)
        self._radii(self.Z1[-1])
        sheet_velocity_at(zs, self.Z1, self.ops[5], self.q, self.d2w, vb)
        wake_self_velocity(self.zw, self.gw, nw, self.d2w, vw)
        self.uw[:nw] = np.conj(1.0 + vb + vw)

    @property
    def gamma_bound(self):
        return float(self.ops[5] @ self.q)

    @property
    def wake_circulation(self):
        return float(self.gw[:self.nw].sum())

    def _predict(self, h):
        """Second-order extrapolation of zeta to t + h (Newton's initial guess)."""
        if self.h_prev is None:
            return self.Z1 + h * self.V1
        acc = (self.V1 - self.V2) / self.h_prev
        return self.Z1 + h * self.V1 + 0.5 * h * h * acc

    # ---- stepping ----------------------------------------------------------------
    def step(self, h):
        """One BDF2 step of size h. Raises PhysicsFailure (state unchanged) if it fails."""
        m, nw = self.m, self.nw
        zw_save = self.zw[:nw].copy()
        w = 1.0 if self.h_prev is None else h / self.h_prev
        self.zw[:nw] += h * ((1 + 0.5 * w) * self.uw[:nw] - 0.5 * w * self.uw_prev[:nw])
        t1 = self.t + h
        zte = self._te(t1)
        self._radii(zte)
        a0, a1, a2 = bdf2_coefficients(h, self.h_prev)
        hist = (a0, a1, a2, self.Z1, self.Z2, self.V1, self.V2, self.Gam1, self.Gam2)
        W = self.work[9]
        if self.shape is not None:
            Zp = np.asarray(self.shape(t1), dtype=np.complex128)
            wake_velocity_at(Zp, self.zw, self.gw, nw, self.d2w, W)
            F = np.empty(2 * (m - 2))
            try:
                gnew, znew = evaluate(self._unknowns(Zp), zte, self.ops, hist,
                                      self._wake_tuple(h), self._phys(), True, self.work, F)
                status = 0 if np.all(np.isfinite(F)) else 2
            except np.linalg.LinAlgError:
                status, gnew, znew = 2, 0.0, 0j
            its, nj = 0, 0
        else:
            Zpred = self._predict(h)
            Zpred[-1] = zte
            wake_velocity_at(Zpred, self.zw, self.gw, nw, self.d2w, W)
            u = self._unknowns(Zpred)
            if self.jac_h != a0:
                self.have_jac = False
            try:
                status, its, nj, gnew, znew = newton(
                    u, zte, self.ops, hist, self._wake_tuple(h), self._phys(), True, self.work,
                    self.Jinv, self.have_jac, self.num.newton_tol, self.num.newton_maxit)
            except np.linalg.LinAlgError:      # singular or non-finite Jacobian / flow matrix
                status, its, nj, gnew, znew = 2, 0, 1, 0.0, 0j
        self.n_iter += its
        self.n_jac += nj
        if nj:
            self.jac_h = a0
        sa = self.work[3]
        if status != 0 or not np.all(np.isfinite(sa)) or sa.max() > 20.0:
            self.zw[:nw] = zw_save
            self.have_jac = False
            reason = {1: "Newton did not converge", 2: "singular or non-finite linear system"}.get(
                status, "runaway stretch or non-finite state")
            raise PhysicsFailure(f"{reason} at t = {t1:.6g} (h = {h:.3g})")
        self.have_jac = True
        Z = self.work[0].copy()
        Zt = self.work[6].copy()
        self.Z2, self.Z1 = self.Z1, Z
        self.V2, self.V1 = self.V1, Zt
        self.Gam2, self.Gam1 = self.Gam1, self.work[16].copy()
        self.q = self.work[13].copy()
        self._accept_work()
        self._ensure_capacity()
        self.zw[nw] = znew
        self.gw[nw] = gnew
        self.nw = nw + 1
        self.uw_prev[:self.nw] = self.uw[:self.nw]
        self._velocities_of_wake()
        self.uw_prev[nw] = self.uw[nw]     # new element: AB2 starts as Euler
        self.t = t1
        self.h_prev = h
        self.n_steps += 1
        self.nw, _, lost = coarsen(self.zw, self.gw, self.uw, self.uw_prev, self.nw,
                                   zte, self.num.wake_dmin, self.num.wake_eps)
        self.dipole_lost += lost

    def advance(self, H, depth=0):
        """Advance by H, splitting into halves on failure (at most max_halvings deep)."""
        try:
            self.step(H)
        except PhysicsFailure:
            if depth >= self.num.max_halvings:
                raise
            self.advance(0.5 * H, depth + 1)
            self.advance(0.5 * H, depth + 1)

    def frame(self):
        """Diagnostics of the current state (one saved row)."""
        sa, shat, nhat, p, ps = self.acc_sa, self.acc_shat, self.acc_nhat, self.acc_p, self.acc_ps
        F, F0 = forces(ps, nhat, shat, sa, self.ops[5], self.q)
        zte = self.Z1[-1]
        return dict(t=self.t, x=self.Z1.real.copy(), y=self.Z1.imag.copy(), p=p.copy(),
                    gamma=self.q.copy(), lift=F.imag, drag=F.real, lift_noLES=F0.imag,
                    drag_noLES=F0.real, theta=float(np.angle(zte + 1.0)),
                    chord=float(abs(zte + 1.0)), gamma_bound=self.gamma_bound,
                    n_wake=self.nw)


def run(sim, t_end, save_dt, progress=True, label="", every=5.0, checkpoint=None,
        checkpoint_every=120.0, meta=None):
    """Step `sim` to t_end on the grid of sim.num.dt, saving every save_dt.

    With `checkpoint` (a path), the full state is written there every `checkpoint_every`
    wall seconds; if the file exists and its `meta` matches, the run resumes from it
    (bitwise identical to an uninterrupted run). Returns (frames, status, reason) with
    status 'completed' or 'failed'.
    """
    from . import checkpoint as ckpt

    dt = sim.num.dt
    nsave = int(round(save_dt / dt))
    t_start = sim.t
    n_total = int(round((t_end - t_start) / dt))
    meta = dict(meta or {}, t_start=t_start, t_end=t_end, save_dt=save_dt, dt=dt)
    meta = json.loads(json.dumps(meta))
    sim.set_grid(t_start, dt, n_total)
    n_start, wall_offset, frames = 1, 0.0, None
    if checkpoint is not None and os.path.exists(checkpoint):
        try:
            cmeta, n_done, state, frames = ckpt.load(checkpoint)
        except ValueError as exc:
            print(f"{label} ignoring {exc}", file=sys.stderr, flush=True)
            cmeta = None
        if cmeta == meta:
            ckpt.set_state(sim, state)
            n_start = n_done + 1
            wall_offset = frames[-1]["wall_time"]
            print(f"{label} resuming from checkpoint {checkpoint} at t = {sim.t:g}",
                  file=sys.stderr, flush=True)
        else:
            if cmeta is not None:
                print(f"{label} checkpoint {checkpoint} is for other parameters; starting afresh",
                      file=sys.stderr, flush=True)
            frames = None
    wall0 = time.perf_counter() - wall_offset
    if frames is None:
        f = sim.frame()
        f["wall_time"] = 0.0
        frames = [f]
    last_print = last_ckpt = time.perf_counter()
    status, reason = "completed", ""
    for n in range(n_start, n_total + 1):
        try:
            sim.advance(dt)
        except PhysicsFailure as exc:
            status, reason = "failed", str(exc)
            break
        sim.t = t_start + n * dt          # on the grid: no drift from summing steps
        now = time.perf_counter()
        if n % nsave == 0 or n == n_total:
            f = sim.frame()
            f["wall_time"] = now - wall0
            frames.append(f)
        if checkpoint is not None and now - last_ckpt > checkpoint_every and n < n_total:
            ckpt.save(checkpoint, sim, frames, n, meta)
            last_ckpt = time.perf_counter()
        if progress and now - last_print > every:
            rate = (n - n_start + 1) / (now - wall0 - wall_offset)
            eta = (n_total - n) / rate
            print(f"{label} t = {sim.t:8.2f} / {t_end:g}  {rate:7.1f} steps/s  "
                  f"wake {sim.nw:5d}  ETA {eta:6.0f} s", file=sys.stderr, flush=True)
            last_print = now
    if status == "failed" and frames[-1]["t"] < sim.t:
        f = sim.frame()
        f["wall_time"] = time.perf_counter() - wall0
        frames.append(f)
    return frames, status, reason


def stack(frames):
    """List of frame dicts -> dict of arrays (the HDF5 series)."""
    keys = frames[0].keys()
    return {k: np.array([f[k] for f in frames]) for k in keys}


def steady_solve(R3, T0, zte, Z_guess, numerics, tol=1e-11, maxit=40):
    """Direct Newton solve of the steady, wake-free problem (docs/method.md).

    Steady flow past the membrane with the starting vortex at infinity: no free sheet,
    Kutta at the trailing edge, bound circulation free, [p] = mu gamma, and
    -d_alpha(T shat) + [p] ds/dalpha nhat = 0. Returns (Z, converged, residual norm).
    """
    m = numerics.m
    ops = operators(m)
    work = make_work(m)
    Z = np.asarray(Z_guess, dtype=np.complex128)
    u = np.concatenate([Z[1:-1].real, Z[1:-1].imag])
    n = u.size
    F = np.empty(n)
    J = np.empty((n, n))
    zeros_c = np.zeros(m, dtype=np.complex128)
    hist = (0.0, 0.0, 0.0, zeros_c, zeros_c, zeros_c, zeros_c, np.zeros(m), np.zeros(m))
    wake = no_free_sheet()
    phys = (0.0, float(R3), float(T0))

    def resid(v):
        evaluate(v, zte, ops, hist, wake, phys, False, work, F)
        return F.copy()

    r = resid(u)
    norm = np.linalg.norm(r)
    for _ in range(maxit):
        jacobian(u, zte, ops, hist, wake, phys, False, work, r, J)
        try:
            du = np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            return u_to_Z(u, zte), False, norm
        lam = 1.0
        while lam > 1e-3:
            v = u - lam * du
            rv = resid(v)
            nv = np.linalg.norm(rv)
            if np.isfinite(nv) and nv < norm * (1 - 1e-4 * lam) or nv < 1e-13:
                break
            lam *= 0.5
        else:
            return u_to_Z(u, zte), False, norm
        u, r, norm = v, rv, nv
        if np.max(np.abs(lam * du)) < tol * max(1.0, np.max(np.abs(u))):
            return u_to_Z(u, zte), True, norm
    return u_to_Z(u, zte), False, norm


def u_to_Z(u, zte):
    ni = u.size // 2
    Z = np.empty(ni + 2, dtype=np.complex128)
    Z[0] = -1.0
    Z[-1] = zte
    Z[1:-1] = u[:ni] + 1j * u[ni:]
    return Z


def numerics_attrs(num):
    return {k: v for k, v in asdict(num).items()}
