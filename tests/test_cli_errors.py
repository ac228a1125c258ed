"""Bad input everywhere, and physics failure vs. crash.

Bad input: one line on stderr, starting with "error:", naming the offending parameter,
exit status 2, and no file written. Physics failure: status 'failed' in the file, with
reason and t_reached, exit status 0. A bug: an exception, exit status non-zero, no result.
"""
import contextlib
import io as textio
import json
import math
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np
import pytest
from conftest import FAST, run_cli
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver import __version__, cli, simulation
from solver.ranges import run_size_problem
from solver import io as sio

REPO = Path(__file__).resolve().parents[1]


def files_under(folder):
    return sorted(str(p.relative_to(folder)) for p in Path(folder).rglob("*"))


def assert_input_error(rc, err, needle):
    assert rc == 2, err
    assert err.count("\n") == 1 and err.endswith("\n"), repr(err)
    assert err.startswith("error: "), err
    assert needle in err, (needle, err)
    assert "Traceback" not in err


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """A real steady file plus damaged / wrong variants of it, in their own folder."""
    d = tmp_path_factory.mktemp("inputs")
    steady = d / "steady.h5"
    r = subprocess.run([sys.executable, "-m", "solver", "steady", "--R3", "10", "--T0", "1",
                        "--A", "5", "--tf", "5", *FAST, "-o", str(steady)],
                       capture_output=True, text=True, cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr
    good = sio.load(steady)

    def variant(name, attrs=None, series=None, drop=()):
        res = sio.load(steady)
        res.attrs.update(attrs or {})
        res.series.update(series or {})
        for k in drop:
            del res.series[k]
        sio.write_result(d / name, res)
        return d / name

    y_nan = good.series["y"].copy()
    y_nan[-1, 3] = np.nan
    paths = dict(
        steady=steady,
        tack=variant("tack.h5", attrs=dict(kind="tack")),
        failed=variant("failed.h5", attrs=dict(status="failed", status_reason="Newton")),
        no_y=variant("no_y.h5", drop=("y",)),
        nan_shape=variant("nan_shape.h5", series=dict(y=y_nan)),
        bad_A=variant("bad_A.h5", attrs=dict(A=95.0)),
        negative_A=variant("negative_A.h5", attrs=dict(A=-5.0)),
        no_R3=variant("no_R3.h5", attrs=dict(R3="ten")),
    )
    trunc = d / "trunc.h5"
    trunc.write_bytes(steady.read_bytes()[:2000])
    text = d / "text.h5"
    text.write_text("not hdf5\n")
    notckpt = d / "notckpt.bin"
    notckpt.write_bytes(b"precious data")
    paths.update(trunc=trunc, text=text, notckpt=notckpt, folder=d, afile=text)
    return paths


STEADY = ["steady", "--R3", "10", "--T0", "1", "--A", "5", "--tf", "5", *FAST]
TACK = ["tack", "--initial", "{steady}", "--R1", "1", "--tack-time", "2", "--tf", "8", *FAST]
ADAPTIVE = [a for a in STEADY if a not in ("--fixed-step", "--dt", "0.05")]


def with_flags(base, changes):
    """base argv with flags replaced ({flag: value}), removed (value None) or added."""
    argv = list(base)
    for flag, value in changes.items():
        if flag in argv:
            i = argv.index(flag)
            takes_value = i + 1 < len(argv) and not argv[i + 1].startswith("--")
            del argv[i:i + (2 if takes_value else 1)]
        if value is None:
            continue
        argv += [flag] if value is True else [flag, value]
    return argv


# (base, flag changes, text the message must contain)
BAD = [
    # steady: physical parameters
    (STEADY, {"--R1": "0"}, "--R1"), (STEADY, {"--R1": "-1"}, "--R1"),
    (STEADY, {"--R1": "abc"}, "--R1"), (STEADY, {"--R1": "nan"}, "--R1"),
    (STEADY, {"--R3": "-1"}, "--R3"), (STEADY, {"--R3": "-1e-300"}, "--R3"),
    (STEADY, {"--R3": "1,5"}, "--R3"), (STEADY, {"--R3": ""}, "--R3"),
    (STEADY, {"--T0": "-0.5"}, "--T0"), (STEADY, {"--T0": "inf"}, "--T0"),
    (STEADY, {"--A": "90"}, "--A"), (STEADY, {"--A": "-90"}, "--A"),
    (STEADY, {"--A": "1e3"}, "--A"), (STEADY, {"--A": "-inf"}, "--A"),
    (STEADY, {"--A": "5deg"}, "--A"), (STEADY, {"--A": "1e400"}, "--A"),
    (STEADY, {"--tf": "0"}, "--tf"), (STEADY, {"--tf": "-1"}, "--tf"),
    (STEADY, {"--tf": "0.01"}, "--tf"), (STEADY, {"--tf": "1e9"}, "--tf"),
    (STEADY, {"--bump": "1.5"}, "--bump"), (STEADY, {"--bump": "x"}, "--bump"),
    # resolution
    (STEADY, {"--m": "8"}, "--m"), (STEADY, {"--m": "258"}, "--m"),
    (STEADY, {"--m": "13.5"}, "--m"), (STEADY, {"--m": "x"}, "--m"),
    (STEADY, {"--m": "-13"}, "--m"),
    (STEADY, {"--dt": "0"}, "--dt"), (STEADY, {"--dt": "-0.1"}, "--dt"),
    (STEADY, {"--dt": "2"}, "--dt"), (STEADY, {"--dt": "nan"}, "--dt"),
    (STEADY, {"--save-dt": "0.07"}, "--save-dt"), (STEADY, {"--save-dt": "0.01"}, "--save-dt"),
    (STEADY, {"--save-dt": "0"}, "--save-dt"), (STEADY, {"--dt": "0.03"}, "--save-dt"),
    (STEADY, {"--delta": "0"}, "--delta"), (STEADY, {"--delta": "6"}, "--delta"),
    (STEADY, {"--shedding": "vortex"}, "--shedding"),
    (STEADY, {"--checkpoint-every": "0"}, "--checkpoint-every"),
    # time stepping: fixed or adaptive
    (STEADY, {"--fixed-step": None}, "--dt needs --fixed-step"),
    (STEADY, {"--dt": None}, "--fixed-step needs --dt"),
    (STEADY, {"--rtol": "1e-3"}, "--rtol"), (STEADY, {"--dt-max": "0.1"}, "--dt-max"),
    (ADAPTIVE, {"--rtol": "0"}, "--rtol"), (ADAPTIVE, {"--rtol": "-1e-4"}, "--rtol"),
    (ADAPTIVE, {"--rtol": "nan"}, "--rtol"), (ADAPTIVE, {"--atol": "0"}, "--atol"),
    (ADAPTIVE, {"--atol": "x"}, "--atol"), (ADAPTIVE, {"--dt-max": "0"}, "--dt-max"),
    (ADAPTIVE, {"--dt-min": "-1"}, "--dt-min"), (ADAPTIVE, {"--dt-max": "2"}, "--dt-max"),
    (ADAPTIVE, {"--dt-min": "0.2", "--dt-max": "0.1"}, "--dt-min"),
    # flags
    (STEADY, {"--R3": None}, "--R3"), (STEADY, {"--A": None}, "--A"),
    (STEADY, {"--foo": "1"}, "--foo"), (STEADY, {"--R": "1"}, "--R"),
    (STEADY, {"--sav": "0.1"}, "--sav"), (STEADY, {"--quiet": None, "--quiet2": True}, "--quiet2"),
    (STEADY + ["--A", "6"], {}, "--A given more than once"),
    (STEADY + ["--A=6"], {}, "--A given more than once"),
    (STEADY + ["--quiet"], {}, "--quiet given more than once"),
    (STEADY + ["extra"], {}, "extra"), (STEADY + ["--A"], {}, "--A"),
    (STEADY, {"--quiet": "yes"}, "yes"),
    (STEADY, {"--initial": "{steady}"}, "--initial"),     # a tack flag on steady
    # tack: parameters
    (TACK, {"--R1": "0"}, "--R1"), (TACK, {"--R1": None}, "--R1"),
    (TACK, {"--tack-time": "0"}, "--tack-time"), (TACK, {"--tack-time": "-1"}, "--tack-time"),
    (TACK, {"--tack-time": "0.01"}, "--tack-time"),
    (TACK, {"--tack-time": "1e300"}, "--tack-time"),
    (TACK, {"--xi": "0.43"}, "--xi"), (TACK, {"--xi": "-0.43"}, "--xi"),
    (TACK, {"--xi": "1"}, "--xi"), (TACK, {"--xi": "0.42999"}, "--xi"),
    (TACK, {"--sigma": "-0.1"}, "--sigma"), (TACK, {"--sigma": "1e300"}, "--sigma"),
    (TACK, {"--chord": "0"}, "--chord"), (TACK, {"--chord": "2.01"}, "--chord"),
    (TACK, {"--chord": "-1"}, "--chord"),
    (TACK, {"--ti": "-1"}, "--ti"), (TACK, {"--tf": "0"}, "--tf"),
    (TACK, {"--tf": "4"}, "--tf"), (TACK, {"--tf": "5"}, "--tf"),
    (TACK, {"--tf": "1e8"}, "--tf"), (TACK, {"--A": "5"}, "--A"),   # A comes from --initial
    (TACK, {"--bump": "0.1"}, "--bump"),
    # tack: the --initial file
    (TACK, {"--initial": None}, "--initial"),
    (TACK, {"--initial": "{folder}/missing.h5"}, "--initial"),
    (TACK, {"--initial": "{folder}"}, "--initial"),
    (TACK, {"--initial": "{text}"}, "--initial"),
    (TACK, {"--initial": "{trunc}"}, "--initial"),
    (TACK, {"--initial": "{tack}"}, "not a steady result"),
    (TACK, {"--initial": "{failed}"}, "did not complete"),
    (TACK, {"--initial": "{no_y}"}, "--initial"),
    (TACK, {"--initial": "{nan_shape}"}, "non-finite"),
    (TACK, {"--initial": "{bad_A}"}, "--initial"),
    (TACK, {"--initial": "{negative_A}"}, "--initial"),
    (TACK, {"--initial": "{no_R3}"}, "--initial"),
    # output and checkpoint paths
    (STEADY, {"-o": "{folder}"}, "-o"),
    (STEADY, {"-o": "{afile}/x.h5"}, "-o"),
    (STEADY, {"-o": ""}, "-o"),
    (STEADY, {"-o": "/proc/no/such/x.h5"}, "-o"),
    (STEADY, {"-o": None}, "-o"),
    (STEADY, {"--checkpoint": "{folder}"}, "--checkpoint"),
    (STEADY, {"--checkpoint": "{out}"}, "--checkpoint"),
    (STEADY, {"--checkpoint": "{notckpt}"}, "--checkpoint"),
    (TACK, {"--checkpoint": "{steady}"}, "--checkpoint"),
    # subcommands
    ([], {}, "command"), (["stedy"], {}, "stedy"), (["summary"], {}, "file"),
    (["summary", "{steady}", "{steady}"], {}, "unrecognized"),
    (["summary", "{folder}/missing.h5"], {}, "missing.h5"),
    (["summary", "{trunc}"], {}, "trunc.h5"),
]


def _argv(base, changes, inputs, out):
    argv = with_flags(base, changes)
    if base[:1] in (["steady"], ["tack"]) and "-o" not in changes:
        argv += ["-o", "{out}"]
    names = dict({k: str(v) for k, v in inputs.items()}, out=str(out))
    return [a.format(**names) for a in argv]


@pytest.mark.parametrize("base,changes,needle", BAD,
                         ids=[f"{b[0] if b else 'none'}:{c or b[-1:]}" for b, c, _ in BAD])
def test_bad_input(inputs, tmp_path, base, changes, needle):
    out = tmp_path / "out" / "result.h5"
    before = files_under(inputs["folder"])
    rc, stdout, err = run_cli(_argv(base, changes, inputs, out))
    assert_input_error(rc, err, needle)
    assert stdout == ""
    assert files_under(tmp_path) == [], "bad input must not write anything"
    assert files_under(inputs["folder"]) == before
    assert inputs["notckpt"].read_bytes() == b"precious data"


@pytest.mark.parametrize("base,changes,needle", [
    (STEADY, {"--R3": "-1"}, "--R3"), (TACK, {"--initial": "{tack}"}, "--initial"),
    (["summary", "{text}"], {}, "text.h5"),
])
def test_bad_input_real_command_line(inputs, tmp_path, base, changes, needle):
    """The real `python -m solver`: exit status 2, one line, no traceback, nothing written."""
    argv = _argv(base, changes, inputs, tmp_path / "r.h5")
    r = subprocess.run([sys.executable, "-m", "solver", *argv], capture_output=True,
                       text=True, cwd=REPO, timeout=120)
    assert_input_error(r.returncode, r.stderr, needle)
    assert r.stdout == "" and files_under(tmp_path) == []


def test_help_and_version():
    for argv in (["--help"], ["steady", "--help"], ["tack", "--help"], ["summary", "--help"]):
        with pytest.raises(SystemExit) as e:
            run_cli(argv)
        assert e.value.code == 0
    out = textio.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0
    assert out.getvalue().startswith(f"solver {__version__} (git ")
    r = subprocess.run([sys.executable, "-m", "solver", "--version"], capture_output=True,
                       text=True, cwd=REPO, timeout=60)
    assert r.returncode == 0 and __version__ in r.stdout


def test_negative_numbers_in_exponent_form_are_values(inputs, tmp_path, monkeypatch):
    """argparse alone would read `--xi -1e-3` as a flag; the solver reads it as xi."""
    seen = {}
    monkeypatch.setattr("solver.api.simulate_tack", _fake_sim(seen, "tack"))
    out = tmp_path / "t.h5"
    rc, _, err = run_cli(_argv(TACK, {"--xi": "-1e-3", "--sigma": "1E-2"}, inputs, out))
    assert rc == 0, err
    assert seen["xi"] == -1e-3 and seen["sigma"] == 1e-2 and out.exists()


# ------------------------------------------------------------- property-based: numeric flags

def _fake_result(kind, m=13):
    a = -np.cos(np.pi * np.arange(m) / (m - 1))
    series = {"t": np.zeros(1), "x": a[None, :], "y": np.zeros((1, m))}
    attrs = dict(kind=kind, status="completed", status_reason="", t_reached=0.0,
                 A=5.0, R3=10.0, T0=1.0)
    return sio.Result(attrs=attrs, alpha=a, series=series)


def _fake_sim(seen, kind):
    def fake(*args, **kwargs):
        seen.clear()
        seen.update(kwargs)
        seen["args"] = args
        return _fake_result(kind)
    return fake


# flag -> (lo, hi, lo_open, hi_open) as documented in --help and docs/interfaces.md, and
# a band where validity is decided by the kinematics' spline or by overflow (skipped);
# the run itself is replaced by a fake, so only the input checks are exercised
#: --tf at m = 13 and --save-dt 0.1: saved frames of about 2000 + 96 m bytes each, at most 2 GiB
TF_MAX_M13 = 0.1 * 2 * 2 ** 30 / (2000 + 96 * 13)
STEADY_RANGES = {"--R1": (0, None, True, False), "--R3": (0, None, False, False),
                 "--T0": (0, None, False, False), "--A": (0, 90, False, True),
                 "--bump": (-1, 1, False, False), "--delta": (0, 5, True, False),
                 "--checkpoint-every": (0, None, True, False),
                 "--tf": (0.05, TF_MAX_M13, False, False)}
TACK_RANGES = {"--R1": (0, None, True, False), "--sigma": (0, None, False, False),
               "--chord": (0.1, 2, False, False), "--ti": (0, 8, False, True),
               "--xi": (-0.43, 0.43, True, True), "--tack-time": (0.05, None, False, False),
               "--tf": (5, TF_MAX_M13, True, False)}
UNDECIDED = {"--sigma": lambda v: v > 1e6,            # spline fails somewhere in 4e6..1e8
             "--xi": lambda v: 0.4298 < abs(v) < 0.43,  # spline fails above ~0.42984
             "--tack-time": lambda v: v > 1e100}       # overflow of tack_time**2 ~ 1e154


def _in_range(v, lo, hi, lo_open, hi_open):
    if not math.isfinite(v):
        return False
    if lo is not None and (v < lo or (lo_open and v == lo)):
        return False
    return not (hi is not None and (v > hi or (hi_open and v == hi)))


def _near_edge(v, spec):
    """Values within 1e-9 of a range end whose validity depends on rounding: skipped."""
    return any(e is not None and math.isfinite(v) and abs(v - e) <= 1e-9 * max(1.0, abs(e))
               for e in spec[:2])


numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-100, max_value=100),
    st.floats(min_value=-1, max_value=1),
    st.sampled_from([0.0, -0.0, 90.0, -90.0, 0.43, -0.43, 2.0, 5.0, 8.0, 1.0, -1.0, 0.05,
                     1e-300, 5e5]),
)
texts = st.one_of(numbers.map(repr), numbers.map(lambda v: f"{v:g}"),
                  st.text(alphabet="0123456789.eE+-_ xnaif,", min_size=0, max_size=8))


def _parse(text):
    try:
        return float(text)
    except ValueError:
        return None


def _check_numeric_flag(inputs, base, ranges, kind, flag, text):
    spec = ranges[flag]
    v = _parse(text)
    if text.strip() != text or "_" in text:
        return    # float() accepts " 5" and "1_0" (harmless, not worth rejecting)
    if v is not None and (_near_edge(v, spec) or UNDECIDED.get(flag, lambda v: False)(v)):
        return
    expect_ok = v is not None and _in_range(v, *spec)
    seen = {}
    with pytest.MonkeyPatch.context() as mp, tempfile.TemporaryDirectory() as d:
        mp.setattr(f"solver.api.simulate_{kind}", _fake_sim(seen, kind))
        out = Path(d) / "r.h5"
        argv = [text if a == "__VALUE__" else a
                for a in _argv(base, {flag: "__VALUE__"}, inputs, out)]
        rc, _, err = run_cli(argv)
        if expect_ok:
            assert rc == 0, (flag, text, err)
            assert out.exists()
        else:
            assert_input_error(rc, err, flag)
            assert not seen, "the run must not start on bad input"
            assert list(Path(d).iterdir()) == []


@settings(max_examples=80, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(flag=st.sampled_from(sorted(STEADY_RANGES)), text=texts)
def test_property_steady_numeric_flags(inputs, flag, text):
    _check_numeric_flag(inputs, STEADY, STEADY_RANGES, "steady", flag, text)


@settings(max_examples=80, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(flag=st.sampled_from(sorted(TACK_RANGES)), text=texts)
def test_property_tack_numeric_flags(inputs, flag, text):
    _check_numeric_flag(inputs, TACK, TACK_RANGES, "tack", flag, text)


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(m=st.one_of(st.integers(-10**6, 10**6), st.integers(0, 300)))
def test_property_m(inputs, m):
    with pytest.MonkeyPatch.context() as mp, tempfile.TemporaryDirectory() as d:
        seen = {}
        mp.setattr("solver.api.simulate_steady", _fake_sim(seen, "steady"))
        out = Path(d) / "r.h5"
        rc, _, err = run_cli(_argv(STEADY, {"--m": str(m)}, inputs, out))
        if 9 <= m <= 257:
            assert rc == 0 and seen["numerics"].m == m, err
        else:
            assert_input_error(rc, err, "--m")
            assert not seen and list(Path(d).iterdir()) == []


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(dt=st.floats(min_value=1e-9, max_value=2.0), k=st.integers(1, 5))
def test_property_dt_and_save_dt(inputs, dt, k):
    """--save-dt = k --dt is accepted for every dt in (0, 1] with at most 1e7 steps to
    --tf 1 and saved frames that fit the memory limit; a larger dt, more steps or more
    frames is bad input naming the flag."""
    n = 1.0 / dt
    if abs(dt - 1.0) < 1e-9 or abs(n - 1e7) < 1e-2:
        return
    with pytest.MonkeyPatch.context() as mp, tempfile.TemporaryDirectory() as d:
        seen = {}
        mp.setattr("solver.api.simulate_steady", _fake_sim(seen, "steady"))
        out = Path(d) / "r.h5"
        argv = _argv(STEADY, {"--dt": repr(dt), "--save-dt": repr(k * dt), "--tf": "1"},
                     inputs, out)
        rc, _, err = run_cli(argv)
        if dt > 1.0:
            assert_input_error(rc, err, "--dt")
        elif n > 1e7:
            assert_input_error(rc, err, "--tf / --dt")
        elif run_size_problem(1.0, k * dt, 13, dt) is not None:
            assert_input_error(rc, err, "--tf / --save-dt")
        else:
            assert rc == 0, (dt, k, err)
            assert seen["numerics"].dt == dt and out.exists()
        if rc:
            assert not seen and list(Path(d).iterdir()) == []


# ------------------------------------------------------- physics failure vs. crash (point 3)

def test_physics_failure_is_a_result(tmp_path):
    """A membrane without stiffness or pretension (R3 = T0 = 0) cannot hold the flow:
    the run ends 'failed' with its reason and the data up to t_reached; exit status 0."""
    out = tmp_path / "f.h5"
    r = subprocess.run([sys.executable, "-m", "solver", "steady", "--R3", "0", "--T0", "0",
                        "--A", "5", "--tf", "5", *FAST, "-o", str(out)],
                       capture_output=True, text=True, cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr
    res = sio.load(out)
    a = res.attrs
    assert a["status"] == "failed" and a["status_reason"]
    assert 0 < a["t_reached"] < 5 and a["t_reached"] == res.series["t"][-1]
    assert np.all(np.isfinite(res.series["x"])) and np.all(np.isfinite(res.series["y"]))
    s = json.loads(subprocess.run([sys.executable, "-m", "solver", "summary", str(out)],
                                  capture_output=True, text=True, cwd=REPO,
                                  timeout=120).stdout)
    assert s["status"] == "failed" and s["t_reached"] == a["t_reached"]


def _failing_step(t_fail, exc):
    """Simulation.attempt failing beyond t_fail: as a failed solve (PhysicsFailure), or by
    raising exc (a bug)."""
    real = simulation.Simulation.attempt

    def attempt(self, h, estimate=False):
        att = real(self, h, estimate)
        if self.t + h > t_fail:
            if exc is not simulation.PhysicsFailure:
                raise exc(f"injected at t = {self.t + h:.6g}")
            att.status, att.err = simulation.SolveStatus.NOT_CONVERGED, None
        return att
    return attempt


@pytest.mark.parametrize("kind", ["steady", "tack"])
def test_newton_failure_ends_run_failed(inputs, tmp_path, monkeypatch, kind):
    """Every retry of a step failing (as Newton divergence does) ends the run 'failed'."""
    t_fail = 1.0 if kind == "steady" else 6.0
    monkeypatch.setattr(simulation.Simulation, "attempt",
                        _failing_step(t_fail, simulation.PhysicsFailure))
    out = tmp_path / "f.h5"
    base = STEADY if kind == "steady" else TACK
    with np.errstate(all="ignore"):
        rc, _, err = run_cli(_argv(base, {"--no-checkpoint": True}, inputs, out))
    assert rc == 0, err
    a = sio.read_attrs(out)
    assert a["status"] == "failed" and "Newton did not converge" in a["status_reason"]
    assert a["t_reached"] == pytest.approx(t_fail, abs=0.051)
    with h5py.File(out, "r") as f:
        assert f["t"][-1] == a["t_reached"]


def test_bug_raises_and_writes_nothing(inputs, tmp_path, monkeypatch):
    monkeypatch.setattr(simulation.Simulation, "attempt", _failing_step(1.0, ZeroDivisionError))
    out = tmp_path / "f.h5"
    with pytest.raises(ZeroDivisionError), np.errstate(all="ignore"):
        run_cli(_argv(STEADY, {"--no-checkpoint": True}, inputs, out))
    assert not out.exists() and not list(tmp_path.glob(".*.tmp"))


def test_bug_exits_nonzero_real_command_line(tmp_path):
    out = tmp_path / "f.h5"
    code = (
        "import sys\n"
        "from solver import simulation\n"
        "def boom(self, h, estimate=False):\n"
        "    raise KeyError('a bug')\n"
        "simulation.Simulation.attempt = boom\n"
        "from solver.cli import main\n"
        f"sys.exit(main({STEADY + ['--no-checkpoint', '-o', str(out)]!r}))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO,
                       timeout=120)
    assert r.returncode == 1 and "Traceback" in r.stderr and "a bug" in r.stderr
    assert files_under(tmp_path) == []


# ------------------------------------------------------------------ batch: several runs per process

def _datasets(path):
    with h5py.File(path, "r") as f:
        return {k: f[k][()] for k in f if isinstance(f[k], h5py.Dataset) and k != "wall_time"}


def test_batch_runs_each_command_as_on_its_own(inputs, tmp_path):
    """Results of a batch are bitwise those of separate processes; a run with bad input
    is reported with its -o path and flag, and the runs after it still run."""
    tack = _argv(TACK, {"--quiet": None}, inputs, "{out}")
    cmds = [shlex.join(tack).format(out=tmp_path / name) for name in ("a.h5", "a2.h5")]
    cmds.insert(1, shlex.join(_argv(TACK, {"--R1": "0"}, inputs, tmp_path / "bad.h5")))
    r = subprocess.run([sys.executable, "-m", "solver", "batch", *cmds], capture_output=True,
                       text=True, cwd=REPO, timeout=300)
    assert r.returncode == 2, r.stderr
    lines = [line for line in r.stderr.splitlines() if line.startswith(("error:", "batch"))]
    assert lines[1] == f"error: run 2/3 (-o {tmp_path / 'bad.h5'}): --R1 must be > 0, got 0"
    assert [line.rsplit(" ", 1)[-1] for line in lines if line.startswith("batch")] == ["0", "2", "0"]
    assert "Traceback" not in r.stderr and not (tmp_path / "bad.h5").exists()
    alone = tmp_path / "alone.h5"
    r = subprocess.run([sys.executable, "-m", "solver", *_argv(TACK, {}, inputs, alone)],
                       capture_output=True, text=True, cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr
    ref = _datasets(alone)
    for name in ("a.h5", "a2.h5"):
        got = _datasets(tmp_path / name)
        assert got.keys() == ref.keys()
        assert all(np.array_equal(got[k], ref[k], equal_nan=True) for k in ref), name
    assert sio.read_attrs(tmp_path / "a2.h5")["R1"] == 1.0
    assert not list(tmp_path.glob("*.ckpt"))


@pytest.mark.parametrize("cmds,needle", [
    (["summary {steady}"], "run 1/1: a batch command starts with steady or tack, got 'summary'"),
    (["batch 'tack -o x.h5'"], "got 'batch'"),
    ([""], "got an empty command"),
    (["tack --initial '{steady}"], "run 1/1: cannot split the command line"),
    (["tack --initial {steady} --R1 1 --tack-time 2 --tf 8 --xi 0.5 -o {out}"],
     "run 1/1 (-o {out}): --xi"),
    (["steady --R3 10 --T0 1 --A 95 --output={out}"], "run 1/1 (-o {out}): --A"),
    (["steady --R3 10 --T0 1 -o {out}"],
     "run 1/1 (-o {out}): the following arguments are required: --A"),
])
def test_batch_bad_command(inputs, tmp_path, cmds, needle):
    names = dict({k: str(v) for k, v in inputs.items()}, out=str(tmp_path / "o.h5"))
    rc, stdout, err = run_cli(["batch", *[c.format(**names) for c in cmds]])
    assert rc == 2 and stdout == ""
    first, status = err.splitlines()
    assert first.startswith("error: ") and needle.format(**names) in first, err
    assert status == f"batch {first[len('error: '):].split(':')[0]}: exit status 2"
    assert files_under(tmp_path) == []


def test_batch_needs_a_command_and_has_help():
    rc, _, err = run_cli(["batch"])
    assert_input_error(rc, err, "CMD")
    with pytest.raises(SystemExit) as e:
        run_cli(["batch", "--help"])
    assert e.value.code == 0


def test_batch_runs_the_others_after_a_crash(inputs, tmp_path, monkeypatch):
    """A bug in one run: its traceback, status 1, the next run still written; exit 1."""
    real = simulation.Simulation.attempt
    calls = {"n": 0}

    def attempt(self, h, estimate=False):
        if self.R1 == 10.0:
            raise KeyError("a bug")
        calls["n"] += 1
        return real(self, h, estimate)
    monkeypatch.setattr(simulation.Simulation, "attempt", attempt)
    base = _argv(TACK, {"--no-checkpoint": True}, inputs, "{out}")
    bug = shlex.join(with_flags(base, {"--R1": "10"})).format(out=tmp_path / "bug.h5")
    good = shlex.join(base).format(out=tmp_path / "good.h5")
    with np.errstate(all="ignore"):
        rc, _, err = run_cli(["batch", bug, good])
    assert rc == 1 and "Traceback" in err and "a bug" in err
    assert err.splitlines()[-2:] == [f"batch run 1/2 (-o {tmp_path / 'bug.h5'}): exit status 1",
                                     f"batch run 2/2 (-o {tmp_path / 'good.h5'}): exit status 0"]
    assert files_under(tmp_path) == ["good.h5"] and calls["n"] > 0
