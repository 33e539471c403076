"""Ring poses from points, and lattice edges from a lattice's rings.csv: pure geometry that
the stages (sites, health) and the trajectory analyses share."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

_SIGN_TIE = 1e-3  # normal components this close to the largest count as tied (float32 noise)


def _fix_signs(normals: np.ndarray, reference: np.ndarray | None) -> np.ndarray:
    """Orient eigenvectors, whose sign is arbitrary, reproducibly.

    With ``reference`` (N, 3): the sign that makes n . reference >= 0 (continuity along a
    trajectory). Without: the largest-magnitude component is positive, the first of several
    within ``_SIGN_TIE`` of the largest winning, so lattice normals like (-1, 1, 1)/sqrt 3
    are not decided by float32 noise.
    """
    if reference is not None:
        ref = np.asarray(reference, dtype=float).reshape(normals.shape)
        s = np.sign(np.einsum("ij,ij->i", normals, ref))
    else:
        a = np.abs(normals)
        first = np.argmax(a >= a.max(axis=1, keepdims=True) - _SIGN_TIE, axis=1)
        s = np.sign(normals[np.arange(len(normals)), first])
    s[s == 0] = 1.0
    return normals * s[:, None]


def ring_poses(
    positions: np.ndarray, points_per_ring: int, reference: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Centres (N, 3) and unit normals (N, 3) of N rigid rings from their points (N*Np, 3).

    Centre = mean of the ring's points; normal = eigenvector of the smallest eigenvalue of
    their covariance, which for a torus is its symmetry axis (spread r^2/2 along the axis
    against ~Rm^2/2 in the plane). Signs as in ``_fix_signs`` (``reference`` normals, or
    largest component positive). Works in float64 whatever the input precision.
    """
    pts = np.asarray(positions, dtype=float)
    Np = int(points_per_ring)
    if pts.ndim != 2 or pts.shape[1] != 3 or Np < 3 or len(pts) % Np:
        raise ValueError(
            f"positions must be (N*Np, 3) with Np = {Np} >= 3 points per ring, got {pts.shape}"
        )
    pts = pts.reshape(-1, Np, 3)
    centres = pts.mean(axis=1)
    x = pts - centres[:, None, :]
    cov = np.einsum("nki,nkj->nij", x, x) / Np
    _, vecs = np.linalg.eigh(cov)  # ascending eigenvalues, batched over rings
    return centres, _fix_signs(vecs[:, :, 0], reference)


def edges_from_rings_csv(path: str | Path) -> np.ndarray:
    """Lattice edges (E, 2), 0-based, i < j, unique and sorted, from a lattice's rings.csv."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    pairs = {
        (min(i, j), max(i, j))
        for row in rows
        for i, j in ((int(row["ring"]) - 1, int(x) - 1) for x in row["neighbours"].split())
        if i != j
    }
    return np.array(sorted(pairs), dtype=int).reshape(-1, 2)
