"""Benchmark: wall time of a whole Snakemake target, and the cost of its jobs by kind.

    python benchmarks/pipeline.py [--configfile config/quick.yaml] [-j 2] [--target all]
                                  [--results-dir DIR] [--no-run [--until-paper-check]]
                                  [--write-docs]

Runs `python3 -m snakemake -j J TARGET [--configfile ...]` (skipped with --no-run), then
sums the `benchmark:` files under the preset's results_dir (or --results-dir) by kind of job:
steady and tack runs (one file per run, or one per bundle of tack runs,
`tack/bundles/<name>_<n>runs.tsv`, config `bundle`), flip-map boundary points (kind
`flipmap`, one run each), figures, movies, tables (the table and export rules) and the paper
check. A kind without benchmark files (not built, or built before its rule had a
`benchmark:` directive) says so. Two more rows:
- Snakemake and idle cores: the build's wall time times J, less the summed walls of its
  jobs: Snakemake's own work (DAG, scheduling, job start-up outside the job's benchmark) and
  cores left idle (a short DAG's tail, jobs waiting on others). The wall is the measured one,
  or with --no-run the span of the benchmark files (earliest start, the file's time less its
  wall, to latest end: meaningful for a build made in one go).
- numba compilation: what the build's first jobs pay. A single-run steady or tack job spends
  its wall outside the time loop (imports, loading or compiling kernels, reading and writing
  files) less the run file's `wall_time`; the estimate is, summed over the jobs that started
  before the build's first job ended (the ones that find the cache as the build found it),
  their time outside the loop less the median of the later jobs of their kind. It is inside
  those jobs' walls, and near zero when the cache was warm.
Prints the machine and a markdown table; --write-docs puts it in docs/performance.md as the
block `pipeline_<preset>` (`pipeline_<preset>_<target>` for another target). Time it from an
empty results_dir to measure a full build.
"""
import argparse
import csv
import re
import subprocess
import sys
import time
from collections import namedtuple
from pathlib import Path

import h5py
import numpy as np
import yaml

from _machine import machine, print_machine, write_block

ROOT = Path(__file__).resolve().parents[1]

#: Kind of job -> its benchmark files below results_dir/benchmarks (workflow/rules/*.smk).
KINDS = {
    "tack": "runs/*/tack/**/*.tsv",
    "steady": "runs/*/steady/**/*.tsv",
    "flipmap": "flipmap/*/*.tsv",
    "figures": "figures/*.tsv",
    "movies": "movies/*.tsv",
    "tables": "tables/*.tsv",
    "paper check": "paper_check.tsv",
}
#: Kinds whose jobs compute runs (the others only read them).
RUN_KINDS = ("tack", "steady", "flipmap")

Job = namedtuple("Job", "kind runs wall cpu rss end path")
Job.__doc__ = """One benchmark file: kind, runs it computed, wall s, CPU s, max RSS MB, the
file's modification time (the job's end, epoch s) and its path."""


def results_dir(configfile):
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    if configfile:
        cfg.update(yaml.safe_load(Path(configfile).read_text()) or {})
    return ROOT / cfg["results_dir"]


def _num(x):
    try:
        return float(x)
    except (TypeError, ValueError):  # Snakemake writes NA where it could not measure
        return float("nan")


#: A bundle's benchmark file names its number of runs (workflow/lib/runspec.py, `bundles`).
BUNDLE_RUNS = re.compile(r"_(\d+)runs\.tsv$")


def jobs_of(res, kind, pattern=None):
    """The `Job`s of `kind` (a key of KINDS) under results_dir `res`; pattern: the benchmark
    files' glob under benchmarks/ in place of the kind's."""
    jobs = []
    for f in sorted((res / "benchmarks").glob(pattern or KINDS[kind])):
        bundle = BUNDLE_RUNS.search(f.name) if f.parent.name == "bundles" else None
        runs = int(bundle.group(1)) if bundle else (1 if kind in RUN_KINDS else 0)
        with open(f, newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                jobs.append(Job(kind, runs, _num(r["s"]), _num(r["cpu_time"]),
                                _num(r["max_rss"]), f.stat().st_mtime, f))
    return jobs


def run_file(res, path):
    """A runs.csv `path` (relative to the folder the build ran in) as a file under
    results_dir `res`."""
    path = Path(path)
    if path.is_absolute():
        return path
    return next((c for c in (res.parent / path, res / path) if c.exists()), res.parent / path)


def build_tacks(res):
    """The result files of the tacks of the build in results_dir `res` (its runs.csv), or
    None where it has no runs.csv."""
    table = res / "tables" / "runs.csv"
    if not table.exists():
        return None
    with open(table, newline="") as fh:
        return [run_file(res, r["path"]) for r in csv.DictReader(fh) if r.get("path")]


def outside_loop(res, job):
    """Wall of a single-run steady or tack job outside its time loop (the benchmark wall
    less the run file's last `wall_time`), or None for other jobs and unreadable files."""
    if job.kind not in ("steady", "tack") or job.path.parent.name == "bundles":
        return None
    rel = job.path.relative_to(res / "benchmarks" / "runs")
    run = res / "runs" / rel.with_suffix("")       # <run>.h5.tsv -> <run>.h5
    try:
        with h5py.File(run, "r") as f:
            return job.wall - float(f["wall_time"][-1])
    except (OSError, KeyError):
        return None


def compilation(res, jobs):
    """(estimated compilation s, number of jobs it comes from): see the module docstring."""
    first_end = min(j.end for j in jobs)
    cold = [j for j in jobs if j.end - j.wall < first_end]
    total, n = 0.0, 0
    for kind in ("steady", "tack"):
        out = {j.path: outside_loop(res, j) for j in jobs if j.kind == kind}
        out = {k: v for k, v in out.items() if v is not None}
        later = [v for k, v in out.items() if k not in {j.path for j in cold}]
        if not later:
            continue
        median = float(np.median(later))
        for j in cold:
            if j.path in out:
                total += out[j.path] - median
                n += 1
    return total, n


def table(res, jobs_n, target, wall=None, since=None, until=None):
    """Markdown rows by kind, then Snakemake and idle cores and numba compilation. `wall`:
    the measured wall of the build (else the span of its benchmark files); `since`: the
    build's start (epoch s), so that jobs of earlier builds are left out of the last two;
    `until` (epoch s): jobs that ended later (a later build in the same folder) are left out."""
    by_kind = {kind: [j for j in jobs_of(res, kind) if until is None or j.end <= until]
               for kind in KINDS}
    every = [j for js in by_kind.values() for j in js if since is None or j.end >= since]
    if wall is None and every:
        wall = max(j.end for j in every) - min(j.end - j.wall for j in every)
    core_s = wall * jobs_n if wall else float("nan")
    lines = ["| kind | runs | jobs | sum of wall | share of core time | sum of CPU | CPU per run "
             "| max CPU of a job | peak RSS |", "|---|---|---|---|---|---|---|---|---|"]
    for kind, jobs in by_kind.items():
        if not jobs:
            if kind != "flipmap" or target == "flipmap":
                lines.append(f"| {kind} | - | 0 | no benchmark files | | | | | |")
            continue
        runs = sum(j.runs for j in jobs)
        wall_s, cpu = sum(j.wall for j in jobs), sum(j.cpu for j in jobs)
        lines.append(f"| {kind} | {runs if kind in RUN_KINDS else '-'} | {len(jobs)} | "
                     f"{wall_s:.0f} s | {100 * wall_s / core_s:.1f} % | {cpu:.0f} s | "
                     f"{f'{cpu / runs:.1f} s' if runs else '-'} | "
                     f"{max(j.cpu for j in jobs):.0f} s | {max(j.rss for j in jobs):.0f} MB |")
    if every:
        idle = core_s - sum(j.wall for j in every)
        lines.append(f"| Snakemake and idle cores | - | - | {idle:.0f} s | "
                     f"{100 * idle / core_s:.1f} % | | | | |")
        comp, n = compilation(res, every)
        lines.append(f"| numba compilation (estimate, in the first {n} jobs' walls) | - | - | "
                     f"{comp:.0f} s | {100 * comp / core_s:.1f} % | | | | |" if n else
                     "| numba compilation | - | - | not measurable: no single-run steady or "
                     "tack job among the first jobs and the later ones | | | | | |")
    return lines, wall


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--configfile", default=None, help="preset (default: the paper preset)")
    p.add_argument("-j", "--jobs", type=int, default=2,
                   help="Snakemake's -j, also the cores the idle time is counted on (default 2)")
    p.add_argument("--target", default="all", help="Snakemake target to build (default all)")
    p.add_argument("--results-dir", default=None,
                   help="results_dir to build and summarise (default: the preset's)")
    p.add_argument("--no-run", action="store_true", help="only summarise existing benchmark files")
    p.add_argument("--until-paper-check", action="store_true",
                   help="with --no-run: leave out jobs that ended after the build's paper check "
                        "(a flip map built later in the same results_dir)")
    p.add_argument("--write-docs", action="store_true",
                   help="write the table into docs/performance.md (block pipeline_<preset>)")
    args = p.parse_args()
    print_machine()
    preset = Path(args.configfile).stem if args.configfile else "paper"
    res = (ROOT / args.results_dir).resolve() if args.results_dir else results_dir(args.configfile)
    cmd = [sys.executable, "-m", "snakemake", "-j", str(args.jobs), args.target]
    if args.configfile:
        cmd += ["--configfile", args.configfile]
    if args.results_dir:
        # as given (relative to the repository, where Snakemake runs): an absolute path would
        # change every job's paths and params, so an existing build would rerun
        cmd += ["--config", f"results_dir={args.results_dir}"]
    flags = "".join(f" {flag} {value}" for flag, value in (
        ("--configfile", args.configfile), ("-j", args.jobs), ("--target", args.target),
        ("--results-dir", args.results_dir)) if value is not None)
    opts = (" --no-run" if args.no_run else "") + (" --until-paper-check"
                                                    if args.until_paper_check else "")
    lines = [f"`python benchmarks/pipeline.py{flags}{opts}` "
             f"on {machine()}:", ""]
    wall = since = None
    if not args.no_run:
        since = time.time()
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, check=True)
        wall = time.perf_counter() - t0
    until = None
    if args.until_paper_check:
        until = (res / "benchmarks" / "paper_check.tsv").stat().st_mtime + 1
    rows, wall = table(res, args.jobs, args.target, wall, since, until)
    if since is not None:
        lines += [f"Wall time of `{' '.join(['snakemake'] + cmd[3:])}`: {wall:.0f} s; core "
                  f"time {wall * args.jobs:.0f} s on {args.jobs} cores.", ""]
    elif wall:
        lines += [f"Span of the benchmark files (first start to last end): {wall:.0f} s; core "
                  f"time {wall * args.jobs:.0f} s on {args.jobs} cores (-j).", ""]
    lines += rows
    lines += ["", "Snakemake and idle cores: the wall times the cores less the summed job walls "
              "(jobs without benchmark files count as idle). numba compilation: the first "
              "jobs' time outside the time loop less the median of the later jobs of their "
              "kind (part of their walls above; near zero with a warm cache)."]
    print("\n".join(lines))
    if args.write_docs:
        name = f"pipeline_{preset}" + ("" if args.target == "all" else f"_{args.target}")
        write_block(ROOT / "docs" / "performance.md", name, "\n".join(lines))


if __name__ == "__main__":
    main()
