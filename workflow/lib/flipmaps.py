"""Flip-boundary maps of the config (`flipmap:` list) -> boundary points and trial runs.

A map varies one tack parameter (`vary`) over `range`; the other parameters are lists
whose Cartesian product gives its boundary points. A point is named like a tack run
without the varied key, e.g. ``R1=0.1_R3=10_T0=0.01_tack=10_xi=0_sigma=0_chord=2`` for a
map in A. Each trial is an ordinary tack run (runspec.tack_name) in the run folder of the
map's t_f; its steady shape is the preset's (runspec.initial_of).
"""
from . import runspec as rs

NAME_KEYS = {"tack_time": "tack"}


def point_name(point, vary):
    return "_".join(f"{NAME_KEYS.get(k, k)}={rs.fmt(point[k])}" for k in rs.TACK_KEYS if k != vary)


def points(fmap):
    """{point name: parameters (every tack key but the varied one, floats)} of a map."""
    vary = fmap["vary"]
    grid = {k: v for k, v in fmap.items() if k in rs.TACK_KEYS and k != vary}
    keys = tuple(k for k in rs.TACK_KEYS if k != vary)
    defaults = {k: v for k, v in rs.TACK_DEFAULTS.items() if k != vary}
    out = {}
    for p in rs.expand_grid(grid, keys, defaults):
        out[point_name(p, vary)] = p
    return out


def trial(point, vary, value):
    """Tack spec of the trial at `value` of the varied parameter."""
    spec = dict(point)
    spec[vary] = float(value)
    return rs.tack_spec(spec)


def tack_settings(config, fmap):
    """The `tack:` section seen by a map's trials: the preset's t_i and the map's t_f."""
    return {"t_i": config["tack"]["t_i"], "t_f": fmap["t_f"]}


def static_steady(fmap, point, scan, R1_steady):
    """Steady specs (runspec.initial_of) a point needs whatever the trials find: those of
    the coarse scan when the varied parameter changes the steady shape (A, T0), else the
    point's one shape."""
    vary = fmap["vary"]
    values = scan if vary in rs.STEADY_KEYS else [fmap["range"][0]]
    return rs.unique([rs.initial_of(trial(point, vary, v), R1_steady) for v in values])


def trials(point, vary, numerics, steady, steady_dir, tack_dir, t_i, t_f, log=print):
    """`solver.flipmap.Trials` of a point whose results go to the usual paths: steady shapes
    in steady_dir (R1 = steady['R1']), trials in tack_dir. numerics: a config `numerics:` section."""
    from solver.flipmap import Trials
    from solver.numerics import from_config

    def steady_run(A, R3, T0):
        """Path and parameters of the steady run a trial starts from (as steady_args)."""
        spec = dict(R1=steady["R1"], R3=R3, T0=T0, A=A)
        params = dict(spec, bump=rs.steady_bump(A, steady["bump"]))
        if steady["tf"] is not None:
            params["tf"] = steady["tf"]
        return rs.steady_path(steady_dir, spec), params

    return Trials(point, vary, from_config(numerics), steady_run,
                  lambda spec: rs.tack_path(tack_dir, spec), t_i=t_i, t_f=t_f, log=log)
