"""Dense output (`Numerics.dense`): the interpolants, frames at save times against the scheme's
own landing steps and against a landing run, steps longer than save_dt, and restart."""
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from solver import checkpoint as ckpt
from solver.api import simulate_steady, simulate_tack
from solver.kinematics import Tack
from solver.numerics import Numerics, fmt
from solver.runner import run, stack
from solver.runname import numerics_tag
from solver.scheme import hermite, lagrange_weights
from solver.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
COARSE = dict(m=13)
TACK = dict(R1=1.0, tack_time=2.0, xi=0.1)
#: Dense output off: the steps land on every save time (dt_max = save_dt).
LANDING = dict(dense=False, dt_max=Numerics().save_dt)


def _benchmark(name):
    sys.path.insert(0, str(ROOT / "benchmarks"))
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_hermite_is_exact_for_a_cubic_motion(rng):
    c = rng.normal(size=(4, 5)) + 1j * rng.normal(size=(4, 5))

    def z(t):
        return c[0] + c[1] * t + c[2] * t ** 2 + c[3] * t ** 3

    def zt(t):
        return c[1] + 2 * c[2] * t + 3 * c[3] * t ** 2

    t0, h = 0.7, 0.35
    for s in (0.0, 0.1, 0.5, 0.83, 1.0):
        got = hermite(z(t0), zt(t0), z(t0 + h), zt(t0 + h), h, s)
        assert np.allclose(got, z(t0 + s * h), rtol=0, atol=1e-13), s
    # and only to cubics: a quartic term is not reproduced
    q = lambda t: z(t) + t ** 4                                  # noqa: E731
    qt = lambda t: zt(t) + 4 * t ** 3                            # noqa: E731
    mid = hermite(q(t0), qt(t0), q(t0 + h), qt(t0 + h), h, 0.5)
    assert np.all(np.abs(mid - q(t0 + 0.5 * h)) > 1e-4)


def test_lagrange_weights_reproduce_a_quadratic():
    ts, T = [0.0, 0.3, 0.7], 0.55
    w = lagrange_weights(ts, T)
    f = lambda t: 2.0 - t + 3.0 * t * t                          # noqa: E731
    assert sum(wi * f(ti) for wi, ti in zip(w, ts)) == pytest.approx(f(T), abs=1e-14)
    assert lagrange_weights(ts[1:], T) == pytest.approx([0.375, 0.625])


def test_the_run_folder_names_dense_only_when_on():
    steady, tack = dict(tf=None, bump=0.001), dict(t_i=5.0, t_f=500.0)
    on = numerics_tag({}, steady, tack)                  # the default
    off = numerics_tag({"dense": False}, steady, tack)
    assert "dense" not in off
    dtmax = f"_dtmax{fmt(Numerics().dt_max)}_"
    assert on == off.replace(dtmax, dtmax + "dense_")
    assert "dense" not in numerics_tag({"fixed_step": True}, steady, tack)


@pytest.fixture(scope="module")
def steady():
    return simulate_steady(10.0, 1.0, 5.0, tf=5.0, progress=False,
                           numerics=Numerics(**COARSE, fixed_step=True, dt=0.05))


def test_frames_match_the_schemes_own_landing_steps(steady):
    """Each interpolated frame against the step the scheme would have taken to its time from
    the same state: zeta within a quarter of the local error tolerance, in the error test's
    norm (measured 0.07; interpolating zeta linearly gives 0.54); the lift
    within 1 % of its largest magnitude, the order of the ripple that the discrete shedding
    gives the lift from step to step (in the comparison's own short steps too); the run is
    the same with and without the comparison."""
    bench = _benchmark("dense_output")
    num = Numerics(**COARSE, dense=True, dt_max=0.5)
    with bench.landing_references(num.save_dt) as refs:
        r = simulate_tack(steady, tf=8.0, numerics=num, progress=False, **TACK)
    plain = simulate_tack(steady, tf=8.0, numerics=num, progress=False, **TACK)
    assert np.array_equal(r.series["y"], plain.series["y"])
    ez, el, n = bench.interpolation_errors(r, refs, num)
    assert n > 40
    assert ez <= 0.25 and el < 1e-2, (ez, el)


def test_dense_frames_agree_with_a_landing_run(steady):
    """Dense frames at the save times differ from a landing run's by no more than that run
    differs from one at a tolerance ten times tighter (its own time-stepping error)."""
    runs = [simulate_tack(steady, tf=8.0, numerics=Numerics(**COARSE, **kw), progress=False,
                          **TACK)
            for kw in ({}, LANDING, dict(LANDING, rtol=Numerics().rtol / 10,
                                         atol=Numerics().atol / 10))]
    dense, land, fine = (r.series for r in runs)
    assert np.array_equal(dense["t"], land["t"])
    for k in ("x", "y", "lift"):
        d = np.max(np.abs(dense[k] - land[k]))
        e = np.max(np.abs(land[k] - fine[k]))
        assert d <= 3 * e, (k, d, e)


def test_dense_steps_exceed_the_save_interval_and_land_where_they_must(steady):
    """With dt_max = 1 the calm stretch takes steps longer than save_dt, within the free
    sheet's bound (`Simulation.sheet_step`); frames stay on the save grid, the steps land on
    the kinematics' breakpoints and on the free-sheet snapshot times."""
    num = Numerics(**COARSE, dense=True, dt_max=1.0)
    Z0 = steady.series["x"][-1] + 1j * steady.series["y"][-1]
    sim = Simulation(1.0, 10.0, 1.0, Tack(5.0, 2.0, xi=0.0, t_i=1.0), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    taken, bound, times = [], [], []
    real = Simulation.commit

    def spy(self, att, t=None):
        taken.append(att.h)
        bound.append(self.sheet_step())
        real(self, att, t)
        times.append(self.t)

    snaps = []
    Simulation.commit = spy
    try:
        frames, status, _ = run(sim, 12.0, num.save_dt, progress=False, snapshots=snaps,
                                wake_save_dt=5.0)
    finally:
        Simulation.commit = real
    assert status == "completed"
    S = stack(frames)
    assert np.allclose(S["t"], 0.1 * np.arange(S["t"].size), rtol=0, atol=1e-12)
    h = np.array(taken)
    assert h.max() > 1.5 * num.save_dt
    assert np.all(h <= np.maximum(np.array(bound), num.dt_min) * (1 + 1e-9))
    for must in sim.breakpoints() + [5.0, 10.0, 12.0]:
        assert must in times, must
    assert [s["t"] for s in snaps] == [0.0, 5.0, 10.0, 12.0]
    assert np.sum(S["steps_per_save"]) == len(taken)
    assert np.all(S["steps_per_save"][1:] >= 0) and np.any(S["steps_per_save"] == 0)


def test_dense_resume_from_a_checkpoint_is_bitwise(steady, tmp_path):
    """A dense run stopped after a checkpoint between save times and resumed from it ends
    with the same frames and free-sheet snapshots as one run through."""
    num = Numerics(**COARSE, dense=True, dt_max=0.5)
    Z0 = steady.series["x"][-1] + 1j * steady.series["y"][-1]

    def fresh():
        sim = Simulation(1.0, 10.0, 1.0, Tack(5.0, 2.0, xi=0.1, t_i=0.5), num, Z0)
        sim.add_starting_vortex(1.0 + 1e4)
        return sim

    def go(sim, path):
        snaps = []
        frames, status, _ = run(sim, 8.0, num.save_dt, progress=False, checkpoint=path,
                                checkpoint_every=0.0, meta={"x": 1}, snapshots=snaps,
                                wake_save_dt=1.0)
        assert status == "completed"
        return frames, snaps

    ref, ref_snaps = go(fresh(), None)
    path = tmp_path / "run.ckpt.npz"
    real, saved = ckpt.save, []

    def stop_after(*args, **kw):
        real(*args, **kw)
        t = args[1].t
        saved.append((args[3], t))
        if len(saved) >= 30 and abs(t / num.save_dt - round(t / num.save_dt)) > 1e-6:
            raise KeyboardInterrupt     # the first checkpoint between save times after 30
    ckpt.save = stop_after
    try:
        with pytest.raises(KeyboardInterrupt):
            go(fresh(), path)
    finally:
        ckpt.save = real
    position, t = saved[-1]
    assert position["steps"] and position["grid"] is not None
    assert abs(t / num.save_dt - round(t / num.save_dt)) > 1e-6     # between save times
    frames, snaps = go(fresh(), path)
    assert len(frames) == len(ref)
    A, B = stack(ref), stack(frames)
    for k in A:
        if k != "wall_time":
            assert np.array_equal(A[k], B[k], equal_nan=True), k
    assert len(snaps) == len(ref_snaps)
    for a, b in zip(ref_snaps, snaps):
        for k in a:
            assert np.array_equal(a[k], b[k]), k
