"""solver.tables.compression: the first saved time below a tension threshold, and the merge
of the compression table into runs.csv."""
import numpy as np
import pandas as pd

from solver.tables import compression


def _run(R1):
    return dict(R1=R1, R3=10.0, T0=0.1, A=5.0, tack_time=10.0, xi=0.0, sigma=0.0, chord=2.0,
                y_dist=1.0, sweep=True)


def test_first_below_and_merge():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    assert compression.first_below(t, [1.0, -1e-12, -0.05, -0.5], -1e-9 * 10) == 2.0
    assert np.isnan(compression.first_below(t, [1.0, 0.5, 0.2, 0.1], 0.0))
    runs = pd.DataFrame([_run(1.0), _run(10.0)])
    comp = pd.DataFrame([{**{k: runs.iloc[1][k] for k in ("R1", "R3", "T0", "A", "tack_time", "xi",
                                                          "sigma", "chord")},
                          "t_compressed_1e-03": 42.0}])
    out = compression.merged(runs, comp)
    assert np.isnan(out["t_compressed_1e-03"].iloc[0]) and out["t_compressed_1e-03"].iloc[1] == 42.0
    assert len(out) == 2
