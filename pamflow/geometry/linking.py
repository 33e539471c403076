"""Catenation check: Gauss linking numbers of ring centrelines.

Used twice: on the built lattice (every edge must be linked once, nothing else linked) and on
ring poses recovered from a trajectory, where rings that slipped through each other show up
as a changed linking number. The latter poses are noisy, so nothing here assumes a perfect
lattice: linking numbers are computed from the poses and rounded, and the distance from an
integer is reported.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from .torus import ring_frame, ring_frames

_CHUNK_ELEMENTS = 300_000  # segment pairs evaluated per numpy batch (memory bound)


def circle_polyline(
    centre: np.ndarray, normal: np.ndarray, radius: float, n: int = 64
) -> np.ndarray:
    """Closed polyline (n, 3) of a circle; the closing segment n-1 -> 0 is implicit."""
    t = 2.0 * math.pi * np.arange(int(n)) / int(n)
    local = np.column_stack((radius * np.cos(t), radius * np.sin(t), np.zeros_like(t)))
    return local @ ring_frame(normal).T + np.asarray(centre, dtype=float)


def _linking_batch(c1: np.ndarray, c2: np.ndarray) -> np.ndarray:
    """Linking numbers of P polyline pairs: c1 (P, n, 3), c2 (P, m, 3) -> (P,).

    Exact segment-pair formula of Klenin & Langowski (Biopolymers 54, 307, 2000): the Gauss
    integral over segments (r1 -> r2) and (r3 -> r4) is the signed solid angle of the
    quadrilateral they span, Omega = sign(((r4 - r3) x (r2 - r1)) . r13) * [asin(n1.n2)
    + asin(n2.n3) + asin(n3.n4) + asin(n4.n1)], with n1..n4 the unit normals r13 x r14,
    r14 x r24, r24 x r23, r23 x r13. Summed over all segment pairs of two closed polylines
    it is an integer up to rounding, however coarse the polylines.

    The four face normals of neighbouring segment pairs are shared: with D[a, b] =
    c2[b] - c1[a], U = unit(D[a, b] x D[a, b+1]) and V = unit(D[a, b] x D[a+1, b]) give
    n1 = U[i, j], n2 = V[i, j+1], n3 = -U[i+1, j], n4 = -V[i, j], so only two cross-product
    fields are computed.
    """
    # component arrays (P, n, m): explicit cross products are several times faster than
    # np.cross on (..., 3) arrays
    dx, dy, dz = (c2[:, None, :, k] - c1[:, :, None, k] for k in range(3))

    def unit_cross(ax, ay, az, bx, by, bz):
        cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
        norm = np.sqrt(cx * cx + cy * cy + cz * cz)
        inv = np.divide(1.0, norm, out=np.zeros_like(norm), where=norm > 0)
        return cx * inv, cy * inv, cz * inv

    def roll(a, axis):
        return np.roll(a, -1, axis=axis)

    U = unit_cross(dx, dy, dz, roll(dx, 2), roll(dy, 2), roll(dz, 2))
    V = unit_cross(dx, dy, dz, roll(dx, 1), roll(dy, 1), roll(dz, 1))
    V_j1 = tuple(roll(c, 2) for c in V)
    U_i1 = tuple(roll(c, 1) for c in U)

    def asin_dot(a, b):
        return np.arcsin(np.clip(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0))

    omega = asin_dot(U, V_j1) - asin_dot(V_j1, U_i1) + asin_dot(U_i1, V) - asin_dot(V, U)
    e1 = np.roll(c1, -1, axis=1) - c1  # (P, n, 3)
    e2 = np.roll(c2, -1, axis=1) - c2  # (P, m, 3)
    # (e2 x e1) . D, with w = e2_j x e1_i expanded per component
    w = np.cross(e2[:, None, :, :], e1[:, :, None, :])  # (P, n, m, 3), small next to D
    sign = np.sign(w[..., 0] * dx + w[..., 1] * dy + w[..., 2] * dz)
    return (omega * sign).sum(axis=(1, 2)) / (4.0 * math.pi)


def linking_numbers(curves1: np.ndarray, curves2: np.ndarray) -> np.ndarray:
    """Linking numbers (P,) of P pairs of closed polylines (P, n, 3) and (P, m, 3), batched."""
    curves1 = np.asarray(curves1, dtype=float)
    curves2 = np.asarray(curves2, dtype=float)
    per_pair = curves1.shape[1] * curves2.shape[1]
    step = max(1, _CHUNK_ELEMENTS // per_pair)
    out = np.empty(len(curves1))
    for s in range(0, len(curves1), step):
        out[s : s + step] = _linking_batch(curves1[s : s + step], curves2[s : s + step])
    return out


def gauss_linking_number(c1: np.ndarray, c2: np.ndarray) -> float:
    """Gauss linking number of two closed polylines (n, 3) and (m, 3) (closing segment implied).

    Exact for polylines (Klenin & Langowski 2000): an integer up to floating-point rounding.
    Sign follows the orientation of the two curves; |Lk| is what catenation cares about.
    """
    c1 = np.asarray(c1, dtype=float)[None]
    c2 = np.asarray(c2, dtype=float)[None]
    return float(_linking_batch(c1, c2)[0])


def _ring_polylines(centres: np.ndarray, normals: np.ndarray, Rm: np.ndarray, n: int) -> np.ndarray:
    t = 2.0 * math.pi * np.arange(n) / n
    local = np.column_stack((np.cos(t), np.sin(t), np.zeros_like(t)))
    frames = ring_frames(normals)  # (N, 3, 3)
    return np.einsum("nij,kj->nki", frames, local) * Rm[:, None, None] + centres[:, None, :]


def _pairs_to_check(centres: np.ndarray, edges: np.ndarray, reach: float
                    ) -> tuple[set[tuple[int, int]], list[tuple[int, int]]]:
    """The edges as (i < j) pairs, and every pair to check: the edges and all pairs of
    centres within `reach`, sorted."""
    edges = np.asarray(edges, dtype=int).reshape(-1, 2)
    edge_set = {(int(min(i, j)), int(max(i, j))) for i, j in edges}
    near = cKDTree(centres).query_pairs(float(reach)) if len(centres) > 1 else set()
    return edge_set, sorted(near | edge_set)


def linking_matrix_check(
    centres: np.ndarray,
    normals: np.ndarray,
    Rm: float | np.ndarray,
    edges: np.ndarray,
    reach: float,
    *,
    n: int = 48,
) -> dict:
    """Check catenation: |Lk| = 1 on every edge, Lk = 0 on every other pair within ``reach``.

    ``Rm`` is the centreline radius (scalar, or one per ring for poses fitted to a
    trajectory). Rings whose centres are more than 2 Rm apart cannot be linked (each circle
    would have to pass through the other's disk), so ``reach`` >= 2 max(Rm) covers every
    possibly linked pair; edges are checked even when longer than ``reach``. Centrelines are
    polygons of ``n`` vertices: the exact polyline formula then equals the circles' linking
    number unless two centrelines come closer than the sagitta Rm (1 - cos(pi/n)) (0.2% of
    Rm for n = 48), far below any tube thickness.

    Returns plain Python types (JSON-ready): ``pairs_checked``, ``edges_total``,
    ``edges_linked_ok``, ``edges_bad`` and ``nonedges_bad`` (lists of [i, j]),
    ``max_abs_lk``, ``max_int_deviation`` (largest |Lk - round(Lk)|, a noise gauge) and
    ``ok``.
    """
    centres = np.asarray(centres, dtype=float).reshape(-1, 3)
    normals = np.asarray(normals, dtype=float).reshape(-1, 3)
    N = len(centres)
    Rm_arr = np.broadcast_to(np.asarray(Rm, dtype=float), (N,)).astype(float)
    edge_set, pairs = _pairs_to_check(centres, edges, reach)
    report: dict = {
        "pairs_checked": len(pairs),
        "edges_total": len(edge_set),
        "edges_linked_ok": 0,
        "edges_bad": [],
        "nonedges_bad": [],
        "max_abs_lk": 0,
        "max_int_deviation": 0.0,
        "ok": True,
    }
    if not pairs:
        report["ok"] = len(edge_set) == 0
        return report
    curves = _ring_polylines(centres, normals, Rm_arr, int(n))
    pij = np.array(pairs, dtype=int)
    lk = linking_numbers(curves[pij[:, 0]], curves[pij[:, 1]])
    lk_int = np.rint(lk).astype(int)
    is_edge = np.array([p in edge_set for p in pairs], dtype=bool)
    edge_ok = is_edge & (np.abs(lk_int) == 1)
    edge_bad = is_edge & ~edge_ok
    nonedge_bad = ~is_edge & (lk_int != 0)
    report.update(
        edges_linked_ok=int(edge_ok.sum()),
        edges_bad=[[int(i), int(j)] for i, j in pij[edge_bad]],
        nonedges_bad=[[int(i), int(j)] for i, j in pij[nonedge_bad]],
        max_abs_lk=int(np.abs(lk_int).max()),
        max_int_deviation=float(np.abs(lk - lk_int).max()),
        ok=bool(not edge_bad.any() and not nonedge_bad.any()),
    )
    return report
