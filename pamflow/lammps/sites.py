"""Charge sites of the `sites` model, as a data file the charge stage adds to the system.

The sites of ring i sit on the circle of radius sqrt(Rm^2 + r^2/2) in its plane (see
`pamflow.electrostatics`), placed from the ring's pose in the settled state the charge stage
starts from; they join the ring's molecule, so `fix rigid/small molecule` carries them with
it. Atom ids follow the surface points (ring i's sites: N*Np + (i-1)*Nq + 1 ... N*Np + i*Nq),
so every reader of positions keeps the points by id (ids <= N*Np). Their mass is a 1e-6
fraction of a point's: enough for LAMMPS, nothing for the ring's inertia.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pamflow.electrostatics import site_positions, site_radius
from pamflow.geometry.poses import ring_poses
from pamflow.lammps.data_file import read_data_atoms
from pamflow.scene import Scene

SITE_MASS_FRACTION = 1e-6  # of the lightest point's mass
SITES_DATA = "sites.data"


def point_types(lattice_data: Path) -> tuple[int, float]:
    """Number of atom types of the surface points and the lightest point mass (kg)."""
    lines = Path(lattice_data).read_text().splitlines()
    n = int(next(ln.split()[0] for ln in lines if ln.strip().endswith("atom types")))
    start = next(i for i, ln in enumerate(lines) if ln.strip() == "Masses")
    masses = [float(lines[start + 2 + k].split()[1]) for k in range(n)]
    return n, min(masses)


def _box_lines(lattice_data: Path) -> list[str]:
    lines = Path(lattice_data).read_text().splitlines()
    return [ln for ln in lines if ln.endswith(("xlo xhi", "ylo yhi", "zlo zhi"))]


def site_type(lattice_data: Path) -> int:
    """The atom type of the charge sites: the one after the points' types."""
    return point_types(lattice_data)[0] + 1


def site_mass(lattice_data: Path) -> float:
    return SITE_MASS_FRACTION * point_types(lattice_data)[1]


def ring_charges(scene: Scene, n_rings: int) -> np.ndarray:
    """Charge of every ring (C): the scene's amount per point/ring/total, times its ring_map."""
    q = scene.charge
    assert q is not None
    charges = np.full(n_rings, q.ring_charge(scene.lattice.points, n_rings))
    for ring, factor in q.ring_map.items():
        charges[ring - 1] *= factor
    return charges


def write_sites_data(path: Path, scene: Scene, lattice_data: Path, state: Path,
                     n_rings: int) -> int:
    """Write the sites of every ring, posed as in `state` (a data file of the points and
    possibly older sites, which are ignored); returns the number of sites written."""
    q = scene.charge
    assert q is not None and q.model == "sites" and q.n_sites >= 3
    lat = scene.lattice
    n_points = n_rings * lat.points
    ids, _, _, xyz = read_data_atoms(state)
    xyz = xyz[ids <= n_points]
    if len(xyz) != n_points:
        raise ValueError(f"{state}: {len(xyz)} surface points, expected {n_points}")
    centres, normals = ring_poses(xyz, lat.points)
    pos = site_positions(centres, normals, site_radius(lat.R, lat.d), q.n_sites)
    charge = np.repeat(ring_charges(scene, n_rings) / q.n_sites, q.n_sites)
    mol = np.repeat(np.arange(1, n_rings + 1), q.n_sites)
    kind = site_type(lattice_data)
    n = len(pos)
    out = [f"LAMMPS data file: {n} charge sites ({q.n_sites} per ring) for scene "
           f"'{scene.name}', added with read_data ... add merge", "",
           f"{n} atoms", f"{kind} atom types", "",
           # read_data add grows the box to this one: the lattice's box, which stays fixed
           *_box_lines(lattice_data), "", "Atoms # full", ""]
    out += [f"{n_points + k + 1} {mol[k]} {kind} {charge[k]:.12g} "
            f"{p[0]:.12g} {p[1]:.12g} {p[2]:.12g}" for k, p in enumerate(pos)]
    Path(path).write_text("\n".join(out) + "\n")
    return n
