"""Snakemake script: the flip-boundary search of one boundary point (solver.flipmap).

Output: one JSON file with the point, its trials and its transitions. The trials are
ordinary result files in the run folders of the map (reused when they exist).
"""
from _log import logged

with logged(snakemake.log[0]):
    import json

    from solver import flipmap
    from solver.files import atomic_path, plain
    from workflow.lib import flipmaps as fm

    p = snakemake.params
    fmap, point = p.map, dict(p.point)
    say = lambda s: print(s, flush=True)  # noqa: E731
    say(f"map {fmap['name']}, point {snakemake.wildcards.point}: {fmap['vary']} in "
        f"{fmap['range']} ({fmap['scale']}), scan {fmap['scan']}, tol {fmap['tol']}")
    trials = fm.trials(point, fmap["vary"], p.numerics, p.steady, p.steady_dir, p.tack_dir,
                       p.t_i, fmap["t_f"], log=say)
    transitions, _ = flipmap.search(trials, *fmap["range"], fmap["scan"], fmap["tol"],
                                    fmap["scale"], fmap["max_trials"],
                                    log=say)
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
