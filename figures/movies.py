"""Supplementary movies (Fig7a-e, Fig9c1-d3, Fig14_4, Fig14_5) as mp4.

`make_movie(h5_path, mp4_path)`: left, the membrane (blue) at time t with its chord
(dotted), the initial shape (light gray) and its mirror image, the flipped target (red
dashed), and the free sheet from the file's latest snapshot at or before t (dots, red for
positive and blue for negative circulation, area by |Gamma|); right, the y(alpha,t) colour map of the whole run with a cursor at t and the
tack interval's hash marks. Frames are evenly spaced saved steps (at most `max_frames`).
Frames are drawn by matplotlib with blitting (the static parts once, only the membrane,
chord, cursor and title per frame) and piped to the ffmpeg binary of the PyPI package
imageio-ffmpeg (`imageio_ffmpeg.write_frames`, H.264, yuv420p). This is about 50 times
faster than matplotlib.animation's FFMpegWriter, which redraws the whole figure (axes,
ticks, colour map) for every frame.
"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from solver import chebyshev
from solver.io import wake_at

from . import _common, _draw, style


def make_movie(h5_path, mp4_path, max_frames=400, fps=25, dpi=100):
    """Render one result file as an mp4 movie."""
    run = _common.load_run(h5_path)
    why = _draw.run_problem(run)
    if why:
        raise RuntimeError(f"{h5_path}: {why}")
    import imageio_ffmpeg
    fig, (ax, axm) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw=dict(width_ratios=[1.5, 1]))
    x, y = run.x, run.y
    ax.plot(x[0], y[0], color="0.8", lw=1)
    ax.plot(x[0], -y[0], color=style.SHAPE_MIRROR, ls="--", lw=1)
    line, = ax.plot(x[0], y[0], color=style.BLUE, lw=2)
    chord, = ax.plot([x[0, 0], x[0, -1]], [y[0, 0], y[0, -1]], color="0.4", ls=":", lw=0.8)
    pad = 0.1
    snaps = run.result.wake_snapshots
    st = np.asarray(snaps.get("t", np.zeros(0)))
    wake = ax.scatter([], [], s=[], c=[], cmap=style.CMAP_Y, vmin=-1, vmax=1, lw=0)
    # the free sheet leaves through the right edge: show a chord length of it
    ax.set_xlim(np.nanmin(x) - pad, np.nanmax(x) + (2.0 if st.size else pad))
    ax.set_ylim(np.nanmin(y) - pad, np.nanmax(y) + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    title = ax.set_title("")
    vlim = style.y_limits([y])
    a_fine = np.linspace(-1, 1, 101)
    img = chebyshev.interp(y, a_fine)
    qm = axm.imshow(img.T, origin="lower", aspect="auto", cmap=style.CMAP_Y, vmin=vlim[0],
                    vmax=vlim[1], extent=(run.t[0], run.t[-1], -1, 1), interpolation="bilinear")
    _draw.hash_marks(axm, *run.tack_window())
    axm.set_xlabel("$t$")
    axm.set_ylabel(r"$\alpha$")
    fig.colorbar(qm, ax=axm, fraction=0.04, pad=0.02, label=r"$y(\alpha,t)$")
    cursor = axm.axvline(run.t[0], color="k", lw=0.8)
    fig.suptitle(run.label(_common.TACK_KEYS),
                 fontsize=8)
    frames = np.unique(np.linspace(0, run.t.size - 1, min(max_frames, run.t.size)).astype(int))
    moving = (line, chord, cursor, title) + ((wake,) if st.size else ())
    for art in moving:
        art.set_animated(True)
    fig.set_dpi(dpi)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    w, h = canvas.get_width_height()
    Path(mp4_path).parent.mkdir(parents=True, exist_ok=True)
    out = imageio_ffmpeg.write_frames(str(mp4_path), (w, h), fps=fps, codec="libx264",
                                      pix_fmt_in="rgb24", pix_fmt_out="yuv420p",
                                      macro_block_size=8, ffmpeg_log_level="error")
    out.send(None)
    try:
        for k in frames:
            canvas.restore_region(background)
            line.set_data(x[k], y[k])
            chord.set_data([x[k, 0], x[k, -1]], [y[k, 0], y[k, -1]])
            cursor.set_xdata([run.t[k], run.t[k]])
            title.set_text(f"t = {run.t[k]:.1f}")
            if st.size:
                i = max(0, int(np.searchsorted(st, run.t[k] + 1e-9)) - 1)
                w = wake_at(run.result, i)
                wake.set_offsets(np.column_stack([w["x"], w["y"]]))
                wake.set_array(np.sign(w["gamma"]))
                wake.set_sizes(2.0 + 4e3 * np.abs(w["gamma"]))
            for art in moving:
                art.axes.draw_artist(art)
            canvas.blit(fig.bbox)
            out.send(np.ascontiguousarray(np.asarray(canvas.buffer_rgba())[..., :3]))
    finally:
        out.close()
        plt.close(fig)
    return mp4_path
