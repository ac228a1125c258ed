"""The free sheet against the membrane: the proximity and fold records, the absorption of an
element that comes back against the membrane, and the failure classification."""
import math
from dataclasses import replace

import numpy as np
import pytest

from solver.api import simulate_steady
from solver import simulation
from solver.diagnostics import FOLD_TURN, failure_mechanism
from solver.kinematics import Tack
from solver.geometry import crosses_itself, self_gap
from solver.numerics import Numerics
from solver.simulation import PhysicsFailure, Simulation, SolveStatus
from solver.stepsize import FixedSteps, Stepper, advance

NUM = Numerics(m=17, dt=0.02, save_dt=0.2, fixed_step=True)


@pytest.fixture(scope="module")
def steady_shape():
    res = simulate_steady(10.0, 1.0, 10.0, tf=20.0, numerics=NUM, progress=False)
    return res.series["x"][-1] + 1j * res.series["y"][-1]


def _sim(Z0, num, t_i=100.0):
    """A membrane held at its steady angle (the tack starts after the test ends)."""
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, t_i=t_i), num, Z0)
    sim.add_starting_vortex(1.0 + 1e4)
    return sim


def _plant(sim, j, side, panels, G, t_shed=-1.0):
    """An element of circulation G beside the middle of panel j, `panels` panel lengths off
    it; the starting vortex takes -G, so that the total circulation stays zero."""
    a, b = sim.Z1[j], sim.Z1[j + 1]
    n = 1j * (b - a) / abs(b - a)
    k = sim.nw
    sim.zw[k] = 0.5 * (a + b) + side * panels * abs(b - a) * n
    sim.gw[k], sim.r0w[k], sim.tw[k] = G, 0.001, t_shed
    sim.gw[0] -= G
    sim.nw += 1
    return k


def test_proximity_record_names_the_planted_element(steady_shape):
    sim = _sim(steady_shape, NUM)
    assert math.isnan(sim.proximity()["prox_dist"])       # the sheet is far downstream
    j = 8
    k = _plant(sim, j, 1, 0.3, 0.2, t_shed=-3.5)
    rec = sim.proximity()
    panel = abs(sim.Z1[j + 1] - sim.Z1[j])
    assert abs(rec["prox_dist"] - 0.3 * panel) < 1e-12
    mid = 0.5 * (sim.alpha[j] + sim.alpha[j + 1])
    assert abs(rec["prox_alpha"] - mid) < 1e-9
    assert rec["prox_t_shed"] == -3.5
    # blob radius: the floor and the taper by the distance to the trailing edge
    d = abs(sim.zw[k] - sim.Z1[-1])
    ref = math.sqrt(1e-6 + 0.04 * (1 - math.exp(-(d / 2.0) ** 2)))
    assert abs(rec["prox_radius"] - ref) < 1e-12


def test_fold_record_of_a_kinked_polyline(steady_shape):
    sim = _sim(steady_shape, NUM)
    f = sim.fold()
    assert f["turn_max"] < 0.5 and f["tension_min"] > 0 and f["self_gap"] > 0.5
    sim.Z1[5] = sim.Z1[4] + 2.0 * (sim.Z1[4] - sim.Z1[5])   # node 5 folded back past node 4
    f = sim.fold()
    assert f["turn_max"] > FOLD_TURN and f["turn_alpha"] in (sim.alpha[4], sim.alpha[5])
    assert f["self_gap"] == 0.0 and -1.0 < f["self_gap_alpha"] < sim.alpha[5]


def _zigzag(d):
    """A hairpin: along the x axis from 0 to 3, back at height d from 3 to 0 (panels of
    length 1, the turn panel of length d)."""
    return np.array([0, 1, 2, 3, 3 + 1j * d, 2 + 1j * d, 1 + 1j * d, 0 + 1j * d])


@pytest.mark.parametrize("d", [0.05, 0.3, 0.9])
def test_self_gap_of_a_hairpin_is_its_width_over_the_turn_panel(d):
    """The two legs are d apart and their panels are of length 1; the turn panel is 1
    away from the leg panels it shares no node with, over its own length d."""
    gap, i, j = self_gap(_zigzag(d))
    assert abs(gap - d) < 1e-14 and j - i >= 2
    assert not crosses_itself(_zigzag(d))


def test_self_gap_is_zero_and_crosses_itself_when_panels_meet():
    Z = _zigzag(0.3)
    Z[-1] = 0.5 - 0.2j                 # the last panel passes through the first
    assert crosses_itself(Z) and self_gap(Z)[:2] == (0.0, 0)
    Z = np.linspace(-1, 1, 9) + 0j     # straight: nothing but adjacent panels meet
    assert not crosses_itself(Z) and self_gap(Z)[0] == pytest.approx(1.0)
    assert self_gap(Z[:3])[0] == np.inf and not crosses_itself(Z[:3])


def test_a_step_whose_membrane_crosses_itself_is_not_taken(steady_shape, monkeypatch):
    """A solved attempt whose membrane passes through itself is rejected like a failed
    solve, and a run that cannot step past it ends naming it."""
    sim = _sim(steady_shape, NUM)
    advance(sim, NUM.dt)
    monkeypatch.setattr(simulation, "crosses_itself", lambda Z: True)
    att = sim.attempt(NUM.dt)
    assert att.status == SolveStatus.CROSSED and not att.solved
    assert att.message.startswith("the membrane crosses itself at t = ")
    sim.reject(att)
    t = sim.t
    h, why = Stepper(sim, FixedSteps(NUM.dt, max_halvings=2)).step(t + NUM.dt)
    assert h is None and why.startswith("the membrane crosses itself") and sim.t == t


@pytest.mark.parametrize("G, side", [(0.5, 1), (-0.5, -1), (2.0, 1)])
def test_an_element_against_the_membrane_joins_the_bound_sheet(steady_shape, G, side):
    """Absorbed at the first step, its circulation taken up by the body and the newly shed
    vorticity: Kelvin to round-off at every step, and the run goes on."""
    num = replace(NUM, absorb=0.5)
    sim = _sim(steady_shape, num)
    _plant(sim, 13, side, 0.1, G)
    n0 = sim.nw
    for _ in range(100):
        advance(sim, num.dt)
        assert abs(sim.gamma_bound + sim.wake_circulation) < 1e-12
    assert sim.n_absorbed >= 1 and sim.gamma_absorbed >= abs(G) - 1e-15
    assert np.all(np.isfinite(sim.Z1))
    assert n0 > 0 and np.all(sim.gw[:sim.nw] != G)


def test_a_collision_that_stops_the_run_survives_with_absorption(steady_shape):
    """A strong element planted 0.02 panel lengths from the membrane near its trailing
    edge: without absorption the solve fails within 50 steps (the bound sheet cannot
    resolve it between the nodes); with absorption the run goes on, Kelvin to round-off."""
    sim = _sim(steady_shape, NUM)
    _plant(sim, 13, 1, 0.02, 4.0)
    with pytest.raises(PhysicsFailure):
        for _ in range(50):
            advance(sim, NUM.dt)
    num = replace(NUM, absorb=0.5)
    sim = _sim(steady_shape, num)
    _plant(sim, 13, 1, 0.02, 4.0)
    for _ in range(100):
        advance(sim, num.dt)
        assert abs(sim.gamma_bound + sim.wake_circulation) < 1e-12
    assert sim.n_absorbed >= 1 and np.all(np.isfinite(sim.Z1))


def test_absorption_changes_nothing_where_nothing_comes_close(steady_shape):
    """A tack whose free sheet stays clear of the membrane is bitwise the same with and
    without the absorption rule."""
    runs = []
    for absorb in (0.0, 0.5):
        sim = _sim(steady_shape, replace(NUM, absorb=absorb), t_i=0.5)
        for _ in range(150):
            advance(sim, NUM.dt)
        assert sim.n_absorbed == 0
        runs.append((sim.Z1.copy(), sim.q.copy(), sim.zw[:sim.nw].copy(), sim.gw[:sim.nw].copy()))
    for a, b in zip(*runs):
        assert np.array_equal(a, b)


def _series(turn, prox, t=None, alpha=None):
    m = 9
    alpha = np.linspace(-1, 1, m) if alpha is None else alpha
    n = len(turn)
    t = np.arange(n, dtype=float) if t is None else t
    x = np.tile(alpha, (n, 1))
    return dict(t=t, turn_max=np.asarray(turn, float), turn_alpha=np.full(n, -0.99),
                prox_dist=np.asarray(prox, float), prox_alpha=np.zeros(n), x=x,
                y=np.zeros_like(x)), alpha


def test_failure_mechanism_takes_the_first_event():
    S, a = _series([0.1, 0.2, 2.0, 3.0], [np.nan, np.nan, np.nan, 1e-4])
    assert failure_mechanism(S, a, window=10) == ("fold, leading edge", 2.0)
    S, a = _series([0.1, 0.2, 2.0, 3.0], [np.nan, 1e-3, np.nan, 1e-4])
    assert failure_mechanism(S, a, window=10) == ("sheet contact", 1.0)
    S, a = _series([0.1, 0.2], [np.nan, 0.2])          # farther than half a panel (0.25)
    assert failure_mechanism(S, a, "runaway stretch or non-finite state", 10) == (
        "runaway stretch", 1.0)
    mech, t = failure_mechanism(S, a, "Newton did not converge", 10)
    assert mech == "unclassified" and math.isnan(t)
    assert failure_mechanism(S, a, "the membrane crosses itself at t = 1 (h = 1e-06)", 10) == (
        "self-crossing", 1.0)
    assert failure_mechanism({"t": np.zeros(1)}, a)[0] == ""


def test_the_reason_of_a_failed_run_names_the_event_before_it():
    from solver.api import _failure
    S, a = _series([0.1, 0.2, 2.0, 3.0], [np.nan, np.nan, np.nan, 1e-4])
    out = _failure("failed", "Newton did not converge at t = 3.1", S, a)
    assert out["status_reason"] == ("Newton did not converge at t = 3.1; before it: "
                                    "fold, leading edge at t = 2.00")
    assert out["failure_mechanism"] == "fold, leading edge" and out["failure_t"] == 2.0
    S, a = _series([0.1, 0.2], [np.nan, np.nan])
    assert _failure("failed", "Newton did not converge", S, a)["status_reason"] == (
        "Newton did not converge")                      # nothing recorded: the reason alone
    done = _failure("completed", "", S, a)
    assert done["status_reason"] == "" and done["failure_mechanism"] == ""


def test_the_crossing_check_changes_nothing_where_the_membrane_stays_clear(steady_shape,
                                                                          monkeypatch):
    """A tack whose membrane stays clear of itself is bitwise the same with the check and
    with a check that never finds a crossing."""
    runs = []
    for check in (simulation.crosses_itself, lambda Z: False):
        monkeypatch.setattr(simulation, "crosses_itself", check)
        sim = _sim(steady_shape, NUM, t_i=0.5)
        for _ in range(150):
            advance(sim, NUM.dt)
        assert sim.fold()["self_gap"] > 0.5
        runs.append((sim.Z1.copy(), sim.q.copy(), sim.zw[:sim.nw].copy(), sim.gw[:sim.nw].copy()))
    for a, b in zip(*runs):
        assert np.array_equal(a, b)
