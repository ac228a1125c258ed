"""The state of one simulation and its time step (the scheme's formulas: `solver.scheme`).

One step t -> t + h:
  1. advect the free sheet to t + h (Adams-Bashforth 2 on the Birkhoff-Rott velocities),
  2. impose the trailing-edge position from the kinematics (eq. (12), eq:bc_TE),
  3. solve the membrane + bound-sheet equations at t + h by chord-Newton (membrane.newton),
     implicit BDF2, shedding one new element whose circulation is fixed by Kelvin's theorem,
  4. append it, update velocities, coarsen the far wake (wake.coarsen).
Before the solve, free-sheet elements that have come back against the membrane (closer than
`Numerics.absorb` panel lengths) join the bound sheet (`Simulation._absorb`).
`Simulation.attempt` tries a step without changing the state; `Simulation.commit` takes an
accepted attempt and `Simulation.reject` keeps only what its solve learnt (the Jacobian, the
counts). Which attempts are accepted, and what is tried after a rejected one, is decided in
one place, `solver.stepsize.Stepper`.
"""
import math
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from ._jit import jit
from .bound_sheet import free_sheet_velocities
from .forces import forces
from .geometry import CROSSED_REASON, crosses_itself, self_gap, turn_max
from .membrane import (FreeSheet, History, bending_acts, compressed, evaluate, make_work, matvec,
                       membrane_phys,
                       newton, operators, rest_history, tension_min)
from .scheme import BDF2, hermite
from .wake import (absorbed_elements, absorbed_history_offset, advect, blob_radii, coarsen,
                   nearest_beside, wake_velocity_at)

#: The tack's starting vortex sits this far downstream (in half-chords).
STARTING_VORTEX_DISTANCE = 1.0e4

#: Initial length of the free-sheet arrays (doubled when full): a few thousand elements
#: last a typical tack without growing.
WAKE_CAPACITY = 4096

#: A solve whose stretch ds/dalpha exceeds this anywhere has run away: an elastic membrane
#: stretches by a few percent to tens of percent, so this is a diverged, not a physical, state.
MAX_STRETCH = 20.0

#: A time within this fraction of a step of a point of the trailing-edge grid is that point:
#: the step times are sums of steps, which round differently from t0 + k dt.
GRID_TOLERANCE = 1e-7


class PhysicsFailure(Exception):
    """The solve cannot proceed (Newton divergence, non-finite values, runaway stretch, a
    membrane that passes through itself)."""


class SolveStatus(IntEnum):
    """Status of a step's solve. CONVERGED and NOT_CONVERGED are `membrane.newton`'s status
    codes; SINGULAR (a singular or non-finite linear system), RUNAWAY (a non-finite or
    runaway stretch) and CROSSED (the solved membrane passes through itself,
    `membrane.crosses_itself`) are what `Simulation.attempt` finds around the solve."""
    CONVERGED = 0
    NOT_CONVERGED = 1
    SINGULAR = 2
    RUNAWAY = 3
    CROSSED = 4

    @property
    def text(self):
        return _STATUS_TEXT[self]


_STATUS_TEXT = {SolveStatus.CONVERGED: "converged",
                SolveStatus.NOT_CONVERGED: "Newton did not converge",
                SolveStatus.SINGULAR: "singular or non-finite linear system",
                SolveStatus.RUNAWAY: "runaway stretch or non-finite state",
                SolveStatus.CROSSED: CROSSED_REASON}


@dataclass(slots=True)
class Attempt:
    """One tried step (`Simulation.attempt`): its size, end time and trailing edge, the
    status of its solve, its scaled local error estimate (None for a failed solve, and for
    fixed steps, which take none), and what `Simulation.commit` needs to take it. Valid until
    the next attempt: the solved state lives in the simulation's work arrays and trial
    buffers."""
    h: float
    t1: float
    zte: complex
    status: SolveStatus
    err: object
    its: int
    nj: int
    nev: int
    a0: float
    gnew: float
    znew: complex
    Gam1: np.ndarray
    absorbed: object
    g_absorbed: object
    jinv: object          # the inverse Jacobian the solve leaves (None: no Newton solve)
    serial: int

    @property
    def solved(self):
        return self.status == SolveStatus.CONVERGED

    @property
    def message(self):
        return f"{self.status.text} at t = {self.t1:.6g} (h = {self.h:.3g})"


@jit
def runaway(sa, max_stretch):
    """Whether a stretch ds/dalpha is not finite or above max_stretch."""
    for v in sa:
        if not np.isfinite(v) or v > max_stretch:
            return True
    return False


@jit
def fold_values(Z, sa, T0, R3):
    """(smallest tension, largest turning angle, its node, self-gap, its first panel) of the
    membrane Z with stretch sa (`Simulation.fold`)."""
    turn, j = turn_max(Z)
    gap, i, _ = self_gap(Z)
    return tension_min(sa, T0, R3), turn, j, gap, i


@jit
def interpolated_shape(Z0, V0, Z1, V1, h, s, D, T0, R3, Za, sa):
    """The membrane at t0 + s h between two accepted steps (`scheme.hermite`), its stretch
    |D zeta| (written to sa; Za scratch) and its `fold_values`: (zeta, fold values)."""
    Z = hermite(Z0, V0, Z1, V1, h, s)
    matvec(D, Z, Za)
    for i in range(Z.size):
        sa[i] = abs(Za[i])
    return Z, fold_values(Z, sa, T0, R3)


class Simulation:
    """Membrane history for BDF2, bound sheet, free sheet with its AB2 velocities, and the
    quasi-Newton inverse Jacobian: everything one step needs.

    The attributes fall into three declared groups. `STATE_ARRAYS` and `STATE_SCALARS`
    are the evolving state: a checkpoint stores exactly these, so a resumed run repeats
    the same floating-point operations. `REBUILT` are fixed by the constructor's
    arguments. Every attribute belongs to one group (the restart tests check this).
    """

    STATE_ARRAYS = ("Z1", "Z2", "V1", "V2", "Gam1", "Gam2", "q", "zw", "gw", "uw", "uw_prev",
                    "d2w", "r0w", "tw", "Jinv", "acc_sa", "acc_shat", "acc_nhat", "acc_p", "acc_ps")
    STATE_SCALARS = ("t", "h_prev", "nw", "have_jac", "jac_h", "n_jac", "n_iter", "n_resid", "n_steps", "n_rejected",
                     "dipole_lost", "n_absorbed", "gamma_absorbed", "t_bend")
    REBUILT = ("R1", "R3", "T0", "kin", "num", "m", "ops", "alpha", "work", "_grid",
               "scheme", "_pdist", "_pwhere", "_pidx", "_zw_try", "_gw_try", "_d2w_try",
               "_jinv_try", "_du", "_serial", "_phys_c", "_phys_key")
    #: The arrays with one entry per free-sheet element (the first nw are live).
    WAKE_ARRAYS = ("zw", "gw", "uw", "uw_prev", "d2w", "r0w", "tw")
    #: Scratch of the same length: proximity search, and the free sheet of an attempt.
    WAKE_SCRATCH = ("_pdist", "_pwhere", "_pidx", "_zw_try", "_gw_try", "_d2w_try")

    def __init__(self, R1, R3, T0, kinematics, numerics, Z0, t0=0.0, wake=None):
        self.R1, self.R3, self.T0 = float(R1), float(R3), float(T0)
        self._phys_key = self._phys_c = None
        self.t_bend = np.nan    # since when R2 acts (NaN: not yet; `bending`)
        self.kin = kinematics
        self.num = numerics
        m = numerics.m
        self.m = m
        self.ops = operators(m)
        self.alpha = self.ops.alpha
        self.work = make_work(m)
        self.scheme = BDF2(m)
        self._grid = None
        self.t = float(t0)
        self.h_prev = None
        self.Z1 = np.asarray(Z0, dtype=np.complex128).copy()
        self.Z2 = self.Z1.copy()
        self.V1 = np.zeros(m, dtype=np.complex128)
        self.V2 = self.V1.copy()
        cap = WAKE_CAPACITY
        self.zw = np.zeros(cap, dtype=np.complex128)
        self.gw = np.zeros(cap)
        self.uw = np.zeros(cap, dtype=np.complex128)
        self.uw_prev = np.zeros(cap, dtype=np.complex128)
        self.d2w = np.zeros(cap)
        self.r0w = np.full(cap, self._delta0(numerics.dt))   # blob radius floor of each element
        self.tw = np.full(cap, self.t)                       # time each element was shed
        self._pdist, self._pwhere = np.zeros(cap), np.zeros(cap)   # proximity scratch
        self._pidx = np.zeros(cap, dtype=np.int64)
        self._zw_try, self._gw_try, self._d2w_try = self.zw.copy(), self.gw.copy(), self.d2w.copy()
        self.nw = 0
        if wake is not None:
            zw, gw = wake
            self.nw = len(gw)
            self.zw[:self.nw] = zw
            self.gw[:self.nw] = gw
            self.uw[:self.nw] = 1.0
            self.uw_prev[:self.nw] = 1.0
        self.Jinv = np.zeros((2 * (m - 2), 2 * (m - 2)))
        self._jinv_try = self.Jinv.copy()
        self._du = np.zeros(2 * (m - 2))    # correction not applied to the accepted solve
        self._serial = 0
        self.have_jac = False
        self.jac_h = None
        self.n_jac = 0
        self.n_iter = 0
        self.n_resid = 0            # residual evaluations of the solves (Jacobian columns not counted)
        self.n_steps = 0
        self.n_rejected = 0
        self.dipole_lost = 0.0      # first moment changed by opposite-sign merges (wake.coarsen)
        self.n_absorbed = 0         # elements joined to the bound sheet (`_absorb`) ...
        self.gamma_absorbed = 0.0   # ... and the sum of their |Gamma|
        # bound-sheet state of the initial shape (steady flow solve: membrane at rest)
        u = self._unknowns(self.Z1)
        F = np.empty(u.size)
        evaluate(u, self.Z1[-1], self.ops, rest_history(self.Z1),
                 self._free_sheet(1.0, self.zw, self.gw, self.d2w), self._phys(), False,
                 self.work, F)
        self.Gam1 = self.work.Gam.copy()
        self.Gam2 = self.Gam1.copy()
        self.q = self.work.q.copy()
        self._accept_work()
        self._velocities_of_wake()
        self._note_compression()

    # ---- checkpoint state ----------------------------------------------------------
    def get_state(self):
        """Copy of the evolving state (`STATE_ARRAYS` and `STATE_SCALARS`)."""
        d = {k: np.asarray(getattr(self, k)).copy() for k in self.STATE_ARRAYS}
        d.update({k: getattr(self, k) for k in self.STATE_SCALARS})
        return d

    def set_state(self, d):
        for k in self.STATE_ARRAYS:
            setattr(self, k, np.array(d[k]))
        for k in self.STATE_SCALARS:
            setattr(self, k, d[k])

    def _accept_work(self):
        """Copy what frame() needs from the work arrays of the accepted solve."""
        w = self.work
        self.acc_sa, self.acc_shat, self.acc_nhat = w.sa.copy(), w.shat.copy(), w.nhat.copy()
        self.acc_p, self.acc_ps = w.p.copy(), w.ps.copy()

    def add_starting_vortex(self, z):
        """One far element carrying -Gamma_b, so that total circulation is zero (Kelvin)."""
        self._ensure_capacity()
        self.zw[self.nw] = z
        self.gw[self.nw] = -self.gamma_bound
        self.r0w[self.nw] = self._delta0(self.num.dt)
        self.tw[self.nw] = self.t
        self.nw += 1
        self._velocities_of_wake()
        self.uw_prev[:self.nw] = self.uw[:self.nw]

    # ---- small helpers -------------------------------------------------------------
    def _unknowns(self, Z):
        return np.concatenate([Z[1:-1].real, Z[1:-1].imag])

    def _phys(self):
        key = self._phys_key
        if key is None or key[0] is not self.num or key[1] != self.bending:
            # built once per settings and bending state
            self._phys_c = membrane_phys(self.R1, self.R3, self.T0, self.num,
                                         was_compressed=self.bending)
            self._phys_key = (self.num, self.bending)
        return self._phys_c

    @property
    def bending(self):
        """Whether R2 acts (`membrane.bending_acts`); from `t_bend` on."""
        return not math.isnan(self.t_bend)

    def _note_compression(self):
        """From the first accepted state where the bending rigidity acts
        (`membrane.bending_acts`: with `Numerics.bend_latch`, the first with a compressed node,
        eq. (4), eq:membrane; without, the start), R2 acts for the rest of the run
        (docs/method.md). The Jacobian is rebuilt for the new residual."""
        if self.bending or self.num.R2 <= 0.0:
            return
        if bending_acts(self.num, compressed(self.acc_sa, self.T0, self.R3)):
            self.t_bend = self.t
            self.have_jac = False

    def set_grid(self, t0, dt, n):
        """Precompute the trailing-edge positions on the step grid t0 + k dt, k = 0..n
        (one evaluation once the motion has ended: most of a run's grids)."""
        if self.kin.at_rest_from(t0):
            z = np.full(n + 1, self.kin.te_position_at_rest(t0), dtype=np.complex128)
        else:
            z = np.asarray(self.kin.te_position(t0 + dt * np.arange(n + 1)), dtype=np.complex128)
        self._grid = (t0, dt, z)

    def _grid_index(self, t):
        """Index of t in the precomputed trailing-edge grid, or None."""
        g = self._grid
        if g is None:
            return None
        k = (t - g[0]) / g[1]
        kr = int(round(k))
        return kr if abs(k - kr) < GRID_TOLERANCE and 0 <= kr < g[2].size else None

    def on_grid(self, t):
        return self._grid_index(t) is not None

    def breakpoints(self):
        """Times where the kinematics are not smooth (adaptive steps land on them)."""
        return [] if self.kin is None else self.kin.breakpoints()

    def _te(self, t):
        k = self._grid_index(t)
        if k is not None:
            return complex(self._grid[2][k])
        return complex(self.kin.te_position(t))

    def _delta0(self, h):
        """Blob radius floor of the element shed by a step h.

        Segment shedding: the fixed delta0, so the model does not depend on the step (the
        marginal flip time moves by ~1 % between delta0 = 0.005 and 0, docs/convergence.md).
        Point shedding: delta0_ratio times the step (fixed steps: dt), so that a blob at
        the trailing edge overlaps its neighbours alike whatever the step."""
        n = self.num
        if n.shedding == "segment":
            return n.delta0
        return n.delta0_ratio * (n.dt if n.fixed_step else h)

    def _free_sheet(self, h, zw, gw, d2w):
        n = self.num
        segment = n.shedding == "segment"
        # the squared blob radius of a point-shed element (the segment model has none)
        d2new = 0.0 if segment else self._delta0(h) ** 2 + (
            n.delta ** 2 if n.taper <= 0 else
            n.delta ** 2 * (1 - np.exp(-(n.place * h / n.taper) ** 2)))
        return FreeSheet(zw, gw, d2w, self.nw, d2new, n.place, h, segment)

    def _ensure_capacity(self):
        if self.nw + 2 > self.zw.size:
            for name in self.WAKE_ARRAYS + self.WAKE_SCRATCH:
                old = getattr(self, name)
                new = np.zeros(2 * old.size, dtype=old.dtype)
                new[:old.size] = old
                setattr(self, name, new)

    def _velocities_of_wake(self):
        """Physical velocities u + i v of the free-sheet elements at the current time."""
        if self.nw == 0:
            return
        n = self.num
        free_sheet_velocities(self.zw, self.gw, self.nw, self.Z1, self.ops.wcheb, self.q,
                              self.Z1[-1], n.delta, n.taper, self.r0w, self.d2w, self.uw)

    @property
    def gamma_bound(self):
        return float(self.ops.wcheb @ self.q)

    @property
    def wake_circulation(self):
        return float(self.gw[:self.nw].sum())

    def _predict(self, h):
        """zeta and d_t zeta extrapolated to t + h (`scheme.BDF2.predict`)."""
        return self.scheme.predict(self.Z1, self.V1, self.V2, h, self.h_prev)

    def _local_error(self, h, a0, Zpred, Vpred):
        """Scaled local error of the solved attempt (`scheme.BDF2.local_error`)."""
        num = self.num
        return self.scheme.local_error(self.work.Z, self.work.Zt, self._du, a0, h, Zpred,
                                       Vpred, num.atol, num.rtol)

    # ---- stepping ----------------------------------------------------------------
    def attempt(self, h, estimate=False):
        """Try one BDF2 step of size h; the state is left as it is (`Attempt`).

        The free sheet is advected into trial buffers, the membrane solved into the work
        arrays and the Jacobian updated in a trial copy. With `estimate`, a solved attempt
        carries its local error estimate (`_local_error`). `commit` takes the attempt,
        `reject` drops it.
        """
        nw = self.nw
        n = self.num
        work = self.work
        zw, d2w = self._zw_try, self._d2w_try
        c1, c2 = self.scheme.advect_weights(h, self.h_prev)
        t1 = self.t + h
        zte = self._te(t1)
        advect(self.zw, self.uw, self.uw_prev, nw, h, c1, c2, zte, n.delta, n.taper, self.r0w,
               zw, d2w)
        a0, a1, a2 = self.scheme.coefficients(h, self.h_prev)
        Zpred, Vpred = self._predict(h)
        Zm = self._membrane_guess(t1, Zpred, zte)
        gw, absorbed, g_absorbed, dGam = self._absorb(Zm, zw, d2w)
        Gam1, Gam2 = self.Gam1, self.Gam2
        if absorbed is not None:
            Gam1, Gam2 = Gam1 + dGam, Gam2 + dGam
        hist = History(a0, a1, a2, self.Z1, self.Z2, self.V1, self.V2, Gam1, Gam2)
        wake_velocity_at(Zm, zw, gw, nw, d2w, work.W)
        status, its, nj, nev, gnew, znew, jinv = self._solve(
            Zm, zte, hist, self._free_sheet(h, zw, gw, d2w), a0)
        if status == 0 and runaway(work.sa, MAX_STRETCH):
            status = SolveStatus.RUNAWAY
        elif status == 0 and crosses_itself(work.Z):
            status = SolveStatus.CROSSED
        status = SolveStatus(status)
        err = None
        if estimate and status == SolveStatus.CONVERGED:
            err = self._local_error(h, a0, Zpred, Vpred)
        self._serial += 1
        return Attempt(h, t1, zte, status, err, its, nj, nev, a0, gnew, znew, Gam1, absorbed,
                       g_absorbed, jinv, self._serial)

    def _membrane_guess(self, t1, Zpred, zte):
        """The membrane of the attempt before the solve: the predictor, the trailing edge
        at its prescribed position (eq. (12), eq:bc_TE)."""
        Zm = Zpred.copy()
        Zm[-1] = zte
        return Zm

    def _solve(self, Zm, zte, hist, sheet, a0):
        """Chord-Newton solve of the membrane + bound sheet at t + h (membrane.newton) on a
        trial copy of the inverse Jacobian, reused while a0 stays close to the one it was
        built at. Returns (status, iterations, Jacobians, residual evaluations, Gamma_new, z_new,
        inverse Jacobian)."""
        n = self.num
        reuse = self.scheme.reuse_jacobian(self.have_jac, self.jac_h, a0, n.fixed_step)
        jinv = self._jinv_try
        if reuse:
            jinv[:, :] = self.Jinv
        weighted, tol = self.scheme.newton_tolerance(n)
        try:
            status, its, nj, nev, gnew, znew = newton(
                self._unknowns(Zm), zte, self.ops, hist, sheet, self._phys(), True, self.work,
                jinv, reuse, weighted, n.rtol, n.atol, tol, n.newton_maxit, self._du)
        except np.linalg.LinAlgError:      # singular or non-finite Jacobian / flow matrix
            status, its, nj, nev, gnew, znew = SolveStatus.SINGULAR, 0, 1, 0, 0.0, 0j
        return status, its, nj, nev, gnew, znew, jinv

    def _learn(self, att):
        """What any solved or failed attempt leaves: its Jacobian and the solver counts."""
        if att.serial != self._serial:
            raise ValueError("only the latest attempt can be committed or rejected")
        self.n_iter += att.its
        self.n_resid += att.nev
        self.n_jac += att.nj
        if att.nj:
            self.jac_h = att.a0
        if att.jinv is not None:
            self.Jinv, self._jinv_try = att.jinv, self.Jinv
        self.have_jac = att.solved

    def reject(self, att):
        """Drop an attempt: the state stays; a solved attempt counts as rejected by the
        error test (`n_rejected`)."""
        self._learn(att)
        if att.solved:
            self.n_rejected += 1

    def commit(self, att, t=None):
        """Take a solved attempt: the state moves to att.t1 (or to t, a time the step lands
        on exactly), the new element is shed and the far wake coarsened."""
        if not att.solved:
            raise ValueError(f"cannot commit a failed attempt ({att.message})")
        self._learn(att)
        work = self.work
        nw = self.nw
        h, t1, zte = att.h, att.t1, att.zte
        self.zw[:nw] = self._zw_try[:nw]
        self.d2w[:nw] = self._d2w_try[:nw]
        self.Z2, self.Z1 = self.Z1, work.Z.copy()
        self.V2, self.V1 = self.V1, work.Zt.copy()
        self.Gam2, self.Gam1 = att.Gam1, work.Gam.copy()
        self.q = work.q.copy()
        self._accept_work()
        absorbed = att.absorbed
        if absorbed is not None:
            self.gw[absorbed] = 0.0
            self._remove(absorbed)
            self.n_absorbed += absorbed.size
            self.gamma_absorbed += float(np.abs(att.g_absorbed).sum())
            nw = self.nw
        self._ensure_capacity()
        self.zw[nw] = att.znew
        self.gw[nw] = att.gnew
        self.r0w[nw] = self._delta0(h)
        self.tw[nw] = t1
        self.nw = nw + 1
        self.uw_prev[:self.nw] = self.uw[:self.nw]
        self._velocities_of_wake()
        self.uw_prev[nw] = self.uw[nw]     # new element: AB2 starts as Euler
        self.t = t1
        self.h_prev = h
        self.n_steps += 1
        self._note_compression()
        self.nw, _, lost = coarsen(self.zw, self.gw, self.uw, self.uw_prev, self.r0w, self.tw, self.nw,
                                   zte, self.num.wake_dmin, self.num.wake_eps)
        self.dipole_lost += lost
        if t is not None:
            self.t = t

    # ---- free sheet against the membrane ------------------------------------------
    def _absorb(self, Zm, zw, d2w):
        """Free-sheet elements that join the bound sheet in this step (membrane at Zm, free
        sheet at zw with radii d2w).

        An element whose nearest membrane point is not the trailing edge and that is closer
        than `Numerics.absorb` times that panel's length sits below the membrane's resolution:
        the bound sheet cannot cancel its normal velocity between the nodes, and its image
        would need more modes than there are nodes. Its circulation goes to the body instead:
        it is left out of the step's Kelvin sum, so the bound and newly shed circulation take
        it up and Kelvin still holds exactly (the free-sheet analogue of vortex surgery).
        The history of Gamma(alpha) is shifted by the image it no longer induces
        (`wake.absorbed_history_offset`), so that d_t Gamma in the pressure (eq. (7),
        eq:pressure) does not see the transfer as a jump.
        Returns (the circulations the step sees, indices, their circulations, Gamma history
        shift): the free sheet's own circulations and three None when none joins, else a
        trial copy with theirs zeroed.
        """
        ratio, nw = self.num.absorb, self.nw
        if ratio <= 0.0 or nw == 0:
            return self.gw, None, None, None
        n = absorbed_elements(zw, self.gw, nw, Zm, ratio, self._pdist, self._pwhere,
                              self._pidx)
        if n == 0:
            return self.gw, None, None, None
        idx = self._pidx[:n].copy()
        dGam = np.empty(self.m)
        absorbed_history_offset(Zm, self._pwhere, self._pdist, np.sqrt(d2w[:nw]), self.gw,
                                n, idx, dGam)
        g = self.gw[idx].copy()
        gw = self._gw_try
        gw[:nw] = self.gw[:nw]
        gw[idx] = 0.0
        return gw, idx, g, dGam

    def _remove(self, idx):
        """Drop the elements idx from the free sheet (keeping the order of the others)."""
        keep = np.ones(self.nw, dtype=bool)
        keep[idx] = False
        n = int(keep.sum())
        for name in self.WAKE_ARRAYS:
            a = getattr(self, name)
            a[:n] = a[:self.nw][keep]
        self.nw = n

    def proximity(self):
        """The free-sheet element nearest the membrane, trailing edge excluded (where the
        sheet leaves the body): dict of its distance, the alpha of the nearest membrane
        point, its shed time and its blob radius (NaN when no element qualifies)."""
        nw, m = self.nw, self.m
        out = dict(prox_dist=np.nan, prox_alpha=np.nan, prox_t_shed=np.nan, prox_radius=np.nan)
        if nw == 0:
            return out
        dist, where = self._pdist, self._pwhere
        k = nearest_beside(self.zw, nw, self.Z1, dist, where)
        if k < 0:
            return out
        d2 = np.empty(1)
        n = self.num
        blob_radii(self.zw[k:k + 1], 1, self.Z1[-1], n.delta, n.taper, self.r0w[k:k + 1], d2)
        j = min(int(where[k]), m - 2)
        s = where[k] - j
        out.update(prox_dist=float(dist[k]),
                   prox_alpha=float((1 - s) * self.alpha[j] + s * self.alpha[j + 1]),
                   prox_t_shed=float(self.tw[k]), prox_radius=float(np.sqrt(d2[0])))
        return out

    def fold(self, Z=None, sa=None):
        """How close the membrane Z (stretch sa = |d_alpha zeta|; default: the current
        state's) is to folding: the smallest tension T0 + R3 (ds/dalpha - 1) (negative:
        compressed, which a membrane without bending rigidity cannot sustain) and the largest
        turning angle between adjacent panels of the node polyline, with the alpha of its
        node (pi: the membrane folds back on itself between two nodes), and how close the
        polyline comes to itself (`membrane.self_gap`, in panel lengths) with the alpha of
        the first of the two panels."""
        if Z is None:
            Z, sa = self.Z1, self.acc_sa
        return self._fold_dict(fold_values(Z, sa, self.T0, self.R3))

    def _fold_dict(self, values):
        tmin, turn, j, gap, i = values
        return dict(tension_min=float(tmin), turn_max=float(turn), turn_alpha=float(self.alpha[j]),
                    self_gap=float(gap),
                    self_gap_alpha=float(0.5 * (self.alpha[i] + self.alpha[i + 1])) if i >= 0
                    else np.nan)

    def shape_diagnostics(self, Z, sa=None, fold=None):
        """The part of a frame that the membrane's shape Z (stretch sa, or its `fold_values`)
        alone fixes: its nodes, the trailing edge's angle and chord, and `fold`."""
        zte = Z[-1]
        if fold is None:
            fold = fold_values(Z, sa, self.T0, self.R3)
        return dict(x=Z.real.copy(), y=Z.imag.copy(), theta=float(np.angle(zte + 1.0)),
                    chord=float(abs(zte + 1.0)), **self._fold_dict(fold))

    def interpolated_shape(self, s, Za, sa):
        """`shape_diagnostics` of the membrane at the fraction s of the last accepted step,
        between (Z2, V2) and (Z1, V1) (`interpolated_shape`; Za and sa: scratch of m)."""
        Z, fold = interpolated_shape(self.Z2, self.V2, self.Z1, self.V1, self.h_prev, s,
                                     self.ops.D, self.T0, self.R3, Za, sa)
        return self.shape_diagnostics(Z, fold=fold)

    def flow_vector(self):
        """The flow of the accepted solve as one vector: [p] and gamma at the nodes, then
        `FLOW_SCALARS` (what dense output interpolates)."""
        sa, shat, nhat, ps = self.acc_sa, self.acc_shat, self.acc_nhat, self.acc_ps
        F, F0 = forces(ps, nhat, shat, sa, self.ops.wcheb, self.q)
        return np.concatenate((self.acc_p, self.q, (F.imag, F.real, F0.imag, F0.real,
                                                    self.gamma_bound)))

    def flow_diagnostics(self, v=None):
        """The part of a frame that the flow of the accepted solve (or a `flow_vector` v)
        fixes: pressure jump, bound vorticity, forces and bound circulation."""
        if v is None:
            v = self.flow_vector()
        m = self.m
        out = dict(p=v[:m].copy(), gamma=v[m:2 * m].copy())
        out.update(zip(FLOW_SCALARS, v[2 * m:].tolist()))
        return out

    def sheet_diagnostics(self):
        """The part of a frame that counts or picks free-sheet elements: their number, the
        absorbed ones and the one nearest the membrane (`proximity`)."""
        return dict(n_wake=self.nw, n_absorbed=self.n_absorbed, **self.proximity())

    def frame(self):
        """Diagnostics of the current state (one saved row)."""
        return frame_row(self.t, self.shape_diagnostics(self.Z1, self.acc_sa),
                         self.flow_diagnostics(), self.sheet_diagnostics())

    def sheet_step(self):
        """The time in which the newest free-sheet element, at its velocity relative to the
        trailing edge, moves one blob radius delta away (inf without a free sheet): a step
        below it sheds elements at most about delta apart, the free sheet's own
        resolution (`stepsize.AdaptiveSteps` with `Numerics.dense`)."""
        if self.nw == 0:
            return math.inf
        speed = abs(self.uw[self.nw - 1] - self.V1[-1])
        return self.num.delta / speed if speed > 0.0 else math.inf

    def grid_layout(self):
        """(t0, dt, n) of the precomputed trailing-edge grid (`set_grid`), or None."""
        g = self._grid
        return None if g is None else (g[0], g[1], g[2].size - 1)


#: The scalars of a `Simulation.flow_vector`, after [p] and gamma at the nodes.
FLOW_SCALARS = ("lift", "drag", "lift_noLES", "drag_noLES", "gamma_bound")

#: The series of a saved row, in their order (`frame_row`).
FRAME_KEYS = ("t", "x", "y", "p", "gamma", "lift", "drag", "lift_noLES", "drag_noLES", "theta",
              "chord", "gamma_bound", "n_wake", "n_absorbed", "prox_dist", "prox_alpha",
              "prox_t_shed", "prox_radius", "tension_min", "turn_max", "turn_alpha", "self_gap",
              "self_gap_alpha")


def frame_row(t, shape, flow, sheet):
    """One saved row at time t from its three parts (`Simulation.shape_diagnostics`,
    `flow_diagnostics`, `sheet_diagnostics`), in the order of FRAME_KEYS."""
    row = dict(t=t, **shape, **flow, **sheet)
    return {k: row[k] for k in FRAME_KEYS}


class PrescribedShape(Simulation):
    """Flow past a body whose shape is given, t -> zeta(alpha_j, t) (Wagner's problem): the
    membrane equations are not solved, one evaluation gives the bound and shed vorticity."""

    REBUILT = Simulation.REBUILT + ("shape",)

    def __init__(self, shape, numerics, t0=0.0):
        self.shape = shape
        super().__init__(0.0, 1.0, 1.0, None, numerics, np.asarray(shape(t0)).copy(), t0=t0)

    def set_grid(self, t0, dt, n):
        pass

    def on_grid(self, t):
        return True

    def breakpoints(self):
        return []

    def _te(self, t):
        return complex(self.shape(t)[-1])

    def _membrane_guess(self, t1, Zpred, zte):
        return np.asarray(self.shape(t1), dtype=np.complex128)

    def _solve(self, Zm, zte, hist, sheet, a0):
        F = np.empty(2 * (self.m - 2))
        try:
            gnew, znew = evaluate(self._unknowns(Zm), zte, self.ops, hist, sheet, self._phys(),
                                  True, self.work, F)
            status = SolveStatus.CONVERGED if np.all(np.isfinite(F)) else SolveStatus.SINGULAR
        except np.linalg.LinAlgError:
            status, gnew, znew = SolveStatus.SINGULAR, 0.0, 0j
        return status, 0, 0, 1, gnew, znew, None
