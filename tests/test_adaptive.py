"""Adaptive time stepping: the variable-step formulas, the step-size controller, the save grid,
the dt_min failure."""
import numpy as np
import pytest

from solver import chebyshev as ch
from solver.api import simulate_steady, simulate_tack
from solver.numerics import Numerics
from solver.runner import run, stack
from solver.scheme import ab2_weights, bdf2_coefficients
from solver.simulation import Simulation
from solver.stepsize import GROW_MAX

LAM = -1.3


def _steps(H, T=2.0):
    """A smooth, strongly varying step sequence: h(t) = H (1 + 0.6 sin(3 t)), ending at T."""
    t, out = 0.0, []
    while t < T - 1e-12:
        h = min(H * (1.0 + 0.6 * np.sin(3.0 * t)), T - t)
        out.append(h)
        t += h
    return out


def _forcing(t):
    return np.cos(2.0 * t)


def _exact(t):
    # y' = LAM y + cos(2 t), y(0) = 1
    a = (LAM ** 2 + 4.0)
    part = (-LAM * np.cos(2.0 * t) + 2.0 * np.sin(2.0 * t)) / a
    return (1.0 + LAM / a) * np.exp(LAM * t) + part


def _bdf2_error(H):
    t, y, y_prev, h_prev = 0.0, 1.0, None, None
    for h in _steps(H):
        a0, a1, a2 = bdf2_coefficients(h, h_prev)
        rhs = _forcing(t + h) - a1 * y - (a2 * y_prev if h_prev is not None else 0.0)
        y, y_prev = rhs / (a0 - LAM), y
        t, h_prev = t + h, h
    return abs(y - _exact(t))


def _ab2_error(H):
    t, y, f_prev, h_prev = 0.0, 1.0, None, None
    for h in _steps(H):
        f = LAM * y + _forcing(t)
        c1, c2 = ab2_weights(h, h_prev)
        y = y + h * (c1 * f - c2 * (f if f_prev is None else f_prev))
        t, f_prev, h_prev = t + h, f, h
    return abs(y - _exact(t))


@pytest.mark.parametrize("error", [_bdf2_error, _ab2_error], ids=["BDF2", "AB2"])
def test_variable_step_formulas_are_second_order(error):
    """Halving a strongly varying step sequence divides the error by ~4."""
    e = [error(H) for H in (0.04, 0.02, 0.01, 0.005)]
    orders = np.log2(np.array(e[:-1]) / np.array(e[1:]))
    assert np.all(orders > 1.8) and np.all(orders < 2.3), orders


@pytest.fixture(scope="module")
def adaptive_tack():
    num = Numerics(m=17)
    st = simulate_steady(10.0, 0.1, 10.0, R1=1.0, tf=20.0, numerics=num, progress=False)
    return simulate_tack(st, R1=1.0, tack_time=10.0, tf=40.0, numerics=num, progress=False)


def test_saved_frames_lie_on_the_save_grid(adaptive_tack):
    t = adaptive_tack.series["t"]
    k = np.arange(t.size)
    assert np.array_equal(t[1:], 0.1 * k[1:])           # exactly t_start + k save_dt
    assert adaptive_tack.attrs["t_reached"] == 40.0


def test_step_grows_in_calm_flow_and_shrinks_in_the_tack(adaptive_tack):
    S, a = adaptive_tack.series, adaptive_tack.attrs
    t, n = S["t"], S["steps_per_save"]
    assert a["status"] == "completed"
    assert np.sum(n) == a["n_steps"]
    calm = (t > 2.0) & (t <= 5.0)             # at rest in the steady shape before the tack
    tack = (t > 5.0) & (t <= 15.0)
    assert a["h_max"] <= Numerics().dt_max * (1 + 1e-12)
    # NaN: a frame interpolated in the same step as the frame before it
    assert np.nanmin(S["h_min"][calm]) > 3 * np.nanmin(S["h_min"][tack])
    assert a["h_min"] == np.nanmin(S["h_min"])


def test_steps_change_by_at_most_the_growth_cap():
    """Every accepted step is at most GROW_MAX times the one before it (BDF2 zero-stability)."""
    num = Numerics(m=13, dt=0.001)
    taken = []
    real = Simulation.commit

    def spy(self, att, t=None):
        taken.append(att.h)
        return real(self, att, t)

    Simulation.commit = spy
    try:
        a = ch.nodes(num.m)
        from solver.kinematics import Ramp
        sim = Simulation(1.0, 10.0, 0.1, Ramp(5.0), num, a.astype(complex))
        run(sim, 10.0, num.save_dt, progress=False)
    finally:
        Simulation.commit = real
    h = np.array(taken)
    assert h.size > 50 and h.max() > 10 * h.min()     # the step did vary
    assert np.all(h[1:] <= GROW_MAX * h[:-1] * (1 + 1e-12))


def test_error_control_below_dt_min_is_a_recorded_failure():
    """A tolerance that needs steps below dt_min ends the run 'failed', keeping its frames."""
    num = Numerics(m=17, rtol=1e-9, atol=1e-10, dt_min=0.01, dt_max=0.1)
    a = ch.nodes(num.m)
    from solver.kinematics import Ramp
    sim = Simulation(0.1, 10.0, 0.1, Ramp(10.0), num, a.astype(complex))
    frames, status, reason = run(sim, 10.0, num.save_dt, progress=False)
    assert status == "failed"
    assert "dt_min" in reason and "t = " in reason
    assert 0.0 < stack(frames)["t"][-1] < 10.0


@pytest.mark.slow
def test_marginal_flip_time_does_not_depend_on_the_step():
    """The marginal snap-through (R3 = 10, T0 = 1, A = 10 deg, R1 = 1, tack_time = 10):
    with segment shedding and its fixed blob floor, the flip time (first downward zero of
    y_mid after t = 15) moves by 0.12 % from dt = 0.02 to 0.005 (with a floor of dt/2:
    0.33 %), and the adaptive default lands within 0.3 % of the dt = 0.005 run (against
    dt = 0.00125, 0.25 %: docs/convergence.md)."""
    from solver import diagnostics as dg

    steady = simulate_steady(10.0, 1.0, 10.0, progress=False)

    def flip_time(num):
        r = simulate_tack(steady, R1=1.0, tack_time=10.0, tf=40.0, numerics=num, progress=False)
        return dg.first_down_crossing(r.series["t"], dg.y_mid(r.series["y"]), after=15.0)

    coarse, fine = (flip_time(Numerics(fixed_step=True, dt=dt)) for dt in (0.02, 0.005))
    adaptive = flip_time(Numerics())
    assert abs(coarse / fine - 1) < 0.002, (coarse, fine)
    assert abs(adaptive / fine - 1) < 0.003, (adaptive, fine)
