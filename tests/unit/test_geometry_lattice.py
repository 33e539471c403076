"""Finite lattices: counts, links, shapes, placement, refusals, points."""

import math

import numpy as np
import pytest
from scipy.spatial.distance import cdist

from pamflow.geometry import (
    GeometryError,
    Lattice,
    best_edge_ratio,
    build_lattice,
    max_d_over_R,
    min_interring_point_distance,
    ring_points,
)

R, D = 1.0e-3, 0.3e-3  # a ring in metres


def interior(lat: Lattice) -> np.ndarray:
    """Rings farther than L + tolerance from the bounding box of all centres."""
    lo, hi = lat.centres.min(axis=0), lat.centres.max(axis=0)
    margin = lat.L * 1.01
    return np.all((lat.centres > lo + margin) & (lat.centres < hi - margin), axis=1)


@pytest.mark.parametrize(("n", "rings"), [(3, 162), (4, 384)])
def test_j4_whole_cells(n: int, rings: int) -> None:
    lat = build_lattice("J4", R, D, cells=(n, n, n))
    assert lat.n_rings == rings
    assert lat.dropped == 0  # every whole-cell J4 ring keeps at least 2 links
    links = lat.links_per_ring()
    assert links.max() == 4 and links.min() >= 2
    assert np.all(links[interior(lat)] == 4)
    assert interior(lat).sum() > 0


@pytest.mark.parametrize("n", [2, 3, 4])
def test_t6_whole_cells(n: int) -> None:
    lat = build_lattice("T6", R, D, cells=(n, n, n))
    # 4 rings per cell are generated; the 4 at the cell-(0,0,0) corner have all six
    # in-plane neighbours outside the cuboid and are dropped
    assert lat.n_rings + lat.dropped == 4 * n**3
    assert lat.dropped == 4
    links = lat.links_per_ring()
    assert links.min() >= 1 and links.max() == 6
    if n >= 3:
        assert interior(lat).sum() > 0
        assert np.all(links[interior(lat)] == 6)


def test_t6_single_cell_has_no_links() -> None:
    with pytest.raises(GeometryError, match="no catenated rings"):
        build_lattice("T6", R, D, cells=(1, 1, 1))


@pytest.mark.parametrize("net", ["J4", "T6"])
def test_edges(net: str) -> None:
    lat = build_lattice(net, R, D, cells=(3, 3, 3))
    e = lat.edges
    assert e.dtype.kind == "i" and np.all(e[:, 0] < e[:, 1]) and e.max() < lat.n_rings
    vec = lat.centres[e[:, 1]] - lat.centres[e[:, 0]]
    assert np.allclose(np.linalg.norm(vec, axis=1), lat.L)
    assert np.allclose(np.einsum("ij,ij->i", vec, lat.normals[e[:, 0]]), 0, atol=1e-15)
    assert np.allclose(np.einsum("ij,ij->i", vec, lat.normals[e[:, 1]]), 0, atol=1e-15)
    assert lat.L == pytest.approx(best_edge_ratio(net)[0] * lat.Rm)
    assert lat.a == pytest.approx(lat.L / {"J4": 0.5, "T6": 1 / math.sqrt(2)}[net])
    i = int(np.argmax(lat.links_per_ring()))
    nb = lat.neighbours(i)
    assert len(nb) == lat.links_per_ring()[i] and nb == sorted(nb)
    assert all(i in lat.neighbours(j) for j in nb)


def test_placement_on_floor() -> None:
    lat = build_lattice("T6", R, D, cells=(3, 3, 3))
    lo, hi = lat.surface_extent()
    assert lo[2] == pytest.approx(0.0, abs=1e-15)
    assert lo[0] == pytest.approx(-hi[0]) and lo[1] == pytest.approx(-hi[1])
    # the sampled surface agrees: nothing below the floor, lowest point close to it
    z = ring_points(lat, 400)[:, 2]
    assert z.min() >= -1e-15 and z.min() < 0.05 * D
    # lowest point of one ring: c_z - Rm sqrt(1 - n_z^2) - d/2
    low = lat.centres[:, 2] - lat.Rm * np.sqrt(1 - lat.normals[:, 2] ** 2) - lat.d / 2
    assert low.min() == pytest.approx(0.0, abs=1e-15)
    up = lat.place_on_floor(2e-3)
    assert up.surface_extent()[0][2] == pytest.approx(2e-3)
    assert np.array_equal(up.edges, lat.edges) and up.n_rings == lat.n_rings
    moved = lat.translated([1.0, 0.0, 0.0])
    assert np.allclose(moved.centres - lat.centres, [1.0, 0.0, 0.0])


def test_boxes_union_and_dedup() -> None:
    t_shape = [((0, 0, 0), (3, 1, 1)), ((1, 0, 1), (2, 1, 3))]
    lat = build_lattice("J4", R, D, boxes=t_shape)
    assert lat.n_rings + lat.dropped == 6 * 5
    overlapping = [((0, 0, 0), (2, 2, 2)), ((1, 1, 1), (3, 3, 3))]
    lat = build_lattice("J4", R, D, boxes=overlapping)
    assert lat.n_rings + lat.dropped == 6 * 15  # 8 + 8 cells sharing one
    same = build_lattice("J4", R, D, boxes=[((0, 0, 0), (3, 3, 3))])
    whole = build_lattice("J4", R, D, cells=(3, 3, 3))
    assert np.allclose(same.centres, whole.centres) and np.array_equal(same.edges, whole.edges)


def test_trim() -> None:
    whole = build_lattice("J4", R, D, cells=(4, 4, 4))
    a = whole.a
    lo, hi = np.zeros(3), np.array([2.0, 2.0, 1.0]) * a
    trimmed = build_lattice("J4", R, D, cells=(4, 4, 4), trim=(lo, hi))
    # net coordinates of the untrimmed rings: sites (c + f) a; count the box by hand
    r = range(4)
    from pamflow.geometry import J4

    frac = np.array([(i, j, k) + s for i in r for j in r for k in r for s in J4.sites])
    inside = np.all((frac >= 0) & (frac <= [2, 2, 1]), axis=1).sum()
    assert trimmed.n_rings + trimmed.dropped == inside
    # trim alone generates the cells it needs
    alone = build_lattice("J4", R, D, trim=(lo, hi))
    assert alone.n_rings == trimmed.n_rings and alone.dropped == trimmed.dropped
    assert np.allclose(np.sort(alone.centres, axis=0), np.sort(trimmed.centres, axis=0))


def test_dropping_reindexes() -> None:
    # a thin slab trimmed so some rings lose every partner
    whole = build_lattice("T6", R, D, cells=(3, 3, 3))
    lat = build_lattice("T6", R, D, cells=(3, 3, 3), trim=((0, 0, 0), (9, 9, 0.6 * whole.a)))
    assert lat.dropped > 0
    assert lat.links_per_ring().min() >= 1
    assert lat.edges.max() < lat.n_rings


def test_custom_edge_length() -> None:
    Rm = R + D / 2
    lat = build_lattice("J4", R, D, cells=(2, 2, 2), edge_length=1.3 * Rm)
    assert lat.L == pytest.approx(1.3 * Rm) and lat.a == pytest.approx(2.6 * Rm)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"net": "K9"}, r"unknown net 'K9'; known nets: J4, T6"),
        ({"R": 0.0}, r"R must be > 0"),
        ({"R": -1e-3}, r"R must be > 0"),
        ({"d": 0.0}, r"d must be > 0"),
        ({"d": -1e-4}, r"d must be > 0"),
        ({"edge_length": 2 * (R + D / 2)}, r"must lie in \(0, 2 Rm\)"),
        ({"edge_length": 3e-3}, r"must lie in \(0, 2 Rm\)"),
        ({"edge_length": 0.0}, r"must lie in \(0, 2 Rm\)"),
        ({"edge_length": 1.05 * (R + D / 2)}, r"tubes overlap"),
        ({"d": 0.9e-3}, r"d/R = 0.9 exceeds the J4 limit 0.8284"),
        ({"net": "T6", "d": 0.54e-3}, r"d/R = 0.54 exceeds the T6 limit 0.5359"),
        ({"cells": None}, r"give the lattice shape"),
        ({"cells": (0, 1, 1)}, r"cells must be three positive integers"),
        ({"cells": None, "boxes": [((0, 0, 0), (1, 0, 1))]}, r"empty"),
        ({"trim": ((0, 0, 0), (1e-3, -1e-3, 1e-3))}, r"trim box needs finite hi > lo"),
        ({"trim": ((0, 0), (1e-3, 1e-3))}, r"trim is"),
    ],
)
def test_refusals(kwargs: dict, match: str) -> None:
    args = {"net": "J4", "R": R, "d": D, "cells": (2, 2, 2)} | kwargs
    net, r, d = args.pop("net"), args.pop("R"), args.pop("d")
    with pytest.raises(GeometryError, match=match):
        build_lattice(net, r, d, **args)


@pytest.mark.parametrize("net", ["J4", "T6"])
def test_limit_is_sharp(net: str) -> None:
    limit = max_d_over_R(net)
    build_lattice(net, R, 0.999 * limit * R, cells=(2, 2, 2))
    with pytest.raises(GeometryError, match=f"exceeds the {net} limit"):
        build_lattice(net, R, 1.001 * limit * R, cells=(2, 2, 2))


def test_ring_points_layout() -> None:
    lat = build_lattice("J4", R, D, cells=(2, 2, 2))
    Np = 120
    pts = ring_points(lat, Np)
    assert pts.shape == (lat.n_rings * Np, 3)
    blocks = pts.reshape(lat.n_rings, Np, 3)
    assert np.allclose(blocks.mean(axis=1), lat.centres, atol=0.02 * D)
    axial = np.einsum("nki,ni->nk", blocks - lat.centres[:, None], lat.normals)
    assert np.max(np.abs(axial)) <= D / 2 * (1 + 1e-12)


def test_min_interring_point_distance_brute_force() -> None:
    lat = build_lattice("J4", R, D, cells=(1, 1, 1))
    Np = 60
    pts = ring_points(lat, Np)
    ring = np.arange(len(pts)) // Np
    full = cdist(pts, pts)
    full[ring[:, None] == ring[None, :]] = np.inf
    assert min_interring_point_distance(pts, Np) == pytest.approx(full.min())
    assert min_interring_point_distance(pts[:Np], Np) == math.inf
