"""Shared look of every figure: colours, fonts, the y(alpha,t) colour map, panel labels, saving.

Importing this module selects matplotlib's Agg backend (figures never open windows) and
sets one rcParams block, so that all figures of the paper look alike. `save` writes the
PNG and a PDF beside it with metadata switched off, so that rebuilding a figure from the
same data gives the same bytes.
"""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap, to_rgb  # noqa: E402

RC = {
    "font.family": "DejaVu Sans",
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "legend.fontsize": 7,
    "axes.linewidth": 0.6,
    "lines.linewidth": 1.0,
    "lines.markersize": 3.5,
    "savefig.dpi": 150,
    "figure.dpi": 100,
    "pdf.fonttype": 42,
    "svg.hashsalt": "sail-tacking",
    "path.simplify": False,
    "image.interpolation": "nearest",
}
plt.rcParams.update(RC)

# Colours named after the captions that use them.
BLUE_DARK = "#08306b"
BLUE = "#2171b5"
BLUE_LIGHT = "#6baed6"
GREEN = "#31a354"
GREEN_LIGHT = "#a1d99b"
ORANGE = "#e6550d"
PURPLE = "#756bb1"
MAGENTA = "#c51b8a"
GOLD = "#d4a017"
RED = "#cb181d"
YELLOW = "#f2c500"
CYAN = "#17becf"
GRAY = "0.55"

# Fig. 6/18: lift with suction for A = 5, 10, 20 deg (green, light blue, dark blue) and the
# companion colours (without suction / analytical arcs: yellow, orange, red).
A_COLORS = {5: GREEN, 10: BLUE_LIGHT, 20: BLUE_DARK}
A_COLORS_ALT = {5: YELLOW, 10: ORANGE, 20: RED}
# Figs. 11-15: horizontal time axes coloured per column.
COLUMN_COLORS3 = (ORANGE, PURPLE, GREEN)
COLUMN_COLORS2 = (ORANGE, PURPLE)
SIGMA_COLORS = (GOLD, MAGENTA, BLUE, GREEN)
# Fig. 4: A = 0, 1, 2, 5 deg from dark blue to light green.
YDEFL_COLORS = (BLUE_DARK, BLUE, GREEN, GREEN_LIGHT)
# Fig. 8: [p] at t_i and t_f; tangent angle and its extremum.
P_INITIAL = BLUE
P_FINAL = MAGENTA
THETA_LINE = PURPLE
THETA_DOT = ORANGE
# Fig. 8/9: initial (green), final (black) and mirror-image (red dashed) shapes.
SHAPE_INITIAL = GREEN
SHAPE_FINAL = "k"
SHAPE_MIRROR = RED

# Diverging map for y(alpha,t): blue below zero, white at zero, red above ("reddish colors
# ... y >= 0" in the caption of fig. 14). Symmetric limits are set by `y_limits`.
CMAP_Y = LinearSegmentedColormap.from_list(
    "sail_y", ["#053061", "#2166ac", "#92c5de", "#f7f7f7", "#f4a582", "#b2182b", "#67001f"])

FLIP_MARKS = {"flipped": "\u2713", "indeterminate": "?", "not_flipped": "\u2717"}
FLIP_COLORS = {"flipped": "#1a7a1a", "indeterminate": "#b8860b", "not_flipped": "#b2182b"}


def y_limits(values, floor=1e-6):
    """Symmetric colour limits (-v, v) covering the finite entries of `values`."""
    arrs = [np.asarray(v, dtype=float).ravel() for v in values if v is not None]
    arrs = [a[np.isfinite(a)] for a in arrs]
    arrs = [a for a in arrs if a.size]
    v = max((np.abs(a).max() for a in arrs), default=1.0)
    return -max(v, floor), max(v, floor)


def shades(n, start="0.78", end="0.0"):
    """n colours from `start` (early times) to `end` (late times), e.g. gray to black."""
    c0, c1 = np.array(to_rgb(start)), np.array(to_rgb(end))
    if n <= 1:
        return [tuple(c1)]
    return [tuple(c0 + (c1 - c0) * k / (n - 1)) for k in range(n)]


def panel_label(ax, text, x=-0.02, y=1.02, **kw):
    """Put a panel label such as '(a)' at the top left outside corner of `ax`."""
    kw.setdefault("fontweight", "bold")
    kw.setdefault("fontsize", 9)
    ax.text(x, y, text, transform=ax.transAxes, ha="right", va="bottom", **kw)


def color_time_axis(ax, color):
    """Colour the horizontal (time) axis of `ax`, as the captions of figs. 11-16 do."""
    ax.spines["bottom"].set_color(color)
    ax.spines["bottom"].set_linewidth(2.0)
    ax.tick_params(axis="x", colors=color)


def flip_mark(ax, flip, x=0.97, y=0.93, size=11):
    """Draw the check / ? / x marker of a flip class in the corner of `ax`."""
    if flip not in FLIP_MARKS:
        return
    ax.text(x, y, FLIP_MARKS[flip], transform=ax.transAxes, ha="right", va="top",
            fontsize=size, color=FLIP_COLORS[flip], fontweight="bold",
            bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.7))


def placeholder(ax, message):
    """An empty panel that says why it is empty (missing or failed run)."""
    ax.set_xticks([])
    ax.set_yticks([])
    ax.text(0.5, 0.5, message, transform=ax.transAxes, ha="center", va="center",
            fontsize=6, color="0.35", wrap=True)


def save(fig, output):
    """Write `output` (PNG) and the PDF beside it, without time stamps or software tags."""
    out = Path(output)
    out.parent.mkdir(parents=True, exist_ok=True)
    png = out if out.suffix.lower() == ".png" else out.with_suffix(".png")
    fig.savefig(png, format="png", metadata={"Software": None})
    fig.savefig(png.with_suffix(".pdf"), format="pdf",
                metadata={"Creator": None, "Producer": None, "CreationDate": None})
    plt.close(fig)
    return png
