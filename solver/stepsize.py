"""Step-size control of adaptive runs: a PI controller on the local error estimate.

The estimate of `Simulation._local_error` is O(h^3) (BDF2 is second order), scaled so that
1 means "at tolerance". After an accepted step with estimate e_n the next step is

    h_{n+1} = h_n * clip(SAFETY * e_n^(-0.7/3) * e_{n-1}^(0.4/3), SHRINK_MIN, GROW_MAX)

(the PI controller of Gustafsson; Hairer & Wanner, Solving ODEs II, sec. IV.8); a rejected
step retries with h * max(SHRINK_MIN, SAFETY * e^(-1/3)). GROW_MAX < 1 + sqrt(2) keeps
variable-step BDF2 zero-stable. A proposed growth below HOLD is not taken, so that calm
stretches run at a constant step and the quasi-Newton Jacobian stays valid.
"""
import math

SAFETY = 0.9
GROW_MAX = 2.0
SHRINK_MIN = 0.2
HOLD = 1.2
_K = 3.0
_EPS = 1e-10


class StepController:
    """Proposes the next step; its state is part of a checkpoint (`get_state`)."""

    def __init__(self, h0, dt_min, dt_max):
        self.dt_min, self.dt_max = float(dt_min), float(dt_max)
        self.h = min(max(float(h0), self.dt_min), self.dt_max)
        self.err_prev = 1.0

    def accepted(self, h, err):
        """Update after an accepted step of size h with scaled error err (<= 1)."""
        err = max(err, _EPS)
        fac = SAFETY * err ** (-0.7 / _K) * self.err_prev ** (0.4 / _K)
        fac = min(GROW_MAX, max(SHRINK_MIN, fac))
        if 1.0 <= fac < HOLD:
            fac = 1.0
        self.err_prev = err
        self.h = min(self.dt_max, max(self.dt_min, h * fac))

    def rejected(self, h, err):
        """Update after a rejected step (err > 1, or NaN); returns the step to retry with."""
        fac = SAFETY * err ** (-1.0 / _K) if math.isfinite(err) else SHRINK_MIN
        self.h = max(h * max(SHRINK_MIN, min(fac, 0.9)), self.dt_min * 0.999)
        return self.h

    def get_state(self):
        return dict(h=self.h, err_prev=self.err_prev)

    def set_state(self, d):
        self.h, self.err_prev = float(d["h"]), float(d["err_prev"])
