"""Pressure jump (eq. (7), eq:pressure) and forces (appendix C, eqs. (C1)-(C6)).

Eq. (7) is d[p]/dalpha = d_t g + d_alpha(gamma (mu - tau)) with g = gamma ds/dalpha,
because d_alpha tau - nu kappa ds/dalpha = d_t(ds/dalpha). We integrate it from the
leading edge:
    [p](alpha) = d_t Gamma(alpha) + (mu - tau) gamma,   Gamma(alpha) = int_{-1}^{alpha} g.
With discrete shedding (gamma = 0 at the trailing edge) this is the form consistent with
the shed circulation; it gives [p](1) = dGamma_b/dt, which vanishes in steady flow
(docs/method.md explains why integrating from [p](1) = 0 would bias the unsteady lift).
"""
import numpy as np

from ._jit import jit


@jit
def pressure_jump(Gt, mu, tau, q, sq, sa, p, ps):
    """[p] at the nodes (p[0] = NaN: [p] ~ (1+alpha)^(-1/2)) and the bounded ps = [p] sqrt(1-alpha^2)."""
    m = q.size
    for i in range(m):
        ps[i] = Gt[i] * sq[i] + (mu[i] - tau[i]) * q[i] / sa[i]
        if sq[i] > 0.0:
            p[i] = Gt[i] + (mu[i] - tau[i]) * q[i] / (sq[i] * sa[i])
        elif i == m - 1:
            p[i] = Gt[i]  # q = 0 at the trailing edge (Kutta)
        else:
            p[i] = np.nan


@jit
def forces(ps, nhat, shat, sa, wcheb, q):
    """(F, F_noLES) as complex numbers drag + i lift (eq. (C5), eq:ftot).

    Pressure part: int -[p] nhat ds/dalpha dalpha = sum_j w_j (-ps_j nhat_j sa_j) with the
    Gauss-Chebyshev-Lobatto weights (alpha = -cos phi, as in eq. (C5)). Leading-edge suction
    (eq. (C4), eq:FLES, in arc-length form): gamma ~ c/sqrt(s) near the LE with
    c^2 = q_0^2/(2 sa_0), F_LES = -(pi/4) c^2 shat_0 = -(pi/8) q_0^2/sa_0 shat_0, which is the paper's -(pi/8) v_{-1}^2 shat_{-1} at sa = 1.
    """
    F = 0j
    for j in range(ps.size):
        F += -wcheb[j] * ps[j] * nhat[j] * sa[j]
    Fles = -(np.pi / 8.0) * q[0] * q[0] / sa[0] * shat[0]
    return F + Fles, F
