"""Bound vortex sheet on the membrane: no penetration (eq. (6), eq:kinematic), Kutta, Kelvin.

The circulation density per unit alpha is g = gamma ds/dalpha = q(alpha)/sqrt(1-alpha^2),
q a polynomial of degree m-2 given by its nodal values q_j (the inverse-square-root
leading-edge singularity is built in). The Cauchy principal value of eq. (6) is analytic,
(1/pi) PV int T_k/((t-x) sqrt(1-t^2)) dt = U_{k-1}(x) (matrix P); the smooth remainder
1/(zeta_i - zeta_j) - 1/(zeta_a,i (alpha_i - alpha_j)) is integrated by Gauss-Chebyshev-
Lobatto quadrature (weights w_j). Unknowns: q_0..q_{m-1} and, when unsteady, the
circulation of the element shed this step (fixed by Kelvin's theorem).
"""
import numpy as np

from ._jit import jit
from .wake import INV_2PI_I, blob_radii, blob_sum, wake_self_velocity


@jit
def remainder_matrix(Z, Za, Zaa, inv_da, R):
    """R[i, j] = 1/(Z_i - Z_j) - 1/(Za_i (alpha_i - alpha_j)); diagonal Zaa_i/(2 Za_i^2).

    inv_da[i, j] = 1/(alpha_i - alpha_j) is precomputed; reciprocals in real arithmetic."""
    m = Z.size
    for i in range(m):
        za = Za[i]
        r2 = za.real * za.real + za.imag * za.imag
        izr = za.real / r2
        izi = -za.imag / r2
        for j in range(m):
            if i == j:
                R[i, j] = Zaa[i] * (izr + 1j * izi) ** 2 * 0.5
            else:
                d = Z[i] - Z[j]
                dr = d.real
                di = d.imag
                s = 1.0 / (dr * dr + di * di)
                c = inv_da[i, j]
                R[i, j] = (dr * s - izr * c) + 1j * (-di * s - izi * c)


@jit
def assemble(sa, nhat, R, P, wcheb, top, Zt, W, Kn, kelvin_rhs, unsteady, A, b):
    """Linear system A x = b for x = (q_0..q_{m-1}[, Gamma_new]).

    Rows 0..m-3: no penetration (eq. (6)) at the interior nodes; row m-2: Kutta (q(1) = 0,
    bounded gamma at the trailing edge); row m-1: the T_{m-1} coefficient of q vanishes
    (it is invisible at the collocation nodes); row m: Kelvin, sum_j w_j q_j + Gamma_new
    = -(free-sheet circulation). Kn[i] is the conjugate velocity of a unit element at
    the shedding point, evaluated at node i.
    """
    m = sa.size
    n = m + 1 if unsteady else m
    for r in range(n):
        b[r] = 0.0
        for c in range(n):
            A[r, c] = 0.0
    for r in range(m - 2):
        i = r + 1
        for j in range(m):
            A[r, j] = -P[i, j] / (2.0 * sa[i]) + (nhat[i] * (wcheb[j] * R[i, j] * INV_2PI_I)).real
        if unsteady:
            A[r, m] = (nhat[i] * Kn[i]).real
        b[r] = (nhat[i] * np.conj(Zt[i])).real - (nhat[i] * (1.0 + W[i])).real
    A[m - 2, m - 1] = 1.0
    for j in range(m):
        A[m - 1, j] = top[j]
    if unsteady:
        for j in range(m):
            A[m, j] = wcheb[j]
        A[m, m] = 1.0
        b[m] = kelvin_rhs


@jit
def mean_tangential_velocity(shat, R, wcheb, q, W, Kn, gnew, mu):
    """mu_i = Re(shat_i (1 + bound + free)) (eq. (8), eq:mu). The PV part of the bound sheet is
    purely normal (it is i times a real number over ds/dalpha), so only the smooth
    remainder enters."""
    m = shat.size
    for i in range(m):
        acc = 0j
        for j in range(m):
            acc += wcheb[j] * R[i, j] * q[j]
        w = 1.0 + acc * INV_2PI_I + W[i] + gnew * Kn[i]
        mu[i] = (shat[i] * w).real


@jit
def sheet_velocity_at(z, Zn, wcheb, q, d2, out):
    """Conjugate velocity of the bound sheet at points z off the membrane (blob-regularised
    quadrature of int g/(z - zeta) dalpha = sum_j w_j q_j/(z - zeta_j), squared radius d2[i]
    of the target element), used to advect the free sheet."""
    blob_sum(z, Zn, wcheb * q, Zn.size, np.zeros(Zn.size), d2, out)


@jit
def free_sheet_velocities(zw, gw, nw, Zn, wcheb, q, z_te, delta, taper, delta0, d2w, uw):
    """Velocities u + i v of the first nw free-sheet elements: the free stream, the bound
    sheet on the membrane Zn (`sheet_velocity_at`) and the free sheet itself (blob
    Birkhoff-Rott, `wake.wake_self_velocity`), with the blob radii at the trailing edge z_te
    (`wake.blob_radii`, written to d2w)."""
    blob_radii(zw, nw, z_te, delta, taper, delta0, d2w)
    vb = np.empty(nw, dtype=np.complex128)
    vw = np.empty(nw, dtype=np.complex128)
    sheet_velocity_at(zw[:nw], Zn, wcheb, q, d2w, vb)
    wake_self_velocity(zw, gw, nw, d2w, vw)
    for k in range(nw):
        uw[k] = np.conj(1.0 + vb[k] + vw[k])
