"""Nets as data: site tables, the edge rule and the registry."""

import math

import numpy as np
import pytest

from pamflow.geometry import J4, NETS, T6, GeometryError, Net, get_net, net_edges


def infinite_patch(net: Net, m: int = 2, a: float = 1.0) -> tuple[np.ndarray, np.ndarray, int]:
    """Sites of cells -m..m; returns centres, normals and how many rings the origin cell has."""
    r = range(-m, m + 1)
    cells = [(0, 0, 0)] + [(i, j, k) for i in r for j in r for k in r if (i, j, k) != (0, 0, 0)]
    centres = np.concatenate([(np.array(c) + net.sites) * a for c in cells])
    normals = np.tile(net.normals, (len(cells), 1))
    return centres, normals, len(net.sites)


def test_registry() -> None:
    assert set(NETS) == {"J4", "T6"}
    assert get_net("J4") is J4
    assert get_net("t6") is T6
    assert get_net(T6) is T6
    with pytest.raises(GeometryError, match=r"unknown net 'K9'.*J4, T6"):
        get_net("K9")


@pytest.mark.parametrize(("net", "k", "factor"), [(J4, 6, 0.5), (T6, 4, 1 / math.sqrt(2))])
def test_tables(net: Net, k: int, factor: float) -> None:
    assert net.sites.shape == net.normals.shape == (k, 3)
    assert np.allclose(np.linalg.norm(net.normals, axis=1), 1.0)
    assert net.edge_factor == pytest.approx(factor)
    assert not net.sites.flags.writeable
    assert net.description


@pytest.mark.parametrize(("net", "links"), [(J4, 4), (T6, 6)])
def test_each_ring_links_its_plane_neighbours(net: Net, links: int) -> None:
    a = 2.0
    centres, normals, k = infinite_patch(net, a=a)
    L = net.edge_factor * a
    edges = net_edges(centres, normals, L)
    assert np.all(edges[:, 0] < edges[:, 1])
    e = centres[edges[:, 1]] - centres[edges[:, 0]]
    assert np.allclose(np.linalg.norm(e, axis=1), L)
    for side in (0, 1):
        assert np.allclose(np.einsum("ij,ij->i", e, normals[edges[:, side]]), 0.0, atol=1e-12)
    degree = np.bincount(edges.ravel(), minlength=len(centres))
    assert np.all(degree[:k] == links)
    # nearest-neighbour distance of the net is L: nothing closer
    from scipy.spatial import cKDTree

    dist, _ = cKDTree(centres).query(centres[:k], k=2)
    assert np.allclose(dist[:, 1], L)


def test_edge_rule_needs_both_planes() -> None:
    centres = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5], [5.5, 5, 5]])
    normals = np.array([[0.0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, 1], [0, 0, 1]])
    edges = net_edges(centres, normals, 1.0)
    # 0-1 (e = x) and 0-2 (e = y) lie in both planes; 1-2 is sqrt(2) apart, 3-4 only 0.5
    assert edges.tolist() == [[0, 1], [0, 2]]
    normals[2] = [0, 1, 0]  # now e = y is along ring 2's normal: not in its plane
    assert net_edges(centres, normals, 1.0).tolist() == [[0, 1]]
    assert net_edges(centres, normals, 1.0 + 1e-5).tolist() == []
    assert net_edges(centres[:1], normals[:1], 1.0).shape == (0, 2)


def test_custom_net_is_data() -> None:
    square = Net(
        "square",
        sites=[[0, 0, 0]],
        normals=[[0, 0, 2]],
        edge_factor=1.0,
        description="rings in one plane",
    )
    assert np.allclose(square.normals, [[0, 0, 1]])
    with pytest.raises(GeometryError):
        Net("bad", sites=[[0, 0, 0]], normals=[[0, 0, 1], [1, 0, 0]], edge_factor=1.0)
