"""The run loop: step a `Simulation` to t_end, saving frames, with progress and checkpoints."""
import json
import os
import sys
import time

import numpy as np

from . import checkpoint as ckpt
from .dense import DenseOutput
from .ranges import DEFAULTS
from .stepsize import AdaptiveSteps, FixedSteps, Stepper


def run(sim, t_end, save_dt, progress=True, label="", every=5.0, checkpoint=None,
        checkpoint_every=DEFAULTS.checkpoint_every, meta=None, snapshots=None,
        wake_save_dt=0.0):
    """Step `sim` to t_end, saving a frame at every t_start + k save_dt (and at t_end).

    Steps are error-controlled (`_adaptive`) unless sim.num.fixed_step, when they are
    sim.num.dt on a fixed grid (`_fixed`); `solver.stepsize.Stepper` takes them. Each frame
    records the steps taken since the previous one and their smallest and largest size
    (none, NaN, for a dense-output frame that shares its step with the one before). With
    `checkpoint` (a path), the full state is written there every `checkpoint_every` wall
    seconds; if the file exists and its `meta` matches, the run resumes from it (bitwise
    identical to an uninterrupted run). With a list `snapshots` and wake_save_dt > 0, a
    snapshot of the free sheet (`wake_snapshot`) is appended to it at the first frame and
    then every wake_save_dt (rounded to a whole number of frames), and at the last frame.
    Returns (frames, status, reason) with status 'completed' or 'failed'.
    """
    num = sim.num
    t_start = sim.t
    meta = dict(meta or {}, t_start=t_start, t_end=t_end, save_dt=save_dt, dt=num.dt)
    meta = json.loads(json.dumps(meta))
    loop = _Loop(sim, t_end, save_dt, progress, label, every, checkpoint, checkpoint_every, meta,
                 snapshots, wake_save_dt)
    resumed = loop.resume()
    if num.fixed_step:
        status, reason = _fixed(loop, resumed)
    else:
        status, reason = _adaptive(loop, resumed)
    frames = loop.frames
    if status == "failed" and frames[-1]["t"] < sim.t:
        loop.save_frame()
    loop.snapshot(last=True)
    return frames, status, reason


def wake_snapshot(sim):
    """The free sheet now: time, element positions, circulations and shed times."""
    nw = sim.nw
    return dict(t=sim.t, x=sim.zw[:nw].real.copy(), y=sim.zw[:nw].imag.copy(),
                gamma=sim.gw[:nw].copy(), t_shed=sim.tw[:nw].copy())


class _Loop:
    """What both loops share: frames, step statistics, progress lines and checkpoints."""

    def __init__(self, sim, t_end, save_dt, progress, label, every, checkpoint,
                 checkpoint_every, meta, snapshots, wake_save_dt):
        self.sim, self.t_end, self.save_dt = sim, t_end, save_dt
        self.snapshots = snapshots
        self.snap_every = (max(1, int(round(wake_save_dt / save_dt)))
                           if snapshots is not None and wake_save_dt > 0 else 0)
        self.progress, self.label, self.every = progress, label, every
        self.checkpoint, self.checkpoint_every, self.meta = checkpoint, checkpoint_every, meta
        self.t_start = sim.t
        self.frames = []
        self.wall_offset = 0.0
        self.steps_done = 0
        self._interval_reset()

    def _interval_reset(self):
        self.n_interval, self.h_lo, self.h_hi = 0, np.inf, 0.0

    def took(self, h):
        self.n_interval += 1
        self.steps_done += 1
        self.h_lo = min(self.h_lo, h)
        self.h_hi = max(self.h_hi, h)

    def resume(self):
        """Load a matching checkpoint; returns its loop position, or None."""
        sim, path, label = self.sim, self.checkpoint, self.label
        pos = None
        if path is not None and os.path.exists(path):
            try:
                cmeta, pos, state, frames, snaps = ckpt.load(path)
            except ValueError as exc:
                print(f"{label} ignoring {exc}", file=sys.stderr, flush=True)
                cmeta = None
            if cmeta == self.meta:
                sim.set_state(state)
                self.frames = frames
                if self.snap_every:
                    self.snapshots[:] = snaps
                self.wall_offset = frames[-1]["wall_time"]
                print(f"{label} resuming from checkpoint {path} at t = {sim.t:g}",
                      file=sys.stderr, flush=True)
            else:
                if cmeta is not None:
                    print(f"{label} checkpoint {path} is for other parameters; starting afresh",
                          file=sys.stderr, flush=True)
                pos = None
        self.wall0 = time.perf_counter() - self.wall_offset
        self.last_print = self.last_ckpt = time.perf_counter()
        if not self.frames:
            self.save_frame(first=True)
        return pos

    def save_frame(self, f=None, first=False):
        """Append the frame f (default: the current state's) with the step statistics."""
        if f is None:
            f = self.sim.frame()
        f["wall_time"] = time.perf_counter() - self.wall0 if not first else 0.0
        f["steps_per_save"] = self.n_interval
        f["h_min"] = self.h_lo if self.n_interval else np.nan
        f["h_max"] = self.h_hi if self.n_interval else np.nan
        self.frames.append(f)
        self._interval_reset()
        if self.snap_every and (len(self.frames) - 1) % self.snap_every == 0:
            self.snapshot()

    def snapshot_times(self, saves):
        """The save times (saves[i - 1] is frame i's) that carry a free-sheet snapshot."""
        if not self.snap_every:
            return []
        return [saves[i - 1] for i in range(self.snap_every, len(saves) + 1, self.snap_every)]

    def snapshot(self, last=False):
        """Append a free-sheet snapshot (at the last frame only if it has none yet)."""
        if not self.snap_every:
            return
        if last and self.snapshots and self.snapshots[-1]["t"] == self.sim.t:
            return
        self.snapshots.append(wake_snapshot(self.sim))

    def tick(self, position, done, can_checkpoint=True):
        """Checkpoint and progress between steps; position (or a function that builds it)
        is what `resume` gives back."""
        now = time.perf_counter()
        sim = self.sim
        if (self.checkpoint is not None and can_checkpoint and not done
                and now - self.last_ckpt > self.checkpoint_every):
            ckpt.save(self.checkpoint, sim, self.frames,
                      position() if callable(position) else position, self.meta,
                      self.snapshots if self.snap_every else None)
            self.last_ckpt = time.perf_counter()
        if self.progress and now - self.last_print > self.every:
            elapsed = now - self.wall0 - self.wall_offset
            rate = self.steps_done / elapsed
            frac = (sim.t - self.t_start) / max(self.t_end - self.t_start, 1e-300)
            eta = elapsed * (1.0 - frac) / max(frac, 1e-12)
            print(f"{self.label} t = {sim.t:8.2f} / {self.t_end:g}  {rate:7.1f} steps/s  "
                  f"h {sim.h_prev or 0.0:.2e}  wake {sim.nw:5d}  ETA {eta:6.0f} s",
                  file=sys.stderr, flush=True)
            self.last_print = now


def _fixed(loop, resumed):
    """Steps of exactly num.dt on the grid t_start + n dt."""
    sim = loop.sim
    dt = sim.num.dt
    nsave = int(round(loop.save_dt / dt))
    n_total = int(round((loop.t_end - loop.t_start) / dt))
    sim.set_grid(loop.t_start, dt, n_total)
    stepper = Stepper(sim, FixedSteps(dt, sim.num.max_halvings))
    n_start = 1 if resumed is None else resumed["n"] + 1
    if resumed is not None:
        loop.n_interval, loop.h_lo, loop.h_hi = resumed["interval"]
    for n in range(n_start, n_total + 1):
        # on the grid: no drift from summing steps
        h, why = stepper.step(loop.t_start + n * dt)
        if h is None:
            return "failed", why
        loop.took(h)
        if n % nsave == 0 or n == n_total:
            loop.save_frame()
        loop.tick(dict(n=n, interval=[loop.n_interval, loop.h_lo, loop.h_hi]), n == n_total)
    return "completed", ""


def _adaptive(loop, resumed):
    """Error-controlled steps (solver.stepsize) that land exactly on the kinematics'
    breakpoints (where Theta or C is not smooth) and on every save time; with
    `Numerics.dense`, only on the free-sheet snapshot times and t_end, the frames between
    accepted steps interpolated (`solver.dense`)."""
    sim, num = loop.sim, loop.sim.num
    dense = num.dense
    ctrl = AdaptiveSteps(num.dt, num.dt_min, num.dt_max, dense=dense)
    stepper = Stepper(sim, ctrl)
    n_save = max(1, int(round((loop.t_end - loop.t_start) / loop.save_dt)))
    saves = loop.t_start + loop.save_dt * np.arange(1, n_save + 1)
    saves = saves[saves < loop.t_end - 1e-9 * loop.save_dt].tolist() + [loop.t_end]
    lands = sorted(set(loop.snapshot_times(saves) + [loop.t_end])) if dense else saves
    kin_breaks = sim.breakpoints()
    out = DenseOutput(sim, kin_breaks) if dense else None
    k = j = 0
    if resumed is not None:
        k = j = resumed["k"]
        ctrl.set_state(resumed["ctrl"])
        loop.n_interval, loop.h_lo, loop.h_hi = resumed["interval"]
        if dense:
            j = resumed["j"]
            out.set_state(resumed["steps"])
            if resumed["grid"] is not None:
                sim.set_grid(*resumed["grid"])
    elif dense:
        out.accepted()
    while k < len(saves):
        T = lands[j]
        stops = [b for b in kin_breaks if sim.t < b < T - 1e-12] + [T]
        h, why = stepper.step(stops[0])
        if h is None:
            return "failed", why
        loop.took(h)
        if dense:
            out.accepted()
        while k < len(saves) and saves[k] <= sim.t:
            loop.save_frame(out.frame_at(saves[k]) if dense else None)
            k += 1
        landed = sim.t == T
        if landed:
            j += 1
        # checkpoints where a resumed run repeats the same operations: landing, at save
        # times, where the trailing-edge grid starts afresh; dense, after any step, with the
        # grid and the steps the frames are interpolated from
        position = None
        if dense:
            def position(k=k, j=j):     # built only when a checkpoint is written
                return dict(k=k, j=j, ctrl=ctrl.get_state(), steps=out.get_state(),
                            grid=sim.grid_layout(),
                            interval=[loop.n_interval, loop.h_lo, loop.h_hi])
        elif landed:
            position = dict(k=k, ctrl=ctrl.get_state(),
                            interval=[loop.n_interval, loop.h_lo, loop.h_hi])
        loop.tick(position, k == len(saves), can_checkpoint=position is not None)
    return "completed", ""


def stack(frames):
    """List of frame dicts -> dict of arrays (the HDF5 series)."""
    keys = frames[0].keys()
    return {k: np.array([f[k] for f in frames]) for k in keys}
