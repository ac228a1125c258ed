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
def advect(zw, uw, uw_prev, nw, h, c1, c2, z_te, delta, taper, delta0, zw_out, d2_out):
    """zw_out = zw + h (c1 uw - c2 uw_prev) for the first nw elements (variable-step
    Adams-Bashforth 2 on their velocities uw = u + i v), and their squared blob radii at the
    new positions (`blob_radii`, trailing edge at z_te) in d2_out."""
    for k in range(nw):
        zw_out[k] = zw[k] + h * (c1 * uw[k] - c2 * uw_prev[k])
    blob_radii(zw_out, nw, z_te, delta, taper, delta0, d2_out)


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
def coarsen(zw, gw, uw, uw_prev, r0, tw, nw, z_te, dmin, eps):
    """Merge adjacent elements far from the trailing edge.

    Elements k, k+1 (adjacent in shedding order, the newest never) merge when both lie
    farther than `dmin` from the trailing edge and their distance is below
    eps * (distance of k from the trailing edge). Total circulation is conserved exactly
    (so Kelvin is unaffected). Same-sign pairs go to the circulation-weighted centroid,
    which also conserves the first moment sum(Gamma z) exactly. Opposite-sign pairs
    (the tiny, sign-alternating elements shed in near-steady flow) go to the
    |Gamma|-weighted centroid; the first moment then changes by 2ab(z_1 - z_2)/(a + b)
    (a, b the two |Gamma|), whose modulus is returned summed as `dipole_lost`.
    Velocities are averaged with the same weights; the radius floor r0 is the larger one
    and the shed time tw the earlier one.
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
                tw[out] = min(tw[k], tw[k + 1])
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
        tw[out] = tw[k]
        out += 1
        k += 1
    return out, nmerge, dipole_lost


@jit
def membrane_proximity(zw, nw, Z, dist, where):
    """Distance of each free-sheet element to the membrane.

    For k < nw: dist[k] is the distance from zw[k] to the polyline through the nodes Z, and
    where[k] = j + s (0 <= s <= 1) locates the nearest point on it, between nodes j and j + 1
    in node-index units: 0 is the leading edge, Z.size - 1 the trailing edge.
    """
    m = Z.size
    for k in range(nw):
        zr = zw[k].real
        zi = zw[k].imag
        best = np.inf
        bw = 0.0
        for j in range(m - 1):
            ar = Z[j].real
            ai = Z[j].imag
            dr = Z[j + 1].real - ar
            di = Z[j + 1].imag - ai
            L2 = dr * dr + di * di
            s = ((zr - ar) * dr + (zi - ai) * di) / L2 if L2 > 0.0 else 0.0
            s = min(max(s, 0.0), 1.0)
            er = zr - ar - s * dr
            ei = zi - ai - s * di
            e2 = er * er + ei * ei
            if e2 < best:
                best = e2
                bw = j + s
        dist[k] = np.sqrt(best)
        where[k] = bw


@jit
def absorbed_elements(zw, gw, nw, Z, ratio, dist, where, out):
    """Elements that have come back against the membrane: nearest point not the trailing
    edge (where the sheet leaves the body) and distance below `ratio` times the length of
    the nearest membrane panel. Writes their indices into out; returns how many."""
    membrane_proximity(zw, nw, Z, dist, where)
    m = Z.size
    n = 0
    for k in range(nw):
        w = where[k]
        if w >= m - 1 or gw[k] == 0.0:
            continue
        j = min(int(w), m - 2)
        if dist[k] < ratio * abs(Z[j + 1] - Z[j]):
            out[n] = k
            n += 1
    return n


@jit
def absorbed_history_offset(Z, where, dist, radius, gamma, n, idx, out):
    """Change of Gamma(alpha_j) = int_-1^alpha_j g when the elements idx[:n] join the bound sheet.

    An element of circulation G at distance d from a straight wall induces there the image
    sheet of circulation -G spread as a Cauchy profile of width d about the nearest point;
    once the element is part of the sheet that image is gone, so Gamma(alpha) downstream of
    the nearest point rises by G: out_j = sum G (atan((s_j - s*) / d_eff) + atan(s* / d_eff)) / pi,
    s_j the arc length of node j from the leading edge, s* that of the nearest point and
    d_eff^2 = d^2 + radius^2 (zero at the leading edge, where Gamma is zero by definition).
    """
    m = Z.size
    arc = np.empty(m)
    arc[0] = 0.0
    for j in range(1, m):
        arc[j] = arc[j - 1] + abs(Z[j] - Z[j - 1])
    for j in range(m):
        out[j] = 0.0
    for i in range(n):
        k = idx[i]
        w = where[k]
        j0 = min(int(w), m - 2)
        s0 = arc[j0] + (w - j0) * (arc[j0 + 1] - arc[j0])
        de = np.sqrt(dist[k] * dist[k] + radius[k] * radius[k])
        for j in range(m):
            out[j] += gamma[k] * (np.arctan((arc[j] - s0) / de) + np.arctan(s0 / de)) / np.pi


@jit
def nearest_beside(zw, nw, Z, dist, where):
    """Index of the element nearest the membrane among those whose nearest membrane point
    is not the trailing edge (`membrane_proximity` fills dist and where), or -1."""
    membrane_proximity(zw, nw, Z, dist, where)
    m = Z.size
    best = -1
    for k in range(nw):
        if where[k] < m - 1 and (best < 0 or dist[k] < dist[best]):
            best = k
    return best
