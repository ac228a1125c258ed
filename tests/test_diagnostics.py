"""Diagnostics (solver/diagnostics.py) on analytic shapes and synthetic histories."""
import json
import math

import numpy as np
import pytest

from solver import chebyshev, diagnostics as dg
from solver.io import Result, load, write_result

M = 33


def arc_shape(kappa, A_deg, side=1, c=2.0, m=M):
    """Exact minor circular arc of curvature kappa through -1 and -1 + c e^{-iA},
    parametrised by arc angle at the Lobatto nodes (uniform stretch)."""
    a = chebyshev.nodes(m)
    h = c / 2
    R = 1 / kappa
    phi = math.asin(h * kappa)
    X = h + R * np.sin(phi * a)
    Y = side * (R * np.cos(phi * a) - math.sqrt(R * R - h * h))
    z = -1 + (X + 1j * Y) * np.exp(-1j * math.radians(A_deg))
    return z.real, z.imag, 2 * R * phi                       # x, y, arc length


def hump(alpha, theta, amp):
    """Chord at angle theta from (-1, 0), hump amp (1 - alpha^2) to the left of LE -> TE."""
    z = -1 + (1 + alpha) * np.exp(1j * theta) + 1j * np.exp(1j * theta) * amp * (1 - alpha ** 2)
    return z.real, z.imag


def tack_history(amp_after, A_deg=10.0, t_f=300.0, dt=0.5, t_i=5.0, tack_time=10.0, m=M):
    """Synthetic tack: hump a0 at -A, the chord turns linearly to +A during the tack,
    then the hump amplitude follows amp_after(t)."""
    a = chebyshev.nodes(m)
    A = math.radians(A_deg)
    t = np.arange(0.0, t_f + dt / 2, dt)
    s = np.clip((t - t_i) / tack_time, 0, 1)
    theta = -A + 2 * A * s
    amp = np.where(t <= t_i, 0.3, np.where(t < t_i + tack_time, 0.3, amp_after(t)))
    x, y = hump(a[None, :], theta[:, None], amp[:, None])
    return t, x, y


# --------------------------------------------------------------------------- arcs

@pytest.mark.parametrize("kappa", [1e-3, 0.2, 0.7, 0.99, 1.0])
@pytest.mark.parametrize("A", [0.0, 5.0, 20.0])
def test_exact_arc_gives_back_kappa(kappa, A):
    x, y, _ = arc_shape(kappa, A)
    k, side = dg.closest_arc(x, y)
    assert k == pytest.approx(kappa, abs=1e-8)
    assert side == 1


def test_arc_below_chord_and_shorter_chord():
    x, y, _ = arc_shape(0.4, 10.0, side=-1)
    assert dg.closest_arc(x, y) == pytest.approx((0.4, -1), abs=1e-8)
    x, y, _ = arc_shape(0.4, 10.0, c=1.9)
    assert dg.kappa_bar(x, y) == pytest.approx(0.4, abs=1e-8)


def test_arc_fit_prefers_nearest_curvature(rng):
    x, y, _ = arc_shape(0.3, 5.0)
    noise = 1e-4 * rng.standard_normal(M)
    noise[[0, -1]] = 0.0
    assert dg.kappa_bar(x, y + noise) == pytest.approx(0.3, abs=1e-3)


@pytest.mark.parametrize("A", [0.0, 5.0, 10.0, 20.0])
def test_arc_lift_limits(A):
    Ar = math.radians(A)
    assert dg.arc_lift(0.0, A) == pytest.approx(2 * math.pi * math.sin(Ar), abs=1e-15)
    assert dg.arc_lift(1e-9, A) == pytest.approx(2 * math.pi * math.sin(Ar), abs=1e-8)
    assert dg.arc_lift(1.0, A) == pytest.approx(2 * math.pi * (math.cos(Ar) + math.sin(Ar)))
    for k in (0.1, 0.5, 0.9):                                # the literal form of eq. (B2)
        s = math.sqrt(1 - k * k)
        lit = 2 * math.pi * (math.sqrt((1 - s) / (1 + s)) * math.cos(Ar) + math.sin(Ar))
        assert dg.arc_lift(k, A) == pytest.approx(lit, rel=1e-13)


def test_arc_lift_sagitta_form_and_linearisation():
    # sagitta h: kappa = 2h/(1+h^2) and L = 2 pi (h cos A + sin A), chord 2
    h, A = 0.1, 5.0
    k = 2 * h / (1 + h * h)
    Ar = math.radians(A)
    assert dg.arc_lift(k, A) == pytest.approx(2 * math.pi * (h * math.cos(Ar) + math.sin(Ar)))
    for eps in (1e-2, 1e-3):                                  # second-order agreement
        diff = abs(dg.arc_lift(eps, eps) - dg.linear_arc_lift(eps, eps))
        assert diff < 5 * eps ** 2
    assert dg.linear_arc_lift(0.2, 10.0) == pytest.approx(math.pi * (0.2 + 2 * math.radians(10)))
    with pytest.raises(ValueError, match="kappa_bar"):
        dg.arc_lift(1.2, 5.0)


# ---------------------------------------------------------------- shapes and frames

def test_y_defl_and_stretch_of_an_arc():
    x, y, S = arc_shape(0.5, 20.0)
    sagitta = 1 / 0.5 - math.sqrt(1 / 0.25 - 1)
    assert dg.y_defl(x, y) == pytest.approx(sagitta, rel=1e-12)
    np.testing.assert_allclose(dg.stretch(x, y), S / 2, rtol=1e-12)
    xs, ys = np.stack([x, x]), np.stack([y, -y])
    np.testing.assert_allclose(dg.y_defl(xs, ys), sagitta, rtol=1e-12)
    Y = dg.deflection(x, y)
    assert np.all(Y[1:-1] > 0) and abs(Y[0]) < 1e-15 and abs(Y[-1]) < 1e-14


def test_spectral_interpolation_of_y_mid_and_quarter(rng):
    a = chebyshev.nodes(M)
    coeffs = rng.standard_normal((5, 8))                       # degree-7 shapes, 5 frames
    y = np.stack([np.polyval(c, a) for c in coeffs])
    np.testing.assert_allclose(dg.y_mid(y), [np.polyval(c, 0.0) for c in coeffs], atol=1e-13)
    np.testing.assert_allclose(dg.y_quarter(y), [np.polyval(c, -0.5) for c in coeffs],
                               atol=1e-13)
    assert isinstance(dg.y_mid(y[0]), float)
    assert dg.y_quarter(y[0]) == pytest.approx(np.polyval(coeffs[0], -0.5), abs=1e-13)


def test_tangent_angle_and_its_extremum():
    a = chebyshev.nodes(M)
    x, y = a.copy(), 0.1 * np.sin(np.pi * (a - 0.2))          # inflection at alpha = 0.2
    th = dg.tangent_angle(x, y)
    np.testing.assert_allclose(th, np.arctan(0.1 * np.pi * np.cos(np.pi * (a - 0.2))),
                               atol=1e-11)
    a_star, th_star = dg.tangent_extremum(x, y)
    assert a_star == pytest.approx(0.2, abs=1e-6)
    assert th_star == pytest.approx(math.atan(0.1 * np.pi), abs=1e-6)
    xa, ya, _ = arc_shape(0.5, 5.0)                            # monotone theta: none
    assert all(math.isnan(v) for v in dg.tangent_extremum(xa, ya))


# ----------------------------------------------------------------------- histories

def test_y_dist_zero_on_the_mirror_image():
    t, x, y = tack_history(lambda t: -0.3 + 0 * t)
    # after the tack every frame is exactly the mirror image of the first one
    after = t >= 15.0
    np.testing.assert_allclose(y[after], np.broadcast_to(-y[0], y[after].shape), atol=1e-15)
    yy = np.where(after[:, None], -y[0][None, :], y)
    xx = np.where(after[:, None], x[0][None, :], x)
    assert dg.y_dist(t, xx, yy) == 0.0
    assert dg.y_dist(t, x, y) < 1e-14


def test_y_dist_of_a_known_history():
    """y(t0) = y0, later y = -y0 + b(t) with b = t: inner integral |b| S/2, window mean
    of t over [t_f/2, t_f] = 3 t_f/4 (t_f/2 between saved steps: linear interpolation
    is exact)."""
    x0, y0, S = arc_shape(0.4, 10.0)
    t = np.linspace(0.0, 301.0, 86)
    assert not np.any(np.isclose(t, 150.5))
    y = -y0[None, :] + t[:, None]
    y[0] = y0
    x = np.broadcast_to(x0, y.shape)
    expected = (0.75 * t[-1]) * (S / 2) / abs(y0[-1])
    assert dg.y_dist(t, x, y) == pytest.approx(expected, rel=1e-12)


def test_upsilon_and_flip_times_exact():
    nodes_t = np.array([0.0, 50.0, 100.0, 150.0, 200.0, 300.0])
    nodes_L = np.array([1.0, 0.05, 0.02, 0.005, 0.0005, 0.0])
    t = np.arange(0.0, 300.25, 0.5)
    L = np.interp(t, nodes_t, nodes_L)
    x0, yf, _ = arc_shape(0.3, 5.0)
    y = yf[None, :] * (1 + 2 * np.sqrt(L))[:, None]           # Upsilon = (2 sqrt L)^2 / 4 = L
    ups = dg.upsilon(y)
    np.testing.assert_allclose(ups, L, atol=1e-14)
    t1, t2, t3 = dg.flip_times(t, y)
    assert t1 == pytest.approx(np.trapezoid(nodes_L, nodes_t), rel=1e-12)
    assert t2 == pytest.approx(100 + (0.02 - 0.01) / 0.015 * 50, rel=1e-12)
    assert t3 == pytest.approx(150 + (0.005 - 0.001) / 0.0045 * 50, rel=1e-12)


def test_last_crossing_cases():
    t = np.arange(0.0, 10.5, 1.0)
    f = np.array([0, 2, 0, 0, 3, 1, 0.5, 0, 0, 0, 0], float)  # last crossing of 0.75: t=5.5
    assert dg.last_crossing(t, f, 0.75) == pytest.approx(5.5, abs=1e-15)
    assert dg.last_crossing(t, f, 0.25) == pytest.approx(6.5, abs=1e-15)
    assert dg.last_crossing(t, f, 2.5) == pytest.approx(4 + 0.5 / 2, abs=1e-15)
    g = f.copy()
    g[-1] = 1.0
    assert dg.last_crossing(t, g, 0.75) == 10.0                # above at the end: t_f
    assert math.isnan(dg.last_crossing(t, f, 5.0))             # never above


def test_flip_classification_on_synthetic_histories():
    flipped = tack_history(lambda t: -0.3 + 0.05 * np.exp(-t / 30) * np.cos(t))
    still = tack_history(lambda t: 0.25 + 0.05 * np.cos(0.7 * t))
    rocking = tack_history(lambda t: 0.3 * np.cos(0.2 * t))    # keeps crossing the chord
    late = tack_history(lambda t: np.where(t < 200, 0.3, -0.3))  # flips after t_f/2 = 150
    assert dg.classify_flip(*flipped) == dg.FLIPPED
    assert dg.classify_flip(*still) == dg.NOT_FLIPPED
    assert dg.classify_flip(*rocking) == dg.INDETERMINATE
    assert dg.classify_flip(*late) == dg.INDETERMINATE
    short = tack_history(lambda t: -0.3 + 0 * t, t_f=120.0)
    assert dg.classify_flip(*short) == dg.INDETERMINATE       # t_reached < 150
    t, x, y = flipped
    assert dg.y_dist(t, x, y) < 0.05 < dg.y_dist(*still)


# ------------------------------------------------------------------ oscillation flag

def wave_history(Y_after, A_deg=10.0, t_f=300.0, dt=0.5, m=M):
    """Chord at +A (after the tack) carrying the chord-frame deflection Y_after(alpha, t)."""
    a = chebyshev.nodes(m)
    t = np.arange(0.0, t_f + dt / 2, dt)
    Y = Y_after(a[None, :], t[:, None])
    z = -1 + (1 + a[None, :] + 1j * Y) * np.exp(1j * math.radians(A_deg))
    return t, z.real, z.imag


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_oscillation_of_a_sustained_swing_is_its_relative_amplitude(side):
    """Y(0, t) = side (0.25 + 0.1 sin 0.7t): amplitude 0.1 about a mean 0.25, either side."""
    h = tack_history(lambda t: side * (0.25 + 0.1 * np.sin(0.7 * t)))
    v = dg.oscillation(*h)
    assert v == pytest.approx(0.1 / 0.25, rel=0.02)
    assert dg.is_oscillating(v) is True


def test_travelling_wave_is_oscillating():
    """A wave running along a cambered membrane, amplitude a third of the mean at mid-chord."""
    h = wave_history(lambda a, t: (1 - a ** 2) * (0.24 + 0.08 * np.sin(3.0 * a - 0.8 * t)))
    v = dg.oscillation(*h)
    assert v == pytest.approx(0.08 / 0.24, rel=0.02)
    assert dg.is_oscillating(v) is True
    assert dg.classify_flip(*h) == dg.NOT_FLIPPED             # on one side all along


def test_decaying_oscillation_and_slow_creep_are_not_oscillating():
    t, x, y = decaying = tack_history(lambda t: 0.25 + 0.05 * np.exp(-t / 30) * np.cos(t))
    v = dg.oscillation(t, x, y)
    assert v < 0.05 * np.exp(-150 / 30) / 0.25 * 1.1         # what is left at t_f/2 = 150
    assert dg.is_oscillating(v) is False
    # creeping towards its shape: the r.m.s. swing about the mean over [150, 300] is above
    # the threshold, the measure (cubic trend removed) is not
    creep = lambda t: 0.25 * (1 + 2 * np.exp(-t / 100))     # noqa: E731
    tw = np.arange(150.0, 300.25, 0.5)
    raw = np.sqrt(2) * np.std(creep(tw)) / np.mean(creep(tw))
    assert raw > 2 * dg.OSCILLATION_THRESHOLD
    v = dg.oscillation(*tack_history(creep))
    assert v < 1e-2 and dg.is_oscillating(v) is False
    assert dg.oscillation(*tack_history(lambda t: 0.25 + 0 * t)) == pytest.approx(0, abs=1e-12)


def test_a_membrane_rocking_across_its_chord_is_oscillating():
    h = tack_history(lambda t: 0.3 * np.cos(0.2 * t))
    assert dg.oscillation(*h) > 1.0 and dg.classify_flip(*h) == dg.INDETERMINATE


def test_oscillation_of_short_nonfinite_or_undefined_runs_is_nan():
    assert math.isnan(dg.oscillation(*tack_history(lambda t: 0.3 + 0 * t, t_f=120.0)))
    t, x, y = tack_history(lambda t: 0.3 + 0.1 * np.sin(t))
    y[-1, 3] = np.nan
    assert math.isnan(dg.oscillation(t, x, y))
    # four saved steps in [150, 300]: too few for a cubic trend and a swing
    assert math.isnan(dg.oscillation(*tack_history(lambda t: 0.3 + 0.1 * np.sin(t), dt=50.0)))
    # mid-chord at rest on the chord line (a node there): no mean to compare with
    h = wave_history(lambda a, t: 0.1 * a * (1 - a ** 2) * np.sin(0.7 * t))
    assert math.isnan(dg.oscillation(*h))
    assert dg.is_oscillating(math.nan) is None and dg.is_oscillating(None) is None
    assert dg.is_oscillating(math.inf) is True


# ------------------------------------------------------------------------ summary

def make_result(kind="tack", t_f=300.0, amp=lambda t: -0.3 + 0 * t, status="completed"):
    t, x, y = tack_history(amp, t_f=t_f) if t_f > 0 else (np.zeros(0), np.zeros((0, M)),
                                                          np.zeros((0, M)))
    nt = t.size
    series = {"t": t, "x": x, "y": y, "lift": np.linspace(0.1, 0.5, nt),
              "drag": np.zeros(nt), "lift_noLES": np.full(nt, 0.4),
              "drag_noLES": np.full(nt, 0.01), "theta": np.zeros(nt), "chord": np.full(nt, 2.0)}
    attrs = {"kind": kind, "status": status, "status_reason": "", "R1": 0.1, "R3": 10.0,
             "T0": 1.0, "A": 10.0, "m": M, "dt": 0.01}
    if kind == "tack":
        attrs.update({"tack_time": 10.0, "xi": 0.0, "sigma": 0.0, "chord": 2.0, "t_i": 5.0,
                      "t_f": 500.0})
    else:
        attrs["eta"] = 5.0
    return Result(attrs=attrs, alpha=chebyshev.nodes(M), series=series)


BASE_KEYS = {"model", "status", "t_reached", "y_defl", "lift", "drag", "lift_noLES", "drag_noLES",
             "kappa_bar", "prox_min", "tension_min", "turn_max", "self_gap_min"}
TACK_KEYS = {"y_dist", "t1", "t2", "t3", "flip", "oscillation", "oscillating"}


def test_summarize_tack_roundtrip(tmp_path):
    res = make_result()
    path = tmp_path / "tack.h5"
    write_result(path, res)
    s = dg.summarize(load(path))
    assert BASE_KEYS | TACK_KEYS | set(res.attrs) <= set(s)
    assert set(s) - (BASE_KEYS | TACK_KEYS | set(res.attrs)) <= {"version", "git_commit",
                                                                 "schema_version"}
    json.dumps(s, allow_nan=False)
    assert s["flip"] == "flipped" and s["y_dist"] < 1e-12
    assert s["t_reached"] == 300.0 and s["lift"] == pytest.approx(0.5)
    assert s["y_defl"] == pytest.approx(0.3, rel=1e-12)
    assert all(type(s[k]) is float for k in ("y_dist", "t1", "t2", "t3", "kappa_bar", "lift",
                                             "oscillation"))
    assert s["oscillation"] == pytest.approx(0.0, abs=1e-12) and s["oscillating"] is False
    assert dg.usable(s)


def test_summarize_flags_a_flipped_membrane_that_keeps_swinging():
    s = dg.summarize(make_result(amp=lambda t: -0.25 + 0.1 * np.sin(0.7 * t)))
    json.dumps(s, allow_nan=False)
    assert s["flip"] == "flipped" and s["oscillating"] is True
    assert s["oscillation"] == pytest.approx(0.4, rel=0.02)


def test_summarize_steady_has_no_tack_keys():
    s = dg.summarize(make_result(kind="steady", t_f=100.0))
    assert BASE_KEYS <= set(s) and not (TACK_KEYS & set(s))
    json.dumps(s, allow_nan=False)
    assert dg.usable(s)


@pytest.mark.parametrize("t_f", [0.0, 5.0, 60.0])
def test_summarize_failed_or_short_run(t_f):
    s = dg.summarize(make_result(t_f=t_f, status="failed"))
    json.dumps(s, allow_nan=False)
    assert BASE_KEYS | TACK_KEYS <= set(s)
    assert s["flip"] == "indeterminate" and not dg.usable(s)
    assert s["oscillation"] is None and s["oscillating"] is None
    if t_f == 0.0:
        assert s["t_reached"] is None and s["y_defl"] is None and s["y_dist"] is None


def test_summarize_nonfinite_frame():
    res = make_result(t_f=200.0, status="failed")
    res.series["y"][-1, 3] = np.nan
    s = dg.summarize(res)
    json.dumps(s, allow_nan=False)
    assert s["y_defl"] is None and s["y_dist"] is None and s["flip"] == "indeterminate"
    assert s["oscillation"] is None and s["oscillating"] is None


@pytest.mark.parametrize("turn", [-0.7, 0.3, 2.0])
def test_chord_frame_measures_are_rotation_invariant(turn, rng):
    """y_defl, kappa_bar and the mean deflection do not depend on the chord's angle."""
    a = chebyshev.nodes(M)
    Y = 0.3 * (1 - a ** 2) * (1 + 0.4 * a) + 0.02 * np.sin(3 * np.pi * a) * (1 - a ** 2)
    z = -1 + (1 + a + 1j * Y) * np.exp(-1j * math.radians(5.0))
    zr = -1 + (z + 1) * np.exp(1j * turn)
    ref = (dg.y_defl(z.real, z.imag), dg.kappa_bar(z.real, z.imag),
           dg.mean_deflection(z.real, z.imag))
    rot = (dg.y_defl(zr.real, zr.imag), dg.kappa_bar(zr.real, zr.imag),
           dg.mean_deflection(zr.real, zr.imag))
    np.testing.assert_allclose(rot, ref, rtol=1e-10)
    np.testing.assert_allclose(dg.deflection(zr.real, zr.imag), Y, atol=1e-14)


def test_first_down_crossing_of_a_cosine():
    t = np.linspace(0.0, 10.0, 2001)
    f = np.cos(t)
    # downward zeros at pi/2 + 2 pi k; the first after t = 3 is 5 pi / 2
    assert abs(dg.first_down_crossing(t, f, after=3.0) - 2.5 * np.pi) < 1e-5
    assert abs(dg.first_down_crossing(t, f) - 0.5 * np.pi) < 1e-5
    assert np.isnan(dg.first_down_crossing(t, f, after=8.0))
