"""The bending term that regularises a slack membrane (`Numerics.R2`, docs/method.md)."""
import numpy as np
import pytest

from solver.api import simulate_steady, simulate_tack
from solver.membrane import add_bending_shear, matvec, operators
from solver.numerics import Numerics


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
    runs = {}
    for R2 in (0.0, 1e-4):
        num = Numerics(R2=R2)
        steady = simulate_steady(10.0, 0.1, 5.0, numerics=num, progress=False)
        runs[R2] = simulate_tack(steady, 100.0, 10.0, xi=0.2, tf=16.0, numerics=num,
                                 progress=False)
    folded, bent = runs[0.0], runs[1e-4]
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
