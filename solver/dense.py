"""Dense output: saved frames between accepted steps (`Numerics.dense`).

With dense output the adaptive steps do not land on the save times; a frame at a save time T
between the accepted steps t_n < T < t_{n+1} is built from the two states around it, each part
of the row (`simulation.frame_row`) by the rule that suits it:
  * the membrane (x, y, and what its shape alone fixes: theta, chord, the tension, turning
    angle and self-gap of `Simulation.fold`): the cubic Hermite interpolant of zeta from zeta
    and d_t zeta at t_n and t_{n+1} (`scheme.hermite`), its stretch recomputed from it;
  * the flow (pressure jump, bound vorticity, forces, bound circulation): the quadratic
    through the last three accepted steps (`scheme.lagrange_weights`), the linear through the
    last two where a breakpoint of the kinematics lies between the first two;
  * the counts and picks of free-sheet elements (n_wake, n_absorbed, the element nearest the
    membrane): the nearer of the two accepted steps, as they change by whole elements.
All three are accurate to O(h^3), the order of the step's local error. The free-sheet
snapshots are not interpolated: the steps land on their times (`solver.runner`), where the
elements are the scheme's own (their set changes between steps by shedding, coarsening and
absorption).
"""
import numpy as np

from .scheme import lagrange_weights
from .simulation import frame_row


class DenseOutput:
    """The last three accepted steps' flow and free-sheet diagnostics of `sim`, and the frames
    between them. `accepted` after every accepted step (and once at the start); its state is
    part of a checkpoint (`get_state`)."""

    def __init__(self, sim, breakpoints=()):
        self.sim = sim
        self.breakpoints = list(breakpoints)
        self.steps = []     # (t, `Simulation.flow_vector`, sheet diagnostics), oldest first
        self._Za = np.empty(sim.m, dtype=np.complex128)
        self._sa = np.empty(sim.m)

    def accepted(self):
        sim = self.sim
        self.steps = self.steps[-2:] + [(sim.t, sim.flow_vector(), sim.sheet_diagnostics())]

    def frame_at(self, T):
        """The frame at T, in (t_n, t_{n+1}] of the last accepted step."""
        sim = self.sim
        t1 = sim.t
        if T == t1:
            return sim.frame()
        t0 = self.steps[-2][0]
        if not t0 < T < t1:
            raise ValueError(f"t = {T} is not within the last step [{t0}, {t1}]")
        shape = sim.interpolated_shape((T - t0) / (t1 - t0), self._Za, self._sa)
        near = self.steps[-1] if T - t0 > t1 - T else self.steps[-2]
        return frame_row(T, shape, sim.flow_diagnostics(self.flow_at(T)), near[2])

    def flow_at(self, T):
        """The flow at T (a `Simulation.flow_vector`): quadratic through the last three
        steps, linear through the last two when there are two or a breakpoint lies in
        (t_{n-1}, t_n]."""
        pts = self.steps[-3:]
        if len(pts) == 3 and any(pts[0][0] < b <= pts[1][0] for b in self.breakpoints):
            pts = pts[1:]
        w = lagrange_weights([p[0] for p in pts], T)
        v = w[0] * pts[0][1]
        for wi, p in zip(w[1:], pts[1:]):
            v += wi * p[1]
        return v

    def get_state(self):
        """The steps as JSON values (a checkpoint's loop position)."""
        return [[t, flow.tolist(), _json(sheet)] for t, flow, sheet in self.steps]

    def set_state(self, state):
        self.steps = [(t, np.array(flow), sheet) for t, flow, sheet in state]


def _json(d):
    """A dict of floats, ints and float arrays as JSON values (floats round-trip exactly)."""
    return {k: v.tolist() if isinstance(v, np.ndarray) else v.item() if isinstance(
        v, np.generic) else v for k, v in d.items()}
