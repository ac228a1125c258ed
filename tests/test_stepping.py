"""The step: a pure attempt, one decision (solver.stepsize.Stepper), fixed steps as the
stepper with the constant proposal dt."""
import numpy as np
import pytest

from solver.api import simulate_steady
from solver.kinematics import Tack
from solver.numerics import Numerics
from solver.runner import run
from solver.simulation import Simulation, SolveStatus
from solver.stepsize import AdaptiveSteps, FixedSteps, Stepper, advance

NUM = Numerics(m=13, dt=0.05, save_dt=0.1, fixed_step=True)


@pytest.fixture(scope="module")
def steady_shape():
    res = simulate_steady(10.0, 0.1, 5.0, tf=8.0, numerics=NUM, progress=False)
    return res.series["x"][-1] + 1j * res.series["y"][-1]


def _sim(Z0, num, R1=1.0, tack_time=2.0):
    sim = Simulation(R1, 10.0, 0.1, Tack(5.0, tack_time, t_i=0.5), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    return sim


def _everything(sim):
    """Every attribute of the simulation that is not scratch, as plain copies."""
    out = {}
    for k in sim.STATE_ARRAYS + sim.STATE_SCALARS:
        v = getattr(sim, k)
        out[k] = np.array(v, copy=True) if isinstance(v, np.ndarray) else v
    return out


def _same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray):
            assert a[k].dtype == b[k].dtype and a[k].tobytes() == b[k].tobytes(), k
        else:
            assert a[k] == b[k] or (a[k] != a[k] and b[k] != b[k]), k


@pytest.mark.parametrize("absorb", [0.0, 0.5])
def test_an_attempt_changes_nothing(steady_shape, absorb):
    """A rejected attempt (error far above tolerance), a failed one and a solved one leave
    the state as it was, bitwise; only reject / commit change it. With absorption, an
    element planted against the membrane is absorbed by the attempt and still there after."""
    num = Numerics(m=13, dt=0.05, save_dt=0.1, absorb=absorb)
    sim = _sim(steady_shape, num)
    for _ in range(20):
        advance(sim, 0.05)
    if absorb:
        j = 6
        d = abs(sim.Z1[j + 1] - sim.Z1[j])
        n = sim.nw
        sim.zw[n] = sim.Z1[j] + 0.05 * d * 1j
        sim.gw[n], sim.r0w[n], sim.tw[n] = 0.3, 0.001, sim.t
        sim.nw += 1
    before = _everything(sim)
    big = sim.attempt(1.0, estimate=True)
    assert big.solved and big.err > 1.0 or not big.solved
    _same(before, _everything(sim))
    ok = sim.attempt(1e-3, estimate=True)
    assert ok.solved and ok.err is not None
    if absorb:
        assert ok.absorbed is not None and ok.absorbed.size >= 1
    _same(before, _everything(sim))
    with pytest.raises(ValueError):
        sim.commit(big)                # only the latest attempt
    sim.reject(ok)
    after = _everything(sim)
    assert after["n_rejected"] == before["n_rejected"] + 1
    for k in ("Z1", "Z2", "V1", "V2", "Gam1", "q", "zw", "gw", "t", "h_prev", "nw", "n_steps"):
        _same({k: before[k]}, {k: after[k]})
    sim.commit(sim.attempt(1e-3))
    assert sim.n_steps == before["n_steps"] + 1 and sim.t > before["t"]


def test_a_failed_attempt_changes_nothing(steady_shape):
    sim = _sim(steady_shape, NUM)
    for _ in range(5):
        advance(sim, NUM.dt)
    sim.Z1 = sim.Z1.copy()
    sim.Z1[4] = np.nan               # a non-finite state: the solve fails
    sim.have_jac = False
    before = _everything(sim)
    att = sim.attempt(NUM.dt)
    assert not att.solved and att.status in (SolveStatus.SINGULAR, SolveStatus.NOT_CONVERGED,
                                             SolveStatus.RUNAWAY)
    assert att.message.startswith(att.status.text) and "at t = " in att.message
    _same(before, _everything(sim))
    with pytest.raises(ValueError):
        sim.commit(att)


def _halving(sim, H, depth, max_halvings, log):
    """Fixed step H as two halves on a failed solve, recursively (the reference)."""
    att = sim.attempt(H)
    log.append(H)
    if att.solved:
        sim.commit(att)
        return True
    sim.reject(att)
    if depth >= max_halvings:
        return False
    return (_halving(sim, 0.5 * H, depth + 1, max_halvings, log)
            and _halving(sim, 0.5 * H, depth + 1, max_halvings, log))


def _failing_at(every, below):
    """Simulation.attempt whose solve fails for steps longer than `below` on every
    `every`-th step: a fixed-step run must then halve."""
    real = Simulation.attempt

    def attempt(self, h, estimate=False):
        att = real(self, h, estimate)
        if self.n_steps % every == every // 2 and h > below:
            att.status = SolveStatus.NOT_CONVERGED
        return att
    return attempt


def test_fixed_steps_are_the_stepper_with_a_constant_proposal(steady_shape, monkeypatch):
    """The run loop's fixed steps equal recursive halving of the constant proposal dt,
    attempt by attempt and bitwise, also where the solve fails and the step is halved twice;
    every step the run records is dt."""
    dt = NUM.dt
    monkeypatch.setattr(Simulation, "attempt", _failing_at(10, dt / 3))
    log_run, log_ref = [], []
    real = Simulation.attempt

    def logged(self, h, estimate=False):
        log_run.append(h)
        return real(self, h, estimate)

    a = _sim(steady_shape, NUM)
    monkeypatch.setattr(Simulation, "attempt", logged)
    frames, status, _ = run(a, 3.0, NUM.save_dt, progress=False)
    monkeypatch.setattr(Simulation, "attempt", real)
    assert status == "completed"
    b = _sim(steady_shape, NUM)
    n_total = int(round(3.0 / dt))
    b.set_grid(0.0, dt, n_total)
    for n in range(1, n_total + 1):
        assert _halving(b, dt, 0, NUM.max_halvings, log_ref)
        b.t = n * dt
    assert log_run == log_ref and dt / 4 in log_run and dt / 2 in log_run
    _same(_everything(a), _everything(b))
    steps = [f for f in frames[1:]]
    assert all(f["h_min"] == dt and f["h_max"] == dt for f in steps)
    assert sum(f["steps_per_save"] for f in steps) == n_total
    assert FixedSteps(dt, 3).plan(a, 1.0).size == dt


def test_a_fixed_step_that_cannot_be_halved_further_ends_the_run(steady_shape, monkeypatch):
    """Failing at every size: dt, dt/2, ..., dt/2^max_halvings are tried, then the stepper
    gives up with the deepest attempt's message and the state of before."""
    dt = NUM.dt
    monkeypatch.setattr(Simulation, "attempt", _failing_at(1, 0.0))
    sim = _sim(steady_shape, NUM)
    before = _everything(sim)
    h, why = Stepper(sim, FixedSteps(dt, 2)).step(dt)
    assert h is None and why.startswith("Newton did not converge") and f"h = {dt / 4:.3g}" in why
    after = _everything(sim)
    for k in ("Z1", "zw", "gw", "t", "nw", "n_steps"):
        _same({k: before[k]}, {k: after[k]})


def test_the_adaptive_stepper_gives_up_only_at_dt_min(steady_shape, monkeypatch):
    """A failed solve shrinks the step by SHRINK_MIN until it is at dt_min, like an error
    rejection, and only then ends the run."""
    num = Numerics(m=13, dt=0.05, save_dt=0.1, dt_min=1e-3)
    monkeypatch.setattr(Simulation, "attempt", _failing_at(1, 0.0))
    tried = []
    real = Simulation.attempt
    monkeypatch.setattr(Simulation, "attempt",
                        lambda self, h, estimate=False: tried.append(h) or real(self, h, estimate))
    sim = _sim(steady_shape, num)
    h, why = Stepper(sim, AdaptiveSteps(num.dt, num.dt_min, num.dt_max)).step(0.1)
    assert h is None and "cannot go below dt_min" in why
    assert tried[-1] <= num.dt_min and all(b < a for a, b in zip(tried, tried[1:]))
    assert sim.t == 0.0 and sim.n_steps == 0
