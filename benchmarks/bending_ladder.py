"""Which bending rigidity R2 rescues the tacks that fail without it, and what else it changes.

    python benchmarks/bending_ladder.py RUNS_CSV [--R2 2.5e-5 5e-5 1e-4 2e-4] [--reference 1e-4]
                                        [--no-bend-latch] [--folder ladder_runs] [-j 2]
                                        [--doc FILE]

RUNS_CSV is the runs.csv of a build without bending rigidity (config/membrane.yaml); its
failed tacks, with figs. 7(c) and 9(d)'s R1 = 100 runs, are run again at each R2 from their
own steady shapes (computed with the same R2), R2 latched as the presets have it (acting
from the first compressed step on; --no-bend-latch: throughout), at the default numerics
otherwise, in J worker processes (`bending_convergence.result`: files in FOLDER, reused
when present).
Prints, per R2, how many complete, how many fail that complete at the reference R2 and the
other way round, and how many of the runs that complete at both change flip class.
"""
import argparse
import sys
from multiprocessing import Pool
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
# first: it keeps each worker process to one core before numpy loads
from bending_convergence import RUNS, bending, compute  # noqa: E402
import pandas as pd  # noqa: E402
from _machine import machine, write_block  # noqa: E402

KEYS = ("R1", "R3", "T0", "A", "tack_time", "xi")
FIGURE_RUNS = ("fig. 7(c)", "fig. 9(d), R1 = 100")


def failed_runs(csv):
    """The two figure runs, then the other failed tacks of a runs.csv, as run dicts."""
    d = pd.read_csv(csv)
    figure = [dict(RUNS[name]) for name in FIGURE_RUNS]
    runs = list(figure)
    for r in d[d.status == "failed"].to_dict("records"):
        run = {k: float(r[k]) for k in KEYS}
        if run in figure and r["sigma"] == 0 and r["chord"] == 2:
            continue
        run.update(sigma=float(r["sigma"]), chord=float(r["chord"]), t_i=float(r["t_i"]),
                   tf=float(r["t_f"]))
        runs.append(run)
    return runs


def table(runs, by_R2, ref):
    """Markdown: one row per R2 of by_R2 ({R2: a `row` per run}) against the reference R2."""
    lines = [f"{len(runs)} tacks (the failed ones of the build without bending rigidity and "
             f"the two figure runs); against R2 = {ref:g}:", "",
             "| R2 | completed | fail here, complete at the reference | complete here, fail at "
             "the reference | flip class changed (of both completed) |",
             "|---|---|---|---|---|"]
    base = by_R2[ref]
    done_ref = [r["status"] == "completed" for r in base]
    for R2, rows in by_R2.items():
        done = [r["status"] == "completed" for r in rows]
        both = [i for i in range(len(rows)) if done[i] and done_ref[i]]
        changed = sum(rows[i]["flip"] != base[i]["flip"] for i in both)
        lines.append(f"| {R2:g} | {sum(done)} of {len(rows)} | "
                     f"{sum(r and not d for d, r in zip(done, done_ref))} | "
                     f"{sum(d and not r for d, r in zip(done, done_ref))} | "
                     f"{changed} of {len(both)} |")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs_csv", help="runs.csv of a build without bending rigidity")
    p.add_argument("--R2", type=float, nargs="+", default=[2.5e-5, 5e-5, 1e-4, 2e-4],
                   help="bending rigidities to try (default 2.5e-5 5e-5 1e-4 2e-4)")
    p.add_argument("--reference", type=float, default=1e-4,
                   help="the R2 the others are compared with (default 1e-4, one of --R2)")
    p.add_argument("--bend-latch", action=argparse.BooleanOptionalAction, default=True,
                   help="R2 acts from the first compressed step on, as in the presets "
                        "(default; --no-bend-latch: throughout)")
    p.add_argument("--folder", default="ladder_runs", help="result files (default ladder_runs)")
    p.add_argument("-j", "--jobs", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--doc", help="markdown file whose block 'bending_ladder' gets the table")
    args = p.parse_args(argv)
    if args.reference not in args.R2:
        p.error(f"--reference {args.reference:g} is not one of --R2")
    runs = failed_runs(args.runs_csv)
    by_R2 = {}
    with Pool(args.jobs) as pool:
        for R2 in args.R2:
            settings = bending(R2, args.bend_latch)
            by_R2[R2] = pool.map(compute, [(args.folder, r, settings) for r in runs],
                                 chunksize=1)
            print(f"R2 = {R2:g}: {sum(r['status'] == 'completed' for r in by_R2[R2])} "
                  f"of {len(runs)} completed", flush=True)
    text = f"machine: {machine()}\n\n" + table(runs, by_R2, args.reference)
    print(text)
    if args.doc:
        write_block(args.doc, "bending_ladder", text)


if __name__ == "__main__":
    main()
