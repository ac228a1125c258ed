"""Snakemake script: does the map's t_f classify as the preset's t_f does? The trials at the
ends of the brackets (solver.tables.flipmap.boundary_sample) are rerun to the preset's t_f,
as ordinary runs of the preset's run folder, and both classes are tabulated."""
from _log import logged

with logged(snakemake.log[0]):
    import pandas as pd

    from solver.files import atomic_path
    from solver.ranges import TACK_KEYS
    from solver.tables.flipmap import boundary_sample
    from workflow.lib import flipmaps as fm

    p = snakemake.params
    sample = boundary_sample(pd.read_csv(snakemake.input.transitions),
                             pd.read_csv(snakemake.input.trials), p.n)
    rows = []
    for r in sample.to_dict("records"):
        spec = {k: float(r[k]) for k in TACK_KEYS}
        point = {k: v for k, v in spec.items() if k != r["vary"]}
        trials = fm.trials(point, r["vary"], p.numerics, p.steady, p.steady_dir, p.tack_dir,
                           p.t_i, p.t_f)
        c = trials(spec[r["vary"]])
        long = trials.rows[0]
        rows.append(dict(map=r["map"], point=r["point"], vary=r["vary"], value=r["value"],
                         t_f_map=r["t_f"], class_map=r["class"], y_dist_map=r["y_dist"],
                         t_f=p.t_f, **{"class": c}, y_dist=long["y_dist"], agree=c == r["class"],
                         path=long["path"]))
        print(f"{r['point']} {r['vary']} = {r['value']:g}: t_f {r['t_f']:g} {r['class']}, "
              f"t_f {p.t_f:g} {c}", flush=True)
    df = pd.DataFrame(rows)
    with atomic_path(snakemake.output[0]) as tmp:
        df.to_csv(tmp, index=False)
    print(f"{int(df['agree'].sum()) if len(df) else 0} of {len(df)} agree")
