"""Rings as 3D tubes from their poses: painting order, tube width, and the figures using them."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from PIL import Image  # noqa: E402

from pamflow.geometry import build_lattice, ring_points  # noqa: E402
from pamflow.plots.curves import plot_grid  # noqa: E402
from pamflow.plots.rings3d import PIECES, _eye, draw_rings, ring_colours  # noqa: E402
from pamflow.plots.snapshots import plot_snapshots  # noqa: E402

R, D, NP = 2.68e-3, 0.8e-3, 40
RM = R + D / 2


def test_pieces_are_painted_far_to_near_each_outlined():
    """The painter's order is what makes interlocked rings pass over and under each other."""
    lat = build_lattice("J4", R, D, cells=(1, 1, 1))
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    artist = draw_rings(ax, lat.centres, lat.normals, RM, D, ring_colours(lat.n_rings))
    segs = np.asarray(artist.collection._segments3d)  # (2 * rings * PIECES, 4, 3), mm
    assert segs.shape == (2 * lat.n_rings * PIECES, 4, 3)
    depth = segs[1::2].mean(axis=1) @ _eye(ax)
    assert np.all(np.diff(depth) >= 0)  # far first
    np.testing.assert_array_equal(segs[0::2], segs[1::2])  # outline, then colour, same piece
    widths = artist.collection.get_linewidth()
    assert np.all(widths[0::2] > widths[1::2])
    plt.close(fig)


def test_thicker_rings_draw_wider_tubes():
    lat = build_lattice("J4", R, D, cells=(1, 1, 1))
    widths = []
    for d in (D, 2 * D):
        fig = plt.figure()
        ax = fig.add_subplot(projection="3d")
        widths.append(draw_rings(ax, lat.centres, lat.normals, RM, d,
                                 ring_colours(lat.n_rings)).width)
        plt.close(fig)
    assert widths[1] == 2 * widths[0]


def test_snapshots_and_a_composite_inset_draw_the_rings(tmp_path):
    lat = build_lattice("J4", R, D, cells=(1, 1, 1))
    p0 = ring_points(lat, NP)
    p1 = p0 + np.array([0.0, 0.0, 5e-4])
    path = tmp_path / "snap.png"
    plot_snapshots([p0, p1], ["a", "b"], NP, path, "tiny", [8e-3, 7e-3], Rm=RM, d=D)
    with Image.open(path) as img:
        assert img.size[0] > 2 * img.size[1]  # two panels and a colour bar
    curve = pd.DataFrame({"strain": [0.0, 0.01, 0.0], "stress_Pa": [0.0, 1e5, 0.0],
                          "branch": ["loading", "loading", "unloading"]})
    band = pd.DataFrame({"strain": [0.0, 0.01], "stress_mean_Pa": [0.0, 1e5],
                         "stress_p16_Pa": [0.0, 1e5], "stress_p84_Pa": [0.0, 1e5],
                         "branch": ["loading", "loading"]})
    inset = {"label": "J4", "centres": lat.centres, "normals": lat.normals, "Rm": RM, "d": D}
    pixels = []
    for insets in ([], [inset]):
        out = tmp_path / f"grid{len(insets)}.png"
        plot_grid([{"title": "t", "protocol": "compression", "insets": insets,
                    "ensembles": [("J4", [curve], band, None)]}], out, "s", ncols=1)
        with Image.open(out) as img:
            pixels.append(np.asarray(img.convert("L"), dtype=float))
    # the inset's rings darken the empty top middle of the panel
    h, w = pixels[0].shape
    top = (slice(int(0.2 * h), int(0.45 * h)), slice(int(0.45 * w), int(0.75 * w)))
    assert pixels[1][top].mean() < pixels[0][top].mean() - 5
