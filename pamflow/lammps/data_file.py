"""LAMMPS data files (atom_style full): one molecule per ring, its points consecutive.

Ring i (1-based) owns atom ids (i-1)*Np+1 ... i*Np; each point carries 1/Np of its ring's
mass (one atom type per distinct point mass) and its charge (zero until the charge stage).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.geometry.poses import ring_poses
from pamflow.lammps.deck import num

POSITION_GRID = 1e-9  # m


def write_data_file(
    path: Path,
    points: np.ndarray,
    points_per_ring: int,
    ring_masses: np.ndarray,
    title: str,
    margin: float,
    charges: np.ndarray | None = None,
) -> None:
    """Write `points` (N*Np, 3) as a data file inside a fixed box.

    The box reaches one sample width beyond the points sideways, one sample height above
    them, and `margin` below the floor (z = 0): room for a lattice to spread as it settles.
    A ring that leaves it is lost and the stage fails ("lost atoms"), which is what a blown-up
    run should do. (Shrink-wrapped x/y boundaries crash this LAMMPS build at random with
    "Too many neighbor bins" when a wall fix and fix ave/time are both defined.)"""
    # Positions on a 1 nm grid: far below any contact length (sigma >= 0.09 mm), and it makes
    # the file the same on every machine although numpy's trigonometry and BLAS may differ in
    # the last bit between CPUs (the dynamics is chaotic: one bit would change every result).
    points = np.rint(np.asarray(points, dtype=float) / POSITION_GRID) * POSITION_GRID
    n_atoms = len(points)
    if n_atoms % points_per_ring:
        raise ValueError("point count is not a multiple of points per ring")
    n_rings = n_atoms // points_per_ring
    ring_masses = np.broadcast_to(np.asarray(ring_masses, float), (n_rings,))
    point_masses = ring_masses / points_per_ring
    kinds, ring_type = np.unique(np.round(point_masses, 15), return_inverse=True)
    q = np.zeros(n_atoms) if charges is None else np.asarray(charges, float)
    pmin, pmax = points.min(axis=0), points.max(axis=0)
    size = pmax - pmin
    side = max(size[0], size[1]) + margin
    lo = np.array([pmin[0] - side, pmin[1] - side, min(0.0, pmin[2]) - margin])
    hi = np.array([pmax[0] + side, pmax[1] + side, pmax[2] + size[2] + margin])
    out = [
        f"LAMMPS data file: {title}",
        "",
        f"{n_atoms} atoms",
        f"{len(kinds)} atom types",
        "",
        f"{num(lo[0])} {num(hi[0])} xlo xhi",
        f"{num(lo[1])} {num(hi[1])} ylo yhi",
        f"{num(lo[2])} {num(hi[2])} zlo zhi",
        "",
        "Masses",
        "",
    ]
    out += [f"{t + 1} {m:.12g}" for t, m in enumerate(kinds)]
    out += ["", "Atoms # full", ""]
    mol = np.repeat(np.arange(1, n_rings + 1), points_per_ring)
    types = np.repeat(ring_type + 1, points_per_ring)
    out += [
        f"{i + 1} {mol[i]} {types[i]} {q[i]:.12g} {p[0]:.12g} {p[1]:.12g} {p[2]:.12g}"
        for i, p in enumerate(points)
    ]
    path.write_text("\n".join(out) + "\n")


def read_data_atoms(path: Path, max_id: int | None = None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Atom ids, molecule ids, charges and positions (sorted by id) from a full-style data file;
    with `max_id`, only atoms with ids up to it (the surface points, not the charge sites)."""
    lines = Path(path).read_text().splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith("Atoms"))
    rows = []
    for ln in lines[start + 2 :]:
        if not ln.strip():
            if rows:
                break
            continue
        rows.append(ln.split()[:7])
    a = np.array(rows, dtype=float)
    order = np.argsort(a[:, 0])
    a = a[order]
    if max_id is not None:
        a = a[a[:, 0] <= max_id]
    return a[:, 0].astype(int), a[:, 1].astype(int), a[:, 3], a[:, 4:7]


def surface_point_positions(state: Path, lattice_dir: Path, points_per_ring: int) -> np.ndarray:
    """Positions (n, 3) of the rings' surface points in a stage's data file: atom ids up to
    rings x points per ring (rings.csv of the lattice), never the charge sites after them."""
    n_points = len(pd.read_csv(Path(lattice_dir) / "rings.csv")) * points_per_ring
    return read_data_atoms(state, max_id=n_points)[3]


def state_ring_poses(state: Path, lattice_dir: Path,
                     points_per_ring: int) -> tuple[np.ndarray, np.ndarray]:
    """Centres and unit normals (N, 3) of the rings in a stage's data file (its surface
    points only, `surface_point_positions`; pose fit of pamflow.geometry.poses.ring_poses)."""
    return ring_poses(surface_point_positions(state, lattice_dir, points_per_ring),
                      points_per_ring)
