"""Free vortex sheet (wake): regularised point vortices shed from the trailing edge.

Velocities are returned as complex conjugates u - i v (the paper's convention, eq. (5)).
A Krasny blob of radius delta regularises the kernel:
    u - i v = Gamma conj(z - z0) / (2 pi i (|z - z0|^2 + delta^2)).
Elements are stored oldest first; the newest (just shed) element is last.
"""
import numpy as np

from ._jit import jit

INV_2PI_I = 1.0 / (2j * np.pi)


@jit
def blob(d, delta2):
    """conj(d) / (|d|^2 + delta^2): regularised 1/d."""
    return np.conj(d) / (d.real * d.real + d.imag * d.imag + delta2)


@jit
def blob_radii(zw, nw, z_te, delta, taper, delta0, d2):
    """Squared blob radii d2[k] = delta0_k^2 + delta^2 (1 - exp(-(|z_k - z_TE|/taper)^2)).

    The regularisation is tapered towards the trailing edge so that the body feels the
    newly shed vorticity almost as point vortices (docs/method.md, Wagner test). Its floor
    delta0_k is per element, set when the element is shed (`Simulation._delta0`)."""
    for k in range(nw):
        d = abs(zw[k] - z_te)
        if taper > 0.0:
            d2[k] = delta0[k] * delta0[k] + delta * delta * (1.0 - np.exp(-(d / taper) ** 2))
        else:
            d2[k] = delta0[k] * delta0[k] + delta * delta


@jit
def blob_sum(z, zs, g, ns, d2_source, d2_target, out):
    """out[i] = sum_k g_k conj(z_i - zs_k) / (2 pi i (|z_i - zs_k|^2 + d2_source[k] + d2_target[i])).

    In real arithmetic: conj(d)/(2 pi i) = (-dy - i dx)/(2 pi)."""
    c = 1.0 / (2.0 * np.pi)
    for i in range(z.size):
        xr = z[i].real
        xi = z[i].imag
        dt2 = d2_target[i]
        ar = 0.0
        ai = 0.0
        for k in range(ns):
            dx = xr - zs[k].real
            dy = xi - zs[k].imag
            s = g[k] * c / (dx * dx + dy * dy + d2_source[k] + dt2)
            ar -= dy * s
            ai -= dx * s
        out[i] = ar + 1j * ai


@jit
def wake_velocity_at(z, zw, gw, nw, d2, out):
    """out[i] = conjugate velocity induced at z[i] by the first nw wake elements."""
    blob_sum(z, zw, gw, nw, d2, np.zeros(z.size), out)


@jit
def wake_self_velocity(zw, gw, nw, d2, out):
    """out[k] = conjugate velocity at element k induced by the other elements (blob BR)."""
    # conj(d)/(|d|^2 + d2)/(2 pi i) = (-dy - i dx)/(2 pi (|d|^2 + d2)), in real arithmetic;
    # the pair kernel is antisymmetric, so each pair is computed once.
    ur = np.zeros(nw)
    ui = np.zeros(nw)
    c = 1.0 / (2.0 * np.pi)
    for k in range(nw):
        xk = zw[k].real
        yk = zw[k].imag
        for l in range(k + 1, nw):
            dx = xk - zw[l].real
            dy = yk - zw[l].imag
            s = c / (dx * dx + dy * dy + 0.5 * (d2[k] + d2[l]))
            vr = -dy * s
            vi = -dx * s
            ur[k] += gw[l] * vr
            ui[k] += gw[l] * vi
            ur[l] -= gw[k] * vr
            ui[l] -= gw[k] * vi
    for k in range(nw):
        out[k] = ur[k] + 1j * ui[k]


@jit
def coarsen(zw, gw, uw, uw_prev, r0, nw, z_te, dmin, eps):
    """Merge adjacent elements far from the trailing edge.

    Elements k, k+1 (adjacent in shedding order, the newest never) merge when both lie
    farther than `dmin` from the trailing edge and their distance is below
    eps * (distance of k from the trailing edge). Total circulation is conserved exactly
    (so Kelvin is unaffected). Same-sign pairs go to the circulation-weighted centroid,
    which also conserves the first moment sum(Gamma z) exactly. Opposite-sign pairs
    (the tiny, sign-alternating elements shed in near-steady flow) go to the
    |Gamma|-weighted centroid; the first moment then changes by 2ab(z_1 - z_2)/(a + b)
    (a, b the two |Gamma|), whose modulus is returned summed as `dipole_lost`.
    Velocities are averaged with the same weights; the radius floor r0 is the larger one.
    Returns (new nw, number of merges, dipole_lost).
    """
    if nw < 3:
        return nw, 0, 0.0
    nmerge = 0
    dipole_lost = 0.0
    out = 0
    k = 0
    while k < nw:
        if k + 1 < nw - 1:
            a = zw[k]
            b = zw[k + 1]
            da = abs(a - z_te)
            db = abs(b - z_te)
            ga = gw[k]
            gb = gw[k + 1]
            if da > dmin and db > dmin and abs(a - b) < eps * da:
                if ga * gb > 0.0:
                    wa = ga / (ga + gb)
                else:
                    s = abs(ga) + abs(gb)
                    wa = abs(ga) / s if s > 0.0 else 0.5
                    if s > 0.0:
                        dipole_lost += 2.0 * abs(ga) * abs(gb) * abs(a - b) / s
                wb = 1.0 - wa
                zw[out] = wa * a + wb * b
                uw[out] = wa * uw[k] + wb * uw[k + 1]
                uw_prev[out] = wa * uw_prev[k] + wb * uw_prev[k + 1]
                r0[out] = max(r0[k], r0[k + 1])
                gw[out] = ga + gb
                nmerge += 1
                out += 1
                k += 2
                continue
        zw[out] = zw[k]
        gw[out] = gw[k]
        uw[out] = uw[k]
        uw_prev[out] = uw_prev[k]
        r0[out] = r0[k]
        out += 1
        k += 1
    return out, nmerge, dipole_lost
