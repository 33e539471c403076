"""Snapshots of a sample at chosen frames (e.g. zero and maximum strain): its rings as
centreline tubes in 3D (`pamflow.plots.rings3d`), drawn from the ring poses of each frame."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402

from pamflow.geometry.poses import ring_poses  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402
from pamflow.plots.rings3d import (  # noqa: E402
    MM,
    bounds,
    displacement_colours,
    draw_rings,
    plane_z,
    ring_colours,
)


def frame_poses(frames: Sequence[np.ndarray], points_per_ring: int
                ) -> list[tuple[np.ndarray, np.ndarray]]:
    """(centres, normals) of every frame of points (metres), signs continuous along frames."""
    poses, last = [], None
    for pos in frames:
        c, n = ring_poses(pos, points_per_ring, last)
        poses.append((c, n))
        last = n
    return poses


def plot_snapshots(frames: Sequence[np.ndarray], titles: Sequence[str], points_per_ring: int,
                   path: Path, suptitle: str, walls: Sequence[float | None] | None = None,
                   *, Rm: float, d: float) -> None:
    """Rings of each frame (points in m) as tubes of centreline radius Rm and thickness d in
    one 3D view: the first frame one colour per ring, the others by each ring's displacement
    since the first (mm, colour bar); `walls` draws the top wall height of a frame (red)."""
    poses = frame_poses(frames, points_per_ring)
    lo, hi = bounds([c for c, _ in poses], Rm)
    if walls is not None:
        top = [w for w in walls if w is not None]
        hi = hi.copy()
        hi[2] = max([hi[2], *top])
    disp = [np.linalg.norm(c - poses[0][0], axis=1) for c, _ in poses]
    vmax = max(float(np.max(x)) for x in disp) or 1e-9
    n = len(frames)
    bar_w = 1.2 if n > 1 else 0.0  # inches for the colour bar
    fig = plt.figure(figsize=(4.2 * n + bar_w, 4.3), dpi=110)
    panel = 4.2 / (4.2 * n + bar_w)
    for k, ((c, nrm), title) in enumerate(zip(poses, titles, strict=True)):
        ax = fig.add_axes((k * panel, 0.0, panel, 0.88), projection="3d",
                          computed_zorder=False)
        colours = ring_colours(len(c)) if k == 0 else displacement_colours(disp[k], vmax)
        draw_rings(ax, c, nrm, Rm, d, colours, lo, hi)
        if walls is not None and walls[k] is not None:
            mid = (lo + hi) / 2
            plane_z(ax, walls[k], mid, float((hi - lo).max()) * 1.05, "tab:red", 0.18)
        ax.set_title(title, fontsize=9, y=0.97)
    if n > 1:
        cax = fig.add_axes((n * panel + 0.02, 0.2, 0.15 / fig.get_figwidth(), 0.55))
        bar = fig.colorbar(ScalarMappable(Normalize(0.0, vmax * MM), "viridis"), cax=cax)
        bar.set_label("displacement since the first frame (mm)", fontsize=7)
        bar.ax.tick_params(labelsize=7)
    fig.suptitle(suptitle, fontsize=10)
    save_figure(fig, path, tight=False)
