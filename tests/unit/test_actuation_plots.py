"""Actuation figures: the metrics PNG and the GIF movie, on tiny synthetic data."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from pamflow.analysis.actuation import actuation_times
from pamflow.plots.actuation import plot_metrics, write_movie

POINTS_PER_RING = 16
TUBE = {"Rm": 2e-3, "d": 0.5e-3}  # the rings of ring(): centreline radius, thickness


def ring(centre: tuple[float, float, float], radius: float = 2e-3) -> np.ndarray:
    a = np.linspace(0.0, 2 * np.pi, POINTS_PER_RING, endpoint=False)
    return np.column_stack([centre[0] + radius * np.cos(a), np.full_like(a, centre[1]),
                            centre[2] + radius * np.sin(a)])


def frames(n: int = 3) -> list[np.ndarray]:
    """Two rings drifting apart in x and sinking towards the floor."""
    return [np.vstack([ring((-3e-3 - 1e-3 * k, 0.0, 4e-3 - 5e-4 * k)),
                       ring((3e-3 + 1e-3 * k, 1e-3, 4e-3 - 5e-4 * k))]) for k in range(n)]


def metrics_table() -> pd.DataFrame:
    t = np.linspace(0.0, 20e-3, 201)
    grow = 1.0 - np.exp(-t / 2e-3)
    return pd.DataFrame({
        "time_s": t,
        "x_extent_m": 0.02 + 0.002 * grow,
        "y_extent_m": 0.02 - 0.001 * grow,
        "height_m": 0.005 + 0.0002 * (1.0 - np.exp(-t / 4e-3)),
        "com_z_m": 0.0025 - 0.0001 * grow,
        "rg_m": 0.008 + 0.0004 * grow,
        "gyration_l1_m2": np.full_like(t, 1e-5),
        "gyration_l2_m2": 2e-5 * (1 + 0.05 * grow),
        "gyration_l3_m2": 3e-5 * (1 + 0.1 * grow),
    })


def test_plot_metrics_writes_png(tmp_path) -> None:
    metrics = metrics_table()
    times = actuation_times(metrics)
    assert times["t_actuation_s"].notna().sum() == 7  # every metric but the constant one
    path = tmp_path / "actuation.png"
    plot_metrics(metrics, times, path, "tiny: actuation")
    assert path.stat().st_size > 0
    with Image.open(path) as img:
        assert img.format == "PNG"


def test_write_movie_gif_has_one_frame_per_input(tmp_path) -> None:
    path = tmp_path / "actuation.gif"
    write_movie(frames(3), [0.0, 1e-3, 2e-3], POINTS_PER_RING, path, "tiny: actuation", **TUBE)
    assert path.stat().st_size > 0
    with Image.open(path) as img:
        assert img.format == "GIF"
        assert img.n_frames == 3
        assert img.size == (640, 320)


def test_write_movie_refuses_bad_input(tmp_path) -> None:
    path = tmp_path / "bad.gif"
    with pytest.raises(ValueError, match="at least one frame"):
        write_movie([], [], POINTS_PER_RING, path, "x", **TUBE)
    with pytest.raises(ValueError, match="3 frames but 2 times"):
        write_movie(frames(3), [0.0, 1e-3], POINTS_PER_RING, path, "x", **TUBE)
    uneven = frames(2)
    uneven[1] = uneven[1][:-1]
    with pytest.raises(ValueError, match="frame 1"):
        write_movie(uneven, [0.0, 1e-3], POINTS_PER_RING, path, "x", **TUBE)
    with pytest.raises(ValueError, match="frame 0"):
        write_movie([np.zeros((4, 2))], [0.0], POINTS_PER_RING, path, "x", **TUBE)
    bad = frames(1)
    bad[0][0, 0] = math.nan
    with pytest.raises(ValueError, match="non-finite"):
        write_movie(bad, [0.0], POINTS_PER_RING, path, "x", **TUBE)
    assert not path.exists()
