"""Direct Newton solve of the steady, wake-free problem (docs/method.md)."""
import numpy as np

from .membrane import evaluate, jacobian, make_work, membrane_phys, no_free_sheet, operators, rest_history


def steady_solve(R3, T0, zte, Z_guess, numerics, tol=1e-11, maxit=40):
    """Direct Newton solve of the steady, wake-free problem (docs/method.md).

    Steady flow past the membrane with the starting vortex at infinity: no free sheet,
    Kutta at the trailing edge, bound circulation free, [p] = mu gamma, and
    -d_alpha(T shat) + [p] ds/dalpha nhat = 0. Returns (Z, converged, residual norm).
    """
    m = numerics.m
    ops = operators(m)
    work = make_work(m)
    Z = np.asarray(Z_guess, dtype=np.complex128)
    u = np.concatenate([Z[1:-1].real, Z[1:-1].imag])
    n = u.size
    F = np.empty(n)
    J = np.empty((n, n))
    hist = rest_history(np.zeros(m, dtype=np.complex128))
    wake = no_free_sheet()
    phys = membrane_phys(0.0, R3, T0, numerics)

    def resid(v):
        evaluate(v, zte, ops, hist, wake, phys, False, work, F)
        return F.copy()

    def within_tol(step):
        return np.max(np.abs(step)) < tol * max(1.0, np.max(np.abs(u)))

    r = resid(u)
    norm = np.linalg.norm(r)
    for _ in range(maxit):
        jacobian(u, zte, ops, hist, wake, phys, False, work, r, J)
        try:
            du = np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            return u_to_Z(u, zte), False, norm
        lam = 1.0
        while lam > 1e-3:
            v = u - lam * du
            rv = resid(v)
            nv = np.linalg.norm(rv)
            if np.isfinite(nv) and nv < norm * (1 - 1e-4 * lam) or nv < 1e-13:
                break
            lam *= 0.5
        else:
            # no decrease: at the residual's round-off floor the full step is within tolerance
            return u_to_Z(u, zte), bool(within_tol(du)), norm
        u, r, norm = v, rv, nv
        if within_tol(lam * du):
            return u_to_Z(u, zte), True, norm
    return u_to_Z(u, zte), False, norm


def u_to_Z(u, zte):
    ni = u.size // 2
    Z = np.empty(ni + 2, dtype=np.complex128)
    Z[0] = -1.0
    Z[-1] = zte
    Z[1:-1] = u[:ni] + 1j * u[ni:]
    return Z
