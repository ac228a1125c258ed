"""Rerun result files of a build with the current code and compare them bitwise.

    python benchmarks/same_runs.py RESULTS [--n 12] [--defaults] [-j 2]

Picks N run files of the build in RESULTS (its tables/runs.csv and steady.csv): tacks spread
over the sweep's groups, the tacks that failed and that bent (t_bend), and steady shapes. Each
is run again from the command its attributes state (`solver.numerics.cli_args`; a tack from
the build's own initial file), and every dataset and attribute is compared with the build's
file (the wall time, the command line and the commit excepted: `solver.io.RUN_ATTRS`). With
--defaults the numerics flags are left out: the run by hand with the solver's defaults. Prints
one line per file and the count; exit status 1 when a file differs.
"""
import argparse
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks._machine import machine  # noqa: E402
from solver import io  # noqa: E402
from solver.numerics import cli_args, fmt  # noqa: E402
from solver.tables.frame import read_table  # noqa: E402


def command(path, build_root, defaults=False):
    """The solver arguments (less -o) that state the run of result file `path`."""
    a = io.read_attrs(path)
    num = [] if defaults else cli_args(a)
    if a["kind"] == "steady":
        args = ["steady", "--R1", fmt(a["R1"]), "--R3", fmt(a["R3"]), "--T0", fmt(a["T0"]),
                "--A", fmt(a["A"]), "--tf", fmt(a["t_f"]), "--bump", fmt(a["bump"])]
    else:
        initial = Path(a["initial"])
        args = ["tack", "--initial", str(initial if initial.is_absolute() else build_root / initial),
                "--R1", fmt(a["R1"]), "--tack-time", fmt(a["tack_time"]), "--xi", fmt(a["xi"]),
                "--sigma", fmt(a["sigma"]), "--chord", fmt(a["chord"]), "--ti", fmt(a["t_i"]),
                "--tf", fmt(a["t_f"])]
    return args + num + ["--wake-save-dt", fmt(a["wake_save_dt"]), "--quiet", "--no-checkpoint"]


def pick(results, n):
    """Up to n tack files (the failed and bent ones first, then evenly spread) and two
    steady files of a build."""
    runs = read_table(Path(results) / "tables" / "runs.csv").sort_values("path")
    special = list(runs[runs["status"] != "completed"]["path"][:2])
    special += list(runs[runs["t_bend"].notna()]["path"][:2])
    rest = [p for p in runs["path"] if p not in special]
    k = max(n - 2 - len(special), 1)
    spread = rest[::max(len(rest) // k, 1)][:k]
    steady = list(read_table(Path(results) / "tables" / "steady.csv").sort_values("path")["path"])
    return special + spread + steady[::max(len(steady) // 2, 1)][:2]


def check(path, build_root, defaults, out_dir):
    out = Path(out_dir) / (Path(path).stem + ".h5")
    args = command(path, build_root, defaults)
    r = subprocess.run([sys.executable, "-m", "solver", *args, "-o", str(out)], cwd=ROOT,
                       capture_output=True, text=True)
    if r.returncode != 0:
        return f"exit {r.returncode}: {r.stderr.strip().splitlines()[-1:]}"
    diff = io.differences(path, out, ignore=io.RUN_ATTRS)
    return "same" if not diff else "differs: " + ", ".join(diff[:6])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("results", help="a build's results folder (with tables/runs.csv)")
    p.add_argument("--n", type=int, default=12, help="how many files (default 12)")
    p.add_argument("--defaults", action="store_true",
                   help="rerun without numerics flags: the solver's defaults")
    p.add_argument("-j", "--jobs", type=int, default=2, help="runs at once (default 2)")
    args = p.parse_args(argv)
    results = Path(args.results).resolve()
    build_root = results.parent       # the build's cwd: its paths are relative to it
    paths = [build_root / q for q in pick(results, args.n)]
    print(f"machine: {machine()}; {len(paths)} files of {results}"
          + (" at the solver's defaults" if args.defaults else ""), flush=True)
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(args.jobs) as pool:
        verdicts = list(pool.map(lambda q: check(q, build_root, args.defaults, tmp), paths))
    for q, v in zip(paths, verdicts):
        print(f"{v:>8}  {q.relative_to(build_root)}" if v == "same" else f"{q}: {v}")
    same = sum(v == "same" for v in verdicts)
    print(f"{same} of {len(paths)} files bitwise the same")
    return 0 if same == len(paths) else 1


if __name__ == "__main__":
    sys.exit(main())
