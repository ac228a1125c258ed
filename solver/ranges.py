"""Accepted ranges of the run parameters, in one table.

The command line (`solver.cli`) builds its argument checks from it, `Numerics.validate`
checks its fields against it, and the config schema (workflow/schemas/config.schema.yaml)
states the same bounds: tests/test_ranges.py fails when the schema and this table
disagree, so a config that validates never gives runs that exit with bad input.

A new numerics setting is one line in `NUMERICS` (and its field in `Numerics`).
"""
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

#: Fields of `solver.numerics.Numerics` (config key `numerics`, CLI flags --m, --dt, ...).
NUMERICS = {
    # tested from 13 to 129 nodes (tests, docs/convergence.md); at 513 the Newton solve of
    # the first steps of a steady ramp no longer converges, and a step costs O(m^3)
    "m": Range(9, 257, integer=True),
    "dt": Range(0, 1, lo_open=True),
    "delta": Range(0, 5, lo_open=True),
    "delta0": Range(0, 0.1),
    "save_dt": POSITIVE,
    "newton_tol": POSITIVE,
    "wake_eps": POSITIVE,
    "rtol": Range(0, 1, lo_open=True),
    "atol": Range(0, 1, lo_open=True),
    "dt_max": Range(0, 1, lo_open=True),
    "dt_min": Range(0, 1, lo_open=True),
    "absorb": Range(0, 2),
}

#: Physical parameters and run times (CLI flags; config grids may ask for less).
PARAMETERS = {
    "R1": POSITIVE,
    "R3": NONNEGATIVE,
    "T0": NONNEGATIVE,
    "A": Range(-90, 90, lo_open=True, hi_open=True),     # degrees
    "bump": Range(-1, 1),
    "tack_time": POSITIVE,
    "xi": Range(-0.43, 0.43, lo_open=True, hi_open=True),
    "sigma": NONNEGATIVE,
    "chord": Range(0, 2, lo_open=True),                  # 2: no slack
    "t_i": NONNEGATIVE,
    "t_f": POSITIVE,
    "checkpoint_every": POSITIVE,
    "wake_save_dt": NONNEGATIVE,
}

#: The parameters of one tack run, in this order: its result path, runs.csv's columns, the
#: flip maps and the figures' labels (the sweep varies the first six, tables.groups.SWEEP_KEYS).
TACK_KEYS = ("R1", "R3", "T0", "A", "tack_time", "xi", "sigma", "chord")
