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
from .io import pack_snapshots, unpack_snapshots
from .simulation import Simulation

STATE_ARRAYS = Simulation.STATE_ARRAYS
STATE_SCALARS = Simulation.STATE_SCALARS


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
    arrays.update({f"w_{k}": v for k, v in pack_snapshots(snapshots).items()})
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
            packed = {k[2:]: z[k] for k in z.files if k.startswith("w_")}
    except (OSError, KeyError, ValueError, EOFError) as exc:
        raise ValueError(f"unreadable checkpoint {path}: {exc}") from None
    sc = header["scalars"]
    missing = [k for k in STATE_SCALARS if k not in sc]
    if missing:     # written by a version that kept less state: start afresh, not crash
        raise ValueError(f"unreadable checkpoint {path}: it has no {', '.join(missing)}")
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
    return header["meta"], header["n"], state, frames, unpack_snapshots(packed)
