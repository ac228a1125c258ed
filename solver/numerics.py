"""Numerical settings of a run: resolution, tolerances, shedding model.

The defaults are those chosen by the convergence study (docs/convergence.md).
"""
import math
from dataclasses import asdict, dataclass

from .ranges import NUMERICS

SHEDDING = ("point", "segment")


@dataclass
class Numerics:
    """Resolution and solver settings (chosen by the convergence study, docs/convergence.md)."""
    m: int = 49                 # Chebyshev-Lobatto nodes
    dt: float = 0.01            # fixed step; first step of an adaptive run
    delta: float = 0.2          # blob radius of the free sheet (far from the TE)
    taper: float = 2.0          # blob radius tapers to delta0 within ~taper of the TE (0: none)
    delta0_ratio: float = 0.5   # point shedding: blob radius floor of a shed element, in units of its step
    delta0: float = 0.001       # segment shedding: blob radius floor of a shed element (half-chords)
    save_dt: float = 0.1        # saving interval
    newton_tol: float = 1e-10   # relative step tolerance of the Newton solve
    newton_maxit: int = 12
    place: float = 0.0          # new element at z_TE + place*dt*shat_TE
    wake_dmin: float = 1.0      # no coarsening within this distance of the TE
    wake_eps: float = 0.05      # merge neighbours closer than wake_eps * distance to TE
    max_halvings: int = 3
    shedding: str = "segment"   # newest vorticity: "segment" behind the TE or "point" (blob at the TE)
    fixed_step: bool = False    # True: every step is dt; False: error-controlled steps
    rtol: float = 3e-4          # local error tolerance of adaptive steps, relative ...
    atol: float = 3e-5          # ... and absolute (half-chords)
    dt_max: float = 0.1         # largest adaptive step
    dt_min: float = 1e-6        # an adaptive step that must go below this ends the run
    wrinkling: bool = False     # True: no compressive tension, T = max(T0 + R3 (ds/dalpha - 1), 0)
    R2: float = 0.0             # bending rigidity that regularises a slack membrane (0: none, the paper's membrane)
    bend_latch: bool = False    # True: R2 acts from the first step with a compressed membrane on (before it, and in steady solves, none)
    absorb: float = 0.0         # free-sheet element closer to the membrane than absorb x panel length joins the bound sheet (0: never)

    def validate(self):
        for name, rng in NUMERICS.items():
            rng.check(name, getattr(self, name))
        if self.shedding not in SHEDDING:
            raise ValueError(f"shedding must be one of {', '.join(SHEDDING)}, got {self.shedding!r}")
        if self.dt_min > self.dt_max:
            raise ValueError(f"dt_min ({self.dt_min}) must be <= dt_max ({self.dt_max})")
        if not self.fixed_step:
            return self
        if self.save_dt < self.dt * (1 - 1e-12):
            raise ValueError(f"save_dt ({self.save_dt}) must be >= dt ({self.dt})")
        n = self.save_dt / self.dt
        if not math.isfinite(n) or abs(n - round(n)) > 1e-9 * n:   # a tiny dt overflows n
            raise ValueError(f"save_dt ({self.save_dt}) must be a multiple of dt ({self.dt})")
        return self


def numerics_attrs(num):
    """The settings as a flat dict (HDF5 attributes, checkpoint metadata)."""
    return dict(asdict(num))
