"""Flip-boundary search (solver/flipmap.py) on analytic boundaries, its tables, and the
quick preset's map through Snakemake."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from solver import flipmap as fm
from solver.tables import flipmap as fmt

REPO = Path(__file__).resolve().parents[1]
NF, F, OSC, IND, FAIL = fm.NOT_FLIPPED, fm.FLIPPED, fm.OSCILLATING, fm.INDETERMINATE, fm.FAILED


class Counter:
    """evaluate(v) of a known class function, counting the calls per value."""

    def __init__(self, cls):
        self.cls, self.calls = cls, {}

    def __call__(self, v):
        self.calls[v] = self.calls.get(v, 0) + 1
        return self.cls(v)


def test_one_boundary_is_bracketed_to_tol():
    ev = Counter(lambda v: F if v > 13.3 else NF)
    transitions, trials = fm.search(ev, 1.0, 25.0, 7, 0.25)
    assert len(transitions) == 1
    t = transitions[0]
    assert t.lo < 13.3 < t.hi and t.hi - t.lo <= 0.25
    assert (t.class_lo, t.class_hi, t.direction) == (NF, F, "not_flipped->flipped")
    assert [s for _, _, s in trials].count("scan") == 7
    assert len(trials) == 7 + 4 == len(ev.calls)          # 4 bisections take 4 deg to 0.25
    assert set(ev.calls.values()) == {1}                  # no value is run twice
    assert t.row("linear", 0.25)["within_tol"] and t.row("linear", 0.25)["mid"] == 0.5 * (t.lo + t.hi)


def test_non_monotone_boundary_reports_both_transitions():
    ev = Counter(lambda v: F if 8.1 < v < 16.7 else NF)
    transitions, _ = fm.search(ev, 1.0, 25.0, 7, 0.25)
    assert [t.direction for t in transitions] == ["not_flipped->flipped", "flipped->not_flipped"]
    assert transitions[0].lo < 8.1 < transitions[0].hi
    assert transitions[1].lo < 16.7 < transitions[1].hi
    assert all(t.hi - t.lo <= 0.25 for t in transitions)


def test_a_third_class_inside_a_bracket_splits_it():
    # the midpoint 11 of the scan bracket [9, 13] lands in an indeterminate window
    ev = Counter(lambda v: NF if v < 10.5 else IND if v < 11.5 else F)
    transitions, _ = fm.search(ev, 1.0, 25.0, 7, 0.25)
    assert [t.direction for t in transitions] == ["not_flipped->indeterminate",
                                                  "indeterminate->flipped"]
    assert transitions[0].lo < 10.5 <= transitions[0].hi
    assert transitions[1].lo < 11.5 <= transitions[1].hi
    assert all(t.flags()["with_indeterminate"] for t in transitions)
    assert not any(t.flags()["with_failed"] for t in transitions)


def test_failed_and_oscillating_runs_are_their_own_classes():
    ev = Counter(lambda v: NF if v < 6 else FAIL if v < 14 else OSC)
    transitions, _ = fm.search(ev, 1.0, 25.0, 7, 0.25)
    assert [t.direction for t in transitions] == ["not_flipped->failed", "failed->oscillating"]
    assert transitions[0].flags()["with_failed"] and transitions[1].flags()["with_oscillating"]


def test_log_scale_bisects_geometrically_to_a_relative_tol():
    ev = Counter(lambda v: F if v > 0.05 else NF)
    transitions, trials = fm.search(ev, 0.01, 1.0, 9, 0.02, scale="log")
    (t,) = transitions
    assert t.lo < 0.05 < t.hi and t.hi / t.lo - 1 <= 0.02 * (1 + 1e-9)
    scan = [v for v, _, s in trials if s == "scan"]
    assert np.allclose(np.diff(np.log(scan)), math.log(10) / 4, rtol=1e-5)


def test_trial_budget_leaves_a_flagged_bracket():
    ev = Counter(lambda v: F if v > 13.3 else NF)
    (t,), trials = fm.search(ev, 1.0, 25.0, 7, 0.25, max_trials=9)
    assert len(trials) == 9
    assert t.hi - t.lo > 0.25 and "budget" in t.reason
    assert not t.row("linear", 0.25)["within_tol"]


def test_no_change_no_transition():
    transitions, trials = fm.search(lambda v: F, 1.0, 25.0, 7, 0.25)
    assert transitions == [] and len(trials) == 7


@pytest.mark.parametrize("kwargs, message", [
    (dict(scan=5), "scan must be at least 6"),
    (dict(lo=5.0, hi=5.0), "lo < hi"),
    (dict(lo=0.0, scale="log"), "lo > 0"),
    (dict(tol=0.0), "tol must be > 0"),
    (dict(scale="cubic"), "scale must be one of"),
])
def test_bad_search_settings(kwargs, message):
    args = dict(lo=1.0, hi=25.0, scan=7, tol=0.25) | kwargs
    with pytest.raises(ValueError, match=message):
        fm.search(lambda v: F, **args)


def test_an_unknown_class_is_refused():
    with pytest.raises(ValueError, match="not one of"):
        fm.search(lambda v: "maybe", 1.0, 25.0, 7, 0.25)


def test_trial_class():
    assert fm.trial_class({"status": "failed", "flip": F}) == FAIL
    assert fm.trial_class({"status": "completed", "flip": F, "oscillating": True}) == OSC
    assert fm.trial_class({"status": "completed", "flip": NF, "oscillating": False}) == NF
    assert fm.trial_class({"status": "completed", "flip": None}) == IND


def test_class_at_reads_the_map():
    trials = [(1.0, NF), (5.0, NF), (9.0, F), (7.0, NF), (8.0, F)]
    brackets = [(7.0, 8.0)]
    assert fm.class_at(3.0, trials, brackets) == NF
    assert fm.class_at(7.5, trials, brackets) is None       # inside the bracket
    assert fm.class_at(8.5, trials, brackets) == F
    assert fm.class_at(0.5, trials, brackets) is None       # outside the scanned range


def _point(name, vary, trials, transitions, **params):
    return dict(map="m", point=name, vary=vary, params=params, scale="linear", tol=0.25, t_f=250,
                trials=trials, transitions=transitions)


def _trial_rows(values, cls, **params):
    return [dict(value=v, **(params | {"A": v}), status="completed", flip=c, oscillating=False,
                 y_dist=0.1 if c == F else 2.0, **{"class": c}, path=f"p{v}") for v, c in
            zip(values, cls)]


def test_tables_and_sweep_consistency(tmp_path):
    base = dict(R1=1.0, R3=10.0, T0=0.1, tack_time=10.0, xi=0.0, sigma=0.0, chord=2.0)
    tr = fm.Transition(5.0, 5.25, NF, F, 4)
    p1 = _point("a", "A", _trial_rows([1, 5, 5.25, 9], [NF, NF, F, F], **base),
                [tr.row("linear", 0.25)], **base)
    p2 = _point("b", "A", _trial_rows([1, 9], [F, F], **base | {"T0": 1.0}), [], **base | {"T0": 1.0})
    paths = []
    for p in (p1, p2):
        paths.append(tmp_path / f"{p['point']}.json")
        paths[-1].write_text(json.dumps(p))
    transitions, trials = fmt.write_tables(paths, tmp_path / "t.csv", tmp_path / "tr.csv")
    assert list(transitions.columns) == list(fmt.TRANSITION_COLUMNS)
    assert list(transitions["direction"]) == ["not_flipped->flipped", "none"]
    assert transitions["class_lo"].iloc[1] == F and math.isnan(transitions["A"].iloc[0])
    assert list(transitions["n_trials"]) == [4, 2]
    assert len(trials) == 6 and pd.read_csv(tmp_path / "tr.csv").shape == trials.shape
    runs = pd.DataFrame([dict(base, A=a, status="completed", flip=c, oscillating=False, y_dist=y,
                              t_f=500.0, sweep=True, path=f"s{a}")
                         for a, c, y in ((2, NF, 2.1), (5.1, F, 0.1), (8, NF, 1.9))]
                        + [dict(base, T0=1.0, A=5, status="completed", flip=F, oscillating=False,
                                y_dist=0.01, t_f=500.0, sweep=True, path="s")])
    check = fmt.sweep_consistency(pd.read_csv(tmp_path / "t.csv"), pd.read_csv(tmp_path / "tr.csv"),
                                  runs)
    got = {(r.point, r.value): r.consistent for r in check.itertuples()}
    assert got == {("a", 2.0): True, ("a", 5.1): None, ("a", 8.0): False, ("b", 5.0): True}
    assert check.loc[check["consistent"] == False, "y_dist"].tolist() == [1.9]  # noqa: E712


@pytest.mark.slow
def test_quick_map_through_snakemake(tmp_path):
    """The quick preset's map from empty results: its tables and figure, trials as ordinary
    runs reused by a second search."""
    res = tmp_path / "results"
    cmd = [sys.executable, "-m", "snakemake", "-j2", "flipmap", "--configfile", "config/quick.yaml",
           "--config", f"results_dir={res}", "-q"]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stderr[-3000:]
    transitions = pd.read_csv(res / "tables" / "flipmap.csv")
    trials = pd.read_csv(res / "tables" / "flipmap_trials.csv")
    assert set(transitions["point"]) == set(trials["point"]) and transitions["point"].nunique() == 2
    assert transitions["within_tol"].all()
    assert set(trials["class"]) <= set(fm.CLASSES)
    assert all(Path(p).exists() for p in trials["path"])
    for r in transitions[transitions["direction"] != "none"].itertuples():
        sel = trials[trials["point"] == r.point].set_index("value")["class"]
        assert (sel[r.lo], sel[r.hi]) == (r.class_lo, r.class_hi)
        assert not sel[(sel.index > r.lo) & (sel.index < r.hi)].size     # nothing inside
    assert (res / "figures" / "flipmap_quick.png").stat().st_size > 10_000
    # a second search from the stored trials reruns none of them
    for js in (res / "flipmap" / "quick").glob("*.json"):
        js.unlink()
    proc = subprocess.run(cmd + ["--forcerun", "flipmap_point"], cwd=REPO, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    for js in (res / "flipmap" / "quick").glob("*.json"):
        assert all(t["reused"] for t in json.loads(js.read_text())["trials"])


def test_a_trial_is_the_run_the_cli_makes(tmp_path):
    """Trials computes a missing steady shape and tack as the steady and tack rules do: the
    datasets and attributes equal those of `python -m solver` (wall times aside), and a
    second Trials reads the file instead of rerunning it."""
    from solver import io
    from solver.numerics import Numerics

    num = dict(m=13, delta=0.2, delta0=0.001, save_dt=0.5, shedding="segment", fixed_step=True, dt=0.05)
    point = dict(R1=1.0, R3=10.0, T0=0.1, tack_time=2.0, xi=0.0, sigma=0.0, chord=2.0)
    steady_path = lambda A, R3, T0: str(tmp_path / f"steady_A{A:g}.h5")  # noqa: E731
    steady_run = lambda A, R3, T0: (steady_path(A, R3, T0),  # noqa: E731
                                    dict(R1=0.1, R3=R3, T0=T0, A=A, tf=4.0, bump=0.0))
    tack_path = lambda spec: str(tmp_path / f"tack_A{spec['A']:g}.h5")  # noqa: E731
    kw = dict(t_i=1.0, t_f=6.0, log=lambda s: None)
    trials = fm.Trials(point, "A", Numerics(**num), steady_run, tack_path, **kw)
    assert trials(5.0) == IND                      # shorter than 150: not classified
    assert not trials.rows[0]["reused"]
    flags = ["--m", "13", "--delta", "0.2", "--save-dt", "0.5", "--shedding", "segment",
             "--fixed-step", "--dt", "0.05", "--quiet"]
    cli = [sys.executable, "-m", "solver"]
    subprocess.run(cli + ["steady", "--R3", "10", "--T0", "0.1", "--A", "5", "--tf", "4",
                          "-o", str(tmp_path / "s.h5")] + flags, check=True, cwd=REPO)
    subprocess.run(cli + ["tack", "--initial", steady_path(5.0, 10, 0.1), "--R1", "1",
                          "--tack-time", "2", "--xi", "0", "--ti", "1", "--tf", "6",
                          "-o", str(tmp_path / "t.h5")] + flags, check=True, cwd=REPO)
    for ours, theirs in ((steady_path(5.0, 10, 0.1), tmp_path / "s.h5"),
                         (tack_path({"A": 5.0}), tmp_path / "t.h5")):
        a, b = io.load(ours), io.load(theirs)
        assert a.attrs.keys() == b.attrs.keys()
        for k in a.attrs:
            assert str(a.attrs[k]) == str(b.attrs[k]), k
        for k in a.series:
            if k != "wall_time":
                np.testing.assert_array_equal(a.series[k], b.series[k], err_msg=k)
    assert io.load(tack_path({"A": 5.0})).attrs["initial"] == steady_path(5.0, 10, 0.1)
    again = fm.Trials(point, "A", Numerics(**num), steady_run, tack_path, **kw)
    assert again(5.0) == IND and again.rows[0]["reused"]


@pytest.mark.parametrize("change, t_f", [({"xi": 0.45}, 6.0), ({}, 1.0), ({"tack_time": 0.01}, 6.0)],
                         ids=["no_profile", "tf_before_ti", "tack_shorter_than_dt"])
def test_a_trial_refuses_bad_input_as_the_cli_does(tmp_path, change, t_f):
    """A trial whose tack has no Theta(t) profile, ends before it starts or is shorter than
    a step is refused before it runs, with the line the command line prints (exit 2), and
    leaves no tack result behind."""
    from solver.cli import flag
    from solver.numerics import Numerics
    from solver.ranges import InputError

    num = dict(m=13, save_dt=0.5, fixed_step=True, dt=0.05)
    point = dict(R1=1.0, R3=10.0, T0=0.1, tack_time=2.0, xi=0.0, sigma=0.0, chord=2.0) | change
    steady = str(tmp_path / "steady.h5")
    trials = fm.Trials(point, "A", Numerics(**num),
                       lambda A, R3, T0: (steady, dict(R1=0.1, R3=R3, T0=T0, A=A, tf=2.0)),
                       lambda spec: str(tmp_path / "tack.h5"), t_i=1.0, t_f=t_f,
                       log=lambda s: None)
    with pytest.raises(InputError) as exc:
        trials(5.0)
    assert not (tmp_path / "tack.h5").exists()
    p = point
    proc = subprocess.run(
        [sys.executable, "-m", "solver", "tack", "--initial", steady, "--R1", "1",
         "--tack-time", str(p["tack_time"]), "--xi", str(p["xi"]), "--ti", "1", "--tf", str(t_f),
         "--m", "13", "--save-dt", "0.5", "--fixed-step", "--dt", "0.05", "--quiet",
         "-o", str(tmp_path / "cli.h5")], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2 and proc.stderr == f"error: {exc.value.text(flag)}\n"
    assert not (tmp_path / "cli.h5").exists()
