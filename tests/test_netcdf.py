"""Result files open in xarray (engine h5netcdf) with labelled coordinates, and hold the
same numbers as h5py reads."""
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from solver import io as sio
from solver.dimensions import LABELS

xr = pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

REPO = Path(__file__).resolve().parents[1]
NUMERICS = ["--m", "13", "--fixed-step", "--dt", "0.05", "--quiet"]


def _solver(*args):
    r = subprocess.run([sys.executable, "-m", "solver", *args, *NUMERICS], capture_output=True,
                       text=True, cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A fresh steady run and a short tack from it."""
    d = tmp_path_factory.mktemp("xr")
    steady, tack = d / "steady.h5", d / "tack.h5"
    _solver("steady", "--R3", "10", "--T0", "1", "--A", "5", "--tf", "5", "-o", str(steady))
    _solver("tack", "--initial", str(steady), "--R1", "1", "--tack-time", "1", "--xi", "0.1",
            "--ti", "0.5", "--tf", "3", "--save-dt", "0.25", "-o", str(tack))
    return {"steady": steady, "tack": tack}


@pytest.mark.parametrize("kind", ["steady", "tack"])
def test_run_file_opens_in_xarray_with_coordinates(runs, kind):
    path = runs[kind]
    with xr.open_dataset(path, engine="h5netcdf") as ds, h5py.File(path, "r") as f:
        assert ds.attrs["kind"] == kind and ds.attrs["schema_version"] == sio.SCHEMA_VERSION
        assert ds.attrs["R3"] == 10.0 and ds.attrs["A"] == 5.0
        assert set(ds.coords) == {"t", "alpha"}
        assert ds["y"].dims == ("t", "alpha") and ds["lift"].dims == ("t",)
        assert ds.sizes["t"] == f["t"].shape[0] > 5 and ds.sizes["alpha"] == 13
        # a value by label against h5py's by index: y at the last time, the trailing edge
        t_last, te = float(f["t"][-1]), float(f["alpha"][-1])
        assert float(ds["y"].sel(t=t_last, alpha=te)) == f["y"][-1, -1]
        assert float(ds["theta"].sel(t=t_last)) == f["theta"][-1]
        for name in ("x", "y", "p", "lift", "drag", "theta", "chord"):
            assert np.array_equal(ds[name].values, f[name][()], equal_nan=True), name
            units, long_name = LABELS[name]
            assert ds[name].attrs["units"] == units and ds[name].attrs["long_name"] == long_name
        assert ds["t"].attrs["units"] == "L/U"
    with xr.open_dataset(path, engine="h5netcdf", group="wake") as wake:
        assert list(wake.coords) == ["index"]
        with h5py.File(path, "r") as f:
            assert np.array_equal(wake["gamma"].values, f["wake/gamma"][()])
            assert wake.sizes["index"] == f["wake/x"].shape[0]


def test_every_dataset_of_a_run_is_labelled(runs):
    """Every axis of every dataset has a dimension scale (what h5netcdf needs), every
    documented dataset has units and a long name."""
    with h5py.File(runs["tack"], "r") as f:
        def check(name, obj):
            if isinstance(obj, h5py.Dataset) and not obj.is_scale:
                assert all(len(obj.dims[i]) == 1 for i in range(obj.ndim)), name
                assert "units" in obj.attrs and "long_name" in obj.attrs, \
                    f"{name}: no units or long name (solver.dimensions.LABELS)"
        f.visititems(check)


def test_readers_do_not_see_the_scales(runs):
    """load() gives the same datasets as before the scales (no wake index, no extra axes)."""
    res = sio.load(runs["tack"])
    assert set(res.wake) == {"x", "y", "gamma"}
    assert set(res.series) <= set(sio.SERIES_1D + sio.SERIES_2D)


def test_extra_arrays_get_dimensions_without_coordinates(tmp_path):
    m, nt = 5, 3
    alpha = -np.cos(np.pi * np.arange(m) / (m - 1))
    res = sio.Result(attrs={"kind": "steady"}, alpha=alpha,
                     series={"t": np.arange(nt, dtype=float), "y": np.zeros((nt, m))},
                     wake={"x": np.zeros(2)}, extra={"table": np.ones((2, 7)), "s": 1.0})
    sio.write_result(tmp_path / "r.h5", res)
    with xr.open_dataset(tmp_path / "r.h5", engine="h5netcdf", group="extra") as ds:
        assert ds["table"].shape == (2, 7) and float(ds["s"]) == 1.0
    back = sio.load(tmp_path / "r.h5")
    assert set(back.extra) == {"table", "s"} and set(back.series) == {"t", "y"}


@pytest.fixture(scope="module")
def sweep_runs(runs, tmp_path_factory):
    """Two tacks from the same steady shape: one to t_f = 3, one that stops at t = 2."""
    d = tmp_path_factory.mktemp("sweep")
    short = d / "R1=0.1_short.h5"
    _solver("tack", "--initial", str(runs["steady"]), "--R1", "0.1", "--tack-time", "1",
            "--xi", "-0.1", "--ti", "0.5", "--tf", "2", "--save-dt", "0.25", "-o", str(short))
    return [str(runs["tack"]), str(short)]


def test_sweep_dataset_holds_each_runs_own_series(sweep_runs, tmp_path):
    from solver import diagnostics
    from solver.tables.sweep import PARAMS, SERIES, write_sweep

    out = tmp_path / "tables" / "sweep.nc"
    names = write_sweep(sweep_runs, out)
    assert names == ["tack", "R1=0.1_short"]
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds["lift"].dims == ("run", "t") and list(ds["run"].values) == names
        assert set(PARAMS) <= set(ds.coords) and set(SERIES) <= set(ds.data_vars)
        for name, path in zip(names, sweep_runs):
            run = ds.sel(run=name)
            with h5py.File(path, "r") as f:
                n = f["t"].shape[0]
                assert np.array_equal(ds["t"].values[:n], f["t"][()])
                for k in ("lift", "drag", "lift_noLES", "drag_noLES", "theta"):
                    assert np.array_equal(run[k].values[:n], f[k][()]), (name, k)
                y, x = f["y"][()], f["x"][()]
                assert np.array_equal(run["y_te"].values[:n], y[:, -1])
                assert np.array_equal(run["y_mid"].values[:n], diagnostics.y_mid(y))
                assert np.array_equal(run["y_defl"].values[:n], diagnostics.y_defl(x, y))
                assert np.isnan(run["lift"].values[n:]).all()      # after t_reached
                for k in PARAMS:
                    assert float(run[k]) == f.attrs[k], (name, k)
                assert float(run["t_reached"]) == f.attrs["t_reached"]
                assert str(run["status"].values) == f.attrs["status"]
        assert ds.sizes["t"] == 13 and np.isnan(ds["lift"].sel(run="R1=0.1_short").values[9:]).all()
        # the y_dist of the summary is the window mean of the per-frame proximity
        res = sio.load(sweep_runs[0])
        t, g = ds["t"].values, ds["proximity"].sel(run="tack").values
        yd = diagnostics.y_dist(res.series["t"], res.series["x"], res.series["y"])
        assert diagnostics._window_mean(t, g, 0.5 * t[-1]) == pytest.approx(yd, rel=1e-12)


def test_sweep_dataset_refuses_other_time_grids_and_bad_files(sweep_runs, tmp_path):
    from solver.tables.sweep import write_sweep

    other = tmp_path / "other.h5"
    res = sio.load(sweep_runs[0])
    res.series["t"] = res.series["t"] * 1.5
    sio.write_result(other, res)
    out = tmp_path / "sweep.nc"
    with pytest.raises(ValueError, match="other.h5: its saved times"):
        write_sweep([sweep_runs[0], str(other)], out)
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not hdf5")
    with pytest.raises(sio.ResultFileError, match="bad.h5"):
        write_sweep([sweep_runs[0], str(bad)], out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.h5", "other.h5"]
