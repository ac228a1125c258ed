"""Output files written atomically, and values made plain for JSON, CSV and attributes.

Result files and tables are written through `atomic_path`, so a reader sees either the
previous file or the complete new one, never a partial one (docs/reliability.md). Values
read back from HDF5 attributes, printed as JSON or put in a table go through `plain`.
"""
import math
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np


@contextmanager
def atomic_path(path):
    """Yield a temporary path in the folder of `path`; on a clean exit, move it to `path`.

    The caller writes the whole file to the yielded path. The temporary name is unique
    (`mkstemp`), so concurrent writers never share it; it is fsync'ed before the rename and
    the folder after it, so the rename cannot reach the disk before the data. On any
    exception (including KeyboardInterrupt) the temporary file is removed and `path` is
    left as it was. Missing parent folders are created.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        _fsync(tmp)
        os.chmod(tmp, 0o666 & ~_umask())   # mkstemp makes 0600; outputs are shared files
        os.replace(tmp, path)
        _fsync_dir(path.parent)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync(name):
    fd = os.open(name, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _fsync_dir(folder):
    # not every file system lets a folder be opened or synced; the rename is done anyway
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def plain(value, finite=True):
    """`value` as plain Python: numpy scalars and 0-d arrays to numbers, arrays to lists,
    bytes to str, dicts, lists and tuples element by element (tuples become lists).

    With `finite` (the default) NaN and +-inf become None, as strict JSON has neither;
    `finite=False` keeps them, for values that are compared or stored as they were read.
    """
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, (np.ndarray, np.generic)):
        value = value.tolist()
    if isinstance(value, dict):
        return {k: plain(v, finite) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v, finite) for v in value]
    if finite and isinstance(value, float) and not math.isfinite(value):
        return None
    return value
