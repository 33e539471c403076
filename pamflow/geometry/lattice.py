"""Build a finite lattice of catenated rings: which rings, where, and which pairs are linked.

Lengths are in metres. A lattice is generated in net coordinates (cell (0, 0, 0) at the
origin, where ``trim`` boxes are given), then placed with its lowest ring-surface point on
z = 0 and its x/y extent centred on the origin, ready to drop onto a floor.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from .errors import GeometryError
from .nets import Net, get_net, net_edges
from .spacing import best_edge_ratio, max_d_over_R, net_clearance
from .torus import _check_ring, centreline_radius, place_rings, torus_points

_MAX_CELLS = 10_000_000  # guard against a trim box in the wrong units

CellBox = tuple[tuple[int, int, int], tuple[int, int, int]]


@dataclass
class Lattice:
    """A finite set of rings on a net: poses, ring size and catenation edges.

    ``centres`` (N, 3) and ``normals`` (N, 3, unit) in m; ``edges`` (E, 2) int, i < j,
    0-based; ``a`` cell parameter and ``L`` edge length (m); ``R`` inner radius and ``d``
    tube thickness (m); ``dropped`` counts rings removed because they had no link.
    """

    net: str
    a: float
    L: float
    R: float
    d: float
    centres: np.ndarray
    normals: np.ndarray
    edges: np.ndarray
    dropped: int = 0

    @property
    def Rm(self) -> float:
        """Centreline radius R + d/2 (m)."""
        return centreline_radius(self.R, self.d)

    @property
    def n_rings(self) -> int:
        return int(len(self.centres))

    @property
    def n_edges(self) -> int:
        return int(len(self.edges))

    def links_per_ring(self) -> np.ndarray:
        """Number of catenated partners of each ring, (N,) int."""
        return np.bincount(self.edges.ravel(), minlength=self.n_rings)

    def neighbours(self, i: int) -> list[int]:
        """Rings catenated with ring ``i``, sorted."""
        e = self.edges
        return sorted(int(x) for x in np.concatenate((e[e[:, 0] == i, 1], e[e[:, 1] == i, 0])))

    def surface_extent(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) (3,) bounding box of all ring surfaces (m).

        A circle of radius Rm with unit normal n reaches Rm sqrt(1 - n_k^2) from its centre
        along axis k; the tube adds d/2.
        """
        reach = self.Rm * np.sqrt(np.clip(1.0 - self.normals**2, 0.0, None)) + self.d / 2.0
        return (self.centres - reach).min(axis=0), (self.centres + reach).max(axis=0)

    def translated(self, shift: Sequence[float] | np.ndarray) -> Lattice:
        """A copy moved rigidly by ``shift`` (3,) m."""
        shift = np.asarray(shift, dtype=float).reshape(3)
        return dataclasses.replace(self, centres=self.centres + shift)

    def place_on_floor(self, clearance: float = 0.0) -> Lattice:
        """A copy with x/y extent centred on 0 and its lowest surface point at z = clearance."""
        lo, hi = self.surface_extent()
        shift = np.array([-(lo[0] + hi[0]) / 2.0, -(lo[1] + hi[1]) / 2.0, clearance - lo[2]])
        return self.translated(shift)


def _cell_indices(cells, boxes, trim, a: float, sites: np.ndarray) -> np.ndarray:
    """Integer cell offsets (M, 3) to populate, from whole cells, a box union or a trim box."""
    blocks: list[np.ndarray] = []

    def box(lo, hi) -> np.ndarray:
        lo = [int(x) for x in lo]
        hi = [int(x) for x in hi]
        if any(h <= lo_ for lo_, h in zip(lo, hi, strict=True)):
            raise GeometryError(f"cell box {lo}..{hi} is empty (half-open ranges need hi > lo)")
        count = math.prod(h - lo_ for lo_, h in zip(lo, hi, strict=True))
        if count > _MAX_CELLS:
            raise GeometryError(f"cell box {lo}..{hi} has {count} cells, more than {_MAX_CELLS}")
        ranges = [np.arange(lo_, h) for lo_, h in zip(lo, hi, strict=True)]
        return np.stack(np.meshgrid(*ranges, indexing="ij"), -1).reshape(-1, 3)

    if cells is not None:
        if len(cells) != 3 or any(int(c) != c or c < 1 for c in cells):
            raise GeometryError(f"cells must be three positive integers, got {cells!r}")
        blocks.append(box((0, 0, 0), cells))
    if boxes is not None:
        if len(boxes) == 0:
            raise GeometryError("boxes is empty")
        for b in boxes:
            if len(b) != 2 or len(b[0]) != 3 or len(b[1]) != 3:
                raise GeometryError(f"a box is ((x0, y0, z0), (x1, y1, z1)), got {b!r}")
            blocks.append(box(b[0], b[1]))
    if not blocks:
        if trim is None:
            raise GeometryError("give the lattice shape: cells, boxes or trim")
        lo, hi = trim
        # a site at fractional f of cell c sits at (c + f) a, f in [fmin, fmax]
        fmin, fmax = sites.min(axis=0), sites.max(axis=0)
        c_lo = np.floor(np.asarray(lo) / a - fmax).astype(int)
        c_hi = np.ceil(np.asarray(hi) / a - fmin).astype(int) + 1
        blocks.append(box(c_lo, c_hi))
    return np.concatenate(blocks)


def _edge_length(net: Net, R: float, d: float, Rm: float, edge_length: float | None) -> float:
    """The edge length: the clearance-maximising one, or the one given; refused if the
    rings could not catenate or their tubes would overlap."""
    if edge_length is None:
        ratio, c = best_edge_ratio(net)
        if c * Rm <= d:
            limit = max_d_over_R(net)
            raise GeometryError(
                f"d/R = {d / R:.4g} exceeds the {net.name} limit {limit:.4g}: tubes of "
                f"thickness d = {d:.4g} m would overlap (best centreline clearance "
                f"{c:.4f} Rm = {c * Rm:.4g} m at L = {ratio:.4f} Rm)"
            )
        return ratio * Rm
    L = float(edge_length)
    if not (np.isfinite(L) and 0.0 < L < 2.0 * Rm):
        raise GeometryError(
            f"edge length L = {L:.4g} m must lie in (0, 2 Rm) = (0, {2 * Rm:.4g} m) for "
            f"rings of centreline radius Rm = {Rm:.4g} m to catenate"
        )
    c = net_clearance(net, L / Rm)
    if c * Rm <= d:
        raise GeometryError(
            f"tubes overlap: at L = {L:.4g} m (L/Rm = {L / Rm:.4f}) the {net.name} "
            f"centreline clearance is {c * Rm:.4g} m = {c:.4f} Rm <= d = {d:.4g} m; "
            f"the best spacing for {net.name} is L/Rm = {best_edge_ratio(net)[0]:.4f}"
        )
    return L


def _trim_box(trim: tuple[Sequence[float], Sequence[float]] | None
              ) -> tuple[np.ndarray, np.ndarray] | None:
    """The trim box as two float 3-vectors, checked (finite, hi > lo)."""
    if trim is None:
        return None
    try:
        lo = np.asarray(trim[0], dtype=float).reshape(3)
        hi = np.asarray(trim[1], dtype=float).reshape(3)
    except (TypeError, ValueError, IndexError) as exc:
        raise GeometryError(f"trim is ((x0, y0, z0), (x1, y1, z1)) in m, got {trim!r}") from exc
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(hi > lo)):
        raise GeometryError(f"trim box needs finite hi > lo, got lo = {lo}, hi = {hi}")
    return lo, hi


def _sites(net: Net, cell_idx: np.ndarray, a: float,
           trim: tuple[np.ndarray, np.ndarray] | None) -> tuple[np.ndarray, np.ndarray]:
    """Ring centres (m) and normals on the given cells: each site once (overlapping boxes
    share cells), in first-occurrence order, only those in the trim box if any."""
    k = len(net.sites)
    frac = (cell_idx[:, None, :] + net.sites[None, :, :]).reshape(-1, 3)
    site_of = np.tile(np.arange(k), len(cell_idx))
    # deduplicate overlapping boxes, keeping first-occurrence order
    _, first = np.unique(np.round(frac * 1e6).astype(np.int64), axis=0, return_index=True)
    first = np.sort(first)
    centres = frac[first] * a
    normals = np.array(net.normals[site_of[first]])
    if trim is not None:
        lo, hi = trim
        tol = 1e-9 * a
        inside = np.all((centres >= lo - tol) & (centres <= hi + tol), axis=1)
        centres, normals = centres[inside], normals[inside]
    return centres, normals


def build_lattice(
    net: str | Net,
    R: float,
    d: float,
    *,
    cells: tuple[int, int, int] | None = None,
    boxes: list[CellBox] | None = None,
    trim: tuple[Sequence[float], Sequence[float]] | None = None,
    edge_length: float | None = None,
) -> Lattice:
    """Build and place a lattice of rings (inner radius R, thickness d, in m) on ``net``.

    Shape: ``cells=(nx, ny, nz)`` whole cells; ``boxes`` a union of half-open integer cell
    ranges ((x0, y0, z0), (x1, y1, z1)) (T-shapes, ladders); ``trim=(lo, hi)`` then keeps
    rings whose centre lies in that box (m, net coordinates: cell (0, 0, 0) at the origin;
    alone, it generates enough cells to fill the box). Both cells and boxes may be given;
    their union is used. Edge length: the clearance-maximising ``best_edge_ratio * Rm``
    unless ``edge_length`` is given.

    Refuses (GeometryError) rings with R <= 0 or d <= 0, an edge length outside (0, 2 Rm)
    (rings that far apart cannot catenate) and geometries whose tubes would overlap
    (centreline clearance of the net <= d). Rings left without any link are dropped and
    counted in ``dropped``. The result stands on z = 0, centred in x and y.
    """
    net = get_net(net)
    _check_ring(R, d)
    R, d = float(R), float(d)
    L = _edge_length(net, R, d, centreline_radius(R, d), edge_length)
    a = L / net.edge_factor
    box = _trim_box(trim)
    centres, normals = _sites(net, _cell_indices(cells, boxes, box, a, net.sites), a, box)

    edges = net_edges(centres, normals, L)
    # Removing a ring with no link changes no other ring's degree, so one pass is final.
    degree = np.bincount(edges.ravel(), minlength=len(centres))
    keep = degree > 0
    if not keep.any():
        raise GeometryError(
            f"no catenated rings in this {net.name} shape ({len(centres)} rings, none linked)"
        )
    new_index = np.cumsum(keep) - 1
    lattice = Lattice(
        net=net.name,
        a=a,
        L=L,
        R=R,
        d=d,
        centres=centres[keep],
        normals=normals[keep],
        edges=new_index[edges],
        dropped=int((~keep).sum()),
    )
    return lattice.place_on_floor(0.0)


def ring_points(lattice: Lattice, Np: int, phases: np.ndarray | None = None) -> np.ndarray:
    """Surface points of every ring, (N * Np, 3) m; ring i owns rows i*Np .. (i+1)*Np - 1,
    turned by `phases[i]` (rad) about its own axis if given."""
    return place_rings(torus_points(lattice.R, lattice.d, Np), lattice.centres, lattice.normals,
                       phases)


@dataclass(frozen=True)
class Realisation:
    """One replica of a lattice: every ring's points turned about its own axis by a random
    phase (the points are an arbitrary sampling of the torus surface), and every ring centre
    moved by a random vector inside a ball of radius `jitter` x half the smallest surface gap
    between rings (an imperfect assembly that keeps every gap >= (1 - jitter) of the built
    one, so the catenation and the start-gap check hold)."""

    seed: int
    jitter: float
    phases: np.ndarray  # (N,) rad
    shifts: np.ndarray  # (N, 3) m


def realise(lattice: Lattice, Np: int, seed: int, jitter: float) -> Realisation:
    """The replica of `lattice` drawn with `seed` (numpy's default generator)."""
    if not 0.0 <= jitter < 1.0:
        raise GeometryError(f"replica jitter must be in [0, 1), got {jitter}")
    rng = np.random.default_rng(seed)
    n = lattice.n_rings
    phases = rng.uniform(0.0, 2.0 * math.pi, n)
    gap = min_interring_point_distance(ring_points(lattice, Np, phases), Np)
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    radius = 0.5 * jitter * gap * rng.uniform(0.0, 1.0, n) ** (1.0 / 3.0)  # uniform in a ball
    return Realisation(seed=seed, jitter=jitter, phases=phases,
                       shifts=direction * radius[:, None])


def min_interring_point_distance(points: np.ndarray, Np: int) -> float:
    """Smallest distance between two points of different rings (ring = consecutive Np rows).

    Queries the k nearest neighbours of every point, doubling k only for the points whose
    k neighbours all lie in their own ring yet could still beat the best distance found.
    """
    points = np.asarray(points, dtype=float)
    ring = np.arange(len(points)) // int(Np)
    if ring[-1] == 0:
        return math.inf
    tree = cKDTree(points)
    todo = np.arange(len(points))
    best = math.inf
    k = 8
    while len(todo):
        kk = min(k, len(points))
        dist, idx = tree.query(points[todo], k=kk)
        other = ring[idx] != ring[todo][:, None]
        found = other.any(axis=1)
        if found.any():
            first = np.argmax(other[found], axis=1)
            best = min(best, float(dist[found][np.arange(found.sum()), first].min()))
        # unresolved points can only matter if their k-th neighbour is still closer than best
        todo = todo[~found & (dist[:, -1] < best)]
        if kk == len(points):
            break
        k *= 4
    return best


def lattice_from_spec(spec) -> Lattice:  # type: ignore[no-untyped-def]
    """The lattice a scene's `LatticeSpec` (pamflow.scene) describes: net, ring size, shape."""
    return build_lattice(
        spec.topology,
        spec.R,
        spec.d,
        cells=spec.cells,
        boxes=list(spec.boxes) if spec.boxes else None,
        trim=spec.trim,
        edge_length=spec.edge_length,
    )
