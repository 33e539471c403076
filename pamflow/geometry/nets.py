"""Crystal nets on which rings sit, as data: a new net is a table entry, not new code.

Each node of a net carries one ring that lies in the plane of that node's edges. The edge
rule is the same for every net: two rings are catenated iff their centres are one edge
length L apart and the edge vector lies in both ring planes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from .errors import GeometryError

EDGE_LENGTH_RTOL = 1e-6
"""Relative tolerance on |c_i - c_j| = L for an edge."""

IN_PLANE_TOL = 1e-6
"""Tolerance on |e_hat . n| (unit edge vector against unit normal) for an edge."""


def _unit_rows(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Net:
    """A cubic crystal net with one ring per site.

    ``sites``: (k, 3) fractional coordinates in the cubic cell of parameter a.
    ``normals``: (k, 3) unit ring normals (sign irrelevant).
    ``edge_factor``: L/a, nearest-neighbour (edge) distance over cell parameter.
    eq=False keeps instances hashable by identity although they hold arrays.
    """

    name: str
    sites: np.ndarray
    normals: np.ndarray
    edge_factor: float
    description: str = field(default="")

    def __post_init__(self) -> None:
        sites = np.asarray(self.sites, dtype=float)
        normals = np.asarray(self.normals, dtype=float)
        if sites.ndim != 2 or sites.shape[1] != 3 or sites.shape != normals.shape:
            raise GeometryError(f"net {self.name}: sites and normals must both be (k, 3)")
        if not self.edge_factor > 0:
            raise GeometryError(f"net {self.name}: edge_factor must be > 0")
        object.__setattr__(self, "sites", _frozen(sites))
        object.__setattr__(self, "normals", _frozen(_unit_rows(normals)))
        object.__setattr__(self, "edge_factor", float(self.edge_factor))


def net_edges(centres: np.ndarray, normals: np.ndarray, L: float) -> np.ndarray:
    """Edges (E, 2) int, i < j, sorted: pairs at distance L whose edge lies in both planes.

    Uses a KD-tree, so it scales to large lattices; L is in the same units as ``centres``.
    """
    centres = np.asarray(centres, dtype=float)
    if len(centres) < 2:
        return np.zeros((0, 2), dtype=int)
    normals = _unit_rows(normals)
    pairs = cKDTree(centres).query_pairs(L * (1.0 + EDGE_LENGTH_RTOL), output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=int)
    i, j = pairs[:, 0], pairs[:, 1]
    e = centres[j] - centres[i]
    dist = np.linalg.norm(e, axis=1)
    e_hat = e / dist[:, None]
    keep = (
        (np.abs(dist - L) <= EDGE_LENGTH_RTOL * L)
        & (np.abs(np.einsum("ij,ij->i", e_hat, normals[i])) < IN_PLANE_TOL)
        & (np.abs(np.einsum("ij,ij->i", e_hat, normals[j])) < IN_PLANE_TOL)
    )
    edges = np.sort(pairs[keep], axis=1)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    return edges[order].astype(int)


_h = 0.5

J4 = Net(
    name="J4",
    sites=np.array([[0, _h, _h], [_h, 0, _h], [_h, _h, 0], [_h, 0, 0], [0, _h, 0], [0, 0, _h]]),
    normals=np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
    edge_factor=0.5,
    description=(
        "NbO net: 6 rings per cubic cell, square-planar nodes, each ring catenated with 4 "
        "neighbours; L = a/2"
    ),
)

T6 = Net(
    name="T6",
    sites=np.array([[0, 0, 0], [_h, _h, 0], [_h, 0, _h], [0, _h, _h]]),
    normals=np.array([[1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]]),
    edge_factor=1.0 / math.sqrt(2.0),
    description=(
        "polybenzene: ring centres on fcc (4 per cubic cell), normals along the four <111>, "
        "each ring catenated with the 6 fcc neighbours in its plane; L = a/sqrt(2)"
    ),
)

NETS: dict[str, Net] = {net.name: net for net in (J4, T6)}


def get_net(name: str | Net) -> Net:
    """Look up a net by name (case-insensitive); a Net passes through unchanged."""
    if isinstance(name, Net):
        return name
    for key, net in NETS.items():
        if str(name).strip().lower() == key.lower():
            return net
    raise GeometryError(f"unknown net {name!r}; known nets: {', '.join(sorted(NETS))}")
