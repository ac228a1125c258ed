"""Geometry of the node polyline zeta(alpha_j): how the membrane folds, how close it comes
to itself, and whether it crosses itself.

A membrane without contact forces cannot describe itself passing through itself: a solved
step whose polyline crosses itself is rejected like a failed solve (`CROSSED_REASON`).
"""
import numpy as np

from ._jit import jit

#: Why a run stopped when no step could avoid the membrane crossing itself.
CROSSED_REASON = "the membrane crosses itself"


@jit
def turn_max(Z):
    """The largest turning angle between adjacent panels of the node polyline Z, and the
    index of its node (pi: the membrane folds back on itself between two nodes)."""
    m = Z.size
    best, jbest = -1.0, 1
    for j in range(1, m - 1):
        turn = abs(np.angle((Z[j + 1] - Z[j]) / (Z[j] - Z[j - 1])))
        if turn > best:
            best, jbest = turn, j
    return best, jbest


@jit
def _cross(a, b, c):
    """Twice the signed area of the triangle a, b, c."""
    return (b.real - a.real) * (c.imag - a.imag) - (b.imag - a.imag) * (c.real - a.real)


@jit
def _point_segment(p, a, b):
    """Distance from p to the segment [a, b]."""
    d = b - a
    dd = d.real * d.real + d.imag * d.imag
    s = 0.0
    if dd > 0.0:
        s = min(1.0, max(0.0, ((p.real - a.real) * d.real + (p.imag - a.imag) * d.imag) / dd))
    return abs(p - (a + s * d))


@jit
def _panels_cross(a, b, c, d):
    """Whether the segments [a, b] and [c, d] meet."""
    c1, c2 = _cross(a, b, c), _cross(a, b, d)
    c3, c4 = _cross(c, d, a), _cross(c, d, b)
    return c1 * c2 <= 0.0 and c3 * c4 <= 0.0 and (c1 != 0.0 or c2 != 0.0)


@jit
def _apart(a, b, c, d, reach):
    """Whether the bounding boxes of [a, b] and [c, d] are more than reach apart."""
    return (min(a.real, b.real) - max(c.real, d.real) > reach
            or min(c.real, d.real) - max(a.real, b.real) > reach
            or min(a.imag, b.imag) - max(c.imag, d.imag) > reach
            or min(c.imag, d.imag) - max(a.imag, b.imag) > reach)


@jit
def crosses_itself(Z):
    """Whether two panels of the node polyline Z that share no node meet (`self_gap` is 0):
    the membrane has passed through itself, which a membrane without contact forces cannot
    describe."""
    m = Z.size
    # a polyline that advances along its chord at every node is a graph over the chord,
    # and a graph cannot meet itself: the usual case costs O(m)
    u = Z[m - 1] - Z[0]
    for k in range(m - 1):
        dz = Z[k + 1] - Z[k]
        if dz.real * u.real + dz.imag * u.imag <= 0.0:
            return self_gap(Z)[0] == 0.0
    return False


@jit
def self_gap(Z):
    """How close the node polyline Z comes to itself: (smallest distance between two panels
    that share no node, over the shorter one's length, 0 when they meet (`crosses_itself`);
    i, j: the two panels, i < j). (inf, -1, -1) for fewer than four nodes."""
    m = Z.size
    best, ib, jb = np.inf, -1, -1
    for i in range(m - 3):
        a, b = Z[i], Z[i + 1]
        la = abs(b - a)
        for j in range(i + 2, m - 1):
            c, d = Z[j], Z[j + 1]
            if best < np.inf and _apart(a, b, c, d, best * la):
                continue       # farther apart than best * la >= best * h: cannot improve it
            h = min(la, abs(d - c))
            if _panels_cross(a, b, c, d):
                return 0.0, i, j
            g = min(min(_point_segment(a, c, d), _point_segment(b, c, d)),
                    min(_point_segment(c, a, b), _point_segment(d, a, b))) / h
            if g < best:
                best, ib, jb = g, i, j
    return best, ib, jb
