"""solver.tables.paper_check: the registry of checks, the compare rules, the schema of
config/paper_reference.yaml and the pairing of runs that differ in one parameter."""
import copy

import numpy as np
import pandas as pd
import pytest
import yaml

from solver.tables import paper_check as pc
from solver.tables import table1

REF = yaml.safe_load(table1.REFERENCE.read_text())


def _claim(claim_id):
    return next(i for i, c in enumerate(REF["claims"]) if c["id"] == claim_id)


def _write(tmp_path, ref):
    path = tmp_path / "ref.yaml"
    path.write_text(yaml.safe_dump(ref))
    return path


def test_every_claim_names_a_registered_check_and_every_check_is_used():
    assert {c["check"] for c in REF["claims"]} == set(pc.CHECKS)
    for c in REF["claims"]:
        assert pc.claim_check(c) is pc.CHECKS[c["check"]]


@pytest.mark.parametrize("where,value,named", [
    (("claims", _claim("T0_star"), "compare"), "abs:0.15", f"claims[{_claim('T0_star')}] (T0_star).compare"),
    (("claims", _claim("T0_star"), "compare"), {"abs": -1}, f"claims[{_claim('T0_star')}] (T0_star).compare.abs"),
    (("claims", _claim("T0_star"), "compare"), {"abs": 0.1, "le": 1}, "(T0_star).compare"),
    (("claims", _claim("n_failed"), "compare"), {"near": 3}, "(n_failed).compare"),
    (("claims", _claim("n_failed"), "check"), 3, "(n_failed).check"),
    (("claims", _claim("n_failed"), "colour"), "red", "(n_failed)"),
    (("table1", "tolerance", "small"), -0.1, "table1.tolerance.small"),
    (("table1", "pct_flipped", 10, 1.0, 5), "six", "table1.pct_flipped.10.1.0.5"),
    (("table1",), {"mean_y_dist": {}}, "table1"),
])
def test_schema_names_the_bad_entry(tmp_path, where, value, named):
    ref = copy.deepcopy(REF)
    node = ref
    for k in where[:-1]:
        node = node[k]
    node[where[-1]] = value
    with pytest.raises(ValueError) as err:
        table1.load_reference(_write(tmp_path, ref))
    msg = str(err.value)
    assert named in msg and "\n" not in msg, msg


def test_missing_claim_key_and_repeated_id_are_refused(tmp_path):
    ref = copy.deepcopy(REF)
    del ref["claims"][3]["paper"]
    with pytest.raises(ValueError, match=r"claims\[3\] \(n_analysed\): 'paper' is a required"):
        table1.load_reference(_write(tmp_path, ref))
    ref = copy.deepcopy(REF)
    ref["claims"][4]["id"] = ref["claims"][3]["id"]
    with pytest.raises(ValueError, match="id 'n_analysed' is used twice"):
        table1.load_reference(_write(tmp_path, ref))


def test_unknown_check_or_bad_args_name_the_claim(tmp_path):
    ref = copy.deepcopy(REF)
    ref["claims"][0]["check"] = "evaluate"          # a function of the module, not a check
    with pytest.raises(ValueError, match="claim 'n_cases': unknown check 'evaluate'"):
        pc.make({}, tmp_path / "pc.md", reference=_write(tmp_path, ref))
    ref = copy.deepcopy(REF)
    ref["claims"][_claim("n_failed")]["args"] = {"time": 150}
    with pytest.raises(ValueError, match="claim 'n_failed': args of check 'n_failed_before'"):
        pc.make({}, tmp_path / "pc.md", reference=_write(tmp_path, ref))
    assert not (tmp_path / "pc.md").exists()


@pytest.mark.parametrize("ours,paper,rule,verdict", [
    (64, 64, "exact", "agree"), (63, 64, "exact", "differ"),
    (True, "words", "true", "agree"), (1, "words", "true", "differ"),
    (74, 64, {"abs": 10}, "agree"), (74.5, 64, {"abs": 10}, "differ"),
    (110, 100, {"rel": 0.1}, "agree"), (111, 100, {"rel": 0.1}, "differ"),
    (0.02, 0.0, {"le": 0.02}, "agree"), (0.03, 0.0, {"le": 0.02}, "differ"),
    (0.5, "words", {"ge": 0.5}, "agree"), (0.4, "words", {"ge": 0.5}, "differ"),
    (None, 1, {"abs": 1}, "untested"), (float("nan"), 1, "exact", "untested"),
])
def test_judge(ours, paper, rule, verdict):
    assert pc.judge(ours, paper, rule) == verdict


@pytest.mark.parametrize("rule", ["abs:0.15", "near", {"abs": "x"}, {"exact": 1}, {"abs": 1, "le": 2},
                                  {"abs": True}, None])
def test_unknown_compare_rule_is_refused(rule):
    with pytest.raises(ValueError, match="unknown compare rule"):
        pc.judge(1, 1, rule)


def test_rule_text_is_the_reports_column():
    assert [pc.rule_text(r) for r in ("exact", "true", {"abs": 10}, {"abs": 0.15}, {"le": 0.02})] \
        == ["exact", "true", "abs:10", "abs:0.15", "le:0.02"]


def _runs(times):
    """Usable flipped sweep runs at R1 = 1, R3 = 10, T0 = 0.1, xi = 0: {(A, tack_time): t1}
    (t2 = t3 = t1); a value None is a run that did not flip."""
    rows = []
    for (A, dt), t in times.items():
        rows.append(dict(R1=1.0, R3=10.0, T0=0.1, A=A, tack_time=dt, xi=0.0, sigma=0, chord=2,
                         sweep=True, t_reached=500, y_dist=0.001 if t else 1.0,
                         flip="flipped" if t else "not_flipped",
                         t1=t or np.nan, t2=t or np.nan, t3=t or np.nan))
    return {"runs": pd.DataFrame(rows)}


def test_pairing_counts_each_faster_run_once():
    # A = 5 is faster than both A = 10 and A = 20 partners: one run, counted once;
    # A = 10 is faster than A = 20: a second run
    tabs = _runs({(5, 10): 20.0, (10, 10): 30.0, (20, 10): 40.0})
    assert pc.n_faster_smaller_A(tabs) == 2
    tabs = _runs({(5, 10): 50.0, (10, 10): 30.0, (20, 10): 20.0})   # the paper's order
    assert pc.n_faster_smaller_A(tabs) == 0
    tabs = _runs({(5, 10): 20.0, (10, 10): None, (20, 10): 40.0})   # a partner that never flipped
    assert pc.n_faster_smaller_A(tabs) == 1


def test_pairing_of_tack_times():
    # tack_time 10 slower than 80 at A = 5 and 20; faster at A = 10; A = 20's partner unflipped
    tabs = _runs({(5, 10): 40.0, (5, 80): 30.0, (10, 10): 20.0, (10, 80): 30.0,
                  (20, 10): 50.0, (20, 80): None})
    assert pc.n_slower_dt10(tabs) == 1
    assert pc.n_flip_dt10_not_dt80(tabs) == 1 and pc.n_flip_dt80_not_dt10(tabs) == 0
    assert pc.n_slower_dt10({"runs": pd.DataFrame()}) is None


def test_pairing_by_one_measure():
    """'Faster by at least one measure': t1 later but t3 sooner still counts."""
    tabs = _runs({(5, 10): 20.0, (10, 10): 30.0})
    df = tabs["runs"]
    df.loc[df["A"] == 5, "t1"] = 35.0
    assert pc.n_faster_smaller_A(tabs) == 1
    df.loc[df["A"] == 5, ["t2", "t3"]] = 35.0
    assert pc.n_faster_smaller_A(tabs) == 0


def test_pairs_match_all_sweep_parameters():
    """Runs that differ in a second parameter besides the varied one are no partners."""
    tabs = _runs({(5, 10): 20.0, (10, 10): 30.0})
    assert pc.n_faster_smaller_A(tabs) == 1
    for k in ("R1", "R3", "T0", "xi"):
        d = tabs["runs"].copy()
        d.loc[d["A"] == 10, k] = d.loc[d["A"] == 10, k] * 2 + 0.1
        assert pc.n_faster_smaller_A({"runs": d}) == 0, k


def test_every_claim_in_both_views(tmp_path):
    """A sweep run compressed before t = 150 is one the paper could not compute: it counts
    among the failures in the paper-comparable view only."""
    rows = []
    for i, tb in enumerate((np.nan, 20.0, 140.0, 151.0)):
        rows.append(dict(R1=100.0, R3=10.0, T0=0.1, A=5.0 + 5 * i, tack_time=10.0, xi=0.0,
                         sigma=0, chord=2, sweep=True, status="completed", t_reached=500.0,
                         y_dist=1.0, flip="not_flipped", t_bend=tb, bend_latch=True))
    pd.DataFrame(rows).to_csv(tmp_path / "runs.csv", index=False)
    by_view = pc.make({"runs": str(tmp_path / "runs.csv")}, tmp_path / "pc.md")
    ours = {v: {r["id"]: r["ours"] for r in rs} for v, rs in by_view.items()}
    assert (ours["all"]["n_failed"], ours["paper"]["n_failed"]) == (0, 2)
    assert (ours["all"]["n_analysed"], ours["paper"]["n_analysed"]) == (4, 2)
    assert ours["paper"]["failed_where"] == 1.0
    md = (tmp_path / "pc.md").read_text()
    assert "| ours (all runs) | verdict (all runs) | ours (paper-comparable) |" in md
