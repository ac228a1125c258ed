"""The headline numbers of the README and docs, generated into one file from a build.

    python3 benchmarks/headline.py RESULTS_DIR [--flipmap DIR] [--quick DIR] [--uncertainty]
        [--sample benchmarks/saved/sample_speed.json]
        [--precision benchmarks/saved/work_precision.json] [-o docs/numbers.md]

RESULTS_DIR is a paper-preset build (`snakemake -j2 all`, made in one go from an empty
results folder): its tables/runs.csv, tables/table1.csv, steady.csv and benchmarks/. --flipmap
is the build of the default flip map (`snakemake -j2 flipmap`; default RESULTS_DIR, whose
flip-map jobs are those that ended after its paper check); --quick a build of the quick
preset; --uncertainty takes the rows of the uncertainty study (`snakemake -j2 uncertainty`,
RESULTS_DIR/tables/uncertainty/ and its benchmark files). --sample and --precision are the JSON files that `sample_speed.py --json` and
`work_precision.py --json` write; the row taken from each is the one at the paper preset's
numerics (config/config.yaml). A source that is missing leaves its rows out, and says so.

Writes a markdown table, one row per number with an anchor (`<a id="paper-build"></a>`), its
value and its source. README and docs quote a number as a link whose text contains the value,
`[945 s](docs/numbers.md#paper-build)`; tests/test_docs.py checks every such link against the
row its anchor names. --sync-quotes sets the text of every such link to its row's new value
and prints the changes, so that the sentences around them can be read again.

Regenerate after a fresh build (paper preset, then the default flip map, in RESULTS):

    python3 benchmarks/sample_speed.py --write --json benchmarks/saved/sample_speed.json
    python3 benchmarks/work_precision.py --cases c --methods adaptive --rtols 2e-4 --R2 1e-4 \
        --bend-latch --json benchmarks/saved/work_precision.json --plot /tmp/wp.png
    python3 benchmarks/headline.py RESULTS --sync-quotes
"""
import argparse
import json
import math
import re
import sys
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine  # noqa: E402
from pipeline import KINDS, jobs_of, run_file  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: The fig. 7(c) run (config/figures.yaml, fig07 panel c).
FIG07C = dict(R1=100.0, R3=100.0, T0=0.01, A=5.0, tack_time=10.0, xi=-0.2)


def preset_numerics():
    """The numerics block of the paper preset (config/config.yaml)."""
    return yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["numerics"]


def same_model(num, ref):
    """Whether a benchmark's numerics (a dict) are the preset's in R2, bend_latch and rtol, and
    in dense and fixed_step where the benchmark states them."""
    return (math.isclose(float(num["R2"]), float(ref["R2"]))
            and bool(num["bend_latch"]) == bool(ref["bend_latch"])
            and math.isclose(float(num["rtol"]), float(ref["rtol"]))
            and all(bool(num[k]) == bool(ref.get(k, False)) for k in ("dense", "fixed_step")
                    if k in num))


def spread(values):
    """'lo-hi' of finite values to 2 decimals, or one value when they agree."""
    lo, hi = f"{np.nanmin(values):.2f}", f"{np.nanmax(values):.2f}"
    return lo if lo == hi else f"{lo}-{hi}"


def minsec(s):
    m, s = divmod(round(s), 60)
    return f"{m} min {s} s"


def _rel(path):
    path = Path(path).resolve()
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def span(jobs):
    """First start to last end of benchmark-file jobs (s)."""
    return max(j.end for j in jobs) - min(j.end - j.wall for j in jobs)


def build_jobs(res):
    """Every benchmark job under results_dir `res`, all kinds."""
    return [j for kind in KINDS for j in jobs_of(res, kind)]


def paper_rows(res):
    """Rows from the paper build: time, cost, counts, paper check, y_dist factor, fig. 7(c)."""
    import pandas as pd

    from solver.tables import groups, paper_check

    rows = []
    paper_end = (res / "benchmarks" / "paper_check.tsv").stat().st_mtime
    jobs = [j for j in build_jobs(res) if j.end <= paper_end + 1]
    wall = span(jobs)
    src = f"`{res.name}/benchmarks/`: first job start to last job end"
    rows.append(("paper-build", "paper preset with `-j2`, wall time", f"{wall:.0f} s", src))
    rows.append(("paper-build-min", "the same in minutes", minsec(wall), src))
    job_walls = sum(j.wall for j in jobs)
    rows.append(("paper-core-hours", "paper preset, core-hours (sum of job walls, one core a job)",
                 f"{job_walls / 3600:.2f} core-hours", f"`{res.name}/benchmarks/`: sum of the "
                 f"walls of its {len(jobs)} jobs"))
    cpu = sum(j.cpu for j in jobs if math.isfinite(j.cpu))
    rows.append(("paper-cpu-hours", "paper preset, CPU-hours of its jobs (Snakemake samples "
                 "`cpu_time`: a lower bound, and the measure least changed by other jobs on "
                 "the machine)", f"{cpu / 3600:.2f} CPU-hours",
                 f"`{res.name}/benchmarks/`: sum of `cpu_time` of its {len(jobs)} jobs"))
    rows.append(("paper-jobs", "paper preset, jobs", f"{len(jobs)} jobs", src))
    tables = {k: res / "tables" / f"{k}.csv" for k in ("runs", "steady", "table1")}
    runs = pd.read_csv(tables["runs"])
    steady = pd.read_csv(tables["steady"])
    rsrc = f"`{res.name}/tables/runs.csv`"
    rows.append(("paper-tacks", "tack runs of the paper preset", f"{len(runs)} tacks", rsrc))
    rows.append(("paper-steady", "steady shapes of the paper preset",
                 f"{len(steady)} steady shapes",
                 f"`{res.name}/tables/steady.csv`"))
    sweep = groups.sweep(runs)
    rows.append(("sweep-runs", "sweep runs", f"{len(sweep)} sweep runs", rsrc))
    failed = sweep[sweep["status"] == "failed"]
    rows.append(("sweep-failed", "sweep runs that stop (status failed)", f"{len(failed)} failed",
                 rsrc))
    by_A = ", ".join(f"{n} at A = {A:g} deg" for A, n in
                     sorted(failed.groupby("A").size().items(), key=lambda kv: -kv[0]))
    where = ", ".join(f"{k} = {'/'.join(f'{v:g}' for v in sorted(failed[k].unique()))}"
                      for k in ("R1", "R3", "tack_time"))
    rows.append(("sweep-failed-where", "where the sweep's failures are", f"{where}; {by_A}", rsrc))
    cross = failed["status_reason"].astype(str).str.contains("crosses itself").sum()
    rows.append(("sweep-failed-crossing", "of them, stopped because the membrane crosses itself",
                 f"{cross} of {len(failed)}", rsrc + " `status_reason`"))
    others = runs[~groups.truthy(runs["sweep"]).to_numpy()
                  & (runs["status"] == "failed").to_numpy()]
    rows.append(("other-failed", "overshoot, slack and figure-only runs that stop",
                 f"{len(others)} failed", rsrc))
    bend = runs[np.isfinite(pd.to_numeric(runs["t_bend"], errors="coerce"))]
    rows.append(("tacks-bend", "tacks ever compressed (R2 acts; finite `t_bend`)",
                 f"{len(bend)} of {len(runs)} tacks", rsrc + " `t_bend`"))
    checks = paper_check.evaluate({k: str(v) for k, v in tables.items()})
    ours = {r["id"]: r["ours"] for r in checks}
    psrc = f"`solver.tables.paper_check` on `{res.name}/tables/` (= `{res.name}/paper_check.md`)"
    rows.append(("sweep-usable", "sweep runs usable (reach t = 150)",
                 f"{ours['n_analysed']} usable",
                 psrc))
    rows.append(("sweep-flipped", "usable sweep runs that flip (groups I, J)",
                 f"{ours['n_flipped']} flip", psrc))
    agree = sum(r["verdict"] == "agree" for r in checks)
    rows.append(("paper-check", "paper-check statements that agree", f"{agree} of {len(checks)}",
                 psrc))
    t1 = pd.read_csv(tables["table1"])
    t1src = f"`{res.name}/tables/table1.csv`: ours / paper mean y_dist"
    ratio = t1["mean_y_dist"] / t1["paper_mean_y_dist"]
    never = (t1["paper_pct_flipped"] == 0) & (t1["pct_flipped"] == 0)
    rows.append(("ydist-factor-never", "y_dist factor, cells that never flip (ours and paper)",
                 spread(ratio[never]),
                 t1src + f", {int(never.sum())} cells"))
    lettered = t1["letter"].fillna("").astype(str).str.len() > 0
    rows.append(("ydist-factor-lettered", "y_dist factor, the paper's lettered cells of Table I",
                 spread(ratio[lettered]),
                 t1src + f", {int(lettered.sum())} cells"))
    always = (t1["paper_pct_flipped"] == 100) & (t1["pct_flipped"] == 100)
    rows.append(("ydist-factor-flipped", "y_dist factor, cells that always flip (ours and paper)",
                 spread(ratio[always]), t1src + f", {int(always.sum())} cells"))
    flips = t1["pct_flipped"] - t1["paper_pct_flipped"]
    done = runs[runs["status"] == "completed"]
    rows.append(("self-gap-min", "smallest distance of a completed tack's membrane to itself, "
                 "over every saved step (panel lengths)",
                 f"{pd.to_numeric(done['self_gap_min']).min():.2f} panel lengths",
                 rsrc + " `self_gap_min`"))
    rows.append(("table1-pct-diff", "largest difference of % flipped in a Table I cell",
                 f"{flips.abs().max():.1f} points", t1src.replace("mean y_dist", "% flipped")))
    sel = np.ones(len(runs), bool)
    for k, v in FIG07C.items():
        sel &= np.isclose(runs[k].astype(float), v)
    sel &= np.isclose(runs["sigma"].astype(float), 0) & np.isclose(runs["chord"].astype(float), 2)
    r = runs[sel].iloc[0]
    osc = "oscillating" if groups.truthy(runs[sel]["oscillating"]).iloc[0] else "not oscillating"
    rows.append(("fig07c", "fig. 7(c)'s run (R1 = 100, R3 = 100, T0 = 0.01, A = 5, xi = -0.2)",
                 f"{r['status']} at t = {r['t_reached']:g}, {r['flip']}, {osc}", rsrc))
    return rows + cost_rows(res, runs, jobs)


def cost_rows(res, runs, jobs):
    """Where the build's time goes: the tacks' steps and time loops (their files' n_steps and
    last wall_time) against their jobs' walls, and each kind's share of the job walls."""
    import h5py

    from solver.tables import groups

    tacks = runs[runs["path"].notna()]
    n, wall = [], []
    for path in tacks["path"]:
        with h5py.File(run_file(res, path), "r") as f:
            n.append(int(f.attrs["n_steps"]))
            wall.append(float(f["wall_time"][-1]))
    n, wall = np.array(n), np.array(wall)
    steps, loops = int(n.sum()), float(wall.sum())
    sweep = groups.truthy(tacks["sweep"]).to_numpy()
    p10, p50, p90 = np.percentile(wall[sweep], [10, 50, 90])
    s10, s90 = np.percentile(n[sweep], [10, 90])
    walls = {k: sum(j.wall for j in jobs if j.kind == k) for k in KINDS}
    src = f"`{res.name}/tables/runs.csv`: the {len(tacks)} tack files' `n_steps` and `wall_time`"
    rows = [("paper-tack-steps", "time steps of the paper preset's tacks",
             f"{steps / 1e6:.2f} million steps", src),
            ("paper-tack-loops", "the tacks' time loops (sum of their wall times)",
             f"{loops:.0f} s", src),
            ("paper-tack-step-us", "the tacks' time loops per step", f"{1e6 * loops / steps:.0f} us",
             src),
            ("paper-tack-run-s", "a sweep run's time loop: 10th-90th percentile (median, "
             "largest)", f"{p10:.1f}-{p90:.1f} s (median {p50:.1f} s, largest {wall[sweep].max():.0f} s)",
             src),
            ("paper-tack-run-steps", "a sweep run's steps to t_f: 10th-90th percentile",
             f"{s10:.0f}-{s90:.0f} steps", src),
            ("paper-tack-outside", "the tack jobs' walls less their time loops (start-up, "
             "reading initial shapes, writing results)", f"{walls['tack'] - loops:.0f} s",
             src + f"; `{res.name}/benchmarks/` tack jobs")]
    total = sum(walls.values())
    names = {"tack": "tacks", "steady": "steady shapes", "paper check": "the paper check"}
    share = ", ".join(f"{names.get(k, k)} {100 * w / total:.0f} %" for k, w in
                      sorted(walls.items(), key=lambda kv: -kv[1]) if w >= 0.005 * total)
    rows.append(("paper-shares", "shares of the paper preset's job walls", share,
                 f"`{res.name}/benchmarks/`: sum of the walls of its {len(jobs)} jobs, by kind"))
    return rows


def later_jobs(res):
    """Jobs of `res` that ended after its paper check (a flip map built after `all`)."""
    pc = res / "benchmarks" / "paper_check.tsv"
    after = pc.stat().st_mtime + 1 if pc.exists() else -math.inf
    return [j for j in build_jobs(res) if j.end > after]


def flipmap_rows(res):
    import pandas as pd

    rows = []
    trials = pd.read_csv(res / "tables" / "flipmap_trials.csv")
    brackets = pd.read_csv(res / "tables" / "flipmap.csv")
    name = "A_T0"
    if "map" in trials.columns:
        trials = trials[trials["map"] == name]
        brackets = brackets[brackets["map"] == name]
    points = trials["point"].nunique()
    src = f"`{res.name}/tables/flipmap.csv`, `flipmap_trials.csv`"
    rows.append(("flipmap-points", "default flip map: boundary points", f"{points} points",
                 f"`{res.name}/tables/flipmap_trials.csv`"))
    rows.append(("flipmap-trials", "default flip map: trials", f"{len(trials)} trials", src))
    rows.append(("flipmap-brackets", "default flip map: transitions (brackets)",
                 f"{len(brackets)} brackets", src))
    ends = [c for c in ("with_failed",) if c in brackets.columns]
    nfail = int(brackets[ends[0]].astype(str).str.lower().eq("true").sum()) if ends else 0
    rows.append(("flipmap-failed-ends", "brackets with a failed end", f"{nfail} with a failed end",
                 src))
    jobs = later_jobs(res)
    if jobs:
        wall = span(jobs)
        rows.append(("flipmap-build", "default flip map with `-j2`, wall time (its steady shapes "
                     "included)", f"{wall:.0f} s", f"`{res.name}/benchmarks/`: the {len(jobs)} "
                     "jobs after the paper check, first start to last end"))
    return rows


def quick_rows(res):
    jobs = build_jobs(res)
    wall = span(jobs)
    return [("quick-build", "quick preset with `-j2`, wall time (numba cache warm)",
             f"{wall:.0f} s", f"`{res.name}/benchmarks/`: {len(jobs)} jobs, first start to "
             "last end")]


def uncertainty_rows(res):
    """Rows of the uncertainty study in results_dir `res`: its plan, what each setting
    changed (tables/uncertainty/settings.csv), its cost, the sensitive runs and the cells
    with a range of % flipped."""
    import pandas as pd

    from solver.tables import groups
    from solver.tables.uncertainty import SETTINGS

    unc = res / "tables" / "uncertainty"
    summary = pd.read_csv(unc / "settings.csv")
    src = f"`{res.name}/tables/uncertainty/settings.csv`"
    every = max(summary["runs"])
    compressed = min(summary["runs"])
    rows = [("unc-plan", "uncertainty study: sweep runs rerun (all settings; the R2 settings "
             "only the compressed ones)", f"{every} runs, {compressed} compressed", src)]
    views = "; ".join(groups.VIEWS.values())
    jobs = []
    for r in summary.itertuples():
        changed = "; ".join(str(getattr(r, f"class_changed_{v}")) for v in groups.VIEWS)
        rows.append((f"unc-{r.setting}-changed", f"{SETTINGS[r.setting][0]}: runs whose class "
                     f"changes ({views}), runs whose completion changes",
                     f"{changed} of {r.runs}; {r.status_changed} completion", src))
        rows.append((f"unc-{r.setting}-ydist", f"{SETTINGS[r.setting][0]}: change of y_dist "
                     "(median, largest)",
                     f"{r.y_dist_change_median:.2g}, {r.y_dist_change_max:.2g}", src))
        mine = jobs_of(res, "tack", f"uncertainty/{r.setting}/**/*.tsv")
        jobs += mine
        rows.append((f"unc-{r.setting}-cost", f"{SETTINGS[r.setting][0]}: core-hours (sum of "
                     "job walls)", f"{sum(j.wall for j in mine) / 3600:.2f} core-hours",
                     f"`{res.name}/benchmarks/uncertainty/{r.setting}/`: {len(mine)} jobs"))
    bsrc = f"`{res.name}/benchmarks/uncertainty/`: {len(jobs)} jobs"
    rows.append(("unc-cost", "uncertainty study, core-hours (sum of job walls)",
                 f"{sum(j.wall for j in jobs) / 3600:.2f} core-hours", bsrc))
    rows.append(("unc-wall", "uncertainty study with `-j2`, wall time", minsec(span(jobs)),
                 bsrc + ", first start to last end"))
    sens = pd.read_csv(unc / "sensitive.csv")
    keys = [k for k in ("R1", "R3", "T0", "A", "tack_time", "xi", "sigma", "chord")
            if k in sens.columns]
    rows.append(("unc-sensitive", "sweep runs whose class changes under some setting, in "
                 "some view", f"{len(sens.drop_duplicates(subset=keys)) if len(sens) else 0} runs",
                 f"`{res.name}/tables/uncertainty/sensitive.csv`"))
    rg = pd.read_csv(unc / "table1_ranges.csv")
    cells = []
    for v, label in groups.VIEWS.items():
        t = rg[rg["view"] == v]
        wide = (t["pct_flipped_hi"] - t["pct_flipped_lo"]).fillna(0) > 1e-9
        cells.append(f"{int(wide.sum())} of {len(t)} ({label})")
    rows.append(("unc-cells", "Table I cells whose % flipped has a range over the settings",
                 ", ".join(cells), f"`{res.name}/tables/uncertainty/table1_ranges.csv`"))
    return rows


def sample_rows(path, ref):
    data = json.loads(Path(path).read_text())
    mode = next((m for m in data["modes"] if same_model(m["numerics"], ref)), None)
    if mode is None:
        return [], f"{path}: no mode at the preset's numerics"
    w = np.array(mode["walls"])
    src = f"`{_rel(path)}` (`sample_speed.py --json` on {data['machine']}), mode {mode['name']!r}"
    return [("sample-median", "24-run sample at the default: median wall per tack",
             f"{np.median(w):.2f} s", src),
            ("sample-mean", "24-run sample at the default: mean wall per tack",
             f"{np.mean(w):.2f} s", src)], None


def precision_rows(path, ref):
    data = json.loads(Path(path).read_text())
    if not same_model(dict(rtol=ref["rtol"], **data["model"]), ref):
        return [], f"{path}: model R2 = {data['model']['R2']}, latch {data['model']['bend_latch']}"
    row = next((r for r in data["cases"].get("c", []) if r["kind"] == "adaptive"
                and math.isclose(r["rtol"], float(ref["rtol"]))), None)
    if row is None:
        return [], f"{path}: no adaptive run of case (c) at the preset's rtol"
    src = (f"`{_rel(path)}` (`work_precision.py --json` on {data['machine']}), case (c) at "
           f"rtol = {row['rtol']:g}")
    return [("flip-time-error", "marginal flip time (case c) at the default, from the dt -> 0 "
             "reference", f"{100 * row['error']:.2f} %", src)], None


QUOTE = re.compile(r"\[([^\]]+)\]\(((?:\.\./)?(?:docs/)?numbers\.md)#([\w-]+)\)")
QUOTING = ("README.md", "config/README.md", "docs/*.md")


def sync_quotes(rows, root=ROOT):
    """Set the text of every quote of numbers.md in README and docs to its row's value, where
    it differs; prints each change (review the sentences around them)."""
    values = {rid: value for rid, _, value, _ in rows}
    for pattern in QUOTING:
        for path in sorted(root.glob(pattern)):
            text = path.read_text()

            def fix(m):
                shown, target, rid = m.groups()
                if rid in values and values[rid] not in " ".join(shown.split()):
                    print(f"{path.relative_to(root)}: [{shown}] -> [{values[rid]}] (#{rid})")
                    return f"[{values[rid]}]({target}#{rid})"
                return m.group(0)

            new = QUOTE.sub(fix, text)
            if new != text:
                path.write_text(new)


def render(rows, notes, argv):
    lines = ["# Headline numbers", "",
             "Generated by `python3 benchmarks/headline.py` (do not edit by hand); the README and",
             "the docs quote these rows, and `tests/test_docs.py` checks every quote.", "",
             f"Command: `python3 benchmarks/headline.py {' '.join(argv)}`", "",
             f"Generated on: {machine()} (the build and the benchmarks ran where their sources "
             "say; timings of a machine shared with other jobs are upper bounds).", "",
             "| id | number | value | source |", "|---|---|---|---|"]
    for rid, what, value, src in rows:
        lines.append(f'| <a id="{rid}"></a>`{rid}` | {what} | {value} | {src} |')
    if notes:
        lines += ["", "Left out: " + "; ".join(notes) + "."]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="results_dir of a paper-preset build")
    ap.add_argument("--flipmap", help="results_dir of the default flip map (default: RESULTS)")
    ap.add_argument("--quick", help="results_dir of a quick-preset build")
    ap.add_argument("--uncertainty", action="store_true",
                    help="also the rows of the uncertainty study built in RESULTS "
                         "(snakemake -j2 uncertainty)")
    ap.add_argument("--sample", default=str(ROOT / "benchmarks" / "saved" / "sample_speed.json"))
    ap.add_argument("--precision",
                    default=str(ROOT / "benchmarks" / "saved" / "work_precision.json"))
    ap.add_argument("-o", "--output", default=str(ROOT / "docs" / "numbers.md"))
    ap.add_argument("--sync-quotes", action="store_true",
                    help="also set every quote of numbers.md in README and docs to its new value")
    args = ap.parse_args(argv)
    argv = sys.argv[1:] if argv is None else argv
    ref = preset_numerics()
    res = Path(args.results).resolve()
    rows, notes = paper_rows(res), []
    fm = Path(args.flipmap).resolve() if args.flipmap else res
    if (fm / "tables" / "flipmap.csv").exists():
        rows += flipmap_rows(fm)
    else:
        notes.append(f"flip map: no {fm.name}/tables/flipmap.csv")
    if args.quick and (Path(args.quick) / "benchmarks").is_dir():
        rows += quick_rows(Path(args.quick).resolve())
    else:
        notes.append("quick preset: no build given (--quick)")
    if args.uncertainty and (res / "tables" / "uncertainty" / "settings.csv").exists():
        rows += uncertainty_rows(res)
    elif args.uncertainty:
        notes.append(f"uncertainty: no {res.name}/tables/uncertainty/settings.csv")
    for fn, path in ((sample_rows, args.sample), (precision_rows, args.precision)):
        if Path(path).exists():
            new, note = fn(path, ref)
            rows += new
            if note:
                notes.append(note)
        else:
            notes.append(f"{Path(path).name}: not found")
    Path(args.output).write_text(render(rows, notes, [a for a in argv if a != "--sync-quotes"]))
    if args.sync_quotes:
        sync_quotes(rows)
    print(f"wrote {args.output}: {len(rows)} numbers" + (f"; left out: {'; '.join(notes)}"
                                                         if notes else ""))


if __name__ == "__main__":
    main()
