"""The real command line against the ranges table (solver.ranges), with real runs.

For every number flag of `steady` and `tack`: a value just inside and just outside each
bound of its range, and -1, -10, 0, NaN, +-inf, 1e308, text and "". Outside the range:
exit 2, one line naming the flag, no file left. Just inside a bound: the run is done (exit
0, the result and nothing else), unless a rule between flags refuses it (REFUSED, with the
flag named). The other values: exit 0 with a result, or exit 2 with one line naming the
flag; never a traceback. Runs are in-process (`cli.main`) at the smallest m and t_f.
"""
import math
import tempfile
from pathlib import Path

import pytest
from conftest import run_cli, write_steady

from solver import cli
from solver.numerics import NUMERICS
from solver.ranges import PARAMETERS

M = "9"                      # the smallest m of the table
FIXED = ["--fixed-step", "--dt", "0.05"]
STEADY = ["steady", "--R3", "10", "--T0", "1", "--A", "5", "--tf", "0.1", "--m", M, "--quiet"]
TACK = ["tack", "--initial", "{steady}", "--R1", "1", "--tack-time", "0.1", "--ti", "0",
        "--tf", "0.2", "--m", M, "--quiet"]
ADAPTIVE_FLAGS = {"--rtol", "--atol", "--dt-max", "--dt-min"}
#: A slack tack runs until its chord is C (t_i + 10).
LONGER = {"--chord": ["--tf", "10.5"]}

NUMERICS_FLAGS = {"--m": "m", "--dt": "dt", "--delta": "delta", "--delta0": "delta0",
                  "--save-dt": "save_dt", "--rtol": "rtol", "--atol": "atol",
                  "--dt-max": "dt_max", "--dt-min": "dt_min",
                  "--checkpoint-every": "checkpoint_every"}
FLAGS = {
    "steady": {"--R3": "R3", "--T0": "T0", "--A": "A", "--R1": "R1", "--tf": "t_f",
               "--bump": "bump", **NUMERICS_FLAGS},
    "tack": {"--R1": "R1", "--tack-time": "tack_time", "--xi": "xi", "--sigma": "sigma",
             "--chord": "chord", "--ti": "t_i", "--tf": "t_f", **NUMERICS_FLAGS},
}
SPECIALS = ["-1", "-10", "0", "nan", "inf", "-inf", "1e308", "text", ""]

#: Values just inside a range that a rule between flags refuses: (kind, flag, bound) -> the
#: words of the one-line message (the flag itself is always named too); fixed steps only:
#: (kind, flag, bound, "fixed").
REFUSED = {
    ("steady", "--tf", "lo", "fixed"): "at least one time step --dt",
    ("tack", "--tf", "lo", "fixed"): "at least one time step --dt",
    ("steady", "--tf", "hi"): "--tf / --save-dt",           # 1e6 saved frames
    ("tack", "--tf", "hi"): "--tf / --save-dt",
    ("steady", "--dt", "lo"): "a multiple of --dt",          # save_dt 0.1 / 5e-324
    ("tack", "--dt", "lo"): "a multiple of --dt",
    ("steady", "--dt", "hi"): "--save-dt",                   # dt 1 > save_dt 0.1
    ("tack", "--dt", "hi"): "--save-dt",
    ("steady", "--save-dt", "lo"): "--save-dt",              # below dt
    ("tack", "--save-dt", "lo"): "--save-dt",
    ("steady", "--dt-max", "lo"): "--dt-min",                # dt_min 1e-6 > dt_max
    ("tack", "--dt-max", "lo"): "--dt-min",
    ("steady", "--dt-min", "hi"): "dt-max",                   # dt_min 1 > dt_max 0.1
    ("tack", "--dt-min", "hi"): "dt-max",
    ("tack", "--tack-time", "lo", "fixed"): "one time step --dt",
    ("tack", "--tack-time", "lo", "adaptive"): "no Theta(t) profile",  # Theta'' overflows
    ("steady", "--dt-min", "lo"): "--save-dt / --dt-min",    # > 1e7 steps between frames
    ("tack", "--dt-min", "lo"): "--save-dt / --dt-min",
    ("tack", "--xi", "lo"): "no Theta(t) profile",           # the spline fails near 0.43
    ("tack", "--xi", "hi"): "no Theta(t) profile",
}


def probes(rng):
    """(bound, inside, text) just inside and just outside each bound of `rng`."""
    out = []
    for side, b, is_open, inward in (("lo", rng.lo, rng.lo_open, math.inf),
                                     ("hi", rng.hi, rng.hi_open, -math.inf)):
        if b is None:
            continue
        if rng.integer:
            inside, outside = (b + 1, b) if is_open else (b, b - 1 if side == "lo" else b + 1)
            out += [(side, True, str(int(inside))), (side, False, str(int(outside)))]
        else:
            step_in = math.nextafter(b, inward)
            step_out = math.nextafter(b, -inward)
            inside, outside = (step_in, b) if is_open else (b, step_out)
            out += [(side, True, repr(float(inside))), (side, False, repr(float(outside)))]
    return out


def in_range(rng, text):
    """Whether the CLI should parse `text` as a value in range (int() for integers)."""
    try:
        v = int(text) if rng.integer else float(text)
    except ValueError:
        return False
    return rng.contains(v)


@pytest.fixture(scope="module")
def steady_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("initial") / "steady.h5"
    rc, _, err = run_cli(STEADY + FIXED + ["-o", str(path)])
    assert rc == 0 and path.exists(), err
    return path


def argv_for(kind, flag, text, steady, out, mode):
    base = [a.format(steady=steady) for a in (STEADY if kind == "steady" else TACK)]
    base += FIXED if mode == "fixed" else []
    for i in range(0, len(LONGER.get(flag, [])), 2):
        j = base.index(LONGER[flag][i])
        base[j + 1] = LONGER[flag][i + 1]
    if flag in base:
        i = base.index(flag)
        argv = base[:i] + [flag, text] + base[i + 2:]
    else:
        argv = base + [flag, text]
    return argv + ["-o", str(out)]


def check(kind, flag, text, steady, mode, expect, refused=None):
    """None if the command behaved as `expect` ('run', 'refused', 'run or refused'),
    else what went wrong. A tack's --m needs a steady shape of the same m: made here for
    a valid m (an invalid one is refused before the shape is read)."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "r.h5"
        if kind == "tack" and flag == "--m" and in_range(NUMERICS["m"], text):
            steady = write_steady(Path(d) / "steady.h5", "--m", text, "--tf", "0.1")
            out = Path(d) / "tack" / "r.h5"
        rc, _, err = run_cli(argv_for(kind, flag, text, steady, out, mode))
        left = sorted(p.name for p in out.parent.iterdir()) if out.parent.exists() else []
    one_line = err.count("\n") == 1 and err.startswith("error: ") and flag in err
    if rc == 0 and expect != "refused":
        return None if left == ["r.h5"] else f"exit 0 but left {left}"
    if rc == 2 and expect != "run":
        if not one_line:
            return f"exit 2 without one line naming {flag}: {err!r}"
        if refused is not None and refused not in err:
            return f"refused for another reason: {err!r}"
        return None if left == [] else f"exit 2 but left {left}"
    return f"exit {rc}, expected {expect}: {err.strip()[-300:]!r}"


def modes(flag):
    """Adaptive-step flags need adaptive steps, --dt fixed ones; --m (the slow one) is
    tried with fixed steps, every other flag with both."""
    if flag in ADAPTIVE_FLAGS:
        return ["adaptive"]
    return ["fixed"] if flag in ("--dt", "--m") else ["fixed", "adaptive"]


#: --m 257 takes most of the time (a step costs O(m^3)): marked slow
CASES = [pytest.param(kind, flag, mode, id=f"{kind}{flag}-{mode}",
                      marks=[pytest.mark.slow] if flag == "--m" else [])
         for kind in FLAGS for flag in FLAGS[kind] for mode in modes(flag)]


@pytest.mark.parametrize("kind, flag, mode", CASES)
def test_every_value_runs_or_is_refused_in_one_line(kind, flag, mode, steady_file):
    rng = (NUMERICS | PARAMETERS)[FLAGS[kind][flag]]
    problems = []
    for side, inside, text in probes(rng):
        refused = None
        if inside:
            refused = REFUSED.get((kind, flag, side), REFUSED.get((kind, flag, side, mode)))
        expect = "run" if inside and refused is None else "refused"
        why = check(kind, flag, text, steady_file, mode, expect, refused)
        if why:
            problems.append(f"{flag} {text} ({'inside' if inside else 'outside'} {side}): {why}")
    for text in SPECIALS:
        expect = "run or refused" if in_range(rng, text) else "refused"
        why = check(kind, flag, text, steady_file, mode, expect)
        if why:
            problems.append(f"{flag} {text!r}: {why}")
    assert not problems, "\n".join(problems)


def test_the_probes_reach_both_sides_of_every_bound():
    assert probes(PARAMETERS["A"]) == [("lo", True, "0.0"), ("lo", False, "-5e-324"),
                                       ("hi", True, "89.99999999999999"), ("hi", False, "90.0")]
    assert probes(NUMERICS["m"]) == [("lo", True, "9"), ("lo", False, "8"),
                                     ("hi", True, "257"), ("hi", False, "258")]
    assert in_range(PARAMETERS["A"], "0") and not in_range(PARAMETERS["A"], "-10")
    assert not in_range(NUMERICS["m"], "1e308") and not in_range(PARAMETERS["A"], "")
