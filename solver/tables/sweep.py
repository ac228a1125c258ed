"""tables/sweep.nc: the time series of every sweep run in one netCDF-4 file.

Dimensions (run, t): `run` is the run's name (its file name without .h5), `t` the saved
times, which the runs share (the same t_i and save_dt; a run that stopped early is NaN
after its t_reached). Per run: one coordinate per run parameter (R1 ... chord), its
status and t_reached. Per run and frame: the quantities of SERIES. Written with h5py
as dimension scales, read with `xarray.open_dataset(path, engine="h5netcdf")`
(docs/interfaces.md).
"""
import math
from pathlib import Path

import h5py
import numpy as np

from .. import __version__, diagnostics
from ..dimensions import LABELS
from ..files import atomic_path
from ..io import ResultFileError, load
from ..version import git_commit
from .runs import TACK_PARAMS

#: Run parameters, one coordinate each along `run` (docs/hdf5.md attribute names).
PARAMS = TACK_PARAMS[:8]
PARAM_UNITS = {"A": "deg", "tack_time": "L/U", "chord": "L", "t_reached": "L/U"}
#: Per-frame quantities: name -> (units, long_name).
SERIES = {
    **{k: LABELS[k] for k in ("lift", "drag", "lift_noLES", "drag_noLES")},
    "theta": LABELS["theta"],
    "y_mid": ("L", "y at mid-chord, y(0, t) (spectral interpolation)"),
    "y_te": ("L", "y at the trailing edge, y(1, t)"),
    "y_defl": ("L", "maximum distance from the chord line per frame, y_defl"),
    "proximity": ("1", "per-frame integrand of y_dist, eq. (15), eq:ydist: "
                       "(1/2) int |y(alpha, t) + y(alpha, t0)| ds / |y(1, t0)|"),
}
#: Times of two runs are the same frame within this fraction of save_dt.
T_MATCH = 1e-6
_PACK = dict(fletcher32=True, compression="gzip", compression_opts=4, shuffle=True)


def frame_series(res):
    """SERIES of one loaded tack result (`solver.io.Result`): {name: (nt,) float array}."""
    x, y = np.asarray(res.series["x"], float), np.asarray(res.series["y"], float)
    nt = y.shape[0]
    out = {k: np.asarray(res.series.get(k, np.full(nt, math.nan)), float)
           for k in ("lift", "drag", "lift_noLES", "drag_noLES", "theta")}
    out["y_mid"] = np.atleast_1d(diagnostics.y_mid(y))
    out["y_te"] = y[:, -1]
    out["y_defl"] = np.atleast_1d(diagnostics.y_defl(x, y))
    norm = abs(y[0, -1]) if nt else 0.0
    out["proximity"] = (diagnostics.y_dist_integrand(x, y, y[0]) / norm if norm
                        else np.full(nt, math.nan))
    return out


def _times(paths):
    """Saved times of each file, and the common grid (the longest run's times)."""
    times = []
    for p in paths:
        try:
            with h5py.File(p, "r") as f:
                times.append(f["t"][()])
        except (OSError, KeyError) as exc:
            raise ResultFileError(f"{p}: not a readable result file ({exc})") from None
    grid = max(times, key=len) if times else np.zeros(0)
    step = np.min(np.diff(grid)) if grid.size > 1 else 1.0
    for p, t in zip(paths, times):
        if t.size and not np.allclose(t, grid[:t.size], rtol=0, atol=T_MATCH * step):
            raise ValueError(f"{p}: its saved times are not those of the other runs "
                             "(a different t_i or save_dt)")
    return times, grid


def _scale(f, name, data, units, long_name, **opts):
    ds = f.create_dataset(name, data=data, **opts)
    ds.make_scale(name)
    ds.attrs.update(units=units, long_name=long_name)
    return ds


def write_sweep(paths, out):
    """Write sweep.nc (atomically) from the tack result files `paths`; returns the run names.

    Files are opened read-only, one at a time; one that cannot be read raises
    `solver.io.ResultFileError` naming it, and nothing is written.
    """
    paths = [str(p) for p in paths]
    names = [Path(p).name[:-len(".h5")] if p.endswith(".h5") else Path(p).name for p in paths]
    if len(set(names)) != len(names):
        raise ValueError("sweep.nc: two runs of the same name (one results folder per export)")
    times, grid = _times(paths)
    n, nt = len(paths), grid.size
    with atomic_path(out) as tmp, h5py.File(tmp, "w", libver=("v110", "latest")) as f:
        f.attrs.update(title="time series of the sweep runs", source=f"sail-tacking {__version__}",
                       git_commit=git_commit())
        run = _scale(f, "run", np.array(names, dtype=object), "1", "run (result file name)",
                     dtype=h5py.string_dtype())
        t = _scale(f, "t", grid, *LABELS["t"])
        coords = {k: np.full(n, math.nan) for k in PARAMS + ("t_reached",)}
        status = []
        opts = dict(chunks=(1, nt), **_PACK) if n and nt else {}   # one chunk per run
        series = {k: f.create_dataset(k, shape=(n, nt), dtype="f8", fillvalue=math.nan, **opts)
                  for k in SERIES}
        for i, p in enumerate(paths):
            res = load(p)
            if res.attrs.get("kind") != "tack":
                raise ValueError(f"{p}: a {res.attrs.get('kind')} run in the sweep dataset")
            for k in coords:
                coords[k][i] = float(res.attrs.get(k, math.nan))
            status.append(str(res.attrs.get("status", "")))
            for k, v in frame_series(res).items():
                row = np.full(nt, math.nan)
                row[:v.size] = v
                series[k][i] = row
        for k, ds in series.items():
            ds.dims[0].attach_scale(run)
            ds.dims[1].attach_scale(t)
            ds.attrs.update(units=SERIES[k][0], long_name=SERIES[k][1],
                            coordinates=" ".join(PARAMS))
        for k, v in coords.items():
            ds = f.create_dataset(k, data=v)
            ds.dims[0].attach_scale(run)
            ds.attrs.update(units=PARAM_UNITS.get(k, "1"),
                            long_name="last time reached" if k == "t_reached" else f"run parameter {k}")
        ds = f.create_dataset("status", data=np.array(status, dtype=object),
                              dtype=h5py.string_dtype())
        ds.dims[0].attach_scale(run)
        ds.attrs.update(long_name="completed or failed (docs/hdf5.md)")
    return names
