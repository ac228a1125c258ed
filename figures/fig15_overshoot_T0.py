"""Fig. 15: effect of the overshoot sigma at T0 = 1.

Rows (a) R1 = 0.1, (b) R1 = 10 (R3 = 100, A = 5 deg, tack_time 10, xi 0); columns
sigma = 0, 0.2, 0.4, 0.6 with gold, magenta, blue, green time axes. y(alpha,t) maps over
t in [2, 70] with [t1, t2, t3]; (a1), (b1): y_mid(t); (a2), (b2) beside them: the zoom.
"""
from . import _effect, style


def make(inputs, tables, output):
    return _effect.effect_figure(
        inputs, output, "ab", [rf"$\sigma$ = {s}" for s in ("0", "0.2", "0.4", "0.6")],
        style.SIGMA_COLORS, (2.0, 70.0), curve="mid", zoom=True, groups_per_row=1,
        row_keys=("R1", "R3", "T0", "A", "tack_time", "xi"), figsize=(11, 7.5),
        zoom_beside=True)
