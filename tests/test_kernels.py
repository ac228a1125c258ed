"""numba kernels against brute-force numpy references on small inputs."""
import numpy as np
import pytest

from solver import chebyshev as ch
from solver.bound_sheet import remainder_matrix, sheet_velocity_at
from solver.wake import (absorbed_elements, absorbed_history_offset, coarsen,
                         membrane_proximity, wake_self_velocity, wake_velocity_at)


def test_blob_velocities_match_numpy(rng):
    n = 7
    zw = rng.normal(size=n) + 1j * rng.normal(size=n)
    gw = rng.normal(size=n)
    d2 = rng.uniform(0.01, 0.1, size=n)
    z = rng.normal(size=5) + 1j * rng.normal(size=5)
    out = np.empty(5, dtype=complex)
    wake_velocity_at(z, zw, gw, n, d2, out)
    d = z[:, None] - zw[None, :]
    ref = (gw * np.conj(d) / (np.abs(d) ** 2 + d2)).sum(axis=1) / (2j * np.pi)
    assert np.allclose(out, ref, rtol=1e-13, atol=1e-15)
    self_v = np.empty(n, dtype=complex)
    wake_self_velocity(zw, gw, n, d2, self_v)
    d = zw[:, None] - zw[None, :]
    D2 = 0.5 * (d2[:, None] + d2[None, :])
    K = np.conj(d) / (np.abs(d) ** 2 + D2)
    np.fill_diagonal(K, 0)
    assert np.allclose(self_v, (K * gw).sum(axis=1) / (2j * np.pi), rtol=1e-13, atol=1e-15)


def test_point_vortex_limit_is_counterclockwise():
    out = np.empty(1, dtype=complex)
    wake_velocity_at(np.array([1.0 + 0j]), np.array([0j]), np.array([2 * np.pi]), 1,
                     np.array([0.0]), out)
    u, v = out[0].real, -out[0].imag
    assert abs(u) < 1e-15 and abs(v - 1.0) < 1e-15


def test_remainder_matrix_smooth_and_diagonal():
    m = 17
    a = ch.nodes(m)
    Z = a + 0.3j * (1 - a**2)
    D = ch.diff_matrix(m)
    Za, Zaa = D @ Z, D @ (D @ Z)
    R = np.empty((m, m), dtype=complex)
    da = a[:, None] - a[None, :]
    np.fill_diagonal(da, 1.0)
    inv_da = 1.0 / da
    np.fill_diagonal(inv_da, 0.0)
    remainder_matrix(Z, Za, Zaa, inv_da, R)
    i, j = 5, 6
    assert np.isclose(R[i, j], 1 / (Z[i] - Z[j]) - 1 / (Za[i] * (a[i] - a[j])), rtol=1e-12)
    # diagonal = limit of the off-diagonal expression
    h = 1e-5
    x = a[i] + h
    zx = np.polyval(np.polyfit(a, Z.imag, m - 1), x) * 1j + x
    lim = 1 / (Z[i] - zx) - 1 / (Za[i] * (a[i] - x))
    assert abs(R[i, i] - lim) < 1e-3


def test_sheet_velocity_quadrature_matches_numpy(rng):
    m = 9
    a = ch.nodes(m)
    Zn = a + 0.1j * (1 - a**2)
    q = rng.normal(size=m)
    w = ch.weights_cheb(m)
    z = np.array([2.0 + 0.5j, -0.3 - 1.0j])
    d2 = np.array([0.04, 0.01])
    out = np.empty(2, dtype=complex)
    sheet_velocity_at(z, Zn, w, q, d2, out)
    d = z[:, None] - Zn[None, :]
    ref = (w * q * np.conj(d) / (np.abs(d) ** 2 + d2[:, None])).sum(axis=1) / (2j * np.pi)
    assert np.allclose(out, ref, rtol=1e-13)


def test_coarsening_same_sign_conserves_first_moment_exactly(rng):
    n = 100
    zw = (np.linspace(3.0, 1.5, n) + 0.01j * rng.normal(size=n)).astype(complex)
    gw = rng.uniform(0.1, 1.0, size=n)
    uw = rng.normal(size=n) + 1j * rng.normal(size=n)
    G0, M0 = gw.sum(), (gw * zw).sum()
    nw, nmerge, lost = coarsen(zw, gw, uw, uw.copy(), np.zeros(n), np.zeros(n), n, 1.0 + 0j, 0.5, 0.05)
    assert nmerge > 0 and lost == 0.0
    assert abs(gw[:nw].sum() - G0) < 1e-12
    assert abs((gw[:nw] * zw[:nw]).sum() - M0) < 1e-11


def test_coarsening_conserves_circulation_and_first_moment(rng):
    n = 200
    zw = np.cumsum(np.full(n, 0.01)) + 1.0 + 0.01j * rng.normal(size=n)
    zw = zw[::-1].copy()          # oldest (farthest) first
    gw = rng.uniform(0.1, 1.0, size=n) * np.where(np.arange(n) % 50 < 25, 1, -1)
    uw = rng.normal(size=n) + 1j * rng.normal(size=n)
    up = uw.copy()
    G0, M0 = gw.sum(), (gw * zw).sum()
    z_newest, g_newest = zw[-1], gw[-1]
    nw, nmerge, lost = coarsen(zw, gw, uw, up, np.zeros(n), np.zeros(n), n, 1.0 + 0j, 0.5, 0.05)
    assert nmerge > 0 and nw == n - nmerge
    assert abs(gw[:nw].sum() - G0) < 1e-12
    # the first moment changes only through opposite-sign merges, by at most `lost`
    assert abs((gw[:nw] * zw[:nw]).sum() - M0) <= lost + 1e-11
    assert lost > 0          # the sign changes at every 25 elements give some
    # the newest element (at the trailing edge) is never merged
    assert zw[nw - 1] == z_newest and gw[nw - 1] == g_newest


def _nearest_on_polyline(z, Z):
    """Brute force: the nearest point of the node polyline, sampled finely on each panel."""
    s = np.linspace(0.0, 1.0, 20001)
    best = (np.inf, 0.0)
    for j in range(Z.size - 1):
        p = Z[j] + s * (Z[j + 1] - Z[j])
        d = np.abs(z - p)
        i = int(np.argmin(d))
        if d[i] < best[0]:
            best = (d[i], j + s[i])
    return best


def test_membrane_proximity_matches_brute_force(rng):
    m = 13
    a = ch.nodes(m)
    Z = a + 0.3j * (1 - a**2)
    zw = rng.uniform(-1.3, 1.5, size=9) + 1j * rng.uniform(-0.2, 0.6, size=9)
    dist, where = np.empty(9), np.empty(9)
    membrane_proximity(zw, 9, Z, dist, where)
    for k in range(9):
        d, w = _nearest_on_polyline(zw[k], Z)
        assert abs(dist[k] - d) < 1e-8
        assert abs(where[k] - w) < 1e-3


def test_absorbed_elements_skips_the_trailing_edge_and_far_elements():
    m = 17
    a = ch.nodes(m)
    Z = a.astype(complex)                   # flat plate on [-1, 1]
    panel = a[9] - a[8]
    zw = np.array([0.5 * (a[8] + a[9]) + 0.2j * panel,     # beside mid-chord: absorbed
                   0.5 * (a[8] + a[9]) + 0.8j * panel,     # farther than 0.5 panels: kept
                   1.0 + 1e-4 + 0j,                        # just behind the trailing edge: kept
                   -1.0 - 1e-4 + 1e-5j])                   # at the leading edge: absorbed
    gw = np.array([0.1, 0.2, 0.3, 0.4])
    dist, where, idx = np.empty(4), np.empty(4), np.zeros(4, dtype=np.int64)
    n = absorbed_elements(zw, gw, 4, Z, 0.5, dist, where, idx)
    assert sorted(idx[:n].tolist()) == [0, 3]
    assert absorbed_elements(zw, gw, 4, Z, 0.0, dist, where, idx) == 0


def test_absorbed_history_offset_is_the_image_step():
    """Gamma(alpha) rises by the element's circulation across its nearest point, over a
    width of its distance; zero at the leading edge."""
    m = 65
    a = ch.nodes(m)
    Z = a.astype(complex)
    zw = np.array([0.1 + 1e-3j])
    dist, where = np.empty(1), np.empty(1)
    membrane_proximity(zw, 1, Z, dist, where)
    out = np.empty(m)
    absorbed_history_offset(Z, where, dist, np.zeros(1), np.array([0.7]), 1,
                            np.array([0]), out)
    assert out[0] == 0.0
    arc = a + 1.0
    ref = 0.7 * (np.arctan((arc - 1.1) / 1e-3) + np.arctan(1.1 / 1e-3)) / np.pi
    assert np.allclose(out, ref, atol=1e-12)
    assert abs(out[a < 0.0].max()) < 0.7 * 0.01 and abs(out[a > 0.2].min() - 0.7) < 0.7 * 0.01


# --- the step's small kernels: the same numbers as the numpy expressions they replace ------
# (bitwise, so that a run's file does not depend on which of the two computed it)

def _c(rng, n):
    return rng.normal(size=n) + 1j * rng.normal(size=n)


def test_extrapolate_is_the_numpy_predictor_bitwise(rng):
    from solver.scheme import extrapolate
    m = 49
    for _ in range(20):
        Z1, V1, V2 = _c(rng, m), _c(rng, m), _c(rng, m)
        h, h_prev = rng.uniform(1e-4, 0.1, size=2)
        Zp, Vp = np.empty(m, dtype=complex), np.empty(m, dtype=complex)
        extrapolate(Z1, V1, V2, h, h_prev, Zp, Vp)
        dV = V1 - V2
        assert np.array_equal(Zp, Z1 + h * V1 + 0.5 * h * h * (dV / h_prev))
        assert np.array_equal(Vp, V1 + (h / h_prev) * dV)


def test_advect_is_ab2_with_blob_radii_bitwise(rng):
    from solver.wake import advect, blob_radii
    nw, h, c1, c2, zte = 150, 0.073, 1.3, 0.3, 1.0 + 0.1j
    zw, uw, up = _c(rng, nw + 5), _c(rng, nw + 5), _c(rng, nw + 5)
    r0 = rng.uniform(1e-4, 1e-2, size=nw + 5)
    out, d2 = np.full(nw + 5, 7.0 + 0j), np.full(nw + 5, 7.0)
    advect(zw, uw, up, nw, h, c1, c2, zte, 0.2, 2.0, r0, out, d2)
    ref = zw[:nw] + h * (c1 * uw[:nw] - c2 * up[:nw])
    d2ref = np.empty(nw)
    blob_radii(ref, nw, zte, 0.2, 2.0, r0, d2ref)
    assert np.array_equal(out[:nw], ref) and np.array_equal(d2[:nw], d2ref)
    assert np.all(out[nw:] == 7.0) and np.all(d2[nw:] == 7.0)     # only the live elements


def test_free_sheet_velocities_are_stream_sheet_and_birkhoff_rott_bitwise(rng):
    from solver.bound_sheet import free_sheet_velocities
    from solver.wake import blob_radii
    m, nw, zte = 49, 120, 1.0 - 0.05j
    zw, gw, r0 = _c(rng, nw), rng.normal(size=nw), rng.uniform(1e-4, 1e-2, size=nw)
    Zn, q, w = _c(rng, m), rng.normal(size=m), rng.uniform(0.01, 0.1, size=m)
    uw, d2 = np.empty(nw, dtype=complex), np.empty(nw)
    free_sheet_velocities(zw, gw, nw, Zn, w, q, zte, 0.2, 2.0, r0, d2, uw)
    d2ref = np.empty(nw)
    blob_radii(zw, nw, zte, 0.2, 2.0, r0, d2ref)
    vb, vw = np.empty(nw, dtype=complex), np.empty(nw, dtype=complex)
    sheet_velocity_at(zw, Zn, w, q, d2ref, vb)
    wake_self_velocity(zw, gw, nw, d2ref, vw)
    assert np.array_equal(d2, d2ref)
    assert np.array_equal(uw, np.conj(1.0 + vb + vw))


def test_milne_difference_is_the_projected_scaled_max(rng):
    from solver.scheme import milne_difference
    m, ni, a0, h, atol, rtol = 49, 47, 31.0, 0.05, 3e-6, 3e-5
    P = ch.lowpass_matrix(m, (m + 1) // 2)
    Zc, Ztc = _c(rng, m), _c(rng, m)
    du = 1e-3 * rng.normal(size=2 * ni)
    Zp, Vp = Zc + 1e-3 * _c(rng, m), Ztc + 1e-3 * _c(rng, m)
    dZ = np.zeros(m, dtype=complex)
    dZ[1:-1] = du[:ni] + 1j * du[ni:]
    Z, Zt = Zc - dZ, Ztc - a0 * dZ
    sz = atol + rtol * np.abs(Z)
    ref = max(np.max(np.abs(P @ (Z - Zp)) / sz), np.max(h * np.abs(P @ (Zt - Vp)) / sz))
    scratch = (np.empty(m, dtype=complex), np.empty(m, dtype=complex), np.empty(m))
    got = milne_difference(P, Zc, Ztc, du, a0, h, Zp, Vp, atol, rtol, *scratch)
    assert got == pytest.approx(ref, rel=1e-13)
