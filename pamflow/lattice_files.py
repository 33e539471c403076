"""The lattice stage: build, verify and write a scene's ring lattice.

Writes lattice.data (LAMMPS), rings.csv (ring id, centre, normal, neighbours),
topology.json (counts, link histogram, linking check, clearances) and lattice.png.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.geometry import build_lattice, ring_points, verify_lattice
from pamflow.geometry.lattice import Lattice
from pamflow.lammps.data_file import write_data_file
from pamflow.plots.lattice import plot_lattice
from pamflow.scene import LatticeSpec, Scene


def lattice_from_spec(spec: LatticeSpec) -> Lattice:
    return build_lattice(
        spec.topology,
        spec.R,
        spec.d,
        cells=spec.cells,
        boxes=list(spec.boxes) if spec.boxes else None,
        trim=spec.trim,
        edge_length=spec.edge_length,
    )


def write_lattice(
    lattice: Lattice,
    points_per_ring: int,
    ring_mass: float,
    out: Path,
    floor_gap: float,
    title: str,
    sigma: float | None = None,
) -> dict:
    """Verify `lattice` and write the four lattice files into `out`; return the report."""
    out.mkdir(parents=True, exist_ok=True)
    lattice = lattice.place_on_floor(floor_gap)
    points = ring_points(lattice, points_per_ring)
    # the discrete points sit slightly above the ideal torus bottom: lift to the exact gap
    dz = floor_gap - points[:, 2].min()
    lattice = lattice.translated(np.array([0.0, 0.0, dz]))
    points[:, 2] += dz
    report = verify_lattice(lattice, points_per_ring)
    report["floor_gap_m"] = floor_gap
    if sigma is not None:
        report["contact_sigma_m"] = sigma
        report["initial_contacts"] = bool(report["min_point_distance_m"] < sigma)
    write_data_file(
        out / "lattice.data",
        points,
        points_per_ring,
        np.full(len(lattice.centres), ring_mass),
        title=title,
        margin=2.0 * (lattice.R + lattice.d),
    )
    rows = []
    for i, (c, n) in enumerate(zip(lattice.centres, lattice.normals, strict=True)):
        rows.append(
            {
                "ring": i + 1,
                "x_m": c[0],
                "y_m": c[1],
                "z_m": c[2],
                "nx": n[0],
                "ny": n[1],
                "nz": n[2],
                "neighbours": " ".join(str(j + 1) for j in sorted(lattice.neighbours(i))),
            }
        )
    pd.DataFrame(rows).to_csv(out / "rings.csv", index=False)
    (out / "topology.json").write_text(json.dumps(report, indent=2) + "\n")
    plot_lattice(
        lattice.centres,
        lattice.normals,
        lattice.R,
        lattice.d,
        out / "lattice.png",
        f"{title}: {report['rings']} rings, {report['edges']} links",
    )
    return report


def build_lattice_files(scene: Scene, out: Path) -> dict:
    spec = scene.lattice
    gap = spec.floor_gap if spec.floor_gap is not None else scene.contact.wall_sigma
    return write_lattice(
        lattice_from_spec(spec),
        spec.points,
        spec.mass,
        out,
        gap,
        title=f"{scene.name} ({spec.topology})",
        sigma=scene.contact.sigma,
    )
