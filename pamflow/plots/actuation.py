"""Actuation figures: shape measures against time, and a movie of the shape change (rings as
3D tubes from their poses, `pamflow.plots.rings3d`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402

from pamflow.plots.figure import save_figure  # noqa: E402
from pamflow.plots.rings3d import VIEW, bounds, displacement_colours, draw_rings  # noqa: E402
from pamflow.plots.snapshots import frame_poses  # noqa: E402

# Metric column -> legend label; one fixed colour per metric across the three panels.
LABELS = {
    "x_extent_m": "x extent",
    "y_extent_m": "y extent",
    "height_m": "height",
    "com_z_m": "centre-of-mass z",
    "rg_m": "radius of gyration",
    "gyration_l1_m2": "gyration λ1",
    "gyration_l2_m2": "gyration λ2",
    "gyration_l3_m2": "gyration λ3",
}
_PANEL_A = ("x_extent_m", "y_extent_m", "height_m")
_PANEL_B = ("rg_m", "com_z_m")


def _colours(names: Sequence[str]) -> dict[str, str]:
    return {name: f"C{k % 10}" for k, name in enumerate(names)}


def _t_actuation(times: pd.DataFrame) -> dict[str, float]:
    t = pd.to_numeric(times["t_actuation_s"], errors="coerce")
    return dict(zip(times["metric"].astype(str), t.to_numpy(dtype=float), strict=True))


def _mark(ax: plt.Axes, t_s: float | None, colour: str) -> None:
    if t_s is not None and np.isfinite(t_s):
        ax.axvline(t_s * 1e3, color=colour, ls="--", lw=0.9, alpha=0.8)


def _label(name: str, t_s: float | None) -> str:
    label = LABELS.get(name, name)
    if t_s is not None and np.isfinite(t_s):
        label += f" (t90 {t_s * 1e3:.3g} ms)"
    return label


def plot_metrics(metrics: pd.DataFrame, times: pd.DataFrame, path: Path, title: str) -> None:
    """Three stacked panels against time (ms): (a) x, y extents and height (mm), (b) radius of
    gyration and centre-of-mass height (mm), (c) relative change (m - m0)/|m0| of every metric.
    Each metric's actuation time (from `times`) is a dashed line in its colour."""
    names = [str(c) for c in metrics.columns if c != "time_s"]
    colour = _colours(names)
    t_act = _t_actuation(times)
    t_ms = metrics["time_s"].to_numpy(dtype=float) * 1e3

    fig, axes = plt.subplots(3, 1, figsize=(6.4, 8.4), dpi=110, sharex=True)
    for ax, group, ylabel in ((axes[0], _PANEL_A, "extent (mm)"),
                              (axes[1], _PANEL_B, "length (mm)")):
        for name in group:
            if name not in metrics.columns:
                continue
            ax.plot(t_ms, metrics[name].to_numpy(dtype=float) * 1e3, color=colour[name],
                    lw=1.4, label=_label(name, t_act.get(name)))
            _mark(ax, t_act.get(name), colour[name])
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7, frameon=False)

    ax = axes[2]
    for name in names:
        values = metrics[name].to_numpy(dtype=float)
        if values[0] == 0.0:  # relative change undefined
            continue
        ax.plot(t_ms, (values - values[0]) / abs(values[0]), color=colour[name], lw=1.2,
                label=LABELS.get(name, name))
        _mark(ax, t_act.get(name), colour[name])
    ax.axhline(0.0, color="0.8", lw=0.8)
    ax.set_ylabel("relative change (–)")
    ax.set_xlabel("time since charges on (ms)")
    ax.legend(fontsize=7, frameon=False, ncol=2)

    for ax, letter in zip(axes, "abc", strict=True):
        ax.text(0.01, 0.97, f"({letter})", transform=ax.transAxes, va="top", fontsize=9)
    axes[0].set_title(title, fontsize=10)
    save_figure(fig, path)


def write_movie(frames: Sequence[np.ndarray], times_s: Sequence[float], points_per_ring: int,
                path: Path, title: str, fps: int = 10, *, Rm: float, d: float) -> None:
    """Animated GIF of the shape change: the rings as tubes (centreline radius Rm, thickness
    d, m) in an oblique 3D view and seen from above, coloured by each ring's displacement
    since the first frame on one scale for the whole movie, on axes fixed over all frames."""
    if len(frames) == 0:
        raise ValueError("write_movie needs at least one frame")
    if len(frames) != len(times_s):
        raise ValueError(f"got {len(frames)} frames but {len(times_s)} times")
    if points_per_ring < 1:
        raise ValueError(f"points_per_ring must be >= 1, got {points_per_ring}")
    if fps < 1:
        raise ValueError(f"fps must be >= 1, got {fps}")
    pts = [np.asarray(f, dtype=float) for f in frames]
    n = pts[0].shape[0] if pts[0].ndim == 2 else -1
    for k, p in enumerate(pts):
        if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] != n or n == 0:
            raise ValueError(
                f"frame {k} has shape {p.shape}; every frame must be the same (n_points, 3) "
                f"array with n_points > 0 (frame 0 has {pts[0].shape})"
            )
    if not all(np.isfinite(p).all() for p in pts):
        raise ValueError("frames contain non-finite coordinates")
    poses = frame_poses(pts, points_per_ring)
    lo, hi = bounds([c for c, _ in poses], Rm)
    disp = [np.linalg.norm(c - poses[0][0], axis=1) for c, _ in poses]
    vmax = max(float(np.max(x)) for x in disp) or 1e-9

    fig = plt.figure(figsize=(8, 4), dpi=80)
    artists = []
    for k, (view, label) in enumerate(((VIEW, "oblique"), ((90.0, -90.0), "from above"))):
        ax = fig.add_axes((k * 0.44, 0.0, 0.44, 0.9), projection="3d", computed_zorder=False)
        artists.append(draw_rings(ax, *poses[0], Rm, d, displacement_colours(disp[0], vmax),
                                  lo, hi))
        ax.view_init(*view)
        if view[0] == 90.0:  # seen from above: z is the depth, its axis only clutters
            ax.set_zticks([])
            ax.set_zlabel("")
        ax.set_title(label, fontsize=9, y=0.96)
    cax = fig.add_axes((0.9, 0.2, 0.02, 0.55))
    bar = fig.colorbar(ScalarMappable(Normalize(0.0, vmax * 1e3), "viridis"), cax=cax)
    bar.set_label("displacement (mm)", fontsize=7)
    bar.ax.tick_params(labelsize=7)
    fig.suptitle(title, fontsize=10)
    clock = fig.text(0.02, 0.02, "", fontsize=9)

    def draw(k: int) -> tuple:
        colours = displacement_colours(disp[k], vmax)
        for artist in artists:
            artist.update(*poses[k], colours)
        clock.set_text(f"t = {float(times_s[k]) * 1e3:.3g} ms")
        return (*[a.collection for a in artists], clock)

    anim = FuncAnimation(fig, draw, frames=len(pts), init_func=lambda: draw(0), blit=False)
    anim.save(str(path), writer=PillowWriter(fps=fps))
    plt.close(fig)
