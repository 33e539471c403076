"""Side views of a sample at chosen frames (e.g. zero and maximum strain)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_snapshots(frames: Sequence[np.ndarray], titles: Sequence[str], points_per_ring: int,
                   path: Path, suptitle: str, walls: Sequence[float | None] | None = None) -> None:
    """x-z side view of every point of each frame (metres in, mm on the axes), coloured by ring;
    `walls` draws the top wall height of each frame where given."""
    n = len(frames)
    fig, axes = plt.subplots(1, n, figsize=(4.4 * n, 4.2), dpi=110, squeeze=False)
    allpts = np.concatenate(frames)
    lo, hi = allpts.min(axis=0) * 1e3, allpts.max(axis=0) * 1e3
    pad = 0.05 * (hi - lo).max()
    for k, (ax, pos, title) in enumerate(zip(axes[0], frames, titles, strict=True)):
        ring = np.arange(len(pos)) // points_per_ring
        ax.scatter(pos[:, 0] * 1e3, pos[:, 2] * 1e3, c=ring % 20, cmap="tab20", s=2, lw=0)
        ax.axhline(0.0, color="k", lw=1.2)
        if walls is not None and walls[k] is not None:
            ax.axhline(walls[k] * 1e3, color="tab:red", lw=1.2)
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(min(lo[2], 0.0) - pad, hi[2] + pad)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(title, fontsize=9)
    fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
