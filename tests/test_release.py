"""Version (setuptools-scm, importlib.metadata), the commit a run records, CITATION.cff and
the console script."""
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import solver
from solver import version

REPO = Path(__file__).resolve().parents[1]
PEP440 = re.compile(r"\d+(\.\d+)*((a|b|rc)\d+)?(\.post\d+)?(\.dev\d+)?(\+[a-z0-9.]+)?")


class FakeDist:
    """An installed distribution as importlib.metadata describes it."""

    def __init__(self, version, location=None, editable_root=None):
        self.version = version
        self._location = Path(location) if location else None
        self._editable = editable_root

    def read_text(self, name):
        if name == "direct_url.json" and self._editable is not None:
            return ('{"dir_info": {"editable": true}, "url": "file://%s"}' % self._editable)
        return None

    def locate_file(self, path):
        return (self._location or Path("/nonexistent")) / path


@pytest.fixture
def installed_as(monkeypatch):
    def install(dist):
        version.installed.cache_clear()
        monkeypatch.setattr(version.metadata, "distribution", lambda name: dist)
        monkeypatch.setattr(version.metadata, "distributions", lambda name: [dist])
    yield install
    version.installed.cache_clear()


def _head():
    return subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True,
                          text=True, check=True).stdout.strip()


def test_wheel_records_the_commit_and_dirty_flag_of_its_version(installed_as):
    site = version.PACKAGE_DIR.parent
    installed_as(FakeDist("0.3.dev4+gabc1234.d20260101", location=site))
    assert version.package_version() == "0.3.dev4+gabc1234.d20260101"
    assert not version.from_checkout()
    assert version.git_commit() == "abc1234" and version.git_dirty() == 1
    installed_as(FakeDist("0.3.dev4+gabc1234", location=site))
    assert version.git_commit() == "abc1234" and version.git_dirty() == 0
    installed_as(FakeDist("0.3.0", location=site))           # built at a clean tag
    assert version.git_commit() == "unknown" and version.git_dirty() == 0


@pytest.mark.skipif(not (REPO / ".git").exists(), reason="not a git checkout")
def test_editable_install_asks_its_checkout(installed_as):
    installed_as(FakeDist("0.3.dev4+gabc1234", editable_root=version.SOURCE_ROOT))
    assert version.package_version() == "0.3.dev4+gabc1234"
    assert version.from_checkout()
    assert version.git_commit() == _head() and version.git_dirty() in (0, 1)


@pytest.mark.skipif(not (REPO / ".git").exists(), reason="not a git checkout")
def test_another_checkouts_install_is_not_this_version(installed_as, tmp_path):
    """The package imported from this checkout while another one is installed (PYTHONPATH)."""
    installed_as(FakeDist("9.9.9", editable_root=tmp_path))
    assert version.package_version() == version.UNKNOWN
    assert version.git_commit() == _head()


def test_version_is_the_installed_metadata_or_unknown():
    dist, _ = version.installed()
    assert solver.__version__ == (dist.version if dist is not None else version.UNKNOWN)
    assert PEP440.fullmatch(solver.__version__), solver.__version__


def test_setuptools_scm_gives_a_version_without_tags(tmp_path):
    """A fresh repository with one commit and no tag, as a CI clone may be: setuptools-scm
    still gives a valid version (0.1.devN+g<commit>), so the editable install never fails."""
    scm = pytest.importorskip("setuptools_scm")
    git = ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    (tmp_path / "pyproject.toml").write_text((REPO / "pyproject.toml").read_text())
    subprocess.run(git + ["add", "pyproject.toml"], check=True)
    subprocess.run(git + ["commit", "-q", "-m", "x"], check=True)
    v = scm.get_version(root=str(tmp_path), fallback_version="0.1.0")
    node = subprocess.run(git + ["rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True).stdout.strip()
    assert PEP440.fullmatch(v) and ".dev" in v and f"+g{node}" in v, v
    subprocess.run(git + ["tag", "v1.2.0"], check=True)
    assert scm.get_version(root=str(tmp_path)) == "1.2.0"


def test_pyproject_takes_the_version_from_git():
    tomllib = pytest.importorskip("tomllib")
    meta = tomllib.loads((REPO / "pyproject.toml").read_text())
    assert meta["project"]["dynamic"] == ["version"] and "version" not in meta["project"]
    assert any(r.startswith("setuptools-scm") for r in meta["build-system"]["requires"])
    assert PEP440.fullmatch(meta["tool"]["setuptools_scm"]["fallback_version"])
    assert '__version__ = "' not in (REPO / "solver" / "__init__.py").read_text()


def test_console_script_is_python_m_solver():
    """[project.scripts] sail-tacking runs what `python3 -m solver` runs."""
    text = (REPO / "pyproject.toml").read_text()
    target = re.search(r'^sail-tacking = "([\w.]+):(\w+)"', text, re.M)
    assert target, "no sail-tacking console script"
    module, func = target.groups()
    # what pip's generated script does: sys.exit(func()) with sys.argv[0] = sail-tacking
    script = (f"import sys; from {module} import {func}; sys.argv = ['sail-tacking', '--version']; "
              f"sys.exit({func}())")
    a = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=REPO)
    b = subprocess.run([sys.executable, "-m", "solver", "--version"], capture_output=True,
                       text=True, cwd=REPO)
    assert a.returncode == b.returncode == 0 and a.stdout == b.stdout
    assert a.stdout.startswith(f"solver {solver.__version__} (git ")
    c = subprocess.run([sys.executable, "-c", script.replace("'--version'", "'tack'")],
                       capture_output=True, text=True, cwd=REPO)
    assert c.returncode == 2 and "error" in c.stderr


def test_citation_cff():
    """CITATION.cff: CFF 1.2.0 required keys, the software, the paper as preferred-citation."""
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0"
    assert {"message", "title", "authors"} <= set(cff) and cff["type"] == "software"
    assert all({"family-names", "given-names"} <= set(a) or "name" in a for a in cff["authors"])
    assert cff["license"] == "MIT" and "MIT" in (REPO / "LICENSE").read_text()
    paper = cff["preferred-citation"]
    assert paper["type"] == "article"
    assert paper["title"] == "Sail dynamics during tacking maneuvers"
    assert [a["family-names"] for a in paper["authors"]] == ["Mavroyiakoumou", "Alben"]
    assert {"type": "other", "value": "arXiv:2410.04966",
            "description": "arXiv preprint"} in paper["identifiers"]
    assert "2410.04966" in paper["url"]
    allowed = {"abbreviation", "abstract", "authors", "cff-version", "commit", "contact",
               "date-released", "doi", "identifiers", "keywords", "license", "license-url",
               "message", "preferred-citation", "references", "repository",
               "repository-artifact", "repository-code", "title", "type", "url", "version"}
    assert set(cff) <= allowed, set(cff) - allowed
