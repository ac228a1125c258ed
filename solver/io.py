"""HDF5 input/output: one file per run, written atomically. Schema: docs/hdf5.md.

Guarantees (docs/reliability.md): a result file appears at its final path only complete
(temporary file in the same folder, fsync, then `os.replace`); every dataset carries a
Fletcher-32 checksum and the HDF5 metadata its own checksums, so a truncated or corrupt
file is reported by `load` / `read_attrs` as one `ResultFileError` line, never a crash.
"""
import hashlib
import json
import os
import platform
import sys
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from . import __version__
from .dimensions import is_bookkeeping, label
from .files import atomic_path, plain
from .version import git_commit, git_dirty

SCHEMA_VERSION = 2   # 2: dimension scales, units and long names (docs/hdf5.md)

# Per-saved-step datasets, in the order documented in docs/hdf5.md.
SERIES_1D = ("t", "lift", "drag", "lift_noLES", "drag_noLES", "theta", "chord",
             "gamma_bound", "wall_time", "n_wake", "steps_per_save", "h_min", "h_max",
             "n_absorbed", "prox_dist", "prox_alpha", "prox_t_shed", "prox_radius",
             "tension_min", "turn_max", "turn_alpha", "self_gap", "self_gap_alpha")
SERIES_2D = ("x", "y", "p", "gamma")


class ResultFileError(Exception):
    """A result file that is missing, truncated, corrupt or not of the expected kind."""


def provenance():
    """Versions of everything that can change the numbers (the file's /provenance group)."""
    import numba
    import scipy

    return dict(package=__version__, git_commit=git_commit(), git_dirty=git_dirty(),
                python=platform.python_version(), numpy=np.__version__,
                scipy=scipy.__version__, numba=numba.__version__, h5py=h5py.version.version,
                hdf5=h5py.version.hdf5_version, platform=platform.platform(),
                machine=platform.machine(), argv=json.dumps(sys.argv),
                # OpenBLAS's kernels, where forced: they set the rounding of the linear algebra
                openblas_coretype=os.environ.get("OPENBLAS_CORETYPE", ""))


@dataclass
class Result:
    """Everything stored for one run. `attrs` holds parameters and status."""
    attrs: dict
    alpha: np.ndarray
    series: dict
    wake: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)
    wake_snapshots: dict = field(default_factory=dict)

    def __getattr__(self, name):
        series = self.__dict__.get("series", {})
        if name in series:
            return series[name]
        raise AttributeError(name)


#: Dataset creation options: checksummed (Fletcher-32), chunked; series compressed.
_CHECK = dict(fletcher32=True)
_PACK = dict(fletcher32=True, compression="gzip", compression_opts=4, shuffle=True)


def _dataset(group, name, arr, opts):
    arr = np.asarray(arr)
    if arr.ndim == 0:                # scalars cannot be chunked, hence not checksummed
        group.create_dataset(name, data=arr)
    else:
        group.create_dataset(name, data=arr, **opts)


def write_result(path, result):
    """Write `result` to `path` atomically (`solver.files.atomic_path`): readers see either
    the previous file or the complete new one, and nothing is left behind on an error.

    The file is built in memory and then written in one piece, so that a write error (a
    full disk) is an OSError here, not an error inside the HDF5 library, which can crash."""
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w", driver="core", backing_store=False, track_order=True,
                       libver=("v110", "latest")) as f:
            attrs = dict(result.attrs)
            attrs.setdefault("schema_version", SCHEMA_VERSION)
            attrs.setdefault("version", __version__)
            attrs.setdefault("git_commit", git_commit())
            for k, v in attrs.items():
                f.attrs[k] = _attr_value(v)
            _dataset(f, "alpha", np.asarray(result.alpha, dtype=float), _CHECK)
            for name, arr in result.series.items():
                _dataset(f, name, arr, _PACK)
            g = f.create_group("wake")
            for name, arr in result.wake.items():
                _dataset(g, name, arr, _CHECK)
            if result.wake_snapshots:
                w = f.create_group("wake_snapshots")
                for name, arr in result.wake_snapshots.items():
                    _dataset(w, name, arr, _PACK)
            if result.extra:
                e = f.create_group("extra")
                for name, arr in result.extra.items():
                    _dataset(e, name, arr, _CHECK)
            label(f, _CHECK)    # coordinates for netCDF readers (xarray)
            prov = f.create_group("provenance")
            for k, v in provenance().items():
                prov.attrs[k] = _attr_value(v)
            # string attributes live in the global heap, which HDF5 does not checksum:
            # a digest of all attributes, itself in a checksummed object header
            prov.attrs[DIGEST] = np.frombuffer(_digest(f), dtype=np.uint8)
            f.flush()
            image = f.id.get_file_image()
        with open(tmp, "wb") as fh:
            fh.write(image)


DIGEST = "attrs_sha256"


def _digest(f):
    """SHA-256 of the root and /provenance attributes as read back (canonical JSON)."""
    items = [("", k, plain(v, finite=False)) for k, v in f.attrs.items()]
    if "provenance" in f:
        items += [("provenance", k, plain(v, finite=False))
                  for k, v in f["provenance"].attrs.items() if k != DIGEST]
    text = json.dumps(sorted(items, key=lambda x: (x[0], x[1])))
    return hashlib.sha256(text.encode("utf-8", "surrogatepass")).digest()


def _verify(f, path):
    """Raise ResultFileError if the attribute digest (when the file has one) mismatches."""
    if "provenance" not in f or DIGEST not in f["provenance"].attrs:
        return
    stored = bytes(np.asarray(f["provenance"].attrs[DIGEST], dtype=np.uint8))
    if stored != _digest(f):
        raise ResultFileError(f"{path}: corrupt file (attribute checksum mismatch)")


def _attr_value(v):
    if v is None:
        return "none"
    if isinstance(v, (dict, list, tuple)):
        return json.dumps(v)
    if isinstance(v, bool):
        return int(v)
    return v


def _why(exc):
    """One short line describing an exception raised while reading a file."""
    text = " ".join(str(exc).split())
    # h5py/HDF5 messages repeat the file name, time and buffer details: keep the gist
    for marker in (", file name =", ", filename =", " (file read failed", ", errno ="):
        if marker in text:
            text = text[:text.index(marker)]
    text = text[:200]
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _open(path):
    p = Path(path)
    if not p.exists():
        raise ResultFileError(f"{path}: no such file")
    if p.is_dir():
        raise ResultFileError(f"{path}: is a directory, not a result file")
    try:
        return h5py.File(p, "r")
    except Exception as exc:  # anything the HDF5 library reports is a file problem
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({_why(exc)})") from None


def read_attrs(path):
    """Only the attributes of a result file (cheap)."""
    f = _open(path)
    try:
        with f:
            _verify(f, path)
            return {k: plain(v, finite=False) for k, v in f.attrs.items()}
    except ResultFileError:
        raise
    except Exception as exc:
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({_why(exc)})") from None


def read_provenance(path):
    """Attributes of the /provenance group (versions, git commit, argv); {} when absent."""
    f = _open(path)
    try:
        with f:
            if "provenance" not in f:
                return {}
            _verify(f, path)
            return {k: plain(v, finite=False) for k, v in f["provenance"].attrs.items()
                    if k != DIGEST}
    except ResultFileError:
        raise
    except Exception as exc:
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({_why(exc)})") from None


def _arrays(group, skip=(), only=None):
    """The result's datasets of a group (not the dimension scales that only label axes),
    or only those named in `only` (None: all). group[k], not group.items(): items() hides
    a link that no longer resolves (corruption)."""
    out = {}
    for k in group.keys():
        if only is not None and k not in only:
            continue
        v = group[k]
        if isinstance(v, h5py.Dataset) and k not in skip and not is_bookkeeping(v):
            out[k] = v[()]
    return out


def load(path, series=None):
    """Read a result file (read-only) into a `Result`: all of it, or with `series` (names
    of root datasets) only t and those series, and no free sheet.

    Raises `ResultFileError` (one line naming the file) for a missing, truncated, corrupt
    (checksum mismatch) or inconsistent file (see `check_result`).
    """
    only = None if series is None else {"t", *series}
    f = _open(path)
    try:
        with f:
            _verify(f, path)
            attrs = {k: plain(v, finite=False) for k, v in f.attrs.items()}
            if "kind" not in attrs or "alpha" not in f or "t" not in f:
                raise ResultFileError(f"{path}: not a solver result file (missing kind/alpha/t)")
            alpha = f["alpha"][()]
            series = _arrays(f, skip=("alpha",), only=only)
            whole = only is None
            wake = _arrays(f["wake"]) if whole and "wake" in f else {}
            extra = _arrays(f["extra"]) if whole and "extra" in f else {}
            snaps = _arrays(f["wake_snapshots"]) if whole and "wake_snapshots" in f else {}
    except ResultFileError:
        raise
    except Exception as exc:  # truncated/corrupt data: h5py raises OSError, KeyError, ...
        raise ResultFileError(f"{path}: not a readable HDF5 result file ({_why(exc)})") from None
    res = Result(attrs=attrs, alpha=alpha, series=series, wake=wake, extra=extra,
                 wake_snapshots=snaps)
    check_result(res, path)
    return res


#: Per-element arrays of a free-sheet snapshot (`runner.wake_snapshot`).
SNAPSHOT_KEYS = ("x", "y", "gamma", "t_shed")


def pack_snapshots(snapshots):
    """Free-sheet snapshots (`runner.wake_snapshot` dicts) -> the /wake_snapshots datasets:
    t and count per snapshot, and x, y, gamma, t_shed of all snapshots end to end."""
    if not snapshots:
        return {}
    out = dict(t=np.array([w["t"] for w in snapshots]),
               count=np.array([w["gamma"].size for w in snapshots], dtype=np.int64))
    for k in SNAPSHOT_KEYS:
        out[k] = np.concatenate([w[k] for w in snapshots])
    return out


def unpack_snapshot(packed, i):
    """Snapshot i of packed snapshots (`pack_snapshots`): dict of t, x, y, gamma, t_shed."""
    ends = np.cumsum(packed["count"])
    lo, hi = ends[i] - packed["count"][i], ends[i]
    return dict(t=float(packed["t"][i]), **{k: packed[k][lo:hi] for k in SNAPSHOT_KEYS})


def unpack_snapshots(packed):
    """Every snapshot of packed snapshots, in order (the inverse of `pack_snapshots`)."""
    return [unpack_snapshot(packed, i) for i in range(len(packed.get("t", ())))]


def wake_at(result, i):
    """Snapshot i of a result's free sheet: dict of t, x, y, gamma, t_shed."""
    return unpack_snapshot(result.wake_snapshots, i)


def check_result(res, path="result"):
    """Shapes of a loaded result are consistent; raises ResultFileError naming the problem.

    Only what is present is checked (test files may omit datasets): `alpha` (m,), `t`
    (nt,), per-step 1-D series (nt,), per-step 2-D series (nt, m), attribute `kind` a
    known kind.
    """
    kind = res.attrs.get("kind")
    if kind not in ("steady", "tack"):
        raise ResultFileError(f"{path}: unknown kind {kind!r} (expected 'steady' or 'tack')")
    alpha = np.asarray(res.alpha)
    if alpha.ndim != 1 or alpha.size < 2:
        raise ResultFileError(f"{path}: dataset alpha has shape {alpha.shape}, expected (m,)")
    t = np.asarray(res.series["t"])
    if t.ndim != 1:
        raise ResultFileError(f"{path}: dataset t has shape {t.shape}, expected (nt,)")
    nt, m = t.size, alpha.size
    for name in SERIES_1D:
        if name in res.series and np.shape(res.series[name]) != (nt,):
            raise ResultFileError(f"{path}: dataset {name} has shape "
                                  f"{np.shape(res.series[name])}, expected ({nt},)")
    for name in SERIES_2D:
        if name in res.series and np.shape(res.series[name]) != (nt, m):
            raise ResultFileError(f"{path}: dataset {name} has shape "
                                  f"{np.shape(res.series[name])}, expected ({nt}, {m})")
    return res


# ---- comparing two result files -------------------------------------------------------------
#: Datasets that differ between two runs of the same command (the wall clock).
NONDETERMINISTIC = {"wall_time"}
#: Attributes that differ when the repository got a commit between two runs (the commit,
#: and the package version, which counts commits), and when the command line differs (the
#: same run computed by hand and by the workflow).
COMMIT_ATTRS = {"@git_commit", "provenance@git_commit", "provenance@git_dirty",
                "provenance@attrs_sha256", "@version", "provenance@package"}
RUN_ATTRS = COMMIT_ATTRS | {"provenance@argv", "@initial"}


def _deref(f, value):
    """Object references (dimension scales' DIMENSION_LIST, REFERENCE_LIST) as the names of
    what they point to, which two files can share; other values unchanged."""
    if isinstance(value, h5py.Reference):
        return f[value].name
    if isinstance(value, np.ndarray) and value.dtype.kind in "OV":
        return repr(_deref(f, value.tolist()))
    if isinstance(value, (list, tuple)):
        return [_deref(f, v) for v in value]
    return value


def contents(path):
    """{dataset path: array} and {attribute owner/name: value} of a whole file."""
    data, attrs = {}, {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                data[name] = obj[()]
            for k, v in obj.attrs.items():
                attrs[f"{name}@{k}"] = _deref(f, v)
        for k, v in f.attrs.items():
            attrs[f"@{k}"] = v
        f.visititems(visit)
    return data, attrs


def differences(a, b, ignore=()):
    """What differs between result files a and b: dataset names (bitwise, but
    NONDETERMINISTIC) and attribute names (but `ignore`); [] when the two are the same run."""
    da, aa = contents(a)
    db, ab = contents(b)
    out = sorted(set(da) ^ set(db)) + sorted((set(aa) ^ set(ab)) - set(ignore))
    for name in sorted(set(da) & set(db) - NONDETERMINISTIC):
        x, y = da[name], db[name]
        if x.dtype != y.dtype or x.shape != y.shape or not np.array_equal(
                x, y, equal_nan=x.dtype.kind in "fc"):
            out.append(name)
    for k in sorted(set(aa) & set(ab) - set(ignore)):
        x, y = aa[k], ab[k]
        same = np.array_equal(x, y, equal_nan=True) if isinstance(
            x, (float, np.floating, np.ndarray)) and np.asarray(x).dtype.kind in "fc" else (
            np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y)
        if not same:
            out.append(k)
    return out
