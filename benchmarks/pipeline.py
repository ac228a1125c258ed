"""Benchmark: wall time of a whole Snakemake target, and the per-job cost of its runs.

    python benchmarks/pipeline.py [--configfile config/quick.yaml] [-j 2] [--target all]
                                  [--no-run] [--write-docs]

Runs `python3 -m snakemake -j J TARGET [--configfile ...]` (skipped with --no-run), then
sums the `benchmark:` files of the steady and tack jobs under the preset's results_dir: one
per run, or one per bundle of tack runs (`tack/bundles/<name>_<n>runs.tsv`, config `bundle`).
Prints the machine and a markdown table; --write-docs puts it in docs/performance.md as the
block `pipeline_<preset>` (`pipeline_<preset>_<target>` for another target). Boundary points
of a flip map are counted as jobs of kind `flipmap`. Time it from an empty results_dir to
measure a full build.
"""
import argparse
import csv
import re
import subprocess
import sys
import time
from pathlib import Path

import yaml

from _machine import machine, print_machine, write_block

ROOT = Path(__file__).resolve().parents[1]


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


def job_rows(res, kind):
    """(runs, wall s, cpu s, max RSS MB) of every job of `kind` ('steady', 'tack', or
    'flipmap': one boundary point, counted as one run)."""
    rows = []
    files = ((res / "benchmarks" / "flipmap").glob("*/*.tsv") if kind == "flipmap" else
             (res / "benchmarks" / "runs").glob(f"*/{kind}/**/*.tsv"))
    for f in sorted(files):
        bundle = BUNDLE_RUNS.search(f.name) if f.parent.name == "bundles" else None
        with open(f, newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                rows.append((int(bundle.group(1)) if bundle else 1, _num(r["s"]),
                             _num(r["cpu_time"]), _num(r["max_rss"])))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--configfile", default=None, help="preset (default: the paper preset)")
    p.add_argument("-j", "--jobs", type=int, default=2)
    p.add_argument("--target", default="all")
    p.add_argument("--no-run", action="store_true", help="only summarise existing benchmark files")
    p.add_argument("--write-docs", action="store_true")
    args = p.parse_args()
    print_machine()
    preset = Path(args.configfile).stem if args.configfile else "paper"
    cmd = [sys.executable, "-m", "snakemake", "-j", str(args.jobs), args.target]
    if args.configfile:
        cmd += ["--configfile", args.configfile]
    lines = [f"`python benchmarks/pipeline.py{' --configfile ' + args.configfile if args.configfile else ''}"
             f" -j {args.jobs} --target {args.target}` on {machine()}:", ""]
    if not args.no_run:
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, check=True)
        wall = time.perf_counter() - t0
        lines += [f"Wall time of `{' '.join(['snakemake'] + cmd[3:])}`: {wall:.0f} s.", ""]
    lines += ["| kind | runs | jobs | sum of wall | sum of CPU | CPU per run | max CPU of a job "
              "| peak RSS |", "|---|---|---|---|---|---|---|---|"]
    for kind in ("tack", "steady", "flipmap"):
        rows = job_rows(results_dir(args.configfile), kind)
        if rows:
            runs, wall_s, cpu, rss = zip(*rows)
            lines.append(f"| {kind} | {sum(runs)} | {len(rows)} | {sum(wall_s):.0f} s | "
                         f"{sum(cpu):.0f} s | {sum(cpu) / sum(runs):.1f} s | {max(cpu):.0f} s | "
                         f"{max(rss):.0f} MB |")
    print("\n".join(lines))
    if args.write_docs:
        name = f"pipeline_{preset}" + ("" if args.target == "all" else f"_{args.target}")
        write_block(ROOT / "docs" / "performance.md", name, "\n".join(lines))


if __name__ == "__main__":
    main()
