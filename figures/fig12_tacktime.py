"""Fig. 12: effect of the tack time.

Rows (a)-(f): {R1, R3, T0, A, xi} of the caption; columns tack_time = 10 (orange) and 80
(purple). y(alpha,t) maps with [t1, t2, t3]; (a1)-(f1): y_mid(t) = y(0, t); (a2)-(f2): the
same zoomed on the late-time window [end of the longest tack, t_f], y-range from the
second half of that window.
"""
from . import _effect, style


def make(inputs, tables, output):
    return _effect.effect_figure(
        inputs, output, "abcdef", [r"$\Delta t$ = 10", r"$\Delta t$ = 80"],
        style.COLUMN_COLORS2, (0.0, 250.0), curve="mid", zoom=True, groups_per_row=3,
        row_keys=("R1", "R3", "T0", "A", "xi"), figsize=(14, 10))
