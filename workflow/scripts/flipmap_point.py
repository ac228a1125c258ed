"""Snakemake script: the flip-boundary search of one boundary point (solver.flipmap).

Output: one JSON file with the point, its trials and its transitions. The trials are
ordinary result files in the run folders of the map (reused when they exist).
"""
import os

from _log import logged

threads = str(snakemake.threads)
for var in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ[var] = threads

with logged(snakemake.log[0]):
    import json

    from solver import flipmap
    from solver.files import atomic_path, plain
    from solver.numerics import Numerics
    from workflow.lib import runspec as rs

    p = snakemake.params
    fmap, point = p.map, dict(p.point)
    steady_dir, tack_dir = p.steady_dir, p.tack_dir

    def steady_path(A, R3, T0):
        return f"{steady_dir}/{rs.steady_name(dict(R1=p.steady['R1'], R3=R3, T0=T0, A=A))}"

    def tack_path(spec):
        return f"{tack_dir}/{rs.tack_name(spec)}"

    print(f"map {fmap['name']}, point {snakemake.wildcards.point}: {fmap['vary']} in "
          f"{fmap['range']} ({fmap['scale']}), scan {fmap['scan']}, tol {fmap['tol']}", flush=True)
    trials = flipmap.Trials(point, fmap["vary"], Numerics(**p.numerics).validate(), steady_path,
                            tack_path, steady=p.steady, t_i=p.t_i, t_f=fmap["t_f"],
                            log=lambda s: print(s, flush=True))
    transitions, _ = flipmap.search(trials, *fmap["range"], fmap["scan"], fmap["tol"],
                                    fmap["scale"], fmap["max_trials"],
                                    log=lambda s: print(s, flush=True))
    out = dict(map=fmap["name"], point=snakemake.wildcards.point, params=point,
               vary=fmap["vary"], scale=fmap["scale"], tol=fmap["tol"], t_f=fmap["t_f"],
               trials=trials.rows,
               transitions=[t.row(fmap["scale"], fmap["tol"]) for t in transitions])
    for t in out["transitions"]:
        print(f"transition {t['direction']} in [{t['lo']:g}, {t['hi']:g}]"
              + (f" ({t['reason']})" if t["reason"] else ""))
    with atomic_path(snakemake.output[0]) as tmp:
        with open(tmp, "w") as fh:
            json.dump(plain(out), fh, indent=1, allow_nan=False)
