"""Benchmark: wall time of a whole Snakemake target, and the per-job cost of its runs.

    python benchmarks/pipeline.py [--configfile config/quick.yaml] [-j 2] [--target all]
                                  [--no-run] [--write-docs]

Runs `python3 -m snakemake -j J TARGET [--configfile ...]` (skipped with --no-run), then
sums the `benchmark:` files of the steady and tack runs under the preset's results_dir.
Prints the machine and a markdown table; --write-docs puts it in docs/performance.md as the
block `pipeline_<preset>`. Time it from an empty results_dir to measure a full build.
"""
import argparse
import csv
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


def job_rows(res, kind):
    """(wall s, cpu s, max RSS MB) of every run of `kind` ('steady' or 'tack')."""
    rows = []
    for f in sorted((res / "benchmarks" / "runs").glob(f"*/{kind}/*.tsv")):
        with open(f, newline="") as fh:
            for r in csv.DictReader(fh, delimiter="\t"):
                rows.append((_num(r["s"]), _num(r["cpu_time"]), _num(r["max_rss"])))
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
    lines += ["| jobs | n | sum of wall | sum of CPU | mean CPU | max CPU | peak RSS |",
              "|---|---|---|---|---|---|---|"]
    for kind in ("tack", "steady"):
        rows = job_rows(results_dir(args.configfile), kind)
        if rows:
            wall_s, cpu, rss = zip(*rows)
            lines.append(f"| {kind} | {len(rows)} | {sum(wall_s):.0f} s | {sum(cpu):.0f} s | "
                         f"{sum(cpu) / len(rows):.1f} s | {max(cpu):.0f} s | {max(rss):.0f} MB |")
    print("\n".join(lines))
    if args.write_docs:
        write_block(ROOT / "docs" / "performance.md", f"pipeline_{preset}", "\n".join(lines))


if __name__ == "__main__":
    main()
