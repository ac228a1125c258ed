"""Snakemake script: the sweep runs a flip map covers, and whether the map classifies them
as their own runs do (solver.tables.flipmap.sweep_consistency)."""
from _log import logged

with logged(snakemake.log[0]):
    import pandas as pd

    from solver.files import atomic_path
    from solver.tables.flipmap import sweep_consistency

    i = snakemake.input
    df = sweep_consistency(pd.read_csv(i.transitions), pd.read_csv(i.trials), pd.read_csv(i.runs))
    with atomic_path(snakemake.output[0]) as tmp:
        df.to_csv(tmp, index=False)
    bad = df[df["consistent"] == False]  # noqa: E712  (None inside a bracket)
    print(f"{len(df)} sweep runs covered, {int((df['consistent'] == True).sum())} consistent, "  # noqa: E712
          f"{int(df['consistent'].isna().sum())} inside a bracket, {len(bad)} exceptions")
    for r in bad.itertuples():
        print(f"  {r.map} {r.point} {r.vary} = {r.value:g}: sweep {r.sweep_class}, map "
              f"{r.map_class}, y_dist {r.y_dist}")
