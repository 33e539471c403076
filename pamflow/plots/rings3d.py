"""Rings drawn as a PAM researcher draws them: centreline circles as tubes in 3D.

A frame is its ring poses (centres, normals: `pamflow.geometry.poses.ring_poses`), not its
surface points. Each circle is cut into short pieces that are painted far to near along
the view direction (matplotlib's 3D axes do not sort lines by depth), each piece a dark
outline under its colour, so the over-and-under of interlocked rings reads at a glance.
The tube width is the ring's thickness d at the axes' scale.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d import Axes3D  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

from pamflow.geometry.linking import circle_polyline  # noqa: E402

PIECES = 24  # pieces per circle: enough for the occlusion of one ring by its neighbour
VIEW = (22.0, -60.0)  # elevation, azimuth (degrees): an oblique view from the front left
MM = 1e3


def ring_colours(n: int) -> np.ndarray:
    """One colour per ring (tab20, repeating), as RGBA rows."""
    return plt.get_cmap("tab20")(np.arange(n) % 20)


def displacement_colours(disp: np.ndarray, vmax: float, cmap: str = "viridis") -> np.ndarray:
    """RGBA per ring for displacements `disp` (m) on a 0..vmax scale."""
    return plt.get_cmap(cmap)(np.clip(np.asarray(disp) / max(vmax, 1e-30), 0.0, 1.0))


def _eye(ax: Axes3D) -> np.ndarray:
    """Unit vector from the scene towards the viewer (data axes, equal aspect)."""
    e, a = np.radians(ax.elev), np.radians(ax.azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def tube_width_points(ax: Axes3D, d: float, span_m: float) -> float:
    """Line width (points) that draws a tube of thickness d (m) on axes spanning span_m."""
    fig = ax.get_figure()
    width_in = ax.get_position().width * fig.get_figwidth()
    # a 3D box seen obliquely fills ~0.6 of the axes' width per axis span
    return max(0.6, 0.5 * width_in * 72.0 * d / max(span_m, 1e-30))


class RingArtist:
    """The rings of one 3D axes: `update` redraws them for new poses and colours (a movie
    updates one artist instead of rebuilding its axes)."""

    def __init__(self, ax: Axes3D, Rm: float, width: float) -> None:
        self.ax, self.Rm, self.width = ax, float(Rm), float(width)
        # butt caps: a piece's outline must not cross the tube where it meets the next piece
        self.collection = Line3DCollection([], capstyle="butt", joinstyle="round")
        ax.add_collection3d(self.collection, autolim=False)

    def update(self, centres: np.ndarray, normals: np.ndarray, colours: np.ndarray) -> None:
        loops = np.stack([circle_polyline(c, n, self.Rm, PIECES * 2) for c, n in
                          zip(centres, normals, strict=True)]) * MM  # (N, 2P, 3)
        closed = np.concatenate([loops, loops[:, :1]], axis=1)
        closed = np.concatenate([closed, loops[:, 1:2]], axis=1)
        # piece k of ring i: vertices 2k .. 2k+3, overlapping the next piece by one
        # sub-segment so that the butt ends leave no notch at the bend
        pieces = np.stack([closed[:, 2 * k:2 * k + 4] for k in range(PIECES)], axis=1)
        pieces = pieces.reshape(-1, 4, 3)
        colour = np.repeat(np.asarray(colours), PIECES, axis=0)
        order = np.argsort(pieces.mean(axis=1) @ _eye(self.ax))  # far first
        pieces, colour = pieces[order], colour[order]
        dark = colour.copy()
        dark[:, :3] *= 0.35
        segs = np.empty((2 * len(pieces), 4, 3))
        segs[0::2], segs[1::2] = pieces, pieces
        cols = np.empty((2 * len(pieces), 4))
        cols[0::2], cols[1::2] = dark, colour
        widths = np.tile([self.width + 1.6, self.width], len(pieces))
        self.collection.set_segments(segs)
        self.collection.set_color(cols)
        self.collection.set_linewidth(widths)


def frame_axes(ax: Axes3D, lo: np.ndarray, hi: np.ndarray, floor: bool = True) -> float:
    """Cube axes around lo..hi (m), labelled in mm, the floor z = 0 as a grey square;
    returns the cube's span (m)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    if floor:
        lo = lo.copy()
        lo[2] = min(lo[2], 0.0)
    span = float((hi - lo).max()) * 1.05
    mid = (lo + hi) / 2
    for setlim, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid * MM, strict=True):
        setlim(m - span * MM / 2, m + span * MM / 2)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(*VIEW)
    if floor:
        plane_z(ax, 0.0, mid, span, "0.55", 0.25)
    ax.set_xlabel("x (mm)", labelpad=-6, fontsize=7)
    ax.set_ylabel("y (mm)", labelpad=-6, fontsize=7)
    ax.set_zlabel("z (mm)", labelpad=-6, fontsize=7)
    ax.tick_params(labelsize=6, pad=-2)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.pane.set_alpha(0.0)
    return span


def plane_z(ax: Axes3D, z: float, mid: np.ndarray, span: float, colour: str,
            alpha: float) -> Poly3DCollection:
    """A horizontal square at height z (m) under the sample: floor or wall."""
    h = span / 2
    x0, y0 = mid[0], mid[1]
    square = np.array([[x0 - h, y0 - h, z], [x0 + h, y0 - h, z], [x0 + h, y0 + h, z],
                       [x0 - h, y0 + h, z]]) * MM
    poly = Poly3DCollection([square], facecolor=colour, alpha=alpha, edgecolor="none")
    ax.add_collection3d(poly, autolim=False)
    return poly


def draw_rings(ax: Axes3D, centres: np.ndarray, normals: np.ndarray, Rm: float, d: float,
               colours: np.ndarray, lo: np.ndarray | None = None,
               hi: np.ndarray | None = None, floor: bool = True) -> RingArtist:
    """One frame of rings on fresh 3D axes, bounded by lo..hi (m; default: the rings)."""
    lo = centres.min(axis=0) - Rm if lo is None else lo
    hi = centres.max(axis=0) + Rm if hi is None else hi
    span = frame_axes(ax, lo, hi, floor)
    artist = RingArtist(ax, Rm, tube_width_points(ax, d, span))
    artist.update(centres, normals, colours)
    return artist


def bounds(frames: Sequence[np.ndarray], Rm: float) -> tuple[np.ndarray, np.ndarray]:
    """lo, hi (m) of every ring of every frame of centres (N, 3)."""
    allc = np.concatenate(list(frames))
    return allc.min(axis=0) - Rm, allc.max(axis=0) + Rm
