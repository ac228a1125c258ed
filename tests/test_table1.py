"""Table I on a hand-made runs.csv with known means and percentages."""
import math

import numpy as np
import pandas as pd
import pytest

from solver.tables import groups, table1


def _row(R3, T0, A, y_dist, flip, t_reached=500.0, **kw):
    r = dict(kind="tack", R1=1.0, R3=R3, T0=T0, A=A, tack_time=10.0, xi=0.0, sigma=0.0,
             chord=2.0, status="completed", t_reached=t_reached, y_dist=y_dist, flip=flip,
             t1=10.0, t2=20.0, t3=30.0, sweep=True, overshoot=False, slack=False)
    r.update(kw)
    return r


@pytest.fixture
def runs_csv(tmp_path):
    rows = [
        # (10, 0.01, 5): family A; mean (2 + 3 + 4) / 3 = 3, 0 % flipped; a run that
        # stopped at t = 100 (excluded) would pull the mean to 52.
        _row(10, 0.01, 5, 2.0, "not_flipped"), _row(10, 0.01, 5, 3.0, "not_flipped"),
        _row(10, 0.01, 5, 4.0, "not_flipped"),
        _row(10, 0.01, 5, 200.0, "not_flipped", t_reached=100.0, status="failed"),
        # (100, 0.1, 5): 1 of 4 flipped (J) and 1 oscillating near the flip (I): 50 %
        _row(100, 0.1, 5, 0.5, "not_flipped"), _row(100, 0.1, 5, 0.6, "not_flipped"),
        _row(100, 0.1, 5, 0.002, "flipped"), _row(100, 0.1, 5, 0.05, "indeterminate"),
        # (10, 1, 20): all flipped; mean 2e-3
        _row(10, 1.0, 20, 1e-3, "flipped"), _row(10, 1.0, 20, 3e-3, "flipped"),
        # an overshoot run (not in the sweep) must not count
        _row(10, 1.0, 20, 9.0, "not_flipped", sigma=0.2, sweep=False, overshoot=True),
    ]
    p = tmp_path / "runs.csv"
    pd.DataFrame(rows).to_csv(p, index=False)
    return p


def _cell(t, R3, T0, A):
    return t[(t.R3 == R3) & np.isclose(t.T0, T0) & (t.A == A)].iloc[0]


def test_means_and_percentages(runs_csv, tmp_path):
    t = table1.make(runs_csv, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    c = _cell(t, 10, 0.01, 5)
    assert c.n_runs == 3 and c.mean_y_dist == pytest.approx(3.0) and c.pct_flipped == 0.0
    c = _cell(t, 100, 0.1, 5)
    assert c.n_runs == 4 and c.pct_flipped == pytest.approx(50.0)
    assert c.mean_y_dist == pytest.approx((0.5 + 0.6 + 0.002 + 0.05) / 4)
    c = _cell(t, 10, 1.0, 20)
    assert c.n_runs == 2 and c.mean_y_dist == pytest.approx(2e-3) and c.pct_flipped == 100.0
    assert len(t) == 18
    assert math.isnan(_cell(t, 10, 0.1, 10).mean_y_dist)


def test_paper_values_beside_ours(runs_csv, tmp_path):
    t = table1.make(runs_csv, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    c = _cell(t, 10, 0.01, 5)
    assert c.paper_mean_y_dist == pytest.approx(2.70)
    assert c.diff_mean_y_dist == pytest.approx(0.30)
    assert c.agree_mean_y_dist == "agree" and c.letter == "A"
    c = _cell(t, 100, 0.1, 5)
    assert c.paper_pct_flipped == pytest.approx(14.29)
    assert c.agree_pct_flipped == "differ"
    assert _cell(t, 10, 1.0, 20).agree_mean_y_dist == "agree"  # both O(1e-3)
    md = (tmp_path / "t.md").read_text()
    assert "3 / 2.7 (A)" in md and "50.00% / 14.29%" in md
    tex = (tmp_path / "t.tex").read_text()
    assert tex.count("\\begin{tabular}") == 4 and "50.00\\%" in tex
    back = pd.read_csv(tmp_path / "t.csv")
    assert len(back) == 18 and "paper_pct_flipped" in back.columns


def test_empty_runs_csv(tmp_path):
    p = tmp_path / "runs.csv"
    p.write_text("")
    t = table1.make(p, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    assert len(t) == 18 and t.n_runs.sum() == 0
    assert "No usable run" in (tmp_path / "t.md").read_text()


def test_group_rule():
    df = pd.DataFrame([
        _row(10, 0.01, 5, 2.7, "not_flipped"), _row(10, 0.1, 10, 1.2, "not_flipped"),
        _row(100, 0.01, 5, 0.5, "not_flipped"), _row(10, 1, 20, 1e-3, "flipped"),
        _row(100, 0.01, 5, 0.03, "indeterminate"), _row(10, 1, 5, 1.3, "indeterminate"),
        _row(100, 1, 10, 0.45, "not_flipped"),  # no paper family: nearest median (G, 0.5)
    ])
    assert list(groups.assign(df)) == ["A", "F", "G", "J", "I", "E", "G"]
