"""Layout shared by the 'effect of a parameter' figures (figs. 11, 12, 13, 15).

Top: one group of y(alpha,t) colour maps per panel (one map per value of the varied
parameter, time axes coloured per column, [t1, t2, t3] under each map). Below: one axes
per panel with y_1/4(t) = y(-1/2, t) or y_mid(t) = y(0, t) of the group's runs in the same
colours and a dashed zero line; optionally a zoom on the late-time oscillations.
"""
import matplotlib.pyplot as plt
import numpy as np

from . import _common, _draw, style

CURVES = {"quarter": (-0.5, r"$y_{1/4}(t)$"), "mid": (0.0, r"$y_{\mathrm{mid}}(t)$")}


def _zoom_window(runs):
    ok = [r for r in runs if r is not None and r.ok]
    if not ok:
        return None
    t_off = max(r.tack_window()[1] for r in ok)
    t_end = max(r.t_end for r in ok)
    if t_end <= t_off:
        t_off = min(r.t[0] for r in ok)
    return t_off, t_end


def effect_figure(inputs, output, panels, col_labels, col_colors, t_range, curve="mid",
                  zoom=True, groups_per_row=1, row_keys=None, figsize=None,
                  zoom_beside=False):
    runs = _common.load_panels(inputs)
    ncol = len(col_labels)
    rows = [_common.panel_runs(runs, k, ncol) for k in panels]
    n = len(panels)
    nrow_maps = int(np.ceil(n / groups_per_row))
    n_cells = groups_per_row * ncol + (groups_per_row - 1)
    width_ratios = []
    for g in range(groups_per_row):
        width_ratios += [1.0] * ncol + ([0.25] if g < groups_per_row - 1 else [])
    figsize = figsize or (2.6 * groups_per_row * ncol + 1, 2.0 * nrow_maps + 4.2)
    fig = plt.figure(figsize=figsize)
    n_curve_rows = 1 if (not zoom or zoom_beside) else 2
    outer = fig.add_gridspec(2, 1, height_ratios=[2.0 * nrow_maps, 2.2 * n_curve_rows],
                             hspace=0.28, right=0.9, top=0.95, bottom=0.06)
    top = outer[0].subgridspec(nrow_maps, n_cells, width_ratios=width_ratios, hspace=0.85,
                               wspace=0.12)
    vlim = _draw.y_window_limits([r for row in rows for r in row], t_range)
    qm, map_axes = None, []
    for i, (key, row) in enumerate(zip(panels, rows)):
        gr, gc = divmod(i, groups_per_row)
        c0 = gc * (ncol + 1)
        cells = [top[gr, c0 + j] for j in range(ncol)]
        axes, q = _draw.maps_row(fig, cells, row, [t_range] * ncol, vlim, colors=col_colors,
                                 fliptimes=True, label=f"({key})")
        qm = qm or q
        map_axes += axes
        if gr == 0:
            for ax, lab, c in zip(axes, col_labels, col_colors):
                ax.set_title(lab, color=c, pad=12)
        first = next((r for r in row if r is not None and r.ok), None)
        if row_keys:
            _draw.row_title(axes[0], first, row_keys)
    _draw.add_colorbar(fig, qm, map_axes)
    a0, ylab = CURVES[curve]
    per_row = 2 * n if (zoom and zoom_beside) else n
    bottom = outer[1].subgridspec(n_curve_rows, per_row, hspace=0.55, wspace=0.35)
    for i, (key, row) in enumerate(zip(panels, rows)):
        vals = [r.y_at(a0) if (r is not None and r.ok) else None for r in row]
        cell = bottom[0, 2 * i] if zoom_beside else bottom[0, i]
        ax = fig.add_subplot(cell)
        _draw.time_series(ax, row, vals, col_colors, t_range, ylabel=ylab if i == 0 else None)
        style.panel_label(ax, f"({key}1)")
        if not zoom:
            continue
        cell = bottom[0, 2 * i + 1] if zoom_beside else bottom[1, i]
        axz = fig.add_subplot(cell)
        win = _zoom_window(row)
        style.panel_label(axz, f"({key}2)")
        if win is None:
            style.placeholder(axz, "no data")
            continue
        late = (win[0] + 0.5 * (win[1] - win[0]), win[1])
        _draw.time_series(axz, row, vals, col_colors, win)
        lim = _draw.zoom_limits(row, vals, late)
        if lim is not None:
            c = 0.5 * (lim[0] + lim[1])
            h = max(lim[1] - lim[0], 1e-3 * max(abs(c), 1e-2))
            axz.set_ylim(c - 1.5 * h, c + 1.5 * h)
    return style.save(fig, output)
