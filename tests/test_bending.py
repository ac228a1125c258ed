"""The bending term that regularises a slack membrane (`Numerics.R2`, docs/method.md), and
its latch (`Numerics.bend_latch`): none until the membrane is first compressed."""
import numpy as np
import pytest

from solver.api import simulate_steady, simulate_tack
from solver.membrane import add_bending_shear, matvec, operators
from solver.numerics import Numerics


#: A coarse fixed-step setting (as in tests/test_restart.py) and a tack of it whose membrane
#: (R3 = 10, T0 = 1, A = 10 deg) stays in tension at R1 = 1 and is compressed at R1 = 10.
COARSE = dict(m=13, dt=0.05, save_dt=0.1, fixed_step=True)
LATCHED = Numerics(**COARSE, R2=1e-4, bend_latch=True)


@pytest.fixture(scope="module")
def coarse_steady():
    return {name: simulate_steady(10.0, 1.0, 10.0, tf=8.0, numerics=num, progress=False)
            for name, num in (("paper", Numerics(**COARSE, R2=0.0)), ("latched", LATCHED))}


def _coarse_tack(steady, R1, num):
    return simulate_tack(steady, R1, 2.0, xi=0.2, t_i=0.5, tf=6.0, numerics=num,
                         progress=False)


def test_latched_bending_leaves_a_membrane_in_tension_bitwise_the_papers(coarse_steady):
    """The steady solve never bends, and a tack that is never compressed never does either:
    both are the membrane without bending rigidity, to the last bit."""
    paper, latched = coarse_steady["paper"], coarse_steady["latched"]
    assert np.isnan(latched.attrs["t_bend"])
    for key in ("x", "y", "gamma", "lift"):
        assert np.array_equal(paper.series[key], latched.series[key]), key
    a = _coarse_tack(paper, 1.0, Numerics(**COARSE, R2=0.0))
    b = _coarse_tack(latched, 1.0, LATCHED)
    assert np.nanmin(a.series["tension_min"]) > 0.0 and np.isnan(b.attrs["t_bend"])
    for key in ("x", "y", "gamma", "lift", "t"):
        assert np.array_equal(a.series[key], b.series[key]), key
    assert np.array_equal(a.wake["gamma"], b.wake["gamma"])


def test_latched_bending_switches_on_at_the_first_compressed_step(coarse_steady):
    """Up to the first step with a compressed node the run is the paper's membrane; R2 acts
    from there on, and Kelvin still holds."""
    paper = coarse_steady["paper"]
    a = _coarse_tack(paper, 10.0, Numerics(**COARSE, R2=0.0))
    b = _coarse_tack(coarse_steady["latched"], 10.0, LATCHED)
    tb = b.attrs["t_bend"]
    t, tension = a.series["t"], a.series["tension_min"]
    k = int(np.argmin(np.abs(t - tb)))
    assert 0.5 < tb < 6.0 and abs(t[k] - tb) < 1e-9     # a saved time at these steps
    assert np.all(tension[:k] >= 0.0) and tension[k] < 0.0
    for key in ("x", "y", "gamma", "lift"):
        assert np.array_equal(a.series[key][:k + 1], b.series[key][:k + 1]), key
        assert not np.array_equal(a.series[key][k + 1:k + 3], b.series[key][k + 1:k + 3]), key
    assert b.attrs["status"] == "completed"
    kelvin = b.series["gamma_bound"][-1] + b.wake["gamma"].sum()
    assert abs(kelvin) < 1e-10 * np.abs(b.series["gamma_bound"]).max()


@pytest.mark.parametrize("m", [33, 49])
def test_small_slope_bending_force_is_minus_R2_y4(m):
    """y = eps sin(pi (alpha + 1) / 2) has kappa = 0 at both ends (hinged), and
    d_alpha(-d_s(R2 kappa) nhat) -> -R2 y'''' = -R2 eps (pi/2)^4 y/eps in y as eps -> 0."""
    ops = operators(m)
    a = ops.alpha
    R2, eps = 1e-4, 1e-4
    k = np.pi / 2
    Z = a + 1j * eps * np.sin(k * (a + 1))
    Za, Zaa = np.empty_like(Z), np.empty_like(Z)
    matvec(ops.D, Z, Za)
    matvec(ops.D, Za, Zaa)
    sa = np.abs(Za)
    nhat = 1j * Za / sa
    Ts = np.zeros(m, dtype=np.complex128)
    M, dM = np.zeros(m), np.zeros(m)
    add_bending_shear(ops.D, Za, Zaa, sa, nhat, R2, M, dM, Ts)
    force = np.empty_like(Ts)
    matvec(ops.D, Ts, force)
    exact = -R2 * eps * k ** 4 * np.sin(k * (a + 1))
    inner = slice(1, m - 1)
    assert np.max(np.abs(force[inner].imag - exact[inner])) < 1e-3 * R2 * eps * k ** 4
    # the tangential part is second order in the slope
    assert np.max(np.abs(force[inner].real)) < 1e-2 * R2 * eps * k ** 4
    assert M[0] == M[-1] == 0.0


def test_a_circle_arc_carries_a_constant_moment_and_no_shear():
    """On an arc of constant curvature the moment is constant in the interior and the
    shear -d_s M vanishes there, away from the hinged ends."""
    m = 49
    ops = operators(m)
    a = ops.alpha
    R, R2 = 3.0, 1e-3
    th = a / R
    Z = R * np.sin(th) + 1j * R * (np.cos(th) - 1.0)          # curvature -1/R
    Za, Zaa = np.empty_like(Z), np.empty_like(Z)
    matvec(ops.D, Z, Za)
    matvec(ops.D, Za, Zaa)
    sa = np.abs(Za)
    Ts = np.zeros(m, dtype=np.complex128)
    M, dM = np.zeros(m), np.zeros(m)
    add_bending_shear(ops.D, Za, Zaa, sa, 1j * Za / sa, R2, M, dM, Ts)
    np.testing.assert_allclose(M[1:-1], -R2 / R, rtol=1e-9)


@pytest.mark.slow
def test_a_heavy_membrane_that_folds_without_bending_rigidity_runs_on_with_it():
    """A sweep run of the paper preset (R1 = 100, R3 = 10, T0 = 0.1, A = 5 deg, tack time 10,
    xi = 0.2) that folds at its leading edge without bending rigidity, compressed there,
    until the membrane passes through itself (docs/failures.md), runs on with R2 = 1e-4,
    its total circulation zero to round-off."""
    runs, steady = {}, {}
    for key, num in ((0.0, Numerics(R2=0.0)), (1e-4, Numerics(R2=1e-4, bend_latch=False)),
                     ("latched", Numerics())):
        steady[key] = simulate_steady(10.0, 0.1, 5.0, numerics=num, progress=False)
        runs[key] = simulate_tack(steady[key], 100.0, 10.0, xi=0.2, tf=16.0, numerics=num,
                                  progress=False)
    folded, bent, latched = runs[0.0], runs[1e-4], runs["latched"]
    assert folded.attrs["status"] == "failed" and folded.attrs["t_reached"] < 16.0
    assert folded.attrs["failure_mechanism"] == "fold, leading edge"
    assert np.nanmin(folded.series["tension_min"]) < 0.0
    # it stops because its leading edge passes through itself, just after the last saved step
    assert folded.attrs["status_reason"].startswith("the membrane crosses itself")
    assert 0.0 < folded.series["self_gap"][-1] < 1e-3
    assert np.nanmin(bent.series["self_gap"]) > 0.1
    assert bent.attrs["status"] == "completed" and bent.attrs["t_reached"] == 16.0
    kelvin = bent.series["gamma_bound"][-1] + bent.wake["gamma"].sum()
    assert abs(kelvin) < 1e-10 * np.abs(bent.series["gamma_bound"]).max()
    # latched: the steady shape is the paper's, and the bending that starts at the first
    # compression (during the tack) carries the run to its end as well
    assert np.array_equal(steady["latched"].series["y"], steady[0.0].series["y"])
    assert 10.0 < latched.attrs["t_bend"] < folded.attrs["t_reached"]
    assert latched.attrs["status"] == "completed" and np.nanmin(latched.series["self_gap"]) > 0.1
