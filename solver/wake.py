"""Free vortex sheet (wake): regularised point vortices shed from the trailing edge.

Velocities are returned as complex conjugates u - i v (the paper's convention, eq. 6).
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
    """Squared blob radii d2[k] = delta0^2 + delta^2 (1 - exp(-(|z_k - z_TE|/taper)^2)).

    The regularisation is tapered towards the trailing edge so that the body feels the
    newly shed vorticity almost as point vortices (docs/method.md, Wagner test)."""
    for k in range(nw):
        d = abs(zw[k] - z_te)
        if taper > 0.0:
            d2[k] = delta0 * delta0 + delta * delta * (1.0 - np.exp(-(d / taper) ** 2))
        else:
            d2[k] = delta0 * delta0 + delta * delta


@jit
def wake_velocity_at(z, zw, gw, nw, d2, out):
    """out[i] = conjugate velocity induced at z[i] by the first nw wake elements."""
    c = 1.0 / (2.0 * np.pi)
    for i in range(z.size):
        xr = z[i].real
        xi = z[i].imag
        ar = 0.0
        ai = 0.0
        for k in range(nw):
            dx = xr - zw[k].real
            dy = xi - zw[k].imag
            s = gw[k] * c / (dx * dx + dy * dy + d2[k])
            ar -= dy * s
            ai -= dx * s
        out[i] = ar + 1j * ai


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
def coarsen(zw, gw, uw, uw_prev, nw, z_te, dmin, eps):
    """Merge adjacent same-sign elements far from the trailing edge.

    Elements k, k+1 (adjacent in shedding order) merge when both lie farther than `dmin`
    from the trailing edge, their circulations have the same sign, and their distance
    is below eps * (distance of k from the trailing edge). The merged element sits at
    the circulation-weighted centroid, so total circulation and its first moment
    sum(Gamma z) are conserved exactly; its velocities are weighted the same way.
    Returns (new nw, number of merges, circulation carried by merged elements).
    """
    if nw < 3:
        return nw, 0, 0.0
    nmerge = 0
    merged_circ = 0.0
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
            if (da > dmin and db > dmin and ga * gb > 0.0
                    and abs(a - b) < eps * da):
                g = ga + gb
                zw[out] = (ga * a + gb * b) / g
                uw[out] = (ga * uw[k] + gb * uw[k + 1]) / g
                uw_prev[out] = (ga * uw_prev[k] + gb * uw_prev[k + 1]) / g
                gw[out] = g
                merged_circ += abs(g)
                nmerge += 1
                out += 1
                k += 2
                continue
        zw[out] = zw[k]
        gw[out] = gw[k]
        uw[out] = uw[k]
        uw_prev[out] = uw_prev[k]
        out += 1
        k += 1
    return out, nmerge, merged_circ
