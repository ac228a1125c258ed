"""Run specifications -> result paths, for the Snakemake workflow.

A run is named by its parameters only: the path of a result file is a pure function
of the run's physical parameters and of the preset's numerics (resolution and times),
so a run listed by several sets or figures is computed once. Numbers are written with
`fmt` (shortest exact form: 0.01, 10, -0.2), which round-trips through `float`.

Layout, below ``<results_dir>/runs/<numerics tag>/``::

    steady/R1=0.1_R3=10_T0=0.01_A=5.h5
    tack/R1=1_R3=10_T0=0.01_A=5_tack=10_xi=0_sigma=0_chord=2.h5
"""
import itertools

from solver.ranges import TACK_KEYS
from solver.numerics import fmt
from solver.runname import numerics_tag  # noqa: F401 (the run folder's name)

#: Regular expression of one number as written by `fmt` (used as wildcard constraint).
NUMBER = r"-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?"

STEADY_KEYS = ("R3", "T0", "A")
TACK_DEFAULTS = {"sigma": 0.0, "chord": 2.0}


class SpecError(ValueError):
    """A run spec (config or figure spec) that is missing keys or has unknown ones."""


def steady_spec(spec, R1):
    """Normalised steady spec: dict with R1, R3, T0, A as floats."""
    extra = set(spec) - set(STEADY_KEYS) - {"kind", "R1"}
    missing = set(STEADY_KEYS) - set(spec)
    if extra or missing:
        raise SpecError(f"steady run spec {spec}: "
                        + (f"unknown keys {sorted(extra)} " if extra else "")
                        + (f"missing keys {sorted(missing)}" if missing else ""))
    out = {"R1": float(spec.get("R1", R1))}
    out.update({k: float(spec[k]) for k in STEADY_KEYS})
    return out


def tack_spec(spec):
    """Normalised tack spec: dict with every key of TACK_KEYS as floats."""
    extra = set(spec) - set(TACK_KEYS) - {"kind"}
    missing = set(TACK_KEYS) - set(TACK_DEFAULTS) - set(spec)
    if extra or missing:
        raise SpecError(f"tack run spec {spec}: "
                        + (f"unknown keys {sorted(extra)} " if extra else "")
                        + (f"missing keys {sorted(missing)}" if missing else ""))
    full = dict(TACK_DEFAULTS)
    full.update({k: v for k, v in spec.items() if k != "kind"})
    return {k: float(full[k]) for k in TACK_KEYS}


def expand_grid(grid, keys, defaults=None):
    """Cartesian product of a grid {key: [values]} in the order of `keys` (first key slowest)."""
    defaults = defaults or {}
    lists = []
    for k in keys:
        if k in grid:
            values = grid[k]
        elif k in defaults:
            values = [defaults[k]]
        else:
            raise SpecError(f"grid {grid}: missing key {k!r}")
        lists.append([float(v) for v in values])
    return [dict(zip(keys, combo)) for combo in itertools.product(*lists)]


def steady_grid(grid, R1):
    return [dict(R1=float(R1), **s) for s in expand_grid(grid, STEADY_KEYS)]


def tack_grid(grid):
    return expand_grid(grid, TACK_KEYS, TACK_DEFAULTS)


def unique(specs):
    """Specs without repeats, first occurrence first."""
    seen, out = set(), []
    for s in specs:
        key = tuple(sorted(s.items()))
        if key not in seen:
            seen.add(key)
            out.append(s)
    return out


def steady_name(spec):
    return f"R1={fmt(spec['R1'])}_R3={fmt(spec['R3'])}_T0={fmt(spec['T0'])}_A={fmt(spec['A'])}.h5"


def tack_name(spec):
    return (f"R1={fmt(spec['R1'])}_R3={fmt(spec['R3'])}_T0={fmt(spec['T0'])}_A={fmt(spec['A'])}"
            f"_tack={fmt(spec['tack_time'])}_xi={fmt(spec['xi'])}"
            f"_sigma={fmt(spec['sigma'])}_chord={fmt(spec['chord'])}.h5")


#: Snakemake output patterns (wildcards named after the parameters).
STEADY_PATTERN = "R1={R1}_R3={R3}_T0={T0}_A={A}.h5"
TACK_PATTERN = ("R1={R1}_R3={R3}_T0={T0}_A={A}_tack={tack_time}_xi={xi}"
                "_sigma={sigma}_chord={chord}.h5")


def steady_path(folder, spec):
    """Result path of a steady run in a run folder."""
    return f"{folder}/{steady_name(spec)}"


def tack_path(folder, spec):
    """Result path of a tack run in a run folder."""
    return f"{folder}/{tack_name(spec)}"


def steady_bump(A, bump):
    """The initial bump of a steady run: the config's only at A = 0, where the flat state
    is steady too and the bump picks the cambered one; none elsewhere."""
    return float(bump) if float(A) == 0.0 and bump > 0 else 0.0


def initial_of(tack, R1_steady):
    """Steady spec whose shape a tack run starts from (R1 does not affect steady shapes)."""
    return {"R1": float(R1_steady), "R3": tack["R3"], "T0": tack["T0"], "A": tack["A"]}



def bundles(runs, size, R1_steady):
    """Tack runs grouped by initial shape, each group cut into as few parts of at most `size`
    runs as it takes, sizes differing by at most one: {name: [runs]}, in the order of `runs`.
    A name gives the shape, the part and its number of runs: R3=10_T0=0.1_A=5_part1of5_6runs."""
    groups = {}
    for s in runs:
        shape = initial_of(s, R1_steady)
        key = "_".join(f"{k}={fmt(shape[k])}" for k in STEADY_KEYS)
        groups.setdefault(key, []).append(s)
    out = {}
    for key, group in groups.items():
        out.update(parts(group, size, key))
    return out


def parts(runs, size, key):
    """`runs` cut into as few parts of at most `size` runs as it takes, sizes differing by at
    most one: {f"{key}_part<j>of<n>_<count>runs": [runs]}, in order."""
    n_parts = -(-len(runs) // size)
    small, extra = divmod(len(runs), n_parts)
    out, start = {}, 0
    for j in range(n_parts):
        n = small + (j < extra)
        out[f"{key}_part{j + 1}of{n_parts}_{n}runs"] = runs[start:start + n]
        start += n
    return out
