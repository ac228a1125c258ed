"""Drawing blocks shared by the figures: y(alpha,t) colour maps, snapshot stacks, shapes."""
import numpy as np
from matplotlib import transforms

from . import style

MAX_COLUMNS = 1500  # time columns drawn in a colour map (more are decimated evenly)


def run_problem(run):
    """Why a run cannot be drawn, or '' when it can."""
    if run is None:
        return "run not built\n(quick preset)"
    if run.result is None:
        return "missing:\n" + run.path.split("/")[-1]
    if not run.ok:
        return "no saved steps"
    return ""


def status_note(ax, run):
    """Mark a run that failed (physics) before its t_f, with the time it reached."""
    if run is not None and run.failed:
        ax.text(0.02, 0.04, f"failed at t={run.t_end:.4g}", transform=ax.transAxes,
                fontsize=5.5, color="#b2182b", va="bottom", ha="left",
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))


def hash_marks(ax, t0, t1, color="k"):
    """Black vertical hash marks at the tack start and end, at the top and bottom edges."""
    tr = transforms.blended_transform_factory(ax.transData, ax.transAxes)
    for tt in (t0, t1):
        for y0, y1 in ((0.0, 0.12), (0.88, 1.0)):
            ax.plot([tt, tt], [y0, y1], color=color, lw=1.4, transform=tr, clip_on=False,
                    solid_capstyle="butt")


def ymap(ax, run, t_range=(None, None), vlim=(-1, 1), mark=True, hashes=True,
         xlabel=True, ylabel=True, axis_color=None):
    """Colour map of y(alpha,t): alpha vertical, t horizontal (figs. 7, 9, 11-16)."""
    why = run_problem(run)
    if why:
        style.placeholder(ax, why)
        return None
    m = run.window(*t_range)
    if not m.any():
        m = np.ones_like(run.t, dtype=bool)
    t, y = run.t[m], run.y[m]
    if t.size > MAX_COLUMNS:
        idx = np.unique(np.linspace(0, t.size - 1, MAX_COLUMNS).round().astype(int))
        t, y = t[idx], y[idx]
    if t.size == 1:
        t = np.array([t[0], t[0] + 1e-6])
        y = np.vstack([y, y])
    qm = ax.pcolormesh(t, run.alpha, y.T, shading="gouraud", cmap=style.CMAP_Y,
                       vmin=vlim[0], vmax=vlim[1], rasterized=True)
    lo = t_range[0] if t_range[0] is not None else t[0]
    hi = min(t_range[1], run.t_end) if t_range[1] is not None else t[-1]
    ax.set_xlim(lo, max(hi, lo + 1e-6))
    ax.set_ylim(-1, 1)
    ax.set_yticks([-1, 0, 1])
    if hashes:
        ta, tb = run.tack_window()
        hash_marks(ax, ta, tb)
    if mark:
        style.flip_mark(ax, run.flip)
    if xlabel:
        ax.set_xlabel("$t$")
    if ylabel:
        ax.set_ylabel(r"$\alpha$")
    else:
        ax.set_yticklabels([])
    if axis_color:
        style.color_time_axis(ax, axis_color)
    status_note(ax, run)
    return qm


def y_window_limits(runs, t_range=(None, None)):
    """Common symmetric colour limits for the y(alpha,t) maps of several runs."""
    vals = []
    for r in runs:
        if r is not None and r.ok:
            vals.append(r.y[r.window(*t_range)])
    return style.y_limits(vals)


def snapshot_times(run, t0, t1, n):
    """n saved times spread evenly over [t0, t1] (clipped to what the run reached)."""
    t = run.t
    lo, hi = max(t0, t[0]), min(t1, t[-1])
    if hi < lo:
        lo = hi = t[-1]
    idx = sorted({run.index_at(v) for v in np.linspace(lo, hi, n)})
    return idx


def snapshot_stack(ax, run, t0, t1, n=8, start="0.78", end="0.0", spacing=None,
                   lw=0.9):
    """Membrane snapshots arrayed vertically, downward with time, gray to black (figs. 7, 8, 16)."""
    why = run_problem(run)
    if why:
        style.placeholder(ax, why)
        return
    idx = snapshot_times(run, t0, t1, n)
    if spacing is None:
        ext = [np.ptp(run.y[k]) for k in idx]
        spacing = 1.15 * max(max(ext, default=0.2), 0.2)
    cols = style.shades(len(idx), start, end)
    for j, k in enumerate(idx):
        ax.plot(run.x[k], run.y[k] - j * spacing, color=cols[j], lw=lw)
    ax.set_aspect("equal", adjustable="datalim")
    ax.axis("off")
    status_note(ax, run)
    return spacing


def overlay_snapshots(ax, run, t0, t1, n=10, start="0.8", end="0.0", lw=0.8):
    """Snapshots drawn in place (not offset), light to dark with time (fig. 10)."""
    why = run_problem(run)
    if why:
        style.placeholder(ax, why)
        return
    idx = snapshot_times(run, t0, t1, n)
    for c, k in zip(style.shades(len(idx), start, end), idx):
        ax.plot(run.x[k], run.y[k], color=c, lw=lw)
    ax.set_aspect("equal", adjustable="datalim")


def final_vs_mirror(ax, run, lw=1.0):
    """Shape at t_f (black) and the flipped target -y(alpha,t0) (red dashed) (figs. 8, 9)."""
    why = run_problem(run)
    if why:
        style.placeholder(ax, "–")
        return
    ax.plot(run.x[-1], run.y[-1], color=style.SHAPE_FINAL, lw=lw)
    ax.plot(run.x[0], -run.y[0], color=style.SHAPE_MIRROR, ls="--", lw=lw)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xticks([])
    ax.set_yticks([])


def time_series(ax, runs, values, colors, t_range=(None, None), zero=True, ylabel=None):
    """Curves such as y_1/4(t) or y_mid(t) of several runs in their colours."""
    if not any(r is not None and r.ok for r in runs):
        style.placeholder(ax, "no runs")
        return
    for r, v, c in zip(runs, values, colors):
        if r is None or not r.ok or v is None or v.size == 0:
            continue
        m = r.window(*t_range)
        ax.plot(r.t[m], v[m], color=c, lw=0.9)
    if zero:
        ax.axhline(0.0, color="k", ls="--", lw=0.7)
    lo, hi = t_range
    ends = [r.t_end for r in runs if r is not None and r.ok]
    if lo is not None and hi is not None and ends:
        ax.set_xlim(lo, max(min(hi, max(ends)), lo + 1e-6))
    ax.ticklabel_format(axis="y", useOffset=False)
    ax.set_xlabel("$t$")
    if ylabel:
        ax.set_ylabel(ylabel)


def zoom_limits(runs, values, t_range):
    """y-limits for a zoom on late-time oscillations: robust range of the values in t_range."""
    pts = []
    for r, v in zip(runs, values):
        if r is None or not r.ok or v is None or v.size == 0:
            continue
        m = r.window(*t_range)
        if m.any():
            pts.append(v[m])
    if not pts:
        return None
    allv = np.concatenate(pts)
    allv = allv[np.isfinite(allv)]
    if allv.size == 0:
        return None
    lo, hi = np.percentile(allv, [1, 99])
    pad = 0.1 * max(hi - lo, 1e-6)
    return lo - pad, hi + pad


def add_colorbar(fig, mappable, axes, label=r"$y(\alpha,t)$", width=0.012, pad=0.012):
    """Colour bar to the right of the union of `axes` (figures use fixed gridspec layouts)."""
    if mappable is None:
        return None
    axes = list(np.atleast_1d(axes))
    boxes = [a.get_position() for a in axes]
    x1 = max(b.x1 for b in boxes)
    y0, y1 = min(b.y0 for b in boxes), max(b.y1 for b in boxes)
    h = y1 - y0
    cax = fig.add_axes([x1 + pad, y0 + 0.2 * h, width, 0.6 * h])
    cb = fig.colorbar(mappable, cax=cax)
    cb.set_label(label)
    return cb


def maps_row(fig, cells, runs, t_ranges, vlim, colors=None, fliptimes=False, label=None,
             numbers=None):
    """One row of y(alpha,t) maps in the gridspec `cells`; returns (axes, first mappable).

    `t_ranges` and `colors` hold one entry per column; `fliptimes` writes [t1, t2, t3]
    under each map in the column's colour (figs. 11-13); `numbers` puts a label such as
    '4' on selected maps (fig. 14).
    """
    axes, qm = [], None
    for j, (cell, run) in enumerate(zip(cells, runs)):
        ax = fig.add_subplot(cell)
        col = colors[j] if colors else None
        q = ymap(ax, run, t_ranges[j], vlim, ylabel=(j == 0), axis_color=col,
                 xlabel=not fliptimes)
        qm = qm or q
        if fliptimes:
            from ._common import fliptimes_text
            ax.text(0.5, -0.32, fliptimes_text(run), transform=ax.transAxes, ha="center",
                    va="top", fontsize=6.5, color=col or "k")
        if numbers and numbers.get(j):
            ax.text(0.03, 0.95, numbers[j], transform=ax.transAxes, ha="left", va="top",
                    fontsize=8, fontweight="bold",
                    bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec="k", lw=0.5))
        axes.append(ax)
    if label and axes:
        style.panel_label(axes[0], label)
    return axes, qm


def row_title(ax, run, keys):
    """Write the parameters shared by a row of runs above its first axes."""
    if run is not None and run.ok:
        ax.text(0.0, 1.04, run.label(keys), transform=ax.transAxes, fontsize=6, ha="left",
                va="bottom", color="0.25")
