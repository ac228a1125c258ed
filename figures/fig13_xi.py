"""Fig. 13: effect of the offset xi.

Rows (a)-(f): {R1, R3, T0, A, tack_time} of the caption; columns xi = 0.2 (orange),
0 (purple), -0.2 (green). Same quantities as fig. 12: y(alpha,t) maps with [t1, t2, t3],
y_mid(t) in (a1)-(f1) and its late-time zoom in (a2)-(f2).
"""
from . import _effect, style


def make(inputs, tables, output):
    return _effect.effect_figure(
        inputs, output, "abcdef", [r"$\xi$ = 0.2", r"$\xi$ = 0", r"$\xi$ = -0.2"],
        style.COLUMN_COLORS3, (0.0, 200.0), curve="mid", zoom=True, groups_per_row=2,
        row_keys=("R1", "R3", "T0", "A", "tack_time"), figsize=(14, 12))
