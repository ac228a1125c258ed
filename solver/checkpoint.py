"""Checkpoint / restart of a run (issue 7).

A checkpoint holds the complete state of a `stepper.Membrane` (membrane history for BDF2,
free sheet with its AB2 velocities, quasi-Newton inverse Jacobian, counters), the frames
saved so far and the step counter, in one .npz file written atomically (temporary name,
then rename). Resuming from it continues the same sequence of floating-point operations,
so a run killed at any moment and restarted ends bitwise identical to an uninterrupted one.
"""
import json
import os
import tempfile
from pathlib import Path

import numpy as np

STATE_ARRAYS = ("Z1", "Z2", "V1", "V2", "Gam1", "Gam2", "q", "zw", "gw", "uw", "uw_prev",
                "d2w", "Jinv", "acc_sa", "acc_shat", "acc_nhat", "acc_p", "acc_ps")
STATE_SCALARS = ("t", "h_prev", "nw", "have_jac", "jac_h", "n_jac", "n_iter", "n_steps",
                 "dipole_lost")


def get_state(sim):
    d = {k: np.asarray(getattr(sim, k)).copy() for k in STATE_ARRAYS}
    d.update({k: getattr(sim, k) for k in STATE_SCALARS})
    return d


def set_state(sim, d):
    for k in STATE_ARRAYS:
        setattr(sim, k, np.array(d[k]))
    for k in STATE_SCALARS:
        v = d[k]
        setattr(sim, k, None if v is None else v)


def save(path, sim, frames, n, meta):
    """Write the checkpoint atomically."""
    path = Path(path)
    state = get_state(sim)
    arrays = {f"s_{k}": state[k] for k in STATE_ARRAYS}
    scalars = {k: (None if state[k] is None else (state[k].item() if hasattr(state[k], "item")
                                                   else state[k])) for k in STATE_SCALARS}
    keys = list(frames[0].keys())
    for k in keys:
        arrays[f"f_{k}"] = np.array([f[k] for f in frames])
    header = json.dumps(dict(meta=meta, n=int(n), scalars=scalars, frame_keys=keys))
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    os.close(fd)
    try:
        with open(tmp, "wb") as fh:
            np.savez(fh, header=np.array(header), **arrays)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def load(path):
    """(meta, n, state, frames) from a checkpoint file; raises ValueError if unreadable."""
    try:
        with np.load(path, allow_pickle=False) as z:
            header = json.loads(str(z["header"]))
            state = {k: z[f"s_{k}"] for k in STATE_ARRAYS}
            keys = header["frame_keys"]
            cols = {k: z[f"f_{k}"] for k in keys}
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
    return header["meta"], header["n"], state, frames
