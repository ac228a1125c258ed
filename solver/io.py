"""HDF5 input/output: one file per run, written atomically. Schema: docs/hdf5.md."""
import json
import os
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from . import __version__

SCHEMA_VERSION = 1

# Per-saved-step datasets, in the order documented in docs/hdf5.md.
SERIES_1D = ("t", "lift", "drag", "lift_noLES", "drag_noLES", "theta", "chord",
             "gamma_bound", "wall_time", "n_wake")
SERIES_2D = ("x", "y", "p", "gamma")


class ResultFileError(Exception):
    """A result file that is missing, truncated, corrupt or not of the expected kind."""


def git_commit():
    """Commit of the source tree the package runs from ('unknown' outside git)."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"],
                             capture_output=True, text=True, timeout=5)
        if out.returncode == 0:
            return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return "unknown"


@dataclass
class Result:
    """Everything stored for one run. `attrs` holds parameters and status."""
    attrs: dict
    alpha: np.ndarray
    series: dict
    wake: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)

    def __getattr__(self, name):
        series = self.__dict__.get("series", {})
        if name in series:
            return series[name]
        raise AttributeError(name)


def write_result(path, result):
    """Write `result` to `path` atomically: a temporary file in the same folder, then rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        with h5py.File(tmp, "w", track_order=True) as f:
            attrs = dict(result.attrs)
            attrs.setdefault("schema_version", SCHEMA_VERSION)
            attrs.setdefault("version", __version__)
            attrs.setdefault("git_commit", git_commit())
            for k, v in attrs.items():
                f.attrs[k] = _attr_value(v)
            f.create_dataset("alpha", data=np.asarray(result.alpha, dtype=float))
            for name, arr in result.series.items():
                f.create_dataset(name, data=np.asarray(arr), compression="gzip",
                                 compression_opts=4, shuffle=True)
            g = f.create_group("wake")
            for name, arr in result.wake.items():
                g.create_dataset(name, data=np.asarray(arr))
            if result.extra:
                e = f.create_group("extra")
                for name, arr in result.extra.items():
                    e.create_dataset(name, data=np.asarray(arr))
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _attr_value(v):
    if v is None:
        return "none"
    if isinstance(v, (dict, list, tuple)):
        return json.dumps(v)
    if isinstance(v, bool):
        return int(v)
    return v


def _plain(v):
    if isinstance(v, bytes):
        v = v.decode()
    if isinstance(v, np.generic):
        v = v.item()
    return v


def read_attrs(path):
    """Only the attributes of a result file (cheap)."""
    try:
        with h5py.File(path, "r") as f:
            return {k: _plain(v) for k, v in f.attrs.items()}
    except FileNotFoundError:
        raise ResultFileError(f"{path}: no such file") from None
    except (OSError, KeyError) as exc:
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({exc})") from None


def load(path):
    """Read a whole result file (read-only) into a `Result`."""
    try:
        with h5py.File(path, "r") as f:
            attrs = {k: _plain(v) for k, v in f.attrs.items()}
            if "kind" not in attrs or "alpha" not in f or "t" not in f:
                raise ResultFileError(f"{path}: not a solver result file (missing kind/alpha/t)")
            alpha = f["alpha"][()]
            series = {k: f[k][()] for k in f.keys()
                      if isinstance(f[k], h5py.Dataset) and k != "alpha"}
            wake = {k: v[()] for k, v in f["wake"].items()} if "wake" in f else {}
            extra = {k: v[()] for k, v in f["extra"].items()} if "extra" in f else {}
    except ResultFileError:
        raise
    except FileNotFoundError:
        raise ResultFileError(f"{path}: no such file") from None
    except (OSError, KeyError, ValueError) as exc:
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({exc})") from None
    return Result(attrs=attrs, alpha=alpha, series=series, wake=wake, extra=extra)
