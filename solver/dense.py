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

from .scheme import hermite, lagrange_weights
from .simulation import frame_row


class DenseOutput:
    """The last three accepted steps' flow and free-sheet diagnostics of `sim`, and the frames
    between them. `accepted` after every accepted step (and once at the start); its state is
    part of a checkpoint (`get_state`)."""

    def __init__(self, sim, breakpoints=()):
        self.sim = sim
        self.breakpoints = list(breakpoints)
        self.steps = []     # (t, flow diagnostics, sheet diagnostics), oldest first

    def accepted(self):
        sim = self.sim
        self.steps = self.steps[-2:] + [(sim.t, sim.flow_diagnostics(), sim.sheet_diagnostics())]

    def frame_at(self, T):
        """The frame at T, in (t_n, t_{n+1}] of the last accepted step."""
        sim = self.sim
        t1 = sim.t
        if T == t1:
            return sim.frame()
        t0 = self.steps[-2][0]
        if not t0 < T < t1:
            raise ValueError(f"t = {T} is not within the last step [{t0}, {t1}]")
        Z = hermite(sim.Z2, sim.V2, sim.Z1, sim.V1, sim.h_prev, (T - t0) / (t1 - t0))
        near = self.steps[-1] if T - t0 > t1 - T else self.steps[-2]
        return frame_row(T, sim.shape_diagnostics(Z, sim.stretch(Z)), self.flow_at(T), near[2])

    def flow_at(self, T):
        """The flow diagnostics at T: quadratic through the last three steps, linear through
        the last two when there are two or a breakpoint lies in (t_{n-1}, t_n]."""
        pts = self.steps[-3:]
        if len(pts) == 3 and any(pts[0][0] < b <= pts[1][0] for b in self.breakpoints):
            pts = pts[1:]
        w = lagrange_weights([p[0] for p in pts], T)
        return {k: sum(wi * p[1][k] for wi, p in zip(w, pts)) for k in pts[-1][1]}

    def get_state(self):
        """The steps as JSON values (a checkpoint's loop position)."""
        return [[t, _json(flow), _json(sheet)] for t, flow, sheet in self.steps]

    def set_state(self, state):
        self.steps = [(t, _arrays(flow), sheet) for t, flow, sheet in state]


def _json(d):
    """A dict of floats, ints and float arrays as JSON values (floats round-trip exactly)."""
    return {k: v.tolist() if isinstance(v, np.ndarray) else v.item() if isinstance(
        v, np.generic) else v for k, v in d.items()}


def _arrays(d):
    return {k: np.array(v) if isinstance(v, list) else v for k, v in d.items()}
