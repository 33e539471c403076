"""Picture of a ring lattice: centrelines coloured by ring orientation (like the paper's Fig. 1)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from pamflow.geometry.linking import circle_polyline  # noqa: E402
from pamflow.geometry.torus import centreline_radius  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402


def orientation_classes(normals: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """Group rings by normal direction (up to sign) for colouring; labels like '[1 1 -1]'."""
    keys: list[np.ndarray] = []
    labels: list[str] = []
    cls = np.empty(len(normals), dtype=int)
    for i, n in enumerate(normals):
        n = n / np.linalg.norm(n)
        for k, m in enumerate(keys):
            if abs(abs(float(n @ m)) - 1.0) < 1e-3:
                cls[i] = k
                break
        else:
            keys.append(n)
            v = n / np.abs(n[np.abs(n) > 1e-6]).min()
            labels.append("[" + " ".join(f"{x:.0f}" for x in v) + "]")
            cls[i] = len(keys) - 1
    return cls, labels


def plot_lattice(
    centres: np.ndarray, normals: np.ndarray, R: float, d: float, path: Path, title: str
) -> None:
    """Draw every ring as a thick centreline loop in 3D; colour = normal direction."""
    rm = centreline_radius(R, d)
    cls, labels = orientation_classes(normals)
    colours = plt.get_cmap("tab10")
    fig = plt.figure(figsize=(6.4, 6.0), dpi=120)
    ax = fig.add_subplot(projection="3d")
    mm = 1e3
    for c, n, k in zip(centres, normals, cls, strict=True):
        loop = circle_polyline(c, n, rm, 48)
        loop = np.vstack([loop, loop[:1]]) * mm
        ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], color=colours(k % 10), lw=1.6)
    for k, lab in enumerate(labels):
        ax.plot([], [], color=colours(k % 10), lw=3, label=f"normal {lab}")
    span = (centres.max(axis=0) - centres.min(axis=0)).max() * mm + 4 * rm * mm
    mid = (centres.max(axis=0) + centres.min(axis=0)) / 2 * mm
    for setlim, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, strict=True):
        setlim(m - span / 2, m + span / 2)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper left", fontsize=7, frameon=False)
    save_figure(fig, path)
