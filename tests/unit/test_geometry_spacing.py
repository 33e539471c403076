"""Centreline clearance and the clearance-maximising edge length of each net."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize

from pamflow.geometry import (
    J4,
    T6,
    best_edge_ratio,
    build_lattice,
    centreline_clearance,
    max_d_over_R,
    net_clearance,
    ring_frame,
)


def brute_force_distance(c: np.ndarray, n: np.ndarray, Rm: float) -> float:
    """Independent reference: 2-D grid over both angles, then Nelder-Mead."""
    f0, f1 = ring_frame(n[0]), ring_frame(n[1])

    def dist(t: np.ndarray) -> float:
        p = c[0] + Rm * (f0[:, 0] * np.cos(t[0]) + f0[:, 1] * np.sin(t[0]))
        q = c[1] + Rm * (f1[:, 0] * np.cos(t[1]) + f1[:, 1] * np.sin(t[1]))
        return float(np.linalg.norm(p - q))

    g = np.linspace(0, 2 * math.pi, 240, endpoint=False)
    t0, t1 = np.meshgrid(g, g, indexing="ij")
    p = c[0] + Rm * (np.cos(t0)[..., None] * f0[:, 0] + np.sin(t0)[..., None] * f0[:, 1])
    q = c[1] + Rm * (np.cos(t1)[..., None] * f1[:, 0] + np.sin(t1)[..., None] * f1[:, 1])
    k = np.unravel_index(np.argmin(np.linalg.norm(p - q, axis=-1)), t0.shape)
    res = minimize(
        dist,
        [g[k[0]], g[k[1]]],
        method="Nelder-Mead",
        options={"xatol": 1e-12, "fatol": 1e-15, "maxiter": 5000},
    )
    return float(res.fun)


def test_simple_pairs() -> None:
    z = np.array([[0.0, 0, 1], [0, 0, 1]])
    # coaxial parallel circles h apart
    assert centreline_clearance([[0, 0, 0], [0, 0, 0.3]], z, 1.0) == pytest.approx(0.3, rel=1e-9)
    # coplanar circles, centres D > 2 Rm apart
    assert centreline_clearance([[0, 0, 0], [2.5, 0, 0]], z, 1.0) == pytest.approx(0.5, rel=1e-9)
    # intersecting (coplanar, centres Rm apart)
    assert centreline_clearance([[0, 0, 0], [1, 0, 0]], z, 1.0) == pytest.approx(0.0, abs=1e-9)
    # perpendicular Hopf link with centres Rm apart: every point of one circle is exactly
    # Rm from the other, (|1 + cos t| - 1)^2 + sin^2 t = 1
    d = centreline_clearance([[0, 0, 0], [1, 0, 0]], [[0, 0, 1], [0, 1, 0]], 1.0)
    assert d == pytest.approx(1.0, rel=1e-9)
    assert centreline_clearance([[0, 0, 0], [9, 0, 0]], z, 1.0) == math.inf


def test_random_pairs_against_brute_force() -> None:
    rng = np.random.default_rng(0)
    for _ in range(6):
        c = rng.normal(size=(2, 3))
        n = rng.normal(size=(2, 3))
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        got = centreline_clearance(c, n, 1.0, pairs=[[0, 1]])
        assert got == pytest.approx(brute_force_distance(c, n, 1.0), rel=1e-8, abs=1e-10)


def test_best_edge_ratio_j4() -> None:
    ratio, c = best_edge_ratio("J4")
    # DESIGN.md: L = sqrt(2) Rm, clearance (2 - sqrt(2)) Rm
    assert ratio == pytest.approx(math.sqrt(2), abs=1e-6)
    assert c == pytest.approx(2 - math.sqrt(2), abs=1e-6)
    assert max_d_over_R("J4") == pytest.approx(2 * math.sqrt(2) - 2, abs=1e-6)  # 0.828
    assert max_d_over_R(J4) == pytest.approx(0.83, abs=0.005)


def test_best_edge_ratio_t6() -> None:
    ratio, c = best_edge_ratio("T6")
    # DESIGN.md: L ~ 1.58 Rm, clearance ~ 0.42 Rm; measured: 1 + 1/sqrt(3) and 1 - 1/sqrt(3)
    assert ratio == pytest.approx(1.58, abs=0.005)
    assert c == pytest.approx(0.42, abs=0.005)
    assert ratio == pytest.approx(1 + 1 / math.sqrt(3), abs=1e-6)
    assert c == pytest.approx(1 - 1 / math.sqrt(3), abs=1e-6)
    assert max_d_over_R(T6) == pytest.approx(4 - 2 * math.sqrt(3), abs=1e-6)  # 0.536
    assert max_d_over_R("T6") == pytest.approx(0.53, abs=0.01)


@pytest.mark.parametrize("net", ["J4", "T6"])
def test_optimum_is_a_maximum(net: str) -> None:
    ratio, c = best_edge_ratio(net)
    assert net_clearance(net, ratio) == pytest.approx(c, abs=1e-9)
    for x in (1.05, ratio - 0.05, ratio + 0.05, 1.95):
        assert net_clearance(net, x) < c


@pytest.mark.parametrize(("net", "cells"), [("J4", (2, 2, 2)), ("T6", (3, 3, 3))])
def test_finite_lattice_clearance_matches_net(net: str, cells: tuple) -> None:
    lat = build_lattice(net, 1.0e-3, 0.2e-3, cells=cells)
    c = centreline_clearance(lat.centres, lat.normals, lat.Rm)
    assert c / lat.Rm == pytest.approx(best_edge_ratio(net)[1], rel=1e-6)
