"""Dimension scales, units and long names of a result file (docs/hdf5.md), so that it opens
with `xarray.open_dataset(path, engine="h5netcdf")` with labelled coordinates.

`t` and `alpha` are the coordinates of the root datasets (axis 0 of a per-step series is
`t`, axis 1 of a per-node one `alpha`); the free-sheet arrays of /wake have the coordinate
`wake/index`. Any other axis gets a netCDF-4 dimension without a variable (a scale named
as netCDF-C names one), which h5netcdf reads as a plain dimension. Only attributes and
these small scale datasets are added: the data of every other dataset is unchanged.
"""
import h5py
import numpy as np

#: netCDF-4's name of a dimension scale that is not a variable (netCDF-C, h5netcdf).
NOT_A_VARIABLE = "This is a netCDF dimension but not a netCDF variable."
#: The free-sheet element index, the coordinate of /wake.
WAKE_INDEX = "index"

L, TIME, ONE = "L", "L/U", "1"     # half-chord, its time scale, dimensionless
#: (units, long_name) of each dataset: lengths in half-chords L, time in L/U, pressure in rho_f U^2.
LABELS = {
    "t": (TIME, "time"),
    "alpha": (ONE, "material coordinate of the nodes, -cos(pi j/(m-1))"),
    "x": (L, "membrane position, x"),
    "y": (L, "membrane position, y"),
    "p": ("rho_f U^2", "pressure jump [p] = p(+) - p(-)"),
    "gamma": ("U L", "bounded bound-sheet density gamma ds/dalpha sqrt(1-alpha^2)"),
    "lift": ("rho_f U^2 L", "lift, with leading-edge suction"),
    "drag": ("rho_f U^2 L", "drag, with leading-edge suction"),
    "lift_noLES": ("rho_f U^2 L", "lift without leading-edge suction"),
    "drag_noLES": ("rho_f U^2 L", "drag without leading-edge suction"),
    "theta": ("rad", "trailing-edge angle Theta"),
    "chord": (L, "distance between the membrane ends C"),
    "gamma_bound": ("U L", "bound circulation Gamma_b"),
    "wall_time": ("s", "cumulative wall-clock time"),
    "n_wake": (ONE, "number of live free-sheet elements"),
    "steps_per_save": (ONE, "time steps since the previous saved step"),
    "h_min": (TIME, "smallest time step since the previous saved step"),
    "h_max": (TIME, "largest time step since the previous saved step"),
    "n_absorbed": (ONE, "free-sheet elements joined to the bound sheet so far"),
    "prox_dist": (L, "distance of the nearest free-sheet element beside the membrane"),
    "prox_alpha": (ONE, "alpha of that element's nearest membrane point"),
    "prox_t_shed": (TIME, "time that element was shed"),
    "prox_radius": (L, "blob radius of that element"),
    "tension_min": ("rho_f U^2 L", "smallest tension T0 + R3 (ds/dalpha - 1)"),
    "turn_max": ("rad", "largest turning angle between adjacent panels"),
    "turn_alpha": (ONE, "alpha of the node of the largest turn"),
    "self_gap": (ONE, "smallest distance between two panels sharing no node, in panel lengths"),
    "self_gap_alpha": (ONE, "alpha of the middle of the first of those panels"),
    "wake_snapshots/t": (TIME, "time of the free-sheet snapshot"),
    "wake_snapshots/count": (ONE, "free-sheet elements in the snapshot"),
    "wake_snapshots/x": (L, "free-sheet element position, x, snapshot after snapshot"),
    "wake_snapshots/y": (L, "free-sheet element position, y, snapshot after snapshot"),
    "wake_snapshots/gamma": ("U L", "free-sheet element circulation, snapshot after snapshot"),
    "wake_snapshots/t_shed": (TIME, "time the element was shed, snapshot after snapshot"),
    "wake/index": (ONE, "free-sheet element index"),
    "wake/x": (L, "free-sheet element position, x"),
    "wake/y": (L, "free-sheet element position, y"),
    "wake/gamma": ("U L", "free-sheet element circulation"),
}


def is_bookkeeping(ds):
    """True for a scale dataset this module adds that is not part of the result."""
    name = ds.attrs.get("NAME", b"")
    name = name.decode() if isinstance(name, bytes) else str(name)
    return name.startswith(NOT_A_VARIABLE) or ds.name == f"/wake/{WAKE_INDEX}"


def _datasets(group):
    return [v for v in group.values() if isinstance(v, h5py.Dataset)]


def _unnamed_axis(group, n, opts):
    """A netCDF dimension without a variable, of length n, in `group` (one per length)."""
    name = f"dim_{n}"
    if name not in group:
        ds = group.create_dataset(name, shape=(n,), dtype="f4", **opts)
        ds.make_scale(f"{NOT_A_VARIABLE}{n:10d}")
    return group[name]


def label(f, opts):
    """Add the dimension scales and the units / long_name attributes to an open file `f`;
    `opts`: creation options of the scale datasets added (checksums)."""
    if "t" not in f or "alpha" not in f:
        return
    t, alpha = f["t"], f["alpha"]
    t.make_scale("t")
    alpha.make_scale("alpha")
    scales = {0: t, 1: alpha}
    if "wake" in f:
        wake = f["wake"]
        lengths = {d.shape[0] for d in _datasets(wake) if d.ndim == 1}
        if len(lengths) == 1:
            index = wake.create_dataset(WAKE_INDEX, data=np.arange(lengths.pop()), **opts)
            index.make_scale(WAKE_INDEX)
    for group in [f] + [g for g in f.values() if isinstance(g, h5py.Group)]:
        own = group.get(WAKE_INDEX) if group.name == "/wake" else None
        for ds in _datasets(group):
            if ds.is_scale:
                continue
            for axis, n in enumerate(ds.shape):
                scale = scales.get(axis) if group.name == "/" else own if axis == 0 else None
                if scale is None or scale.shape != (n,):
                    scale = _unnamed_axis(group, n, opts)
                ds.dims[axis].attach_scale(scale)
    for name, (units, long_name) in LABELS.items():
        if name in f:
            f[name].attrs["units"] = units
            f[name].attrs["long_name"] = long_name
