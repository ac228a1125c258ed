"""Checkpoint / restart of a run.

A checkpoint holds the evolving state of a `simulation.Simulation`, as the class declares
it (`STATE_ARRAYS`, `STATE_SCALARS`: membrane history for BDF2, free sheet with its AB2
velocities, quasi-Newton inverse Jacobian, counters), the frames saved so far and the
loop's position (step counter, or save index and step-size controller), in one .npz file
written by `solver.files.atomic_path`. Resuming from it continues the same sequence of
floating-point operations, so a run killed and restarted ends bitwise identical to an
uninterrupted one.
"""
import json
from pathlib import Path

import numpy as np

from .files import atomic_path
from .simulation import Simulation

STATE_ARRAYS = Simulation.STATE_ARRAYS
STATE_SCALARS = Simulation.STATE_SCALARS


SNAPSHOT_KEYS = ("x", "y", "gamma", "t_shed")


def save(path, sim, frames, n, meta, snapshots=None):
    """Write the checkpoint atomically (with the free-sheet snapshots taken so far)."""
    path = Path(path)
    state = sim.get_state()
    arrays = {f"s_{k}": state[k] for k in STATE_ARRAYS}
    scalars = {k: (None if state[k] is None else (state[k].item() if hasattr(state[k], "item")
                                                   else state[k])) for k in STATE_SCALARS}
    keys = list(frames[0].keys())
    for k in keys:
        arrays[f"f_{k}"] = np.array([f[k] for f in frames])
    snaps = snapshots or []
    arrays["w_t"] = np.array([w["t"] for w in snaps], dtype=float)
    arrays["w_count"] = np.array([w["gamma"].size for w in snaps], dtype=np.int64)
    for k in SNAPSHOT_KEYS:
        arrays[f"w_{k}"] = (np.concatenate([w[k] for w in snaps]) if snaps
                            else np.zeros(0))
    header = json.dumps(dict(meta=meta, n=n, scalars=scalars, frame_keys=keys))
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        np.savez(fh, header=np.array(header), **arrays)


def load(path):
    """(meta, n, state, frames, snapshots) from a checkpoint file; raises ValueError if
    unreadable."""
    try:
        with np.load(path, allow_pickle=False) as z:
            header = json.loads(str(z["header"]))
            state = {k: z[f"s_{k}"] for k in STATE_ARRAYS}
            keys = header["frame_keys"]
            cols = {k: z[f"f_{k}"] for k in keys}
            wt, wn = z["w_t"], z["w_count"]
            wcols = {k: z[f"w_{k}"] for k in SNAPSHOT_KEYS}
    except (OSError, KeyError, ValueError, EOFError) as exc:
        raise ValueError(f"unreadable checkpoint {path}: {exc}") from None
    sc = header["scalars"]
    state.update(sc)
    if state["jac_h"] is not None:
        state["jac_h"] = float(state["jac_h"])
    state["have_jac"] = bool(state["have_jac"])
    nf = len(cols[keys[0]])
    frames = []
    for i in range(nf):
        f = {}
        for k in keys:
            v = cols[k][i]
            f[k] = v.copy() if v.ndim else v.item()
        frames.append(f)
    ends = np.cumsum(wn)
    snapshots = [dict(t=float(wt[i]), **{k: wcols[k][e - c:e].copy() for k in SNAPSHOT_KEYS})
                 for i, (e, c) in enumerate(zip(ends, wn))]
    return header["meta"], header["n"], state, frames, snapshots
