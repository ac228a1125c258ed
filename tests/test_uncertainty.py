"""solver.tables.uncertainty on hand-made tables: the rerun plan, the ranges, the sensitive runs."""
import numpy as np
import pandas as pd
import pytest

from solver.tables import uncertainty


def _row(R1, R3, T0, A, flip, y_dist, t_bend=np.nan, status="completed", t_reached=500.0,
         tack_time=10.0, xi=0.0):
    return dict(R1=R1, R3=R3, T0=T0, A=A, tack_time=tack_time, xi=xi, sigma=0.0, chord=2.0,
                status=status, t_reached=t_reached, y_dist=y_dist, flip=flip, t_bend=t_bend,
                bend_latch=True, sweep=True, overshoot=False, slack=False, path="")


@pytest.fixture
def base():
    return pd.DataFrame([
        # a mixed cell (10, 0.1, 10): 1 of 3 flipped
        _row(0.01, 10, 0.1, 10, "not_flipped", 1.2), _row(0.1, 10, 0.1, 10, "not_flipped", 1.3),
        _row(100, 10, 0.1, 10, "flipped", 0.05, t_bend=30.0),
        # an always-flipped cell with one compressed and one failed run
        _row(0.01, 10, 1, 20, "flipped", 0.003), _row(10, 10, 1, 20, "flipped", 0.004, t_bend=160.0),
        _row(100, 10, 1, 20, "flipped", 0.3, t_bend=12.0, status="failed", t_reached=29.0),
        # a never-flipped cell, nothing compressed: not rerun
        _row(0.01, 10, 0.01, 5, "not_flipped", 2.7), _row(1, 10, 0.01, 5, "not_flipped", 2.6),
    ])


def test_plan_picks_mixed_cells_compressed_and_failed_runs(base):
    p = uncertainty.plan(base)
    assert sorted(p.R1) == [0.01, 0.1, 10, 100, 100]
    by = {(r.R1, r.A): r for r in p.itertuples()}
    assert by[(0.01, 10)].reason == "mixed cell" and not by[(0.01, 10)].compressed
    assert by[(100, 10)].reason == "mixed cell; compressed at t = 30"
    assert by[(10, 20)].reason == "compressed at t = 160"
    assert by[(100, 20)].reason == "compressed at t = 12; failed"
    assert len(uncertainty.runs_of(p, "rtol_div10")) == 5
    assert {r["R1"] for r in uncertainty.runs_of(p, "R2_half")} == {10.0, 100.0}


def test_settings_change_one_thing_each():
    num = dict(m=49, rtol=3e-4, atol=3e-5, R2=1e-4, bend_latch=True, fixed_step=False)
    s = uncertainty.settings(num)
    assert set(s) == set(uncertainty.SETTINGS)
    assert s["rtol_div10"]["rtol"] == pytest.approx(3e-5) and s["m_double"]["m"] == 97
    assert s["R2_half"]["R2"] == pytest.approx(5e-5) and s["R2_double"]["R2"] == pytest.approx(2e-4)
    for name, changed in (("rtol_div10", "rtol"), ("m_double", "m"), ("R2_half", "R2")):
        assert {k for k in num if s[name][k] != num[k]} == {changed}
    # another CPU's BLAS: the build's numerics, in an environment of its own
    assert s["blas_other"] == num and set(uncertainty.ENVIRONMENT) == {"blas_other"}
    with pytest.raises(ValueError, match="^numerics.R2: "):
        uncertainty.settings({**num, "R2": 0})
    with pytest.raises(ValueError, match="^numerics.fixed_step: "):
        uncertainty.settings({**num, "fixed_step": True})


def test_ranges_and_sensitive_runs(base):
    # under m_double the heavy run of the mixed cell does not flip; under R2_half it fails
    m = base.iloc[[0, 1, 2]].copy()
    m.loc[2, ["flip", "y_dist"]] = ["not_flipped", 1.1]
    r2 = base.iloc[[2, 4, 5]].copy()
    r2.loc[2, ["status", "t_reached"]] = ["failed", 40.0]
    rg = uncertainty.ranges(base, {"m_double": m, "R2_half": r2})
    cell = rg[(rg.view == "all") & (rg.R3 == 10) & np.isclose(rg.T0, 0.1) & (rg.A == 10)].iloc[0]
    assert cell.pct_flipped == pytest.approx(100 / 3)
    assert (cell.pct_flipped_lo, cell.pct_flipped_hi) == (0.0, pytest.approx(100 / 3))
    assert (cell.n_lo, cell.n_hi) == (2, 3)
    # build (1.2 + 1.3 + 0.05) / 3, m_double (1.2 + 1.3 + 1.1) / 3, R2_half (1.2 + 1.3) / 2
    assert cell.mean_y_dist_lo == pytest.approx(0.85) and cell.mean_y_dist_hi == pytest.approx(1.25)
    paper = rg[(rg.view == "paper") & (rg.R3 == 10) & np.isclose(rg.T0, 0.1) & (rg.A == 10)].iloc[0]
    assert paper.n_runs == 2 and paper.pct_flipped_hi == 0.0     # the heavy run is left out
    s = uncertainty.sensitive(base, {"m_double": m, "R2_half": r2})
    s = s[s.view == "all"]
    assert len(s) == 1 and s.iloc[0].R1 == 100
    assert s.iloc[0].reason == "m_double: flipped -> not flipped; R2_half: flipped -> out"
    sm = uncertainty.setting_summary(base, {"m_double": m, "R2_half": r2}).set_index("setting")
    assert sm.loc["m_double", "runs"] == 3 and sm.loc["m_double", "status_changed"] == 0
    assert sm.loc["m_double", "class_changed_all"] == 1
    assert sm.loc["m_double", "class_changed_paper"] == 0       # the heavy run is out there
    assert sm.loc["m_double", "y_dist_change_max"] == pytest.approx(1.05)
    assert sm.loc["m_double", "y_dist_change_median"] == 0.0
    assert sm.loc["R2_half", "status_changed"] == 1 and sm.loc["R2_half", "class_changed_all"] == 1


def test_make_writes_every_output(base, tmp_path):
    base.to_csv(tmp_path / "runs.csv", index=False)
    m = base.iloc[[0, 1, 2]].copy()
    m.to_csv(tmp_path / "m.csv", index=False)
    out = {k: tmp_path / f"{k}.out" for k in ("csv", "md", "settings", "sensitive", "figure",
                                               "paper_check")}
    uncertainty.make(tmp_path / "runs.csv", {"m_double": tmp_path / "m.csv"}, out)
    md = out["md"].read_text()
    assert "m_double" in md and "## Sensitive runs" in md and "None." in md
    assert "## What each setting changed" in md and "| m_double (" in md
    assert list(pd.read_csv(out["settings"]).setting) == ["m_double"]
    assert out["figure"].read_bytes()[:4] == b"\x89PNG"
    assert "inside our range" in out["paper_check"].read_text()
    with pytest.raises(ValueError, match="reruns: unknown setting 'm97'"):
        uncertainty.make(tmp_path / "runs.csv", {"m97": tmp_path / "m.csv"}, out)
