"""Python API: steady runs (ramp of eq. (13), eq:transientVartheta, + direct steady solve) and tacking runs.

    spec = prepare("steady", R3=10, T0=0.1, A=5)            # checked: InputError if not
    res = run(spec)                                        # solver.io.Result
    res = run(prepare("tack", initial="s.h5", R1=1, tack_time=10, xi=0))

A is in degrees. `prepare` checks a run's parameters against their domain (`check_*`) and
`run` computes it: the one path from a run spec to a result, taken by the command line and
the flip-map trials alike. `simulate_steady` / `simulate_tack` are the unchecked
computations; `solver.io.write_result` stores a result.
"""
from dataclasses import dataclass, field, replace

import numpy as np

from . import chebyshev as ch
from .io import SERIES_1D, SERIES_2D, Result, pack_snapshots
from .kinematics import Ramp, Tack
from .diagnostics import failure_mechanism
from .forces import forces
from .membrane import Phys, evaluate, make_work, no_free_sheet, operators, rest_history
from .numerics import Numerics, model_text, numerics_attrs
from .ranges import DEFAULTS, PARAMETERS, InputError, named, run_size_problem
from . import runner
from .runner import stack
from .simulation import STARTING_VORTEX_DISTANCE, PrescribedShape, Simulation
from .steady import steady_solve

#: Adaptive ramps of steady runs use at least this tolerance: the ramp only seeds the direct
#: steady solve, which converges the shape whatever the ramp's time accuracy.
RAMP_RTOL = 1e-4


def _series(frames):
    """Saved frames -> the per-step datasets of docs/hdf5.md (io.SERIES_1D + io.SERIES_2D)."""
    S = stack(frames)
    return {k: S[k] for k in SERIES_1D + SERIES_2D}


def _step_history(sim, frames):
    """Attributes summarising the steps: rejected steps, smallest and largest step."""
    h_lo = [f["h_min"] for f in frames if f["steps_per_save"]]
    h_hi = [f["h_max"] for f in frames if f["steps_per_save"]]
    return dict(n_rejected=sim.n_rejected, h_min=float(min(h_lo)) if h_lo else np.nan,
                h_max=float(max(h_hi)) if h_hi else np.nan)


def _failure(status, reason, series, alpha):
    """Attributes naming what happened before a failed run stopped
    (`diagnostics.failure_mechanism`): failure_mechanism ('' for a completed run),
    failure_t, the time of that event, and status_reason, the solver's reason followed by
    that event, so that the one line a user reads names the physical cause."""
    if status != "failed":
        return dict(status_reason=reason, failure_mechanism="", failure_t=np.nan)
    mech, t_ev = failure_mechanism(series, alpha, reason)
    if np.isfinite(t_ev):
        reason = f"{reason}; before it: {mech} at t = {t_ev:.2f}"
    return dict(status_reason=reason, failure_mechanism=mech, failure_t=t_ev)


def _y_defl(Z):
    """Max distance from the chord line (for choosing among steady seeds)."""
    c = (Z[-1] - Z[0]) / abs(Z[-1] - Z[0])
    return float(np.max(np.abs(((Z - Z[0]) / c).imag)))


def simulate_steady(R3, T0, A, R1=DEFAULTS.steady_R1, tf=DEFAULTS.steady_t_f, numerics=None,
                    bump=0.0, progress=True, checkpoint=None,
                    checkpoint_every=DEFAULTS.checkpoint_every,
                    wake_save_dt=DEFAULTS.wake_save_dt):
    """Steady shape at angle of attack -A (paper sec. 3).

    1. Ramp Theta(t) = -(1 - exp(-(t/5)^3)) A from the flat membrane at rest (eq. (13)),
       optionally with a symmetric bump y = bump (1 - alpha^2), integrated to t = tf.
    2. Polish: direct Newton solve of the steady, wake-free equations (starting vortex at
       infinity) seeded by the ramp's last shape. Because the starting vortex's influence
       decays only like 1/t, the ramp alone would leave lifts ~1-3 % low; the polish
       converges to the steady state to the Newton tolerance (docs/method.md).
       For A = 0 with a bump, a second seed with a finite hump of the same sign is
       tried as well, and the nontrivial solution kept when it exists.
    The last row of the result is the polished steady state (when it converged).
    """
    num = (numerics or Numerics()).validate()
    kin = Ramp(A)
    ramp_num = num if num.fixed_step else replace(num, rtol=max(num.rtol, RAMP_RTOL),
                                                   atol=max(num.atol, 0.1 * RAMP_RTOL))
    m = num.m
    a = ch.nodes(m)
    Z0 = a.astype(np.complex128) + 1j * bump * (1.0 - a * a)
    sim = Simulation(R1, R3, T0, kin, ramp_num, Z0)
    meta = dict(kind="steady", R1=R1, R3=R3, T0=T0, A=A, bump=bump, **numerics_attrs(num))
    snaps = []
    frames, status, reason = runner.run(sim, tf, num.save_dt, progress=progress,
                                        label="steady", checkpoint=checkpoint,
                                        checkpoint_every=checkpoint_every, meta=meta,
                                        snapshots=snaps, wake_save_dt=wake_save_dt)
    Zr = sim.Z1.copy()
    lift_ramp = frames[-1]["lift"]
    converged = False
    shift = np.nan
    if status == "completed":
        zte = complex(-1.0 + 2.0 * np.exp(-1j * np.deg2rad(A)))
        seeds = [Zr]
        if A == 0 and bump != 0:
            # y -> -y maps steady states to steady states at A = 0: put the ramp's hump on
            # the bump's side, and add finite humps in case the ramp is still near flat
            side = np.sign(bump)
            if np.sign(Zr.imag[np.argmax(np.abs(Zr.imag))]) != side:
                seeds = [np.conj(Zr)]
            seeds += [a + 1j * side * h * (1.0 - a * a) for h in (0.6, 0.3)]
        best = None
        for seed in seeds:
            Zs, ok, _ = steady_solve(R3, T0, zte, seed, num)
            if not ok:
                continue
            if A == 0 and bump != 0 and _y_defl(Zs) > 1e-6:
                if np.sign(Zs.imag[np.argmax(np.abs(Zs.imag))]) != np.sign(bump):
                    continue
            # the largest deflection wins (at A = 0 the flat state and S-shaped states
            # are steady too)
            if best is None or _y_defl(Zs) > 1.001 * _y_defl(best) + 1e-9:
                best = Zs
        if best is not None:
            converged = True
            shift = float(np.max(np.abs(best - Zr)))
            polished = Simulation(R1, R3, T0, kin, num, best, t0=sim.t)
            f = polished.frame()
            f.update({k: frames[-1][k] for k in ("wall_time", "n_wake", "steps_per_save",
                                                 "h_min", "h_max")})
            frames[-1] = f
        else:
            reason = "steady polish did not converge; last row is the ramp state"
    series = _series(frames)
    attrs = dict(kind="steady", status=status,
                 t_reached=float(frames[-1]["t"]), R1=float(R1), R3=float(R3), T0=float(T0),
                 A=float(A), eta=kin.eta, t_f=float(tf), bump=float(bump),
                 steady_converged=int(converged), ramp_lift_end=float(lift_ramp),
                 ramp_rtol=float(ramp_num.rtol),
                 polish_shift=shift, wake_dipole_lost=sim.dipole_lost,
                 n_absorbed=sim.n_absorbed, gamma_absorbed=sim.gamma_absorbed,
                 t_bend=sim.t_bend,
                 wake_save_dt=float(wake_save_dt), **_failure(status, reason, series, a),
                 n_steps=sim.n_steps, n_jacobians=sim.n_jac, **_step_history(sim, frames),
                 n_newton=sim.n_iter, n_residuals=sim.n_resid)
    attrs.update(numerics_attrs(num))
    wake = dict(x=sim.zw[:sim.nw].real.copy(), y=sim.zw[:sim.nw].imag.copy(),
                gamma=sim.gw[:sim.nw].copy())
    return Result(attrs=attrs, alpha=a, series=series, wake=wake,
                  wake_snapshots=pack_snapshots(snaps))


#: Wagner's function Phi(t) (t in half-chords), from Theodorsen's function: the lift of a
#: flat plate started impulsively from rest, over its steady value 2 pi sin A.
WAGNER_PHI = {1.0: 0.6006, 2.0: 0.6693, 5.0: 0.7882, 10.0: 0.8750, 20.0: 0.9366}


def simulate_impulsive_plate(A=2.0, t_end=20.0, numerics=None):
    """Wagner's problem: a rigid flat plate at angle of attack A (degrees), at rest in the
    stream from t = 0 (its shape prescribed, the membrane equations unused).

    Returns (t, phi, sim, status): phi = lift / (2 pi sin A) at the saved times, to compare
    with WAGNER_PHI (docs/validation.md), and the Simulation it ran.
    """
    num = (numerics or Numerics()).validate()
    Ar = np.deg2rad(A)
    Zp = -1.0 + (ch.nodes(num.m) + 1.0) * np.exp(-1j * Ar)
    sim = PrescribedShape(lambda t: Zp, num)
    frames, status, _ = runner.run(sim, t_end, num.save_dt, progress=False)
    S = stack(frames)
    return S["t"], S["lift"] / (2 * np.pi * np.sin(Ar)), sim, status


def initial_state(steady):
    """Shape of the last row of a steady result (the tack's initial condition)."""
    return steady.series["x"][-1] + 1j * steady.series["y"][-1]


def simulate_tack(steady, R1, tack_time, xi=0.0, sigma=0.0, chord=2.0, t_i=DEFAULTS.t_i,
                  tf=DEFAULTS.tack_t_f, numerics=None, progress=True, initial_path="",
                  checkpoint=None, checkpoint_every=DEFAULTS.checkpoint_every,
                  wake_save_dt=DEFAULTS.wake_save_dt):
    """Tacking run from a steady result (paper secs. 4-7).

    The membrane starts at rest in the steady shape with the steady bound circulation
    Gamma_b; the steady run's wake is not carried over: Kelvin's theorem is kept by one
    starting vortex of circulation -Gamma_b placed 10^4 half-chords downstream, the
    far-field image of a steady state reached from rest (its induced velocity on the
    membrane is ~2e-5). Theta(t) follows appendix A (and eqs. (17)-(20), eq:slackChord, when chord < 2).
    """
    num = (numerics or Numerics()).validate()
    A = float(steady.attrs["A"])
    R3 = float(steady.attrs["R3"])
    T0 = float(steady.attrs["T0"])
    kin = Tack(A, tack_time, xi=xi, sigma=sigma, t_i=t_i, chord=chord)
    Z0 = initial_state(steady)
    if Z0.size != num.m:
        Z0 = _resample(Z0, num.m)
    sim = Simulation(R1, R3, T0, kin, num, Z0)
    sim.add_starting_vortex(1.0 + STARTING_VORTEX_DISTANCE)
    meta = dict(kind="tack", R1=R1, R3=R3, T0=T0, A=A, tack_time=tack_time, xi=xi,
                sigma=sigma, chord=chord, t_i=t_i, Z0=[Z0.real.tolist(), Z0.imag.tolist()],
                **numerics_attrs(num))
    snaps = []
    frames, status, reason = runner.run(sim, tf, num.save_dt, progress=progress,
                                        label="tack", checkpoint=checkpoint,
                                        checkpoint_every=checkpoint_every, meta=meta,
                                        snapshots=snaps, wake_save_dt=wake_save_dt)
    series = _series(frames)
    attrs = dict(kind="tack", status=status,
                 t_reached=float(frames[-1]["t"]), R1=float(R1), R3=R3, T0=T0, A=A,
                 tack_time=float(tack_time), xi=float(xi), sigma=float(sigma),
                 chord=float(chord), t_i=float(t_i), t_f=float(tf), initial=str(initial_path),
                 n_steps=sim.n_steps, n_jacobians=sim.n_jac, **_step_history(sim, frames),
                 n_newton=sim.n_iter, n_residuals=sim.n_resid,
                 wake_dipole_lost=sim.dipole_lost, n_absorbed=sim.n_absorbed,
                 gamma_absorbed=sim.gamma_absorbed, t_bend=sim.t_bend,
                 wake_save_dt=float(wake_save_dt),
                 **_failure(status, reason, series, sim.alpha))
    attrs.update({k: v for k, v in kin.attrs().items() if k not in attrs})
    attrs.update(numerics_attrs(num))
    wake = dict(x=sim.zw[:sim.nw].real.copy(), y=sim.zw[:sim.nw].imag.copy(),
                gamma=sim.gw[:sim.nw].copy())
    return Result(attrs=attrs, alpha=sim.alpha, series=series, wake=wake,
                  wake_snapshots=pack_snapshots(snaps))


def _resample(Z, m):
    """Spectral interpolation of a shape onto m Chebyshev-Lobatto nodes."""
    a = ch.nodes(m)
    E = ch.interp_matrix(Z.size, a)
    return E @ Z.real + 1j * (E @ Z.imag)


def flow_on_shape(Z, numerics=None):
    """Steady, wake-free flow past a prescribed shape at rest (nodes Z on the Lobatto grid).

    Returns a dict with lift, drag, lift_noLES, drag_noLES, gamma_bound, q and p.
    Used for the flat-plate and circular-arc validations (docs/validation.md).
    """
    Z = np.asarray(Z, dtype=np.complex128)
    m = Z.size
    num = numerics or Numerics(m=m)
    ops = operators(m)
    work = make_work(m)
    u = np.concatenate([Z[1:-1].real, Z[1:-1].imag])
    F = np.empty(u.size)
    wake = no_free_sheet(num.delta ** 2)
    evaluate(u, Z[-1], ops, rest_history(Z), wake, Phys(0.0, 0.0, 0.0), False, work, F)
    Ft, F0 = forces(work.ps, work.nhat, work.shat, work.sa, ops.wcheb, work.q)
    return dict(lift=Ft.imag, drag=Ft.real, lift_noLES=F0.imag, drag_noLES=F0.real,
                gamma_bound=float(ops.wcheb @ work.q), q=work.q.copy(), p=work.p.copy())


# ---- the checked path: run spec -> result ----------------------------------------------

#: The parameters of each kind of run and their defaults (None: required).
RUN_PARAMETERS = {
    "steady": dict(R3=None, T0=None, A=None, R1=DEFAULTS.steady_R1, tf=DEFAULTS.steady_t_f,
                   bump=0.0),
    "tack": dict(initial=None, R1=None, tack_time=None, xi=0.0, sigma=0.0, chord=2.0,
                 t_i=DEFAULTS.t_i, tf=DEFAULTS.tack_t_f),
}


@dataclass
class RunSpec:
    """A checked run (`prepare`): its kind, parameters and numerics, and for a tack the
    steady result it starts from."""
    kind: str
    params: dict
    numerics: Numerics
    steady: object = field(default=None, repr=False)

    def named(self):
        """The parameters a result path names (solver.runname), the steady ones of a tack
        from its initial shape."""
        p = {k: v for k, v in self.params.items() if k not in ("tf", "bump", "initial")}
        if self.kind == "tack":
            a = self.steady.attrs
            p.update(R3=a["R3"], T0=a["T0"], A=a["A"])
        return p | {"t_f": self.params["tf"]}


def prepare(kind, numerics=None, **params):
    """Check a run against the domain of its parameters and its numerics; returns a RunSpec
    or raises InputError (naming the parameters as {key}, `solver.ranges.InputError`)."""
    if kind not in RUN_PARAMETERS:
        raise InputError(f"a run is 'steady' or 'tack', got {kind!r}")
    known = RUN_PARAMETERS[kind]
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise InputError(f"unknown parameters of a {kind} run: {', '.join(unknown)}")
    full = {k: params.get(k, v) for k, v in known.items()}
    missing = [k for k, v in full.items() if v is None]
    if missing:
        raise InputError(f"missing parameters of a {kind} run: {', '.join(missing)}")
    for k, v in full.items():
        key = "t_f" if k == "tf" else k
        if key in PARAMETERS:
            try:
                PARAMETERS[key].check("{" + key + "}", v)
            except ValueError as exc:
                raise InputError(str(exc)) from None
    num = numerics or Numerics()
    try:
        num.validate()
    except ValueError as exc:
        raise InputError(named(str(exc))) from None
    steady = None
    if kind == "tack":
        steady = check_initial(full["initial"])
        check_model(full["initial"], steady.attrs, num)
        check_tack(steady.attrs["A"], full, num)
    check_steps(full["tf"], num)
    return RunSpec(kind, full, num, steady)


def run(spec, progress=True, checkpoint=None, checkpoint_every=DEFAULTS.checkpoint_every,
        wake_save_dt=DEFAULTS.wake_save_dt):
    """The result (`solver.io.Result`) of a prepared run, checkpointed at `checkpoint`."""
    p, restart = spec.params, dict(progress=progress, checkpoint=checkpoint,
                                   checkpoint_every=checkpoint_every, wake_save_dt=wake_save_dt)
    if spec.kind == "steady":
        return simulate_steady(p["R3"], p["T0"], p["A"], R1=p["R1"], tf=p["tf"],
                               numerics=spec.numerics, bump=p["bump"], **restart)
    return simulate_tack(spec.steady, p["R1"], p["tack_time"], xi=p["xi"], sigma=p["sigma"],
                         chord=p["chord"], t_i=p["t_i"], tf=p["tf"], numerics=spec.numerics,
                         initial_path=p["initial"], **restart)


def check_steps(tf, num, t0=0.0):
    """The run's steps and saved frames: at least one step, at most the limits of
    `solver.ranges.run_size_problem` (checked before the run, so memory is never exhausted)."""
    if num.fixed_step and (tf - t0) / num.dt < 1 - 1e-9:
        raise InputError(f"{{t_f}} ({tf:g}) must be at least one time step {{dt}} "
                         f"({num.dt:g}) after t = {t0:g}")
    if num.fixed_step:
        why = run_size_problem(tf - t0, num.save_dt, num.m, num.dt)
    else:
        why = run_size_problem(tf - t0, num.save_dt, num.m, num.dt_max, num.dt_min)
    if why is not None:
        raise InputError(named(why))


def check_tack(A, p, num):
    """A tack's motion: at least one step long, a usable Theta(t) profile (the kinematics
    probe, `kinematics.tack_problem`), ending after it starts."""
    from .kinematics import tack_problem

    if num.fixed_step and p["tack_time"] < num.dt:
        raise InputError(f"{{tack_time}} ({p['tack_time']:g}) must be at least one time "
                         f"step {{dt}} ({num.dt:g})")
    why = tack_problem(A, p["tack_time"], xi=p["xi"], sigma=p["sigma"], t_i=p["t_i"],
                       chord=p["chord"], t_f=p["tf"])
    if why is not None:
        raise InputError(f"{{xi}}/{{sigma}}/{{tack_time}}: no Theta(t) profile for xi = "
                         f"{p['xi']:g}, sigma = {p['sigma']:g}, tack time = "
                         f"{p['tack_time']:g} ({why})")
    if p["tf"] <= p["t_i"]:
        raise InputError(f"{{t_f}} ({p['tf']:g}) must be larger than {{t_i}} ({p['t_i']:g})")


def check_model(path, attrs, num):
    """A tack starts from a steady shape of its own membrane model and node count: the model
    (`Numerics.model`: R2, the latch, wrinkling) and m of the steady file are the tack's."""
    from .runname import implied

    have = {k: attrs.get(k, implied().get(k)) for k in ("R2", "bend_latch", "wrinkling")}
    theirs = model_text(have["R2"], bool(have["bend_latch"]), bool(have["wrinkling"]))
    if theirs != num.model:
        raise InputError(f"{{initial}}: {path} was computed with {theirs}, this tack has "
                         f"{num.model}: compute its steady shape with the same {{R2}}, "
                         "{bend_latch} and {wrinkling}")
    m = attrs.get("m")
    if m is not None and int(m) != num.m:
        raise InputError(f"{{initial}}: {path} has m = {int(m)} nodes, this tack {{m}} = "
                         f"{num.m}: compute its steady shape with the same {{m}}")


def check_initial(path):
    """The initial file of a tack: a readable, completed steady result with a usable last
    shape."""
    from . import io
    from .runname import mismatch

    try:
        steady = io.load(path)
    except io.ResultFileError as exc:
        raise InputError(f"{{initial}}: {exc}") from None
    a = steady.attrs
    if a.get("kind") != "steady":
        raise InputError(f"{{initial}}: {path} is not a steady result (kind = {a.get('kind')!r})")
    if a.get("status") != "completed":
        raise InputError(f"{{initial}}: {path} is a steady run that did not complete "
                         f"(status {a.get('status')!r}: {a.get('status_reason', '')})")
    wrong = mismatch(path, a, "steady")
    if wrong is not None:
        raise InputError(f"{{initial}}: {path} is not the run its path names ({wrong})")
    for name in ("R3", "T0", "A"):
        v = a.get(name)
        if not PARAMETERS[name].contains(v):
            raise InputError(f"{{initial}}: {path} has an invalid attribute {name} = {v!r} "
                             f"({name} must be {PARAMETERS[name].problem(v).split(', got')[0]})")
    for name in ("x", "y"):
        arr = steady.series.get(name)
        if arr is None or np.ndim(arr) != 2 or np.shape(arr)[0] < 1:
            raise InputError(f"{{initial}}: {path} has no steady shape (dataset {name})")
        if not np.all(np.isfinite(arr[-1])):
            raise InputError(f"{{initial}}: {path} has a non-finite steady shape (dataset {name})")
    return steady
