"""Kinematics (solver/kinematics.py): ramp (eq. (13), eq:transientVartheta), appendix A tack,
sigma, slack chord."""
import math

import numpy as np
import pytest
from scipy.interpolate import make_smoothing_spline

from solver import kinematics as K
from solver.kinematics import Ramp, Tack

PROFILES = [(xi, sigma) for xi in (-0.2, 0.0, 0.2) for sigma in (0.0, 0.2, 0.6)]


@pytest.mark.parametrize("xi,sigma", PROFILES)
def test_spline_meets_error_constraint(xi, sigma):
    x, y, w = K.spline_targets(xi, sigma)
    lam = Tack(5.0, 10.0, xi=xi, sigma=sigma).lam
    E = K.weighted_error(x, y, w, lam)
    assert abs(E / K.SPAPS_TOL - 1.0) < 1e-10


@pytest.mark.parametrize("xi,sigma", PROFILES)
def test_spline_is_the_penalised_minimiser(xi, sigma):
    """Euler-Lagrange conditions of sum w (y - f)^2 + lam int f''^2 over C^2 cubics:
    f'' = 0 at both ends and lam [f''']_j = w_j (y_j - f(x_j)) at every knot."""
    tack = Tack(5.0, 10.0, xi=xi, sigma=sigma)
    x, y, w, lam = tack.spline_x, tack.spline_y, tack.spline_w, tack.lam
    br, c = tack._breaks, tack._coeffs
    h = np.diff(br)
    np.testing.assert_array_equal(br, x)
    # values, slopes and curvatures continuous at interior knots
    end_val = ((c[0] * h + c[1]) * h + c[2]) * h + c[3]
    end_d1 = (3 * c[0] * h + 2 * c[1]) * h + c[2]
    end_d2 = 6 * c[0] * h + 2 * c[1]
    scale = np.max(np.abs(end_d2))
    np.testing.assert_allclose(end_val[:-1], c[3, 1:], atol=1e-13)
    np.testing.assert_allclose(end_d1[:-1], c[2, 1:], atol=1e-10)
    np.testing.assert_allclose(end_d2[:-1], 2 * c[1, 1:], atol=1e-12 * scale)
    assert abs(c[1, 0]) < 1e-12 * scale and abs(end_d2[-1]) < 1e-12 * scale
    d3 = np.concatenate([[0.0], 6 * c[0], [0.0]])          # f''' = 0 outside [x0, xn]
    fx = np.append(c[3], end_val[-1])
    jump = d3[1:] - d3[:-1]
    np.testing.assert_allclose(lam * jump, w * (y - fx), atol=1e-9 * np.max(w * np.abs(y - fx)))


def test_lam_convention_matches_scipy():
    """scipy's make_smoothing_spline minimises the same functional with the same lam."""
    tack = Tack(10.0, 80.0, xi=0.2)
    s = make_smoothing_spline(tack.spline_x, tack.spline_y, tack.spline_w, tack.lam)
    u = np.linspace(-0.02, 1.02, 1001)
    np.testing.assert_allclose(tack.theta_hat_B(u), s(u), atol=1e-9)


@pytest.mark.parametrize("A,tack_time,xi,sigma,chord",
                         [(5, 10, 0.0, 0.0, 2.0), (20, 80, 0.2, 0.4, 2.0),
                          (10, 10, -0.2, 0.0, 1.9)])
def test_constant_before_and_after(A, tack_time, xi, sigma, chord):
    tack = Tack(A, tack_time, xi=xi, sigma=sigma, chord=chord)
    Ar = math.radians(A)
    before = np.linspace(0.0, tack.tack_start, 200)
    after = np.linspace(tack.tack_end, tack.tack_end + 500, 200)
    np.testing.assert_allclose(tack.theta(before), -Ar, rtol=0, atol=1e-12)
    np.testing.assert_allclose(tack.theta(after), Ar, rtol=0, atol=1e-12)
    for f in (tack.theta_dot, tack.theta_ddot):
        assert np.all(f(before) == 0.0) and np.all(f(after) == 0.0)
    assert tack.tack_end == pytest.approx(tack.tack_start + tack_time)


@pytest.mark.parametrize("kin", [Tack(5, 10), Tack(20, 80, xi=0.2, sigma=0.4),
                                 Tack(10, 10, xi=-0.2, chord=1.9), Ramp(10)],
                         ids=["tack", "overshoot", "slack", "ramp"])
def test_at_rest_from_means_one_trailing_edge_position(kin):
    """Where at_rest_from(t) holds, te_position is the same number at every later time
    (bitwise: the step grids fill it from one evaluation); never during the motion."""
    end = kin.breakpoints()[-1] if kin.breakpoints() else 50.0 * kin.eta
    during = np.linspace(0.0, end, 400, endpoint=False)
    assert not any(kin.at_rest_from(t) for t in during)
    t0 = np.nextafter(end, np.inf)
    for start in (end, t0, end + 0.1, end + 123.456):
        if kin.at_rest_from(start):
            later = start + np.concatenate([[0.0], np.geomspace(1e-12, 500.0, 300)])
            assert np.all(kin.te_position(later) == kin.te_position(start))
    assert kin.at_rest_from(end + 0.1)


def test_offset_xi_sign_at_mid_tack():
    mid = 5.0 + 0.5 * 10.0
    up, zero, down = (Tack(10.0, 10.0, xi=xi).theta(mid) for xi in (0.2, 0.0, -0.2))
    assert up > 0.0 > down
    assert abs(zero) < 1e-6 * math.radians(10.0)
    assert up == pytest.approx(-down, rel=1e-10)          # xi -> -xi is point symmetric
    # xi = 0.2 (concave down) reaches 0.99 A sooner than xi = -0.2
    t = np.linspace(5.0, 15.0, 20001)
    first = [t[np.argmax(Tack(10.0, 10.0, xi=xi).theta(t) >= 0.99 * math.radians(10.0))]
             for xi in (0.2, -0.2)]
    assert first[0] < first[1]


@pytest.mark.parametrize("xi", [-0.2, 0.0, 0.2])
def test_overshoot_maximum_rises_with_sigma(xi):
    t = np.linspace(5.0, 15.0, 20001)
    peaks = [np.max(Tack(5.0, 10.0, xi=xi, sigma=s).theta(t))
             for s in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)]
    assert np.all(np.diff(peaks) > 0.0)
    assert peaks[1] > math.radians(5.0) * 1.05             # a real overshoot above A


@pytest.mark.parametrize("xi,sigma,chord", [(0.0, 0.0, 2.0), (0.2, 0.4, 2.0), (-0.2, 0.0, 1.5)])
def test_theta_derivatives_are_exact(xi, sigma, chord):
    tack = Tack(10.0, 10.0, xi=xi, sigma=sigma, chord=chord)
    t = np.linspace(tack.tack_start - 1.0, tack.tack_end + 1.0, 3001)
    h = 1e-5
    fd1 = (tack.theta(t + h) - tack.theta(t - h)) / (2 * h)
    fd2 = (tack.theta_dot(t + h) - tack.theta_dot(t - h)) / (2 * h)
    d1, d2 = tack.theta_dot(t), tack.theta_ddot(t)
    np.testing.assert_allclose(d1, fd1, atol=1e-7 * np.max(np.abs(d1)))
    # Theta''' jumps at the spline knots: there the central difference is off by O(h)
    np.testing.assert_allclose(d2, fd2, atol=1e-5 * np.max(np.abs(d2)))


@pytest.mark.parametrize("xi,sigma", [(0.0, 0.0), (0.2, 0.6), (-0.2, 0.3)])
def test_theta_is_C2_across_junctions(xi, sigma):
    tack = Tack(20.0, 10.0, xi=xi, sigma=sigma)
    t = np.linspace(5.0, 15.0, 20001)
    scales = [np.max(np.abs(f(t))) for f in (tack.theta, tack.theta_dot, tack.theta_ddot)]
    for tj in (tack.tack_start, tack.tack_end):
        for f, sc in zip((tack.theta, tack.theta_dot, tack.theta_ddot), scales):
            eps = 1e-7
            assert abs(f(tj + eps) - f(tj - eps)) < 1e-5 * sc
            assert abs(f(tj + eps) - f(tj)) < 1e-5 * sc


def test_ramp_eq13():
    A = 5.0
    ramp = Ramp(A)
    Ar = math.radians(A)
    assert ramp.theta(0.0) == 0.0
    assert ramp.theta(5.0) == pytest.approx(-(1 - math.exp(-1.0)) * Ar, rel=1e-14)
    assert ramp.theta(1e6) == -Ar
    t = np.linspace(0.01, 30.0, 3001)
    h = 1e-5
    np.testing.assert_allclose(ramp.theta_dot(t), (ramp.theta(t + h) - ramp.theta(t - h)) / (2 * h),
                               atol=1e-8)
    np.testing.assert_allclose(ramp.theta_ddot(t),
                               (ramp.theta_dot(t + h) - ramp.theta_dot(t - h)) / (2 * h), atol=1e-8)
    assert np.all(ramp.chord(t) == 2.0) and np.all(ramp.chord_dot(t) == 0.0)
    np.testing.assert_allclose(ramp.te_position(t), -1 + 2 * np.exp(1j * ramp.theta(t)), atol=1e-15)
    assert ramp.attrs() == {"A": 5.0, "eta": 5.0}


def test_slack_chord_schedule():
    C = 1.9
    tack = Tack(20.0, 10.0, chord=C, t_i=5.0)
    assert tack.tack_start == pytest.approx(5.0 + 10.0 + 1.0)
    assert tack.attrs()["t_s"] == 10.0
    t = np.linspace(0.0, 60.0, 60001)
    c = tack.chord(t)
    assert np.all(c[t <= 5.0] == 2.0)
    np.testing.assert_allclose(c[t >= 15.0], C, atol=1e-15)
    assert np.max(np.abs(np.diff(c))) < 1.01 * (2.0 - C) / 10.0 * (t[1] - t[0])   # continuous
    assert tack.chord(10.0) == pytest.approx(2.0 + (C - 2.0) / 2.0)
    assert tack.chord_dot(10.0) == pytest.approx((C - 2.0) / 10.0)
    assert tack.chord_dot(30.0) == 0.0 and tack.chord_ddot(10.0) == 0.0
    np.testing.assert_allclose(tack.theta(t[t <= 16.0]), -math.radians(20.0), atol=1e-12)
    z = tack.te_position(t)
    np.testing.assert_allclose(np.abs(z + 1.0), c, atol=1e-14)
    np.testing.assert_allclose(np.angle(z + 1.0), tack.theta(t), atol=1e-14)
    # same profile as the taut tack, shifted by t_s + 1
    taut = Tack(20.0, 10.0)
    np.testing.assert_allclose(tack.theta(t + 11.0), taut.theta(t), atol=1e-14)


def test_scalar_and_vector_agree():
    tack = Tack(10.0, 80.0, xi=-0.2)
    t = np.linspace(0.0, 200.0, 100_000)
    th = tack.theta(t)
    assert isinstance(tack.theta(40.0), float)
    assert isinstance(tack.te_position(40.0), complex)
    assert tack.theta(40.0) == tack.theta(np.array([40.0]))[0]
    np.testing.assert_array_equal(tack.theta(t[::1000]), th[::1000])


def test_attrs():
    a = Tack(5.0, 10.0, xi=0.2, sigma=0.4).attrs()
    assert set(a) == {"A", "tack_time", "xi", "sigma", "chord", "t_i", "t_s",
                      "tack_start", "tack_end"}
    assert a["tack_start"] == 5.0 and a["tack_end"] == 15.0 and a["t_s"] == 0.0


@pytest.mark.parametrize("kwargs,name", [
    ({"tack_time": 0.0}, "tack_time"), ({"tack_time": -1.0}, "tack_time"),
    ({"A": float("nan")}, "A"), ({"A": 95.0}, "A"), ({"A": -5.0}, "A"),
    ({"xi": 0.5}, "xi"), ({"sigma": -0.1}, "sigma"), ({"chord": 2.5}, "chord"),
    ({"chord": 0.0}, "chord"), ({"t_i": -1.0}, "t_i"), ({"xi": "a"}, "xi"),
])
def test_bad_parameters_raise(kwargs, name):
    args = {"A": 5.0, "tack_time": 10.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        Tack(**args)


def test_bad_ramp_parameters_raise():
    with pytest.raises(ValueError, match="eta"):
        Ramp(5.0, eta=0.0)
    with pytest.raises(ValueError, match="A"):
        Ramp(float("inf"))
