"""Accepted ranges and defaults of the run parameters, in one place.

The command line (`solver.cli`) builds its argument checks from the tables,
`Numerics.validate` and the kinematics (`solver.kinematics.Ramp`, `Tack`) check their
fields against them, and the config schema (workflow/schemas/config.schema.yaml) states
the same bounds: tests/test_ranges.py fails when the schema and the tables disagree, so a
config that validates never gives runs that exit with bad input. `DEFAULTS` holds the
defaults of the run parameters that are not numerics (those are `solver.numerics.Numerics`).

The numerics settings carry their ranges themselves (`solver.numerics.Numerics`).
"""
import functools
import math
import numbers
from dataclasses import dataclass


@dataclass(frozen=True)
class Range:
    """lo <= v <= hi (lo < v, v < hi when open); None is no bound. Finite values only."""
    lo: float = None
    hi: float = None
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False

    def problem(self, value):
        """Why `value` is out of range (the end of 'NAME must be ...'), or None if it is in."""
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            return f"a number, got {value!r}"
        v = float(value)
        if not math.isfinite(v):
            return f"finite, got {value!r}"
        if self.integer and v != int(v):
            return f"an integer, got {value!r}"
        if self.lo is not None and (v < self.lo or (self.lo_open and v == self.lo)):
            return f"{'>' if self.lo_open else '>='} {self.lo:g}, got {v:g}"
        if self.hi is not None and (v > self.hi or (self.hi_open and v == self.hi)):
            return f"{'<' if self.hi_open else '<='} {self.hi:g}, got {v:g}"
        return None

    def contains(self, value):
        return self.problem(value) is None

    def check(self, name, value):
        """Raise ValueError('NAME must be ...') when `value` is out of range."""
        why = self.problem(value)
        if why is not None:
            raise ValueError(f"{name} must be {why}")
        return value

    def text(self, name):
        """The range as written in help texts: 'R3 >= 0', '0.1 <= chord <= 2'."""
        lo = None if self.lo is None else f"{self.lo:g} {'<' if self.lo_open else '<='} "
        hi = None if self.hi is None else f" {'<' if self.hi_open else '<='} {self.hi:g}"
        if lo is not None and hi is not None and self.lo == -self.hi and self.lo_open == self.hi_open:
            return f"|{name}|{hi}"
        if lo is None:
            return f"{name}{hi or ''}"
        if hi is None:
            return f"{name} {'>' if self.lo_open else '>='} {self.lo:g}"
        return f"{lo}{name}{hi}"

    def schema(self):
        """The same range as JSON-schema keywords (as written in the config schema)."""
        out = {"type": "integer" if self.integer else "number"}
        if self.lo is not None:
            out["exclusiveMinimum" if self.lo_open else "minimum"] = self.lo
        if self.hi is not None:
            out["exclusiveMaximum" if self.hi_open else "maximum"] = self.hi
        return out


POSITIVE = Range(0, lo_open=True)
NONNEGATIVE = Range(0)

#: Longest run time t_f: 200 times the paper's 500.
T_MAX = 1e5
#: Shortest final chord C of a slack sail (the membrane's length is 2).
CHORD_MIN = 0.1
#: Most time steps of a run (t_f / dt, or t_f / dt_max for adaptive steps), and most
#: adaptive steps between two saved frames (save_dt / dt_min).
MAX_STEPS = 10 ** 7
#: Most saved frames of a run (t_f / save_dt), and most memory they may take.
MAX_FRAMES = 10 ** 6
MAX_FRAME_MEMORY = 2 * 2 ** 30

#: Physical parameters and run times (CLI flags; config grids may ask for less).
PARAMETERS = {
    "R1": POSITIVE,
    "R3": NONNEGATIVE,
    "T0": NONNEGATIVE,
    "A": Range(0, 90, hi_open=True),                     # degrees; Theta -> -A
    "bump": Range(-1, 1),
    "tack_time": POSITIVE,
    "xi": Range(-0.43, 0.43, lo_open=True, hi_open=True),
    "sigma": NONNEGATIVE,
    # 2: no slack; the paper goes down to 1.5, and below ~1e-30 the ends coincide in
    # floating point
    "chord": Range(CHORD_MIN, 2),
    "t_i": NONNEGATIVE,
    "t_f": Range(0, T_MAX, lo_open=True),
    "eta": POSITIVE,                                     # time scale of the steady ramp
    "checkpoint_every": POSITIVE,
    "wake_save_dt": NONNEGATIVE,
}


@dataclass(frozen=True)
class RunDefaults:
    """Defaults of the run parameters (the numerics' are `solver.numerics.Numerics`)."""
    t_i: float = 5.0               # start of the tack (sec. 4)
    eta: float = 5.0               # ramp time scale of eq. (13), eq:transientVartheta
    steady_R1: float = 0.1         # membrane mass during the steady ramp
    steady_t_f: float = 40.0       # end of the steady ramp
    tack_t_f: float = 500.0        # end of a tack run
    checkpoint_every: float = 120.0    # wall-clock seconds between checkpoints
    wake_save_dt: float = 1.0      # interval of the free-sheet snapshots (/wake_snapshots)


DEFAULTS = RunDefaults()


def frame_bytes(m):
    """Memory one saved frame takes while a run holds it, overestimated: the frame's dict
    and 13 numbers, its four m-vectors (x, y, p, gamma), their stacked copy and the file
    image written at the end."""
    return 2000 + 3 * 4 * 8 * m


def run_size_problem(t_span, save_dt, m, h, h_min=None):
    """Why a run over `t_span` saving every `save_dt` with m nodes and steps of at least
    `h` (dt, or dt_max for adaptive steps) is too large to run, or None. Adaptive runs
    also give `h_min` (dt_min): the run loop lays out the trailing edge of up to
    save_dt / dt_min steps at once.

    The limits (MAX_STEPS, MAX_FRAMES, MAX_FRAME_MEMORY) are far above the paper's runs
    (5e3 steps and frames, save_dt / dt_min = 1e5) and keep a run's memory bounded before
    it starts. The message names the config keys (t_f, save_dt, dt, dt_max, dt_min)."""
    steps = t_span / h
    if steps > MAX_STEPS:
        name = "dt_max" if h_min is not None else "dt"
        return f"t_f / {name} = {steps:.3g} time steps, more than the limit {MAX_STEPS:.0e}"
    if h_min is not None and min(save_dt, t_span) / h_min > MAX_STEPS:
        return (f"save_dt / dt_min = {min(save_dt, t_span) / h_min:.3g} steps between saved "
                f"frames, more than the limit {MAX_STEPS:.0e}")
    frames = t_span / save_dt
    if frames > MAX_FRAMES:
        return (f"t_f / save_dt = {frames:.3g} saved frames, more than the limit "
                f"{MAX_FRAMES:.0e}")
    need = frames * frame_bytes(m)
    if need > MAX_FRAME_MEMORY:
        return (f"t_f / save_dt = {frames:.3g} saved frames of m = {m} nodes need about "
                f"{need / 2**30:.3g} GiB, more than the limit "
                f"{MAX_FRAME_MEMORY / 2**30:g} GiB")
    return None


#: The parameters of one tack run, in this order: its result path, runs.csv's columns, the
#: flip maps and the figures' labels (the sweep varies the first six, tables.groups.SWEEP_KEYS).
TACK_KEYS = ("R1", "R3", "T0", "A", "tack_time", "xi", "sigma", "chord")


class InputError(ValueError):
    """Bad input of a run (`solver.api.prepare`). The message names parameters as {key}
    (keys of PARAMETERS, NUMERICS, RunDefaults' times, and 'initial'); `text` writes them
    with the caller's names (the CLI's flags), str() with the keys themselves."""

    def text(self, name=lambda key: key):
        s = self.args[0] if self.args else ""
        for key in _named_keys():
            s = s.replace("{" + key + "}", name(key))
        return s

    def __str__(self):
        return self.text()


def _numerics_keys(ranged=True):
    """The numerics settings' names (ranged: those with a range only)."""
    from .numerics import NUMERICS, SETTINGS    # numerics builds on this module's ranges
    return tuple(NUMERICS) if ranged else tuple(s.name for s in SETTINGS)


@functools.lru_cache(maxsize=1)
def _named_keys():
    """Keys an InputError message may name as {key}, longest first."""
    return tuple(sorted({*PARAMETERS, *_numerics_keys(False), "t_f", "t_i", "initial"}, key=len,
                        reverse=True))


def named(message):
    """A message that names NUMERICS keys and t_f plainly (as `run_size_problem` and
    Numerics.validate do), with those names as {key} for `InputError.text`."""
    import re

    keys = "|".join(sorted([*_numerics_keys(), "t_f"], key=len, reverse=True))
    return re.sub(rf"\b({keys})\b", lambda k: "{" + k.group(1) + "}", message)
