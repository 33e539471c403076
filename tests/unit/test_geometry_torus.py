"""Ring surface points: on the torus, uniform by area, evenly spaced; ring frames."""

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from pamflow.geometry import (
    GeometryError,
    centreline_radius,
    mean_point_spacing,
    place_ring,
    ring_frame,
    ring_frames,
    torus_area,
    torus_points,
)

# (R, d, Np): the paper's rings (figure 2, actuation, figure 3) plus extremes
CASES = [
    (0.62e-3, 0.37e-3, 952),
    (4.13e-3, 1.79e-3, 690),
    (2.68e-3, 0.80e-3, 100),
    (2.35e-3, 0.37e-3, 95),
    (1.0, 1.0, 1000),
    (1.0, 0.1, 3000),
]


def angles(p: np.ndarray, Rm: float) -> tuple[np.ndarray, np.ndarray]:
    theta = np.arctan2(p[:, 1], p[:, 0])
    phi = np.arctan2(p[:, 2], np.hypot(p[:, 0], p[:, 1]) - Rm)
    return theta, phi


def area_cdf(phi: np.ndarray, eps: float) -> np.ndarray:
    """Area fraction of the tube angles in [0, phi): (phi + eps sin phi) / 2 pi."""
    return (phi + eps * np.sin(phi)) / (2 * math.pi)


def test_scalar_helpers() -> None:
    assert centreline_radius(2.0, 1.0) == 2.5
    assert torus_area(2.0, 1.0) == pytest.approx(4 * math.pi**2 * 2.5 * 0.5)
    assert mean_point_spacing(2.0, 1.0, 100) == pytest.approx(math.sqrt(torus_area(2.0, 1.0) / 100))


@pytest.mark.parametrize(("R", "d", "n"), CASES)
def test_points_on_surface(R: float, d: float, n: int) -> None:
    p = torus_points(R, d, n)
    assert p.shape == (n, 3)
    Rm, r = R + d / 2, d / 2
    residual = np.hypot(np.hypot(p[:, 0], p[:, 1]) - Rm, p[:, 2]) - r
    assert np.max(np.abs(residual)) / r < 1e-12
    assert np.allclose(p.mean(axis=0), 0.0, atol=0.02 * r)
    assert len(np.unique(np.round(p / r, 9), axis=0)) == n


@pytest.mark.parametrize(("R", "d", "n"), CASES)
def test_uniform_by_area(R: float, d: float, n: int) -> None:
    p = torus_points(R, d, n)
    Rm, r = R + d / 2, d / 2
    eps = r / Rm
    theta, phi = angles(p, Rm)
    # outer half of the tube, cos phi > 0: area fraction
    #   int_{-pi/2}^{pi/2} (Rm + r cos phi) dphi / (2 pi Rm) = 1/2 + r / (pi Rm)
    outer = np.mean(np.cos(phi) > 0)
    assert abs(outer - (0.5 + r / (math.pi * Rm))) <= 2.0 / n
    # histogram of phi against the area-weighted density (1 + eps cos phi) / 2 pi:
    # the construction stratifies the area CDF, so every bin is within one point
    edges = np.linspace(0, 2 * math.pi, 13)
    counts, _ = np.histogram(np.mod(phi, 2 * math.pi), bins=edges)
    expected = n * np.diff(area_cdf(edges, eps))
    assert np.max(np.abs(counts - expected)) <= 1.5
    # theta is uniform
    counts, _ = np.histogram(theta, bins=8, range=(-math.pi, math.pi))
    assert np.max(np.abs(counts - n / 8)) <= max(3.0, 0.05 * n / 8)


def test_uniform_by_area_in_space() -> None:
    """Fraction of points in half-spaces matches the area fraction (independent quadrature)."""
    R, d, n = 1.0, 0.8, 4000
    Rm, r = R + d / 2, d / 2
    p = torus_points(R, d, n)
    t, f = np.meshgrid(
        np.linspace(0, 2 * math.pi, 1200, endpoint=False),
        np.linspace(0, 2 * math.pi, 1200, endpoint=False),
        indexing="ij",
    )
    rho = Rm + r * np.cos(f)
    q = np.stack((rho * np.cos(t), rho * np.sin(t), r * np.sin(f)), -1).reshape(-1, 3)
    w = rho.ravel() / rho.sum()
    rng = np.random.default_rng(7)
    for _ in range(6):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        offset = rng.uniform(-0.6, 0.6) * Rm
        area_fraction = w[q @ direction > offset].sum()
        assert np.mean(p @ direction > offset) == pytest.approx(area_fraction, abs=0.01)


@pytest.mark.parametrize(("R", "d", "n"), CASES)
def test_even_spacing(R: float, d: float, n: int) -> None:
    p = torus_points(R, d, n)
    dist, _ = cKDTree(p).query(p, k=2)
    nn = dist[:, 1]
    spacing = mean_point_spacing(R, d, n)
    assert 0.7 < nn.mean() / spacing < 1.3
    assert nn.min() / nn.mean() > 0.9  # even, not random (random gives ~0.05)
    assert nn.max() / nn.mean() < 1.1


def test_deterministic_and_seed_rotates() -> None:
    a = torus_points(1.0, 0.5, 300)
    assert np.array_equal(a, torus_points(1.0, 0.5, 300))
    b = torus_points(1.0, 0.5, 300, seed=3)
    assert not np.allclose(a, b)
    # same pattern, rotated about the ring axis
    assert np.allclose(np.sort(a[:, 2]), np.sort(b[:, 2]))
    ang = np.arctan2(b[:, 1], b[:, 0]) - np.arctan2(a[:, 1], a[:, 0])
    assert np.allclose(np.mod(ang - ang[0] + 1, 2 * math.pi), 1.0)


@pytest.mark.parametrize(
    ("R", "d", "n"),
    [(0.0, 1.0, 10), (-1.0, 1.0, 10), (1.0, 0.0, 10), (1.0, -0.1, 10), (1.0, 0.1, 0)],
)
def test_torus_points_refuses(R: float, d: float, n: int) -> None:
    with pytest.raises(GeometryError):
        torus_points(R, d, n)


def test_ring_frame() -> None:
    rng = np.random.default_rng(1)
    normals = np.vstack([rng.normal(size=(50, 3)), np.eye(3), -np.eye(3), [[1, 1e-9, 0]]])
    frames = ring_frames(normals)
    for nrm, rot in zip(normals, frames, strict=True):
        unit = nrm / np.linalg.norm(nrm)
        assert np.allclose(rot.T @ rot, np.eye(3), atol=1e-12)
        assert np.linalg.det(rot) == pytest.approx(1.0)
        assert np.allclose(rot @ [0, 0, 1], unit)
        assert np.allclose(ring_frame(nrm), rot)
    with pytest.raises(GeometryError):
        ring_frame([0, 0, 0])


def test_place_ring() -> None:
    local = torus_points(1.0, 0.4, 200)
    centre, normal = np.array([1.0, -2.0, 3.0]), np.array([0.0, 1.0, 1.0]) / math.sqrt(2)
    p = place_ring(local, centre, normal)
    q = p - centre
    assert np.allclose(q.mean(axis=0), 0.0, atol=0.02)
    # the ring plane passes through the centre with the given normal: axial spread = tube
    assert np.max(np.abs(q @ normal)) <= 0.2 + 1e-12
    assert np.allclose(np.linalg.norm(q, axis=1), np.linalg.norm(local, axis=1))
