"""The time step of a run: one `Stepper` owns it, a control proposes it.

`Stepper.step(target)` is the only place that accepts or rejects: it attempts the control's
proposal (`Simulation.attempt`, no side effects), accepts an attempt whose solve converged and
whose scaled local error is at most 1 (`Simulation.commit`), and otherwise rejects it
(`Simulation.reject`) and asks the control what to try instead, or ends the run. Two controls:

`AdaptiveSteps`, a PI controller on the local error estimate. The estimate of
`scheme.BDF2.local_error` is O(h^3) (BDF2 is second order), scaled so that 1 means "at
tolerance". After an accepted step with estimate e_n the next step is

    h_{n+1} = min(h_n * max(SAFETY * e_n^(-0.7/3) * e_{n-1}^(0.4/3), SHRINK_MIN), GROW_MAX h_n)

(the PI controller of Gustafsson; Hairer & Wanner, Solving ODEs II, sec. IV.8); a rejected
step (error above tolerance, or a failed solve: e = inf) retries with
h * max(SHRINK_MIN, SAFETY * e^(-1/3)), and the run ends when the rejected step was already
dt_min. GROW_MAX < 1 + sqrt(2) keeps variable-step BDF2 zero-stable. A proposed growth
below HOLD is not taken, so that calm stretches run at a constant step and the quasi-Newton
Jacobian stays valid.

With dense output (`Numerics.dense`) the steps need not land on the save times, and two
bounds keep long steps honest: the free sheet's, `Simulation.sheet_step` (the newest
element moves at most SHEET_SPACING blob radii away from the trailing edge per step: the
sheet is shed no coarser than it is resolved), and the trailing-edge grid laid out at most
GRID_STEPS steps ahead (a far target would lay out thousands of positions each time the
step changes).

`FixedSteps`, the constant proposal dt with no error estimate: a failed solve is retried as
two half steps, at most `max_halvings` deep, so the run stays on the grid t_start + n dt.
"""
import math

from .simulation import PhysicsFailure

SAFETY = 0.9
GROW_MAX = 2.0
SHRINK_MIN = 0.2
HOLD = 1.2
_K = 3.0
SHEET_SPACING = 1.0
GRID_STEPS = 64
_EPS = 1e-10


class Plan:
    """A proposed step: its size, the parts it is taken in (a stack of (h, halvings), the
    next part last) and whether its last part ends on the target."""
    __slots__ = ("size", "parts", "lands")

    def __init__(self, size, parts, lands):
        self.size, self.parts, self.lands = size, parts, lands


class AdaptiveSteps:
    """Error-controlled steps that land exactly on the target; its state is part of a
    checkpoint (`get_state`). `dense`: the bounds of dense output (module docstring)."""

    estimates = True

    def __init__(self, h0, dt_min, dt_max, dense=False):
        self.dt_min, self.dt_max = float(dt_min), float(dt_max)
        self.dense = bool(dense)
        self.h = min(max(float(h0), self.dt_min), self.dt_max)
        self.err_prev = 1.0

    def plan(self, sim, target):
        """Even steps to the target, the first at most the controller's step and GROW_MAX
        times the previous one: no slivers, few step changes."""
        h = self.h
        if sim.h_prev is not None:
            h = min(h, GROW_MAX * sim.h_prev)
        if self.dense:
            h = max(min(h, SHEET_SPACING * sim.sheet_step()), self.dt_min)
        r = target - sim.t
        n_left = max(1, math.ceil(r / h * (1.0 - 1e-9)))
        h = r / n_left
        if not sim.on_grid(sim.t + h):
            # trailing edge at these steps in one call
            sim.set_grid(sim.t, h, min(n_left, GRID_STEPS) if self.dense else n_left)
        return Plan(h, [(h, 0)], n_left == 1)

    def accepted(self, h, att):
        """Update after an accepted step of size h with scaled error att.err (<= 1)."""
        err = max(att.err, _EPS)
        fac = SAFETY * err ** (-0.7 / _K) * self.err_prev ** (0.4 / _K)
        fac = max(SHRINK_MIN, fac)
        if 1.0 <= fac < HOLD:
            fac = 1.0
        self.err_prev = err
        self.h = min(self.dt_max, max(self.dt_min, h * fac))

    def rejected(self, sim, target, plan, att):
        """The plan after a rejected attempt, or why the run cannot go on."""
        h = att.h
        if h <= self.dt_min * (1 + 1e-9):
            if not att.solved:
                return f"{att.message}; the step cannot go below dt_min = {self.dt_min:g}"
            return (f"local error {att.err:.3g} x tolerance at t = {att.t1:.6g} "
                    f"needs a step below dt_min = {self.dt_min:g}")
        err = att.err if att.solved else math.inf
        fac = SAFETY * err ** (-1.0 / _K) if math.isfinite(err) else SHRINK_MIN
        self.h = max(h * max(SHRINK_MIN, min(fac, 0.9)), self.dt_min * 0.999)
        return self.plan(sim, target)

    def get_state(self):
        return dict(h=self.h, err_prev=self.err_prev)

    def set_state(self, d):
        self.h, self.err_prev = float(d["h"]), float(d["err_prev"])


class FixedSteps:
    """The constant proposal dt; a failed solve is retried as two halves."""

    estimates = False

    def __init__(self, dt, max_halvings):
        self.dt, self.max_halvings = float(dt), int(max_halvings)

    def plan(self, sim, target):
        return Plan(self.dt, [(self.dt, 0)], True)

    def accepted(self, h, att):
        pass

    def rejected(self, sim, target, plan, att):
        h, depth = plan.parts.pop()
        if depth >= self.max_halvings:
            return att.message
        plan.parts += [(0.5 * h, depth + 1), (0.5 * h, depth + 1)]
        return plan


class Stepper:
    """Takes the steps of `sim` that `control` (AdaptiveSteps or FixedSteps) proposes."""

    def __init__(self, sim, control):
        self.sim, self.control = sim, control

    def step(self, target):
        """One accepted step of the control towards `target` (never past it; exactly on it
        when the step lands there). Returns (its size, '') or (None, why the run cannot go
        on); a failed run is left at its last accepted state."""
        sim, c = self.sim, self.control
        plan = c.plan(sim, target)
        while plan.parts:
            h = plan.parts[-1][0]
            att = sim.attempt(h, estimate=c.estimates)
            if att.solved and (att.err is None or att.err <= 1.0):
                plan.parts.pop()
                sim.commit(att, t=target if plan.lands and not plan.parts else None)
                c.accepted(h, att)
                continue
            sim.reject(att)
            plan = c.rejected(sim, target, plan, att)
            if isinstance(plan, str):
                return None, plan
        return plan.size, ""


def advance(sim, h):
    """One fixed step h of `sim` (the `FixedSteps` control), ending at sim.t + h; raises
    PhysicsFailure (state at the last accepted part) when it cannot be taken."""
    taken, why = Stepper(sim, FixedSteps(h, sim.num.max_halvings)).step(sim.t + h)
    if taken is None:
        raise PhysicsFailure(why)
