"""Fig. 11: effect of the final angle of attack A.

Rows (a)-(d): {R1, R3, T0, tack_time, xi} of the caption; columns A = 5, 10, 20 deg with
orange, purple, green time axes. y(alpha,t) over t in [0, 350], [t1, t2, t3] under each
map; bottom (a1)-(d1): y_1/4(t) = y(-1/2, t) in the same colours, dashed zero line.
"""
from . import _effect, style


def make(inputs, tables, output):
    return _effect.effect_figure(
        inputs, output, "abcd", ["$A$ = 5°", "$A$ = 10°", "$A$ = 20°"], style.COLUMN_COLORS3,
        (0.0, 350.0), curve="quarter", zoom=False, groups_per_row=1,
        row_keys=("R1", "R3", "T0", "tack_time", "xi"), figsize=(9, 12))
