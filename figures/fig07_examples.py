"""Fig. 7: five example tacks.

Top row (a)-(e): membrane snapshots arrayed vertically, downward with time, gray to black,
over t in [2, 100]. Bottom row (a1)-(e1): y(alpha,t) colour maps over the same interval,
tack interval marked by black hash marks, and the mark of `_common.settled_flip`: check
(flipped and settled), x (not flipped and settled), ? (still oscillating at the end,
indeterminate, or ended before t = 150); a failed run also says where it failed.
Panels: a..e, one tack run each (config/figures.yaml).
"""
import matplotlib.pyplot as plt

from . import _common, _draw, style

T_RANGE = (2.0, 100.0)
PANELS = "abcde"


def make(inputs, tables, output):
    runs = _common.load_panels(inputs)
    sel = [_common.panel_runs(runs, k, 1)[0] for k in PANELS]
    fig = plt.figure(figsize=(10, 5.6))
    gs = fig.add_gridspec(2, 5, height_ratios=[2.0, 1], hspace=0.3, wspace=0.25)
    vlim = _draw.y_window_limits(sel, T_RANGE)
    qm = None
    map_axes = []
    for j, (key, run) in enumerate(zip(PANELS, sel)):
        ax = fig.add_subplot(gs[0, j])
        _draw.snapshot_stack(ax, run, *T_RANGE, n=14)
        style.panel_label(ax, f"({key})", x=0.08, y=1.04)
        if run is not None and run.ok:
            ax.set_title(run.label(("R1", "R3", "T0")) + "\n" + run.label(("A", "xi")),
                         fontsize=6, pad=14)
        axm = fig.add_subplot(gs[1, j])
        # the paper's "?" is a membrane that keeps oscillating, so the mark is the
        # settled flip class, not the flip class alone as in the other maps
        q = _draw.ymap(axm, run, T_RANGE, vlim, mark=False, ylabel=(j == 0))
        if q is not None:
            style.flip_mark(axm, run.settled_flip)
        qm = qm or q
        style.panel_label(axm, f"({key}1)")
        map_axes.append(axm)
    _draw.add_colorbar(fig, qm, map_axes)
    return style.save(fig, output)
