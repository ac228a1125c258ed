import contextlib
import io as textio

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest


@pytest.fixture(autouse=True)
def _strict_numpy():
    old = np.seterr(all="raise", under="ignore")
    yield
    np.seterr(**old)
    plt.close("all")


@pytest.fixture
def rng():
    return np.random.default_rng(20241007)


# ---- helpers shared by the command-line tests ------------------------------------------
#: Coarse fixed steps: a run of a few time units in about a second.
FAST = ["--m", "13", "--fixed-step", "--dt", "0.05", "--quiet"]


def run_cli(argv):
    """`python -m solver ARGV` in-process: (exit status, stdout, stderr)."""
    from solver import cli

    out, err = textio.StringIO(), textio.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def assert_one_line_error(rc, err, *needles, status=2):
    """Bad input: exit status 2 (or `status`), one line 'error: ...' naming each needle."""
    assert rc == status, err
    assert err.endswith("\n") and err.count("\n") == 1, repr(err)
    assert err.startswith("error: ") and "Traceback" not in err, err
    for n in needles:
        assert n in err, (n, err)


def write_steady(path, *flags):
    """A coarse steady run (R3 = 10, T0 = 1, A = 5 unless flags say otherwise) written to
    path by the command line; the path."""
    given = {f for f in flags if str(f).startswith("--")}
    shape = [x for k, v in (("--R3", "10"), ("--T0", "1"), ("--A", "5"), ("--tf", "1"),
                            ("--m", "13"), ("--dt", "0.05"))
             if k not in given for x in (k, v)]
    rc, _, err = run_cli(["steady", *shape, "--fixed-step", "--quiet", *flags, "-o", path])
    assert rc == 0, err
    return path


@pytest.fixture(scope="session")
def steady_file(tmp_path_factory):
    """One coarse steady file (`write_steady`) for the tests that only need a valid
    --initial."""
    return write_steady(tmp_path_factory.mktemp("initial") / "steady.h5")
