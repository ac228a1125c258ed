"""Every figure module runs on small synthetic results, writes a non-empty PNG + PDF, and
plots the numbers of the files and tables it reads (lines, markers and maps read back).

The synthetic HDF5 files follow docs/hdf5.md (m = 17, nt ~ 60): a steady single hump at
-A, a tack that flips (y -> -y(alpha,t0) after the tack), one that does not, a short
failed run, and a slack run. The tables are hand-made CSVs with the columns of runs.csv
and steady.csv. The figures read parameters from the file attributes, so one set of
files serves every panel of every figure.
"""
import functools
import importlib
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from solver import chebyshev
from solver.io import Result, write_result

ROOT = Path(__file__).resolve().parents[1]
M = 17


def _attrs(kind, **kw):
    a = dict(kind=kind, status="completed", status_reason="", R1=0.1, R3=10.0, T0=0.1,
             A=10.0, m=M, dt=0.01, delta=0.2, save_dt=1.0, newton_tol=1e-10,
             wake_dmin=1.0, wake_eps=0.1)
    a.update(kw)
    return a


def _hump(A_deg, h=0.25):
    """Chord at -A with a hump of height h on its upper side, at the Lobatto nodes."""
    a = chebyshev.nodes(M)
    th = -math.radians(A_deg)
    bump = h * (1 - a ** 2) * (1 + 0.4 * a)
    z = (-1 + (a + 1) * np.exp(1j * th)) + 1j * np.exp(1j * th) * bump
    return a, z.real, z.imag


def _series(t, a, x, y, theta, lift0=1.5):
    nt = t.size
    p = -1.5 * np.sqrt(np.clip((1 - a) / (1 + a + 1e-300), 0, None))[None, :] * np.ones((nt, 1))
    p[:, 0] = np.nan
    p[:, -1] = 0.0
    lift = lift0 * (1 - np.exp(-t / 5))
    return dict(t=t, x=x, y=y, p=p, gamma=np.zeros_like(x), lift=lift, drag=0.01 * lift,
                lift_noLES=0.9 * lift, drag_noLES=0.0 * lift, theta=theta,
                chord=np.full(nt, 2.0), gamma_bound=-lift, wall_time=0.01 * np.arange(nt),
                n_wake=np.arange(nt))


def write_steady(path, R3=10.0, T0=0.1, A=10.0, nt=40):
    a, x0, y0 = _hump(A, 0.3 / (1 + T0) * (10 / R3) ** 0.5)
    t = np.linspace(0, 40, nt)
    ramp = 1 - np.exp(-(t / 5) ** 3)
    theta = -math.radians(A) * ramp
    x = np.tile(x0, (nt, 1))
    y = np.tile(y0, (nt, 1)) * ramp[:, None]
    res = Result(attrs=_attrs("steady", R3=R3, T0=T0, A=A, eta=5.0, t_f=40.0, t_reached=40.0,
                              steady_converged=1),
                 alpha=a, series=_series(t, a, x, y, theta),
                 wake=dict(x=np.linspace(1, 30, 20), y=0.1 * np.sin(np.linspace(0, 6, 20)),
                           gamma=np.full(20, 0.01)))
    write_result(path, res)


def write_tack(path, flips=True, R1=1.0, R3=10.0, T0=0.1, A=10.0, tack_time=10.0, xi=0.0,
               sigma=0.0, chord=2.0, tf=60.0, nt=61, fail_at=None, swing=0.0):
    """A tack that flips or not; `swing` > 0 makes the hump keep swinging by that fraction
    of itself after the tack (sin 0.9t), without ever crossing the chord."""
    a, x0, y0 = _hump(A)
    t = np.linspace(0, tf, nt)
    ti = 5.0
    s = np.clip((t - ti) / tack_time, 0, 1)
    s = s * s * (3 - 2 * s)
    theta = math.radians(A) * (2 * s - 1)
    if flips:
        c = 1 - 2 * np.clip((t - ti - 0.5 * tack_time) / tack_time, 0, 1)
        c = c + 0.15 * np.exp(-np.clip(t - ti - tack_time, 0, None) / 8) * np.sin(t) * (t > ti)
        c[-5:] = -1.0
        c = c * (1 + swing * np.sin(0.9 * t) * (t > ti + tack_time))
        y = c[:, None] * y0[None, :]
    else:
        shift = (np.sin(theta) - np.sin(-math.radians(A)))[:, None] * (a + 1)[None, :]
        grow = 1 + swing * np.sin(0.9 * t) * (t > ti + tack_time)
        y = grow[:, None] * y0[None, :] + shift
    x = np.tile(x0, (nt, 1))
    status, reason, reached = "completed", "", tf
    if fail_at is not None:
        keep = t <= fail_at
        t, x, y, theta = t[keep], x[keep], y[keep], theta[keep]
        status, reason, reached = "failed", "Newton diverged", float(t[-1])
    res = Result(attrs=_attrs("tack", R1=R1, R3=R3, T0=T0, A=A, tack_time=tack_time, xi=xi,
                              sigma=sigma, chord=chord, t_i=ti, t_f=tf, t_reached=reached,
                              status=status, status_reason=reason, initial="steady.h5"),
                 alpha=a, series=_series(t, a, x, y, theta))
    write_result(path, res)


def runs_table(path):
    """A runs.csv over a small (R3, T0, A) grid with known groups."""
    rows = []
    rng = np.random.default_rng(7)
    for R3 in (10, 100):
        for T0 in (0.01, 0.1, 1):
            for A in (5, 10, 20):
                for R1 in (0.01, 1, 100):
                    for dt in (10, 80):
                        flipped = A == 20 or (R3 == 100 and A == 10) or (T0 == 1 and A == 10)
                        yd = 1e-3 * (1 + rng.random()) if flipped else 1 + rng.random()
                        rows.append(dict(kind="tack", R1=R1, R3=R3, T0=T0, A=A, tack_time=dt,
                                         xi=0.0, sigma=0.0, chord=2.0, status="completed",
                                         t_reached=500.0, y_defl=0.2, y_dist=yd,
                                         t1=20 + A, t2=40 + dt, t3=60 + dt,
                                         flip="flipped" if flipped else "not_flipped",
                                         lift=2.0 + 0.05 * A, drag=0.0, lift_noLES=1.8,
                                         drag_noLES=0.0, sweep=True, overshoot=False,
                                         slack=False))
    rows[0].update(status="failed", t_reached=80.0)
    pd.DataFrame(rows).to_csv(path, index=False)


def steady_table(path):
    rows = []
    for R3 in (10, 100):
        for A in (0, 5, 10, 20):
            for T0 in (0.01, 0.1, 1, 1.6, 1.75, 2):
                yd = 0.0 if (A == 0 and T0 >= 1.75) else 0.2
                rows.append(dict(kind="steady", R1=0.1, R3=R3, T0=T0, A=A, status="completed",
                                 t_reached=200.0, y_defl=yd, lift=1 + 0.1 * A,
                                 lift_noLES=0.9 + 0.08 * A, drag=1e-4, drag_noLES=-0.01,
                                 kappa_bar=0.3))
    pd.DataFrame(rows).to_csv(path, index=False)


@pytest.fixture(autouse=True)
def _low_dpi():
    """Figures are drawn in full; only the PNG resolution is lowered to keep tests fast."""
    import matplotlib.pyplot as plt
    old = plt.rcParams["savefig.dpi"]
    plt.rcParams["savefig.dpi"] = 40
    yield
    plt.rcParams["savefig.dpi"] = old


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("synthetic")
    write_steady(d / "steady.h5")
    write_steady(d / "steady_A0.h5", A=0.0)
    write_tack(d / "flip.h5", flips=True)
    write_tack(d / "noflip.h5", flips=False, A=5.0)
    write_tack(d / "failed.h5", flips=True, fail_at=20.0)
    write_tack(d / "slack.h5", flips=True, chord=1.9)
    runs_table(d / "runs.csv")
    steady_table(d / "steady.csv")
    return d


def _steady_file(d, spec):
    """A synthetic steady file with the spec's (R3, T0, A), written once per data folder."""
    path = d / f"steady_R3{spec['R3']}_T0{spec['T0']}_A{spec['A']}.h5"
    if not path.exists():
        write_steady(path, R3=float(spec["R3"]), T0=float(spec["T0"]), A=float(spec["A"]),
                     nt=12)
    return path


def _inputs(name, d):
    """Panels of config/figures.yaml with synthetic files in place of the real results."""
    spec = yaml.safe_load((ROOT / "config" / "figures.yaml").read_text())[name]
    cycle = [d / "flip.h5", d / "noflip.h5", d / "failed.h5", d / "slack.h5"]
    inputs = {}
    for j, (panel, runs) in enumerate(spec["panels"].items()):
        if runs[0]["kind"] == "steady":
            inputs[panel] = [str(_steady_file(d, r)) for r in runs]
        else:
            inputs[panel] = [str(cycle[(j + k) % len(cycle)]) for k in range(len(runs))]
    tables = {k: str(d / f"{k}.csv") for k in ("runs", "steady")}
    return spec, inputs, tables


SPEC = yaml.safe_load((ROOT / "config" / "figures.yaml").read_text())
FIGURES = [f"fig{n:02d}" for n in range(1, 19)]


# Number of axes of each figure (panels, colour bar): exact, or a minimum ('>=').
N_AXES = {"fig01": 2, "fig02": 1, "fig03": 4, "fig04": ">=2", "fig05": 12, "fig06": 4,
          "fig07": 11, "fig08": 32, "fig09": 25, "fig10": 12, "fig11": 17, "fig12": 25,
          "fig13": 31, "fig14": 23, "fig15": 13, "fig16": 17, "fig17": 4, "fig18": ">=8"}


@pytest.mark.slow
@pytest.mark.parametrize("name", FIGURES)
def test_figure_renders(name, data, tmp_path, monkeypatch):
    """Every figure on synthetic runs; every other panel has only its first run (the quick
    preset builds only that one), so both the full and the one-run layouts are drawn."""
    from figures import style
    spec, inputs, tables = _inputs(name, data)
    inputs = {k: (v if j % 2 == 0 else v[:1]) for j, (k, v) in enumerate(inputs.items())}
    mod = importlib.import_module(f"figures.{spec['module']}")
    seen = []
    real_save = style.save
    monkeypatch.setattr(style, "save", lambda fig, out: (seen.append(len(fig.axes)),
                                                        real_save(fig, out))[1])
    out = tmp_path / f"{name}.png"
    mod.make(inputs, tables, str(out))
    want = N_AXES[name]
    if isinstance(want, str):
        assert seen[0] >= int(want[2:])
    else:
        assert seen[0] == want
    assert out.stat().st_size > 2000
    assert out.with_suffix(".pdf").stat().st_size > 1000


@pytest.mark.parametrize("name", [f for f in FIGURES if SPEC[f]["tables"]])
def test_figure_empty_tables(name, data, tmp_path, monkeypatch):
    """Empty tables and one run per panel (quick preset): the figure still renders.

    (PNG only here: the PDF path is covered by test_figure_renders.)"""
    import matplotlib.pyplot as plt
    from figures import style

    def png_only(fig, output):
        fig.savefig(output, format="png")
        plt.close(fig)
        return Path(output)

    monkeypatch.setattr(style, "save", png_only)
    spec, inputs, _ = _inputs(name, data)
    inputs = {k: v[:1] for k, v in inputs.items()}
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    mod = importlib.import_module(f"figures.{spec['module']}")
    out = tmp_path / f"{name}.png"
    mod.make(inputs, {"runs": str(empty), "steady": str(empty)}, str(out))
    assert out.stat().st_size > 2000


def test_missing_files_render_placeholders(data, tmp_path):
    from figures import fig07_examples
    inputs = {k: [str(tmp_path / "nope.h5")] for k in "abcde"}
    out = tmp_path / "f7.png"
    fig07_examples.make(inputs, {}, str(out))
    assert out.stat().st_size > 2000


def test_save_is_byte_stable(tmp_path):
    import matplotlib.pyplot as plt
    from figures import style
    outs = []
    for k in range(2):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        p = style.save(fig, tmp_path / f"s{k}.png")
        outs.append((p.read_bytes(), p.with_suffix(".pdf").read_bytes()))
    assert outs[0] == outs[1]


def test_paper_check_report(data, tmp_path):
    from solver.tables import paper_check, table1
    table1.make(data / "runs.csv", tmp_path / "t1.csv", tmp_path / "t1.md", tmp_path / "t1.tex")
    tables = {"runs": str(data / "runs.csv"), "steady": str(data / "steady.csv"),
              "table1": str(tmp_path / "t1.csv")}
    rows = paper_check.make(tables, tmp_path / "paper_check.md")["all"]
    ref = yaml.safe_load((ROOT / "config" / "paper_reference.yaml").read_text())
    assert len(rows) == len(ref["claims"]) + 36
    by_id = {r["id"]: r for r in rows}
    assert by_id["A20_always_flips"]["ours"] == 100.0
    assert by_id["A20_always_flips"]["verdict"] == "agree"
    assert by_id["n_failed"]["ours"] == 1 and by_id["n_failed"]["verdict"] == "differ"
    assert by_id["T0_star"]["ours"] == 1.75
    assert by_id["slack_C15_never_flips"]["verdict"] == "untested"
    # synthetic runs.csv: A = 20 and (R3 = 100 or T0 = 1) at A = 10 flip (runs_table)
    assert (by_id["fig10_A20"]["ours"], by_id["fig10_A20"]["verdict"]) == (4, "agree")
    assert (by_id["fig10_A10"]["ours"], by_id["fig10_A10"]["verdict"]) == (3, "agree")
    assert by_id["fig07e"]["ours"] == 1
    md = (tmp_path / "paper_check.md").read_text()
    assert "| n_failed |" in md and "**agree**" in md and "**differ**" in md


def test_paper_check_without_tables(tmp_path):
    from solver.tables import paper_check
    rows = paper_check.make({}, tmp_path / "pc.md")["all"]
    assert rows and all(r["verdict"] == "untested" for r in rows)


def test_movie(data, tmp_path, monkeypatch):
    """The mp4 is written; its colour map is y(alpha,t) of the run and the last frame's
    membrane is the last saved shape."""
    import matplotlib.pyplot as plt
    from figures import movies
    figs = []
    subplots = plt.subplots
    monkeypatch.setattr(plt, "subplots", lambda *a, **k: (figs.append(subplots(*a, **k)),
                                                          figs[-1])[1])
    out = movies.make_movie(data / "flip.h5", tmp_path / "m.mp4", max_frames=12)
    assert Path(out).stat().st_size > 1000
    res = _load(str(data / "flip.h5"))
    x, y = np.asarray(res.series["x"]), np.asarray(res.series["y"])
    fig, (ax, axm) = figs[0]
    moving = ax.get_lines()[2]                   # after the initial shape and its mirror image
    np.testing.assert_array_equal(moving.get_xydata(), np.column_stack([x[-1], y[-1]]))
    (img,) = axm.get_images()
    ref = np.array([_cheb_value(y, a) for a in np.linspace(-1, 1, 101)])
    np.testing.assert_allclose(np.ma.getdata(img.get_array()), ref, rtol=0, atol=1e-12)


# --- plotted data ------------------------------------------------------------------------
# Each figure is drawn on the synthetic files and its artists are read back: the lines,
# markers and y(alpha,t) maps must hold the numbers of the result files and tables they
# come from. fig01 is a drawn schematic with no data, so it has no entry here.

def _drawn(name, data, monkeypatch):
    """(Figure, inputs, tables) of figure `name` drawn on the synthetic files (not saved)."""
    from figures import style
    spec, inputs, tables = _inputs(name, data)
    figs = []
    monkeypatch.setattr(style, "save", lambda fig, out: (figs.append(fig), Path(out))[1])
    importlib.import_module(f"figures.{spec['module']}").make(inputs, tables, "unused.png")
    assert len(figs) == 1
    return figs[0], inputs, tables


@functools.lru_cache(maxsize=None)
def _load(path):
    from solver.io import load
    return load(path)


@functools.lru_cache(maxsize=None)
def _summary(path):
    from solver.diagnostics import summarize
    return summarize(_load(path))


def _labelled(fig, label):
    """The axes that carries the panel label `label`, e.g. '(a1)'."""
    hits = [ax for ax in fig.axes if any(t.get_text() == label for t in ax.texts)]
    assert len(hits) == 1, f"{len(hits)} axes labelled {label}"
    return hits[0]


def _xy(ax):
    return [ln.get_xydata() for ln in ax.get_lines()]


def _has_line(ax, x, y, rtol=0.0, atol=0.0):
    """Some line of `ax` has exactly the points (x, y) (NaNs in the same places)."""
    want = np.column_stack([np.asarray(x, float).ravel(), np.asarray(y, float).ravel()])
    for xy in _xy(ax):
        if xy.shape == want.shape and np.allclose(xy, want, rtol=rtol, atol=atol,
                                                  equal_nan=True):
            return
    raise AssertionError(f"no line with the {want.shape[0]} expected points among "
                         f"{len(ax.get_lines())} lines")


def _offsets(ax, x, y):
    """Offsets c of the lines of `ax` drawn as (x[k], y[k] + c) for a saved step k."""
    out = []
    for xy in _xy(ax):
        for k in range(x.shape[0]):
            if xy.shape[0] == x.shape[1] and np.array_equal(xy[:, 0], x[k]):
                c = xy[:, 1] - y[k]
                if np.allclose(c, c[0], rtol=0, atol=1e-12):
                    out.append((k, c[0]))
                    break
    return out


def _window(t, lo, hi):
    return (t >= lo - 1e-12) & (t <= hi + 1e-12)


def _check_map(ax, path, t_range=None):
    """The one y(alpha,t) map of `ax` is y of the file over consecutive saved steps (over
    exactly the steps in t_range when given), alpha vertical and t horizontal."""
    from matplotlib.collections import QuadMesh
    res = _load(path)
    t, y = np.asarray(res.series["t"]), np.asarray(res.series["y"])
    (qm,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
    xy = qm.get_coordinates()
    tm, am = xy[0, :, 0], xy[:, 0, 1]
    np.testing.assert_array_equal(am, res.alpha)
    k0 = int(np.searchsorted(t, tm[0]))
    steps = np.arange(k0, k0 + tm.size)
    if t_range is not None:
        steps = np.nonzero(_window(t, *t_range))[0]
    np.testing.assert_array_equal(tm, t[steps])
    np.testing.assert_array_equal(np.ma.getdata(qm.get_array()), y[steps].T)


def _cheb_value(y, a0):
    """y(a0) of every row by the degree m-1 polynomial through the Lobatto nodes."""
    a = chebyshev.nodes(y.shape[1])
    return np.array([np.polynomial.Chebyshev.fit(a, row, y.shape[1] - 1)(a0) for row in y])


def test_fig02_plots_the_last_shape_and_the_saved_wake(data, monkeypatch):
    fig, inputs, _ = _drawn("fig02", data, monkeypatch)
    res = _load(inputs["shape"][0])
    x, y = res.series["x"][-1], res.series["y"][-1]
    ax = fig.axes[0]
    _has_line(ax, x, y)
    wx, wy = np.asarray(res.wake["x"]), np.asarray(res.wake["y"])
    keep = wx < x[-1] + 4.0
    order = np.argsort(wx[keep])
    _has_line(ax, np.r_[x[-1], wx[keep][order]], np.r_[y[-1], wy[keep][order]])


def test_fig03_plots_theta_of_the_tack_and_the_spline_targets(data, monkeypatch):
    from solver.kinematics import Tack, spline_targets
    fig, _, _ = _drawn("fig03", data, monkeypatch)
    t = np.linspace(0.0, 20.0, 1201)
    that = np.linspace(-0.05, 1.05, 1101)
    for xi in (-0.2, 0.0, 0.2):
        k = Tack(10.0, 10.0, xi=xi, t_i=5.0)
        _has_line(fig.axes[0], t, np.degrees(k.theta(t)))
        _has_line(fig.axes[2], that, k.theta_hat(that))
        _has_line(fig.axes[2], *spline_targets(xi, 0.0)[:2])
    for sigma in (0.1, 0.3, 0.5):
        _has_line(fig.axes[1], t, np.degrees(Tack(10.0, 10.0, xi=0.2, sigma=sigma,
                                                  t_i=5.0).theta(t)))


def test_fig04_plots_y_defl_of_each_steady_run_against_T0(data, monkeypatch):
    fig, inputs, _ = _drawn("fig04", data, monkeypatch)
    for key in ("A0", "A1", "A2", "A5"):
        pts = sorted((_load(p).attrs["T0"], _summary(p)["y_defl"]) for p in inputs[key])
        _has_line(fig.axes[0], *np.array(pts).T)


def test_fig05_plots_each_pressure_jump_clipped_and_stacked(data, monkeypatch):
    fig, inputs, _ = _drawn("fig05", data, monkeypatch)
    for j, A in enumerate((5, 10, 20)):
        paths = sorted(inputs[f"R3_10_A{A}"], key=lambda p: _load(p).attrs["T0"])
        ax = fig.axes[6 + j]                     # (c): [p] at R3 = 10, one column per A
        for k, p in enumerate(paths):
            res = _load(p)
            _has_line(ax, res.alpha, np.clip(res.series["p"][-1], -6.5, None) - 7.0 * k)
        res = [_load(p) for p in paths]
        x = np.array([r.series["x"][-1] for r in res])
        y = np.array([r.series["y"][-1] for r in res])
        off = _offsets(fig.axes[j], x, y)        # (a): the shapes, stacked downward by T0
        assert [k for k, _ in off] == list(range(len(res)))
        assert np.all(np.diff([c for _, c in off]) < 0)


def test_fig06_plots_steady_lift_and_the_not_flipped_runs_of_the_table(data, monkeypatch):
    fig, inputs, tables = _drawn("fig06", data, monkeypatch)
    ax, axk = fig.axes[0], fig.axes[2]           # (a) and (c): R3 = 10
    df = pd.read_csv(tables["runs"])
    dnf = df[(df["flip"] == "not_flipped") & (df["R3"] == 10) & (df["t_reached"] >= 150)]
    assert len(dnf) > 0
    for A in (5, 10, 20):
        s = sorted((_load(p).attrs["T0"], _summary(p)["lift"], _summary(p)["lift_noLES"],
                    _summary(p)["kappa_bar"]) for p in inputs[f"R3_10_A{A}"])
        T0, L, L0, kap = np.array(s).T
        _has_line(ax, T0, L)
        _has_line(ax, T0, L0)
        _has_line(axk, kap, L)
        d = dnf[dnf["A"] == A]
        if len(d):                               # A = 20 always flips in runs_table
            _has_line(ax, d["T0"], d["lift"])
            _has_line(ax, d["T0"], d["lift_noLES"])


def test_fig07_maps_and_snapshots_are_the_runs(data, monkeypatch):
    fig, inputs, _ = _drawn("fig07", data, monkeypatch)
    for key in "abcde":
        path = inputs[key][0]
        _check_map(_labelled(fig, f"({key}1)"), path, (2.0, 100.0))
        res = _load(path)
        ax = _labelled(fig, f"({key})")
        off = _offsets(ax, res.series["x"], res.series["y"])
        assert len(off) > 1 and len(off) == len(ax.get_lines())
        assert np.all(np.diff([c for _, c in off]) < 0)       # later snapshots lower down


def test_fig07_marks_settled_flips_and_question_marks_the_rest(data, tmp_path, monkeypatch):
    """Runs to t = 200: settled unflipped (x), swinging unflipped (?), failed at t = 20 (?
    and the failure), settled flipped (check), swinging flipped (?)."""
    from figures import fig07_examples, style
    kw = dict(tf=200.0, nt=201)
    files = {"a": dict(flips=False, **kw), "b": dict(flips=False, swing=0.3, **kw),
             "d": dict(flips=True, **kw), "e": dict(flips=True, swing=0.3, **kw)}
    inputs = {"c": [str(data / "failed.h5")]}
    for key, opts in files.items():
        inputs[key] = [str(tmp_path / f"{key}.h5")]
        write_tack(inputs[key][0], **opts)
    figs = []
    monkeypatch.setattr(style, "save", lambda fig, out: (figs.append(fig), Path(out))[1])
    fig07_examples.make(inputs, {}, "unused.png")
    want = {"a": "\u2717", "b": "?", "c": "?", "d": "\u2713", "e": "?"}
    for key, mark in want.items():
        texts = [t.get_text() for t in _labelled(figs[0], f"({key}1)").texts]
        assert [t for t in texts if t in ("\u2713", "\u2717", "?")] == [mark], key
        assert any(t.startswith("failed at t=20") for t in texts) == (key == "c"), key
    # the flip class alone would have marked the swinging runs as settled ones
    assert _summary(inputs["b"][0])["flip"] == "not_flipped"
    assert _summary(inputs["e"][0])["flip"] == "flipped"


def test_fig08_ranking_is_y_dist_of_the_usable_runs_in_descending_order(data, monkeypatch):
    fig, inputs, tables = _drawn("fig08", data, monkeypatch)
    df = pd.read_csv(tables["runs"])
    yd = df.loc[(df["t_reached"] >= 150) & (df["y_dist"] > 0), "y_dist"].to_numpy()
    pts = np.vstack([ln.get_xydata() for ln in fig.axes[0].get_lines()
                     if ln.get_marker() == "."])
    pts = pts[np.argsort(pts[:, 0])]
    np.testing.assert_array_equal(pts[:, 0], np.arange(1, yd.size + 1))
    np.testing.assert_array_equal(pts[:, 1], np.sort(yd)[::-1])
    res = _load(inputs["A"][0])                  # group A: final shape and the mirror image
    x, y = res.series["x"], res.series["y"]
    _has_line(fig.axes[1], x[-1], y[-1])
    _has_line(fig.axes[1], x[0], -y[0])


def test_fig09_maps_and_final_shapes_are_the_runs(data, monkeypatch):
    fig, inputs, _ = _drawn("fig09", data, monkeypatch)
    ax = _labelled(fig, "(a)")
    i = fig.axes.index(ax)
    for j, (path, t_range) in enumerate(zip(inputs["a"], ((2, 70), (2, 70), (2, 250)))):
        _check_map(fig.axes[i + j], path, t_range)
        res = _load(path)
        x, y = res.series["x"], res.series["y"]
        _has_line(fig.axes[i + 3 + j], x[-1], y[-1])
        _has_line(fig.axes[i + 3 + j], x[0], -y[0])


def test_fig10_plots_the_final_shape_of_each_run(data, monkeypatch):
    fig, inputs, _ = _drawn("fig10", data, monkeypatch)
    for k, path in enumerate(inputs["a"]):
        res = _load(path)
        x, y = res.series["x"], res.series["y"]
        _has_line(fig.axes[k], x[-1], y[-1])
        assert len(_offsets(fig.axes[k], x, y)) == len(fig.axes[k].get_lines())


@pytest.mark.parametrize("name,a0,t_range", [("fig11", -0.5, (0, 350)), ("fig12", 0.0, (0, 250)),
                                             ("fig13", 0.0, (0, 200)), ("fig15", 0.0, (2, 70))])
def test_effect_figures_plot_y_at_alpha_of_each_run(name, a0, t_range, data, monkeypatch):
    fig, inputs, _ = _drawn(name, data, monkeypatch)
    ax = _labelled(fig, "(a1)")
    first = fig.axes.index(_labelled(fig, "(a)"))
    for j, path in enumerate(inputs["a"]):
        res = _load(path)
        t = np.asarray(res.series["t"])
        keep = _window(t, *t_range)
        _has_line(ax, t[keep], _cheb_value(np.asarray(res.series["y"]), a0)[keep],
                  rtol=1e-12, atol=1e-13)
        _check_map(fig.axes[first + j], path, t_range)


def test_fig14_maps_and_numbered_snapshots_are_the_runs(data, monkeypatch):
    fig, inputs, _ = _drawn("fig14", data, monkeypatch)
    first = fig.axes.index(_labelled(fig, "(a)"))
    for j, path in enumerate(inputs["a"]):
        _check_map(fig.axes[first + j], path, (2.0, 70.0))
    res = _load(inputs["a"][2])                  # snapshot sequence 3: R1 = 0.01, sigma = 0.4
    ax = next(ax for ax in fig.axes if any(t.get_text().startswith("3. ") for t in ax.texts))
    off = _offsets(ax, res.series["x"], res.series["y"])
    assert len(off) > 1 and len(off) == len(ax.get_lines())


def test_fig16_maps_and_snapshots_are_the_runs(data, monkeypatch):
    fig, inputs, _ = _drawn("fig16", data, monkeypatch)
    path = inputs["a"][0]
    _check_map(_labelled(fig, "(a1)"), path)
    res = _load(path)
    ax = _labelled(fig, "(a)")
    off = _offsets(ax, res.series["x"], res.series["y"])
    assert len(off) > 1 and len(off) == len(ax.get_lines())


def test_fig17_plots_the_spline_and_its_targets(data, monkeypatch):
    from solver.kinematics import Tack, spline_targets
    fig, _, _ = _drawn("fig17", data, monkeypatch)
    that = np.linspace(-0.03, 1.03, 2121)
    for xi in (-0.2, 0.0, 0.2):
        k = Tack(10.0, 1.0, xi=xi, t_i=0.0)
        _has_line(fig.axes[0], that, k.theta_hat_B(that))
        _has_line(fig.axes[0], that, k.theta_hat(that))
        _has_line(fig.axes[0], *spline_targets(xi, 0.0)[:2])
    for sigma in (0.1, 0.3, 0.5):
        _has_line(fig.axes[3], *spline_targets(0.2, sigma)[:2])


def test_fig18_plots_membrane_lift_and_the_arc_lift_at_its_kappa_bar(data, monkeypatch):
    from solver.diagnostics import arc_lift
    fig, inputs, _ = _drawn("fig18", data, monkeypatch)
    for A in (5, 10, 20):
        s = sorted((_load(p).attrs["T0"], _summary(p)["lift"], _summary(p)["kappa_bar"])
                   for p in inputs[f"R3_10_A{A}"])
        T0, L, kap = np.array(s).T
        _has_line(fig.axes[0], T0, L)
        _has_line(fig.axes[0], T0, [arc_lift(k, A) for k in kap])
