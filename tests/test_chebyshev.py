import numpy as np
import pytest

from solver import chebyshev as ch


@pytest.mark.parametrize("m", [9, 33, 65])
def test_differentiation_spectral(m):
    a = ch.nodes(m)
    f = np.sin(2 * a) + a**3
    err = np.abs(ch.diff_matrix(m) @ f - (2 * np.cos(2 * a) + 3 * a**2)).max()
    assert err < (1e-10 if m > 9 else 1e-2)


def test_quadratures():
    m = 33
    a = ch.nodes(m)
    assert abs(ch.weights_cc(m) @ np.exp(a) - (np.e - 1 / np.e)) < 1e-14
    assert abs(ch.weights_cheb(m) @ a**2 - np.pi / 2) < 1e-14


def test_interpolation_matches_function():
    m = 33
    a = ch.nodes(m)
    x = np.array([-0.5, 0.0, 0.3, -1.0])
    assert np.abs(ch.interp(np.sin(2 * a), x) - np.sin(2 * x)).max() < 1e-13


def test_circulation_matrix_exact_for_linear_density():
    # int_{-1}^{x} (1-a)/sqrt(1-a^2) da = pi - arccos x + sqrt(1-x^2)
    m = 17
    a = ch.nodes(m)
    exact = np.pi - np.arccos(a) + np.sqrt(np.clip(1 - a**2, 0, None))
    assert np.abs(ch.circulation_matrix(m) @ (1 - a) - exact).max() < 1e-13


def test_pv_identity_against_quadrature():
    # (1/pi) PV int T_2(t)/((t-x) sqrt(1-t^2)) dt = U_1(x) = 2x
    m = 17
    a = ch.nodes(m)
    T2 = 2 * a**2 - 1
    assert np.abs(ch.pv_matrix(m) @ T2 - 2 * a).max() < 1e-12
