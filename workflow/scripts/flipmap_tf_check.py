"""Snakemake script: does the map's t_f classify as the preset's t_f does? The sampled
trials (flipmap_tf_sample), rerun to the preset's t_f as ordinary runs of the preset's run
folder (tack_run), and both classes side by side."""
from _log import logged

with logged(snakemake.log[0]):
    import pandas as pd

    from solver import io
    from solver.diagnostics import summarize
    from solver.files import atomic_path
    from solver.flipmap import trial_class

    p = snakemake.params
    sample = pd.read_csv(snakemake.input.sample)
    rows = []
    for r, path in zip(sample.to_dict("records"), snakemake.input.runs):
        summary = summarize(io.load(path))
        c = trial_class(summary)
        rows.append(dict(map=r["map"], point=r["point"], vary=r["vary"], value=r["value"],
                         t_f_map=r["t_f"], class_map=r["class"], y_dist_map=r["y_dist"],
                         t_f=p.t_f, **{"class": c}, y_dist=summary.get("y_dist"),
                         agree=c == r["class"], path=path))
        print(f"{r['point']} {r['vary']} = {r['value']:g}: t_f {r['t_f']:g} {r['class']}, "
              f"t_f {p.t_f:g} {c}", flush=True)
    df = pd.DataFrame(rows, columns=["map", "point", "vary", "value", "t_f_map", "class_map",
                                     "y_dist_map", "t_f", "class", "y_dist", "agree", "path"])
    with atomic_path(snakemake.output[0]) as tmp:
        df.to_csv(tmp, index=False)
    print(f"{int(df['agree'].sum()) if len(df) else 0} of {len(df)} agree")
