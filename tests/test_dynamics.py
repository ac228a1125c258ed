"""Unsteady validation: Kelvin, Wagner, static divergence, approach to steady state."""
import numpy as np
import pytest

from solver import chebyshev as ch
from solver import diagnostics as dg
from solver.api import WAGNER_PHI, simulate_impulsive_plate, simulate_steady, simulate_tack
from solver.kinematics import Ramp
from solver.numerics import Numerics
from solver.runner import run, stack
from solver.simulation import Simulation
from solver.stepsize import advance
from solver.steady import steady_solve

WAGNER = WAGNER_PHI


def wagner_lift(numerics, A_deg=2.0, t_end=20.0):
    t, phi, sim, status = simulate_impulsive_plate(A_deg, t_end, numerics)
    assert status == "completed"
    return t, phi, sim


def test_wagner_impulsive_start_default_resolution():
    """The default numerics: lift within 1 % of Wagner's for t >= 2 (measured 0.88 % at
    t = 2, 0.43 % at t = 5; docs/convergence.md)."""
    num = Numerics(save_dt=0.1)
    t, phi, sim = wagner_lift(num)
    for tt, exact in WAGNER.items():
        err = abs(np.interp(tt, t, phi) / exact - 1)
        if tt >= 2:
            assert err < 0.01, (tt, err)
    # Kelvin: bound + free circulation = 0 to round-off
    assert abs(sim.gamma_bound + sim.wake_circulation) < 1e-12


def test_wagner_error_shrinks_with_time_step():
    """Fixed steps, point shedding: with delta0 = dt/2 the error at t = 5 falls as dt goes 0.02 -> 0.005 (below that it
    levels off at 0.2-0.35 %; docs/validation.md)."""
    errs = []
    for dt in (0.02, 0.01, 0.005):
        t, phi, _ = wagner_lift(Numerics(dt=dt, save_dt=0.1, fixed_step=True, shedding="point"),
                                t_end=5.0)
        errs.append(abs(np.interp(5.0, t, phi) / WAGNER[5.0] - 1))
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.6 * errs[0] and errs[0] < 0.01


@pytest.mark.slow
def test_non_flipping_tack_is_converged_in_fixed_dt():
    """docs/convergence.md: with fixed steps and point shedding, the group-B tack (R3 = 10, T0 = 0.1, A = 5 deg, R1 = 1,
    tack_time = 10) changes by < 0.5 % over its whole history when dt is halved from the
    default (measured 1.1e-3 in y_mid, 2.5e-3 in lift at t_f = 50), and by less than when
    dt is doubled from dt/2 to dt (the step refinement converges)."""
    base = Numerics()
    st = simulate_steady(10.0, 0.1, 5.0, numerics=base, progress=False)
    runs = {}
    for dt in (0.02, 0.01, 0.005):
        num = Numerics(dt=dt, fixed_step=True, shedding="point")
        r = simulate_tack(st, R1=1.0, tack_time=10.0, xi=0.0, tf=30.0, numerics=num,
                          progress=False)
        assert r.attrs["status"] == "completed"
        runs[dt] = r.series
    t = runs[0.01]["t"]

    def on_t(dt, key):
        f = dg.y_mid(runs[dt]["y"]) if key == "y_mid" else runs[dt][key]
        return np.interp(t, runs[dt]["t"], f)

    def diff(a, b, key):
        fb = on_t(b, key)
        return np.max(np.abs(on_t(a, key) - fb)) / np.max(np.abs(fb))

    for key in ("y_mid", "lift"):
        fine = diff(0.005, 0.01, key)
        assert fine < 5e-3, (key, fine)
        assert fine < diff(0.02, 0.01, key), key


def test_wagner_segment_shedding_is_independent_of_dt_and_converges_in_m():
    """Newest vorticity as a segment (docs/convergence.md): the error at t = 5 changes by
    0.03 % between dt = 0.02 and 0.005 (point shedding: 0.54 %) and falls with m
    (0.64 % at m = 33, 0.46-0.48 % at 49, 0.38 % at 65)."""
    errs = {}
    for m, dt in ((49, 0.02), (49, 0.005), (33, 0.01), (65, 0.01)):
        t, phi, sim = wagner_lift(Numerics(m=m, dt=dt, save_dt=0.1, shedding="segment",
                                                fixed_step=True), t_end=5.0)
        errs[m, dt] = np.interp(5.0, t, phi) / WAGNER[5.0] - 1
        assert abs(sim.gamma_bound + sim.wake_circulation) < 1e-12
        if m == 49:
            assert abs(np.interp(2.0, t, phi) / WAGNER[2.0] - 1) < 0.03
    assert abs(errs[49, 0.02] - errs[49, 0.005]) < 1e-3
    assert 0 < errs[65, 0.01] < errs[49, 0.005] < errs[33, 0.01] < 0.01


@pytest.fixture(scope="module")
def steady_small():
    num = Numerics(m=17, dt=0.02, save_dt=0.2)
    return simulate_steady(10.0, 1.0, 10.0, tf=20.0, numerics=num, progress=False)


def test_steady_polish_is_a_steady_state(steady_small):
    r = steady_small
    assert r.attrs["steady_converged"] == 1
    lift, drag = r.series["lift"][-1], r.series["drag"][-1]
    # d'Alembert and Kutta-Joukowski
    assert abs(drag) < 1e-4 * lift
    assert abs(lift + r.series["gamma_bound"][-1]) < 1e-4 * lift
    # uniform stretch (uniform tension) along the membrane
    Z = r.series["x"][-1] + 1j * r.series["y"][-1]
    sa = np.abs(ch.diff_matrix(17) @ Z)
    assert sa.max() - sa.min() < 1e-4 * sa.mean()
    # the ramp approaches the polished value from below (starting vortex still nearby)
    assert 0.85 * lift < r.attrs["ramp_lift_end"] < lift


@pytest.mark.parametrize("shedding", ["point", "segment"])
def test_kelvin_holds_at_every_step_of_a_tack(steady_small, shedding):
    from solver.kinematics import Tack
    num = Numerics(m=17, dt=0.02, save_dt=0.2, shedding=shedding)
    Z0 = steady_small.series["x"][-1] + 1j * steady_small.series["y"][-1]
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, xi=0.2, t_i=1.0), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    for _ in range(300):
        advance(sim, num.dt)
        assert abs(sim.gamma_bound + sim.wake_circulation) < 1e-12
    assert np.all(np.isfinite(sim.Z1))


def test_tack_run_flips_sign_of_trailing_edge_and_records(steady_small):
    num = Numerics(m=17, dt=0.02, save_dt=0.2)
    r = simulate_tack(steady_small, R1=1.0, tack_time=10.0, xi=0.0, tf=20.0, numerics=num,
                      progress=False)
    assert r.attrs["status"] == "completed"
    th = r.series["theta"]
    assert abs(th[0] + np.deg2rad(10)) < 1e-9 and abs(th[-1] - np.deg2rad(10)) < 1e-9
    assert r.series["x"].shape == (r.series["t"].size, 17)


@pytest.mark.parametrize("T0,grows", [(1.5, True), (2.0, False)])
def test_static_divergence_at_zero_angle(T0, grows):
    """Flat membrane at A = 0 is unstable below T0* = 1.7275 (linear theory; the paper: "about 1.7")."""
    m = 17
    a = ch.nodes(m)
    num = Numerics(m=m, dt=0.02, save_dt=1.0, fixed_step=True)
    sim = Simulation(0.1, 10.0, T0, Ramp(0.0), num, a + 1e-3j * (1 - a * a))
    frames, status, _ = run(sim, 100.0, 1.0, progress=False)
    ymax = np.abs(stack(frames)["y"]).max(axis=1)
    if grows:
        assert ymax[-1] > 0.1
        # fore-aft symmetric mode: the peak is at mid-chord (its side is set by the
        # impulsive-start transient, not by the sign of the tiny seed)
        y = np.abs(frames[-1]["y"])
        assert abs(ch.interp(y, [0.0])[0] - y.max()) < 0.02 * y.max()
    else:
        assert ymax[-1] < 1e-4


@pytest.mark.parametrize("T0,hump", [(1.70, True), (1.75, False)])
def test_divergence_threshold_by_direct_steady_solve(T0, hump):
    m = 33
    a = ch.nodes(m)
    num = Numerics(m=m)
    Z, ok, _ = steady_solve(10.0, T0, 1.0 + 0j, a + 0.2j * (1 - a * a), num)
    assert ok
    assert (np.abs(Z.imag).max() > 1e-3) == hump


@pytest.mark.slow
def test_steady_polish_converges_from_a_ramp_state_at_its_round_off_floor():
    """Fig. 4's (R3, T0, A) = (10, 0.01, 2 deg) at the default numerics: the ramp ends where
    the direct solve's residual is already at its round-off floor (~1e-10), so no damped
    step decreases it; that is convergence, and the polished shape is the steady one
    (y_defl as from the other seeds of the same ramp, docs/method.md)."""
    r = simulate_steady(10.0, 0.01, 2.0, progress=False)
    assert r.attrs["steady_converged"]
    zte = complex(-1.0 + 2.0 * np.exp(-1j * np.deg2rad(2.0)))
    S = r.series
    Z, ok, _ = steady_solve(10.0, 0.01, zte, S["x"][-10] + 1j * S["y"][-10], Numerics())
    assert ok
    assert np.max(np.abs(Z.imag - S["y"][-1])) < 1e-9


def test_divergence_amplitude_large_R3():
    """y_max ~ 1.26 sqrt((T0* - T0)/R3) for large R3 (weakly nonlinear theory near T0*)."""
    m = 33
    a = ch.nodes(m)
    R3, T0 = 1000.0, 1.6
    Z, ok, _ = steady_solve(R3, T0, 1.0 + 0j, a + 0.05j * (1 - a * a), Numerics(m=m))
    assert ok
    ymax = np.abs(Z.imag).max()
    assert abs(ymax / (1.26 * np.sqrt((1.7275 - T0) / R3)) - 1) < 0.05


@pytest.mark.slow
def test_long_steady_run_drag_decays():
    """R3 = 10, T0 = 1, A = 5 deg: |drag/lift| < 1e-2 by t = 200, uniform tension."""
    m = 33
    a = ch.nodes(m)
    num = Numerics(m=m, dt=0.02, save_dt=1.0)
    sim = Simulation(0.1, 10.0, 1.0, Ramp(5.0), num, a.astype(complex))
    frames, status, _ = run(sim, 200.0, 1.0, progress=False)
    assert status == "completed"
    f = frames[-1]
    assert abs(f["drag"] / f["lift"]) < 1e-2
    Z = f["x"] + 1j * f["y"]
    sa = np.abs(ch.diff_matrix(m) @ Z)
    assert (sa.max() - sa.min()) / sa.mean() < 1e-2


def test_singular_system_is_a_physics_failure_not_a_crash(steady_small):
    from solver.kinematics import Tack
    from solver.simulation import PhysicsFailure
    num = Numerics(m=17, dt=0.02, save_dt=0.2)
    Z0 = steady_small.series["x"][-1] + 1j * steady_small.series["y"][-1]
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    advance(sim, num.dt)
    t = sim.t
    sim.Z1[4] = np.nan
    sim.have_jac = False
    with pytest.raises(PhysicsFailure):
        advance(sim, num.dt)
    assert sim.t == t


def test_run_time_stays_on_the_grid(steady_small):
    num = Numerics(m=17, dt=0.02, save_dt=0.2)
    r = simulate_tack(steady_small, R1=1.0, tack_time=2.0, t_i=1.0, tf=7.0, numerics=num,
                      progress=False)
    assert r.attrs["t_reached"] == 7.0
    assert np.allclose(r.series["t"], 0.2 * np.arange(r.series["t"].size), atol=1e-12, rtol=0)


def test_zero_angle_steady_hump_is_on_the_bump_side():
    num = Numerics(m=17, dt=0.02, save_dt=0.5)
    for bump in (1e-3, -1e-3):
        r = simulate_steady(10.0, 0.1, 0.0, tf=10.0, numerics=num, bump=bump, progress=False)
        y = r.series["y"][-1]
        assert r.attrs["steady_converged"] == 1
        assert np.sign(y[np.argmax(np.abs(y))]) == np.sign(bump)
        assert np.abs(y).max() > 0.1
