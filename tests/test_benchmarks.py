"""The profile tables of benchmarks/step_profile.py and benchmarks/pipeline.py are built from
their measurements as documented (the scripts' logic, never a timing)."""
import importlib.util
import os
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _benchmark(name):
    sys.path.insert(0, str(ROOT / "benchmarks"))   # the scripts import _machine
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_step_profile_rows_of_a_short_run():
    sp = _benchmark("step_profile")
    run = sp.profile_run(sp.RUNS["calm"], 2.0)
    rows = sp.parts(run)
    assert [r[0] for r in rows] == [label for label, _ in sp.PARTS]
    assert all(np.isfinite(r[1]) and np.isfinite(r[2]) for r in rows)
    newton, resid, jac, call, rest = (r[1] for r in rows[:5])
    assert newton > 0 and resid > 0 and jac > 0 and call > 0
    assert resid + jac + call + rest == pytest.approx(newton)
    assert resid == pytest.approx(run["attrs"]["n_residuals"] * run["t_eval"])
    # scaled: the kernels keep their times, the Python rows fill the uninstrumented wall
    compiled = [r for r, (label, kernel) in zip(rows, sp.PARTS) if kernel and label[0] != "-"]
    python = [r for r, (_, kernel) in zip(rows[:-1], sp.PARTS) if not kernel]
    kernels, python = sum(r[2] for r in compiled), sum(r[2] for r in python)
    assert python == pytest.approx(max(run["wall_tack"] - kernels, 0.0))
    assert rows[-1][2] == run["wall_write"]
    text = sp.table({"calm": run}, 2.0)
    body = [line for line in text.splitlines() if line.startswith("| ")]
    assert len(body) == 1 + len(sp.PARTS) + 1          # header, parts, whole run
    assert all(line.count("|") == 4 for line in body)
    assert f"{run['attrs']['n_steps']} steps" in text


def _bench_file(path, wall, end):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\t"
                    f"cpu_time\n{wall}\t0:00:00\t200\t500\t100\t150\t0\t1\t50\t{0.8 * wall}\n")
    os.utime(path, (end, end))


def test_pipeline_table_by_kind_with_overhead_and_compilation(tmp_path):
    pl = _benchmark("pipeline")
    res, t = tmp_path / "results", 1.0e9
    steady = res / "benchmarks" / "runs" / "TAG" / "steady"
    # two steady jobs start together with a cold cache (20 s outside the loop each), two
    # later ones pay 1 s; a bundle of 3 tacks; one figure; no movie, table or paper check
    for i, (start, wall, loop) in enumerate([(0, 25, 5), (0, 26, 6), (26, 6, 5), (32, 5, 4)]):
        _bench_file(steady / f"s{i}.h5.tsv", wall, t + start + wall)
        (res / "runs" / "TAG" / "steady").mkdir(parents=True, exist_ok=True)
        with h5py.File(res / "runs" / "TAG" / "steady" / f"s{i}.h5", "w") as f:
            f["wall_time"] = np.linspace(0, loop, 5)
    _bench_file(res / "benchmarks" / "runs" / "TAG" / "tack" / "bundles" / "b_3runs.tsv", 30,
                t + 70)
    _bench_file(res / "benchmarks" / "figures" / "fig01.tsv", 4, t + 80)
    rows, wall = pl.table(res, 2, "all")
    by = {r.split(" | ")[0][2:]: r for r in rows[2:]}
    assert wall == pytest.approx(80)
    assert by["tack"].startswith("| tack | 3 | 1 | 30 s |")
    assert by["steady"].startswith("| steady | 4 | 4 | 62 s |")
    assert by["figures"].startswith("| figures | - | 1 | 4 s |")
    for kind in ("movies", "tables", "paper check"):
        assert "no benchmark files" in by[kind]
    assert "flipmap" not in by
    assert by["Snakemake and idle cores"].startswith(f"| Snakemake and idle cores | - | - | "
                                                     f"{2 * 80 - 96} s |")
    # outside the loop: 20, 20 s for the first two jobs, 1 s for the later ones
    comp = [r for r in rows if r.startswith("| numba compilation")]
    assert len(comp) == 1 and "(estimate, in the first 2 jobs' walls) | - | - | 38 s |" in comp[0]


def test_bending_ladder_reruns_each_failure_once_and_counts_against_the_reference(tmp_path):
    bl = _benchmark("bending_ladder")
    keys = dict(sigma=0.0, chord=2.0, t_i=5.0, t_f=500.0)
    fig7c = dict(bl.RUNS["fig. 7(c)"], status="failed", **keys)
    other = dict(R1=10.0, R3=10.0, T0=0.1, A=20.0, tack_time=10.0, xi=0.2, status="failed",
                 **dict(keys, chord=1.9))
    done = dict(other, xi=0.0, status="completed")
    csv = tmp_path / "runs.csv"
    pd.DataFrame([fig7c, other, done]).to_csv(csv, index=False)
    runs = bl.failed_runs(csv)
    # the two figure runs first, fig. 7(c)'s not twice; the slack chord is kept
    assert runs[:2] == [bl.RUNS[n] for n in bl.FIGURE_RUNS] and len(runs) == 3
    assert runs[2]["chord"] == 1.9 and runs[2]["tf"] == 500.0
    ok, bad = dict(status="completed", flip="flipped"), dict(status="failed", flip="indeterminate")
    by_R2 = {1e-4: [ok, ok, bad], 5e-5: [ok, bad, ok]}
    text = bl.table(runs, by_R2, 1e-4)
    assert "| 0.0001 | 2 of 3 | 0 | 0 | 0 of 2 |" in text
    assert "| 5e-05 | 2 of 3 | 1 | 1 | 0 of 1 |" in text


def test_the_failure_figure_draws_every_failure_or_the_uncrossed_first():
    fl = _benchmark("failures")
    from types import SimpleNamespace

    def row(mech, reason):
        return ("p.h5", SimpleNamespace(series={"turn_max": []}, attrs={"status_reason": reason}),
                mech, 0.0, {})

    crossed = [row("fold, interior", fl.CROSSED_REASON) for _ in range(fl.MAX_PANELS)]
    newton = row("fold, interior", "Newton did not converge")
    assert fl.drawn(crossed[:-1] + [newton]) == crossed[:-1] + [newton]
    # more than fit: two of the mechanism, the run that did not cross itself first
    assert fl.drawn(crossed + [newton]) == [newton, crossed[0]]
    no_records = ("q.h5", SimpleNamespace(series={}, attrs={}), "", 0.0, {})
    assert fl.drawn([no_records, newton]) == [newton]


def test_records_cost_times_every_record(capsys):
    rc = _benchmark("records_cost")
    rc.main([])
    out = capsys.readouterr().out
    for label in ("one time step", "proximity record", "fold record", "free-sheet snapshot",
                  "self-crossing check", "absorption check"):
        assert label in out


def test_a_build_after_the_paper_check_is_left_out(tmp_path):
    """pipeline.table(until=...) and headline.py count the paper build alone when a flip map
    was built later in the same results_dir, and headline.py counts the later jobs apart."""
    pl, hl = _benchmark("pipeline"), _benchmark("headline")
    res, t = tmp_path / "results", 1.0e9
    steady = res / "benchmarks" / "runs" / "TAG" / "steady"
    _bench_file(steady / "a.h5.tsv", 10, t + 10)
    _bench_file(res / "benchmarks" / "paper_check.tsv", 1, t + 50)
    _bench_file(steady / "b.h5.tsv", 7, t + 100)              # the flip map's scan shape
    _bench_file(res / "benchmarks" / "flipmap" / "A_T0" / "p0.tsv", 20, t + 130)
    rows, wall = pl.table(res, 2, "all", until=t + 51)
    by = {r.split(" | ")[0][2:]: r for r in rows[2:]}
    assert by["steady"].startswith("| steady | 1 | 1 | 10 s |") and wall == pytest.approx(50)
    rows, wall = pl.table(res, 2, "all")
    assert wall == pytest.approx(130)
    later = hl.later_jobs(res)
    assert sorted(j.path.name for j in later) == ["b.h5.tsv", "p0.tsv"]
    assert hl.span(later) == pytest.approx(130 - 93)


def test_headline_rows_of_the_uncertainty_study(tmp_path):
    """headline.uncertainty_rows reads what each setting changed, the sensitive runs, the
    ranges and the cost of each setting's jobs."""
    import pandas as pd

    hl = _benchmark("headline")
    res = tmp_path / "results"
    unc = res / "tables" / "uncertainty"
    unc.mkdir(parents=True)
    pd.DataFrame([dict(setting="rtol_div10", what="rtol / 10", runs=199, status_changed=6,
                       y_dist_change_median=1.1e-6, y_dist_change_max=0.051,
                       class_changed_all=6, class_changed_paper=1),
                  dict(setting="R2_half", what="R2 / 2", runs=61, status_changed=2,
                       y_dist_change_median=0.0046, y_dist_change_max=0.076,
                       class_changed_all=2, class_changed_paper=0)]).to_csv(
        unc / "settings.csv", index=False)
    pd.DataFrame([dict(view=v, R1=100, R3=10, T0=1, A=10, tack_time=10, xi=0.2) for v in
                  ("all", "paper")]).to_csv(unc / "sensitive.csv", index=False)
    pd.DataFrame([dict(view=v, pct_flipped_lo=lo, pct_flipped_hi=hi) for v, lo, hi in
                  (("all", 0, 10), ("all", 100, 100), ("paper", 0, 0), ("paper", 50, 50))]
                 ).to_csv(unc / "table1_ranges.csv", index=False)
    t = 1.0e9
    _bench_file(res / "benchmarks" / "uncertainty" / "rtol_div10" / "tack" / "a.tsv", 1800, t)
    _bench_file(res / "benchmarks" / "uncertainty" / "rtol_div10" / "steady" / "s.tsv", 100, t - 1800)
    _bench_file(res / "benchmarks" / "uncertainty" / "R2_half" / "tack" / "b.tsv", 900, t + 600)
    rows = {rid: value for rid, _, value, _ in hl.uncertainty_rows(res)}
    assert rows["unc-plan"] == "199 runs, 61 compressed"
    assert rows["unc-rtol_div10-changed"] == "6; 1 of 199; 6 completion"
    assert rows["unc-R2_half-ydist"] == "0.0046, 0.076"
    assert rows["unc-rtol_div10-cost"] == "0.53 core-hours"
    assert rows["unc-cost"] == "0.78 core-hours"
    assert rows["unc-wall"] == "41 min 40 s"         # 1900 s before t to t + 600
    assert rows["unc-sensitive"] == "1 runs"
    assert rows["unc-cells"] == "1 of 2 (all runs), 0 of 2 (paper-comparable)"


def test_headline_cost_rows_sum_the_tacks_steps_and_loops(tmp_path):
    """headline.cost_rows: steps and time loops from the run files (paths relative to the
    folder the build ran in), the rest of the tack jobs' walls, and each kind's share."""
    import h5py
    import pandas as pd

    hl = _benchmark("headline")
    pl = _benchmark("pipeline")
    res = tmp_path / "results"
    paths = []
    for i, (n, wall) in enumerate(((1_200_000, 600.0), (1_230_000, 1830.0), (5, 9.0))):
        rel = Path("results") / "runs" / "TAG" / "tack" / f"r{i}.h5"
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        with h5py.File(tmp_path / rel, "w") as f:
            f.attrs["n_steps"] = n
            f["wall_time"] = [0.0, wall / 2, wall]
        paths.append(str(rel))
    runs = pd.DataFrame({"path": paths, "sweep": [True, True, False]})
    jobs = [pl.Job("tack", 2, 3009.0, 2900.0, 1, 0, None),
            pl.Job("figures", 0, 1500.0, 1400.0, 1, 0, None),
            pl.Job("tables", 0, 500.0, 400.0, 1, 0, None)]
    rows = {rid: value for rid, _, value, _ in hl.cost_rows(res, runs, jobs)}
    assert rows["paper-tack-steps"] == "2.43 million steps"
    assert rows["paper-tack-loops"] == "2439 s" and rows["paper-tack-step-us"] == "1004 us"
    assert rows["paper-tack-outside"] == "570 s"
    # per-run percentiles over the sweep's runs only (the third, not in the sweep, is left out)
    assert rows["paper-tack-run-s"] == "723.0-1707.0 s (median 1215.0 s, largest 1830 s)"
    assert rows["paper-tack-run-steps"] == "1203000-1227000 steps"
    assert rows["paper-shares"] == "tacks 60 %, figures 30 %, tables 10 %"
