"""Flow solver against classical steady results (thin-aerofoil and circular-arc theory)."""
import numpy as np
import pytest

from solver import chebyshev as ch
from solver.api import flow_on_shape


def plate(m, A):
    a = ch.nodes(m)
    return -1.0 + (a + 1.0) * np.exp(-1j * A)


def arc(m, h, A):
    """Circular arc of sagitta h through (-1, 0) and (1, 0), rotated to angle -A about the LE."""
    a = ch.nodes(m)
    R = (1 + h * h) / (2 * h)
    half = np.arcsin(1.0 / R)
    ang = np.pi / 2 + half * (-a)
    Z = R * np.cos(ang) + 1j * (h - R + R * np.sin(ang))
    Z = (Z - Z[0]) * np.exp(-1j * A) - 1.0
    return Z


@pytest.mark.parametrize("m", [17, 33, 65])
@pytest.mark.parametrize("A_deg", [1.0, 5.0, 20.0])
def test_flat_plate_lift_drag_circulation(m, A_deg):
    A = np.deg2rad(A_deg)
    r = flow_on_shape(plate(m, A))
    L = 2 * np.pi * np.sin(A)
    assert abs(r["lift"] / L - 1) < 1e-6
    assert abs(r["drag"]) < 1e-6 * L
    # Kutta-Joukowski: steady lift = -Gamma_b, Gamma_b = -2 pi sin A
    assert abs(r["gamma_bound"] / (-L) - 1) < 1e-6


@pytest.mark.parametrize("A_deg", [2.0, 10.0])
def test_leading_edge_suction_normalisation(A_deg):
    # flat plate: pressure gives the normal force 2 pi sin A cos A, suction 2 pi sin^2 A
    A = np.deg2rad(A_deg)
    r = flow_on_shape(plate(33, A))
    Fp = r["drag_noLES"] + 1j * r["lift_noLES"]
    Fs = (r["drag"] - r["drag_noLES"]) + 1j * (r["lift"] - r["lift_noLES"])
    assert abs(abs(Fp) / (2 * np.pi * np.sin(A) * np.cos(A)) - 1) < 1e-8
    assert abs(abs(Fs) / (2 * np.pi * np.sin(A) ** 2) - 1) < 1e-8
    # suction points upstream along the plate: -shat_LE
    assert abs(np.angle(Fs) - np.angle(-np.exp(-1j * A))) < 1e-8


@pytest.mark.parametrize("m", [33, 65])
@pytest.mark.parametrize("h,A_deg", [(0.1, 0.0), (0.2, 5.0), (0.4, 10.0)])
def test_circular_arc_lift(m, h, A_deg):
    A = np.deg2rad(A_deg)
    r = flow_on_shape(arc(m, h, A))
    L = 2 * np.pi * (h * np.cos(A) + np.sin(A))
    assert abs(r["lift"] / L - 1) < 1e-6
    assert abs(r["drag"]) < 1e-6 * L


def test_pressure_vanishes_at_trailing_edge_and_is_negative():
    r = flow_on_shape(arc(33, 0.2, np.deg2rad(5)))
    assert abs(r["p"][-1]) < 1e-12
    assert np.all(r["p"][1:-1] < 0)
