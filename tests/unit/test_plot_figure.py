"""save_figure: the one writer of every figure (pamflow.plots and the benchmarks)."""

from __future__ import annotations

import matplotlib.pyplot as plt
from PIL import Image

from pamflow.plots.figure import save_figure


def test_it_creates_the_folder_writes_at_the_dpi_and_closes(tmp_path):
    fig, ax = plt.subplots(figsize=(2.0, 1.0))
    ax.plot([0, 1], [0, 1])
    out = save_figure(fig, tmp_path / "new" / "deeper" / "f.png", dpi=50)
    assert out.is_file()
    assert Image.open(out).size == (100, 50)  # 2 x 1 inch at 50 dpi
    assert not plt.fignum_exists(fig.number)


def test_tight_false_leaves_hand_placed_axes_where_they_are(tmp_path):
    fig = plt.figure(figsize=(2.0, 2.0))
    ax = fig.add_axes((0.3, 0.3, 0.2, 0.2))
    save_figure(fig, tmp_path / "f.png", tight=False)
    assert tuple(round(v, 6) for v in ax.get_position().bounds) == (0.3, 0.3, 0.2, 0.2)
    fig2 = plt.figure(figsize=(2.0, 2.0))
    ax2 = fig2.add_subplot()
    before = ax2.get_position().bounds
    save_figure(fig2, tmp_path / "g.png")
    assert ax2.get_position().bounds != before  # tight_layout moved the subplot
