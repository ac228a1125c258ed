"""The package version and the commit a run records (its file's provenance, docs/hdf5.md).

The version is the one setuptools-scm derived from the git tags when the package was
installed, read back with `importlib.metadata`. Where the package runs from a git
checkout (an editable install, or the checkout on PYTHONPATH) the commit and the dirty
flag are looked up in that checkout when asked, so a run records the source it actually
ran; from a wheel they come from the version's local part (``+g<commit>[.d<date>]``),
and git is never asked (site-packages may sit inside some other checkout).
"""
import json
import re
import subprocess
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from urllib.parse import unquote, urlparse

DISTRIBUTION = "sail-tacking"
PACKAGE_DIR = Path(__file__).resolve().parent
SOURCE_ROOT = PACKAGE_DIR.parent
#: Version of a package imported from a checkout that was not installed from it.
UNKNOWN = "0+unknown"


def _editable_root(dist):
    """Source folder of an editable install (PEP 610 direct_url.json), or None."""
    try:
        info = json.loads(dist.read_text("direct_url.json") or "{}")
    except (ValueError, OSError):
        return None
    if not info.get("dir_info", {}).get("editable"):
        return None
    url = urlparse(info.get("url", ""))
    return Path(unquote(url.path)).resolve() if url.scheme == "file" else None


@lru_cache(maxsize=1)
def installed():
    """(distribution, editable) of the installed sail-tacking this package was imported
    from; (None, False) when it was imported from elsewhere (another checkout on PYTHONPATH)."""
    try:
        dist = metadata.distribution(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return None, False
    if _editable_root(dist) == SOURCE_ROOT:
        return dist, True
    # run from the checkout's root, the first metadata found is the checkout's own
    # *.egg-info, left there by the editable build: the install's record may come later
    for other in metadata.distributions(name=DISTRIBUTION):
        if _editable_root(other) == SOURCE_ROOT:
            return other, True
    try:
        here = Path(dist.locate_file("solver/__init__.py")).resolve()
    except (OSError, TypeError):
        return None, False
    return (dist, False) if here == PACKAGE_DIR / "__init__.py" else (None, False)


def package_version():
    """Version of the installed distribution this package belongs to, else UNKNOWN."""
    dist, _ = installed()
    return dist.version if dist is not None else UNKNOWN


def from_checkout():
    """True when the package runs from a git checkout rather than an installed wheel."""
    dist, editable = installed()
    return (dist is None or editable) and (SOURCE_ROOT / ".git").exists()


def _git(*args):
    try:
        out = subprocess.run(["git", "--no-optional-locks", "-C", str(SOURCE_ROOT), *args],
                             capture_output=True, text=True, timeout=10)
        if out.returncode == 0:
            return out.stdout
    except (OSError, subprocess.SubprocessError):
        pass
    return None


#: Local part of a setuptools-scm version: +g<node>, then .d<date> when the tree was dirty.
_LOCAL = re.compile(r"\+(?:g(?P<node>[0-9a-f]{4,40}))?(?:\.?d(?P<date>\d{8}))?$")


def git_commit():
    """Commit of the source the package runs from ('unknown' when it cannot be told):
    the checkout's HEAD, or for a wheel the (abbreviated) commit in its version."""
    if from_checkout():
        out = _git("rev-parse", "HEAD")
        return out.strip() if out else "unknown"
    match = _LOCAL.search(package_version())
    return match["node"] if match and match["node"] else "unknown"


def git_dirty():
    """1 when the solver package differs from the recorded commit, 0 when not, -1 unknown."""
    if from_checkout():
        out = _git("status", "--porcelain", "--untracked-files=no", "--", str(PACKAGE_DIR))
        return -1 if out is None else int(bool(out.strip()))
    version = package_version()
    if version == UNKNOWN:
        return -1
    match = _LOCAL.search(version)
    return int(bool(match and match["date"]))
