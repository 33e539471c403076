"""The lattice stage: build, verify and write a scene's ring lattice.

Writes lattice.data (LAMMPS), rings.csv (ring id, centre, normal, neighbours),
topology.json (counts, link histogram, linking check, clearances) and lattice.png.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.geometry import lattice_from_spec, ring_points, verify_lattice
from pamflow.geometry.lattice import Lattice, realise
from pamflow.lammps.data_file import write_data_file
from pamflow.layout import LATTICE_FILES
from pamflow.plots.lattice import plot_lattice
from pamflow.scene import Scene


def write_lattice(
    lattice: Lattice,
    points_per_ring: int,
    ring_mass: float,
    out: Path,
    floor_gap: float,
    title: str,
    sigma: float | None = None,
    phases: np.ndarray | None = None,
    replica: dict | None = None,
) -> dict:
    """Verify `lattice` (its rings' points turned by `phases` about their axes, if given)
    and write the four lattice files into `out`; return the report."""
    out.mkdir(parents=True, exist_ok=True)
    lattice = lattice.place_on_floor(floor_gap)
    points = ring_points(lattice, points_per_ring, phases)
    # the discrete points sit slightly above the ideal torus bottom: lift to the exact gap
    dz = floor_gap - points[:, 2].min()
    lattice = lattice.translated(np.array([0.0, 0.0, dz]))
    points[:, 2] += dz
    report = verify_lattice(lattice, points_per_ring, phases)
    report["floor_gap_m"] = floor_gap
    if replica is not None:
        report["replica"] = replica
    if sigma is not None:
        report["contact_sigma_m"] = sigma
        report["initial_contacts"] = bool(report["min_point_distance_m"] < sigma)
    write_data_file(
        out / LATTICE_FILES["data"],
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
    pd.DataFrame(rows).to_csv(out / LATTICE_FILES["rings"], index=False)
    (out / LATTICE_FILES["topology"]).write_text(json.dumps(report, indent=2) + "\n")
    plot_lattice(
        lattice.centres,
        lattice.normals,
        lattice.R,
        lattice.d,
        out / LATTICE_FILES["picture"],
        f"{title}: {report['rings']} rings, {report['edges']} links",
    )
    return report


def build_lattice_files(scene: Scene, out: Path) -> dict:
    """The lattice of a scene, or of one replica of it (`lattice.replica_seed`), in `out`."""
    spec = scene.lattice
    gap = spec.floor_gap if spec.floor_gap is not None else scene.contact.wall_sigma
    lattice, phases, replica = lattice_from_spec(spec), None, None
    if spec.replica_seed is not None:
        r = realise(lattice, spec.points, spec.replica_seed, spec.replica_jitter)
        lattice = dataclasses.replace(lattice, centres=lattice.centres + r.shifts)
        phases = r.phases
        replica = {"replica": scene.replica, "seed": r.seed, "jitter": r.jitter,
                   "max_shift_m": float(np.linalg.norm(r.shifts, axis=1).max())}
    report = write_lattice(lattice, spec.points, spec.mass, out, gap,
                           title=f"{scene.name} ({spec.topology})", sigma=scene.contact.sigma,
                           phases=phases, replica=replica)
    return report
