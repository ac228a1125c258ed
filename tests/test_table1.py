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


def _cell(t, R3, T0, A, view="all"):
    return t[(t.view == view) & (t.R3 == R3) & np.isclose(t.T0, T0) & (t.A == A)].iloc[0]


def test_means_and_percentages(runs_csv, tmp_path):
    t = table1.make(runs_csv, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    c = _cell(t, 10, 0.01, 5)
    assert c.n_runs == 3 and c.mean_y_dist == pytest.approx(3.0) and c.pct_flipped == 0.0
    c = _cell(t, 100, 0.1, 5)
    assert c.n_runs == 4 and c.pct_flipped == pytest.approx(50.0)
    assert c.mean_y_dist == pytest.approx((0.5 + 0.6 + 0.002 + 0.05) / 4)
    c = _cell(t, 10, 1.0, 20)
    assert c.n_runs == 2 and c.mean_y_dist == pytest.approx(2e-3) and c.pct_flipped == 100.0
    assert len(t[t.view == "all"]) == 18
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
    assert "/ 2.7 (A)" in md and "50.00%✗ [4]" in md and "/ 14.29%" in md
    tex = (tmp_path / "t.tex").read_text()
    assert tex.count("\\begin{tabular}") == 8 and "50.00\\%" in tex
    back = pd.read_csv(tmp_path / "t.csv")
    assert len(back) == 36 and "paper_pct_flipped" in back.columns
    assert set(back.view) == {"all", "paper"}


def test_empty_runs_csv(tmp_path):
    p = tmp_path / "runs.csv"
    p.write_text("")
    t = table1.make(p, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    assert len(t) == 36 and t.n_runs.sum() == 0
    assert "No usable run" in (tmp_path / "t.md").read_text()


def test_group_rule():
    df = pd.DataFrame([
        _row(10, 0.01, 5, 2.7, "not_flipped"), _row(10, 0.1, 10, 1.2, "not_flipped"),
        _row(100, 0.01, 5, 0.5, "not_flipped"), _row(10, 1, 20, 1e-3, "flipped"),
        _row(100, 0.01, 5, 0.03, "indeterminate"), _row(10, 1, 5, 1.3, "indeterminate"),
        _row(100, 1, 10, 0.45, "not_flipped"),  # no paper family: nearest median (G, 0.5)
    ])
    assert list(groups.assign(df)) == ["A", "F", "G", "J", "I", "E", "G"]


def _views_csv(tmp_path, rows):
    p = tmp_path / "runs.csv"
    pd.DataFrame(rows).to_csv(p, index=False)
    return p


def test_paper_comparable_view_leaves_out_runs_compressed_before_150(tmp_path):
    rows = [_row(100, 0.1, 5, 0.5, "not_flipped", bend_latch=True, t_bend=np.nan),
            _row(100, 0.1, 5, 0.6, "not_flipped", bend_latch=True, t_bend=151.0),
            _row(100, 0.1, 5, 0.002, "flipped", bend_latch=True, t_bend=43.8),
            _row(100, 0.1, 5, 0.7, "not_flipped", bend_latch=True, t_bend=12.0),
            # a run that failed before 150 is out of both views
            _row(100, 0.1, 5, 9.0, "not_flipped", bend_latch=True, t_bend=10.0,
                 t_reached=30.0, status="failed")]
    t = table1.make(_views_csv(tmp_path, rows), tmp_path / "t.csv", tmp_path / "t.md",
                    tmp_path / "t.tex")
    c, p = _cell(t, 100, 0.1, 5), _cell(t, 100, 0.1, 5, "paper")
    assert (c.n_runs, c.pct_flipped) == (4, 25.0)
    assert p.n_runs == 2 and p.pct_flipped == 0.0 and p.mean_y_dist == pytest.approx(0.55)
    md = (tmp_path / "t.md").read_text()
    assert "| not analysed (stopped or compressed before t = 150) | 1 | 3 | 64 |" in md
    # the cell's left-out runs are named with their time of compression
    assert "(1, 10, 0) 43.8" in md and "(1, 10, 0) 12" in md


def test_view_without_latch_uses_the_compression_table():
    df = pd.DataFrame([_row(10, 0.1, 5, 1.0, "not_flipped", bend_latch=False, t_bend=5.0,
                            **{"t_compressed_1e-09": 20.0}),
                       _row(10, 0.1, 5, 1.0, "not_flipped", bend_latch=False, t_bend=5.0,
                            **{"t_compressed_1e-09": np.nan, "t_compressed_1e-03": 90.0})])
    assert list(groups.compressed_at(df)) == [20.0, pytest.approx(np.nan, nan_ok=True)]
    assert len(groups.usable_sweep(groups.view(df, "paper"))) == 1
    with pytest.raises(ValueError, match="strain 0.01: no column t_compressed_1e-02"):
        groups.compressed_at(df, 1e-2)
    with pytest.raises(ValueError, match="view 'paper2'"):
        groups.view(df, "paper2")


@pytest.mark.parametrize("pct,allowed", [
    (3.85, [(1, 26)]), (13.79, [(4, 29)]), (6.67, [(1, 15), (2, 30)]),
    (14.29, [(1, 7), (2, 14), (3, 21), (4, 28)]),
])
def test_implied_counts(pct, allowed):
    assert table1.implied(pct) == allowed
    assert all(round(100 * k / n, 2) == pct for k, n in table1.implied(pct, 60))


def test_hypothesis_cell_by_cell(tmp_path):
    # (10, 0.1, 10): 1 flipped of 27 usable, one compressed run flipped: paper-comparable
    # 0 of 26 does not fit the paper's 3.85 % (1 of 26); all runs, 1 of 27, neither
    rows = [_row(10, 0.1, 10, 1.2, "not_flipped", R1=0.01 * (i + 1)) for i in range(26)]
    rows.append(_row(10, 0.1, 10, 0.01, "flipped", R1=100.0, bend_latch=True, t_bend=20.0))
    df = pd.read_csv(_views_csv(tmp_path, rows))
    ref = table1.load_reference()
    t = table1.with_reference(table1.compute_views(df), ref)
    h = {(x["R3"], x["T0"], x["A"]): x for x in table1.hypothesis(df, t, ref)}
    c = h[(10, 0.1, 10)]
    assert c["allowed"] == [(1, 26)]
    assert c["all"] == (1, 27) and not c["all_fits"]
    assert c["paper"] == (0, 26) and not c["paper_fits"]
    assert c["left_out"] == [("(100, 10, 0)", 20.0)]
    assert c["flipped"] == [("(100, 10, 0)", False)]


def test_larger_compression_thresholds(tmp_path):
    """A run that latched at t = 20 on a dip that never reaches -1e-2 R3 stays in the view at
    that threshold."""
    rows = [_row(100, 0.1, 5, 0.5, "not_flipped", bend_latch=True, t_bend=np.nan),
            _row(100, 0.1, 5, 0.002, "flipped", R1=100.0, bend_latch=True, t_bend=20.0)]
    runs = _views_csv(tmp_path, rows)
    comp = pd.DataFrame([{**{k: r[k] for k in ("R1", "R3", "T0", "A", "tack_time", "xi", "sigma",
                                                "chord")},
                          "t_compressed_1e-09": r["t_bend"] + 0.1 if r["t_bend"] == r["t_bend"] else np.nan,
                          "t_compressed_1e-03": 30.0 if r["t_bend"] == r["t_bend"] else np.nan,
                          "t_compressed_1e-02": np.nan} for r in rows])
    comp.to_csv(tmp_path / "c.csv", index=False)
    t = table1.make(runs, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex",
                    compression=tmp_path / "c.csv")
    assert _cell(t, 100, 0.1, 5, "paper").n_runs == 1
    assert _cell(t, 100, 0.1, 5, "paper_1e-03").n_runs == 1
    assert _cell(t, 100, 0.1, 5, "paper_1e-02").n_runs == 2
    md = (tmp_path / "t.md").read_text()
    assert "- paper-comparable, T < -1e-3 R3: no cell changes" in md
    assert "(100, 0.1, 5°): n 1 -> 2, 0.00% -> 50.00%" in md
