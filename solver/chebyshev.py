"""Chebyshev tools on the Lobatto grid alpha_j = -cos(pi j/(m-1)), j = 0..m-1.

Node 0 is the leading edge (alpha = -1), node m-1 the trailing edge (alpha = +1).
All functions return plain numpy arrays so that the numba kernels can take them.
"""
from functools import lru_cache

import numpy as np


def nodes(m):
    """Chebyshev-Lobatto nodes alpha_j = -cos(pi j/(m-1)), increasing from -1 to 1."""
    if m < 3:
        raise ValueError(f"m must be >= 3, got {m}")
    return -np.cos(np.pi * np.arange(m) / (m - 1))


def vandermonde(x, n):
    """V[j, k] = T_k(x_j) for k = 0..n-1."""
    x = np.asarray(x, dtype=float)
    V = np.empty((x.size, n))
    V[:, 0] = 1.0
    if n > 1:
        V[:, 1] = x
    for k in range(2, n):
        V[:, k] = 2.0 * x * V[:, k - 1] - V[:, k - 2]
    return V


@lru_cache(maxsize=16)
def _operators(m):
    a = nodes(m)
    V = vandermonde(a, m)
    Vinv = np.linalg.inv(V)
    # Differentiation matrix (Trefethen, Spectral Methods in MATLAB, ch. 6), for
    # nodes cos(pi j/N) and then mapped alpha -> -alpha (D changes sign, order reversed
    # is already accounted for by using alpha directly in the formula).
    N = m - 1
    c = np.ones(m)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(m)
    X = np.tile(a, (m, 1)).T
    dX = X - X.T
    D = np.outer(c, 1.0 / c) / (dX + np.eye(m))
    D -= np.diag(D.sum(axis=1))
    # Gauss-Chebyshev-Lobatto weights for int f(a)/sqrt(1-a^2) da.
    wcheb = np.full(m, np.pi / N)
    wcheb[0] *= 0.5
    wcheb[-1] *= 0.5
    # Clenshaw-Curtis weights for int f(a) da: integrate the interpolant exactly.
    k = np.arange(m)
    mom = np.zeros(m)
    even = k % 2 == 0
    mom[even] = 2.0 / (1.0 - k[even] ** 2)
    wcc = mom @ Vinv
    return a, V, Vinv, D, wcheb, wcc


def diff_matrix(m):
    """Spectral differentiation matrix D with (D f)_j = f'(alpha_j)."""
    return _operators(m)[3].copy()


def to_coeffs(m):
    """Matrix mapping nodal values to Chebyshev coefficients c_k, k = 0..m-1."""
    return _operators(m)[2].copy()


def lowpass_matrix(m, keep):
    """Projection of nodal values onto their Chebyshev modes k < keep (the rest set to 0)."""
    _, V, Vinv, _, _, _ = _operators(m)
    return V[:, :keep] @ Vinv[:keep, :]


def weights_cheb(m):
    """Weights w_j with sum_j w_j f(alpha_j) = int_{-1}^{1} f/sqrt(1-a^2) da (Lobatto)."""
    return _operators(m)[4].copy()


def weights_cc(m):
    """Clenshaw-Curtis weights: sum_j w_j f(alpha_j) = int_{-1}^{1} f da."""
    return _operators(m)[5].copy()


def interp_matrix(m, x):
    """Matrix E with E @ f = interpolant of nodal f evaluated at points x (barycentric)."""
    a = nodes(m)
    x = np.atleast_1d(np.asarray(x, dtype=float))
    w = (-1.0) ** np.arange(m)
    w[0] *= 0.5
    w[-1] *= 0.5
    E = np.zeros((x.size, m))
    for i, xi in enumerate(x):
        d = xi - a
        hit = np.nonzero(np.abs(d) < 1e-14)[0]
        if hit.size:
            E[i, hit[0]] = 1.0
        else:
            r = w / d
            E[i] = r / r.sum()
    return E


def interp(f, x):
    """Spectral interpolation of nodal values f (last axis has length m) at points x."""
    f = np.asarray(f, dtype=float)
    E = interp_matrix(f.shape[-1], x)
    return f @ E.T


def pv_matrix(m):
    """P with (P q)_i = sum_k c_k U_{k-1}(alpha_i) at all nodes, c = to_coeffs(q).

    The identity (1/pi) PV int T_k(t)/((t-x) sqrt(1-t^2)) dt = U_{k-1}(x) (U_{-1} = 0)
    makes the Cauchy principal value of the bound sheet analytic.
    """
    a = nodes(m)
    U = np.zeros((m, m))  # U[i, k] = U_{k-1}(a_i)
    if m > 1:
        U[:, 1] = 1.0
    if m > 2:
        U[:, 2] = 2.0 * a
    for k in range(3, m):
        U[:, k] = 2.0 * a * U[:, k - 1] - U[:, k - 2]
    return U @ to_coeffs(m)


def circulation_matrix(m):
    """G with (G q)_j = Gamma(alpha_j) = int_{-1}^{alpha_j} q(a)/sqrt(1-a^2) da.

    With a = cos(phi): int_{-1}^{x} T_k/sqrt(1-a^2) da = pi - phi (k = 0) and
    -sin(k phi)/k (k >= 1), phi = arccos(x).
    """
    a = nodes(m)
    phi = np.arccos(np.clip(a, -1.0, 1.0))
    S = np.empty((m, m))
    S[:, 0] = np.pi - phi
    for k in range(1, m):
        S[:, k] = -np.sin(k * phi) / k
    return S @ to_coeffs(m)


def top_mode_row(m):
    """Row r with r @ q = c_{m-1}, the coefficient of T_{m-1} (invisible to collocation)."""
    return to_coeffs(m)[m - 1].copy()
