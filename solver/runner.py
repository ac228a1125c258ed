"""The run loop: step a `Simulation` to t_end, saving frames, with progress and checkpoints."""
import json
import os
import sys
import time

import numpy as np

from . import checkpoint as ckpt
from .simulation import PhysicsFailure


def run(sim, t_end, save_dt, progress=True, label="", every=5.0, checkpoint=None,
        checkpoint_every=120.0, meta=None):
    """Step `sim` to t_end on the grid of sim.num.dt, saving every save_dt.

    With `checkpoint` (a path), the full state is written there every `checkpoint_every`
    wall seconds; if the file exists and its `meta` matches, the run resumes from it
    (bitwise identical to an uninterrupted run). Returns (frames, status, reason) with
    status 'completed' or 'failed'.
    """
    dt = sim.num.dt
    nsave = int(round(save_dt / dt))
    t_start = sim.t
    n_total = int(round((t_end - t_start) / dt))
    meta = dict(meta or {}, t_start=t_start, t_end=t_end, save_dt=save_dt, dt=dt)
    meta = json.loads(json.dumps(meta))
    sim.set_grid(t_start, dt, n_total)
    n_start, wall_offset, frames = 1, 0.0, None
    if checkpoint is not None and os.path.exists(checkpoint):
        try:
            cmeta, n_done, state, frames = ckpt.load(checkpoint)
        except ValueError as exc:
            print(f"{label} ignoring {exc}", file=sys.stderr, flush=True)
            cmeta = None
        if cmeta == meta:
            sim.set_state(state)
            n_start = n_done + 1
            wall_offset = frames[-1]["wall_time"]
            print(f"{label} resuming from checkpoint {checkpoint} at t = {sim.t:g}",
                  file=sys.stderr, flush=True)
        else:
            if cmeta is not None:
                print(f"{label} checkpoint {checkpoint} is for other parameters; starting afresh",
                      file=sys.stderr, flush=True)
            frames = None
    wall0 = time.perf_counter() - wall_offset
    if frames is None:
        f = sim.frame()
        f["wall_time"] = 0.0
        frames = [f]
    last_print = last_ckpt = time.perf_counter()
    status, reason = "completed", ""
    for n in range(n_start, n_total + 1):
        try:
            sim.advance(dt)
        except PhysicsFailure as exc:
            status, reason = "failed", str(exc)
            break
        sim.t = t_start + n * dt          # on the grid: no drift from summing steps
        now = time.perf_counter()
        if n % nsave == 0 or n == n_total:
            f = sim.frame()
            f["wall_time"] = now - wall0
            frames.append(f)
        if checkpoint is not None and now - last_ckpt > checkpoint_every and n < n_total:
            ckpt.save(checkpoint, sim, frames, n, meta)
            last_ckpt = time.perf_counter()
        if progress and now - last_print > every:
            rate = (n - n_start + 1) / (now - wall0 - wall_offset)
            eta = (n_total - n) / rate
            print(f"{label} t = {sim.t:8.2f} / {t_end:g}  {rate:7.1f} steps/s  "
                  f"wake {sim.nw:5d}  ETA {eta:6.0f} s", file=sys.stderr, flush=True)
            last_print = now
    if status == "failed" and frames[-1]["t"] < sim.t:
        f = sim.frame()
        f["wall_time"] = time.perf_counter() - wall0
        frames.append(f)
    return frames, status, reason


def stack(frames):
    """List of frame dicts -> dict of arrays (the HDF5 series)."""
    keys = frames[0].keys()
    return {k: np.array([f[k] for f in frames]) for k in keys}
