"""A stage's health record: what the monitors saw, what tripped, where the last good state is.

LAMMPS watches distances and speeds while it runs (`fix halt`, see
`pamflow.lammps.effects.health_block`); pamflow checks the catenation of the final state
here, because a ring that slipped through another is not visible in any force or energy.
Every stage folder gets a `health.json`, also when the stage fails, so the diagnosis
survives Snakemake removing the failed job's outputs.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.geometry.linking import linking_matrix_check
from pamflow.geometry.poses import edges_from_rings_csv
from pamflow.geometry.torus import centreline_radius
from pamflow.lammps.data_file import state_ring_poses
from pamflow.lammps.restart_file import restart_timestep
from pamflow.layout import LATTICE_FILES
from pamflow.scene import Scene

HEALTH_FILE = "health.json"
CHECKPOINTS = ("checkpoint.a.restart", "checkpoint.b.restart")


def limits(scene: Scene, dt: float) -> dict:
    """The monitors' thresholds in SI, as written into the deck."""
    h = scene.health
    return {"min_distance_m": h.min_distance * scene.contact.sigma,
            "max_speed_m_s": h.max_step * scene.contact.sigma / dt,
            "checkpoint_every": h.checkpoint_every}


def newest_restart(out: Path, names: Iterable[str], newer_than: Path | None = None
                   ) -> str | None:
    """The latest of the restart files `names` in a stage folder (only those later than
    `newer_than`, if given), or None. Later is the larger timestep stored in the file, then
    the later modification time: a restored folder may give every file the same time, and a
    file whose header cannot be read counts as before any readable one."""
    def order(path: Path) -> tuple[int, int]:
        step = restart_timestep(path)
        return (-1 if step is None else step, path.stat().st_mtime_ns)

    floor = order(newer_than) if newer_than is not None else (-1, -1)
    later = [(key, n) for n in names if (out / n).exists() and (key := order(out / n)) > floor]
    return max(later)[1] if later else None


def last_checkpoint(out: Path) -> str | None:
    """The newer of the two alternating checkpoints in a stage folder, or None."""
    return newest_restart(out, CHECKPOINTS)


def final_catenation(scene: Scene, lattice_dir: Path, state: Path) -> dict:
    """Linking number of every lattice edge (and of every other near pair) in a final state."""
    centres, normals = state_ring_poses(state, lattice_dir, scene.lattice.points)
    edges = edges_from_rings_csv(lattice_dir / LATTICE_FILES["rings"])
    Rm = centreline_radius(scene.lattice.R, scene.lattice.d)
    rep = linking_matrix_check(centres, normals, Rm, edges, 2.0 * Rm)
    return {"intact": bool(rep["ok"]), "edges_total": int(len(edges)),
            "edges_linked": int(rep["edges_linked_ok"]),
            "broken_edges": [[int(i) + 1, int(j) + 1] for i, j in rep["edges_bad"]],
            "unexpected_links": [[int(i) + 1, int(j) + 1] for i, j in rep["nonedges_bad"]]}


def series_extremes(series: pd.DataFrame) -> dict:
    """Last recorded step and strain (protocols) of a stage's series."""
    if series.empty:
        return {}
    last = series.iloc[-1]
    out = {"last_step": int(last["step"])}
    if "strain" in series:
        out["last_strain"] = float(last["strain"])
        out["max_strain"] = float(np.nanmax(series["strain"].to_numpy()))
    return out


def write_health(out: Path, record: dict) -> None:
    (out / HEALTH_FILE).write_text(json.dumps(record, indent=2) + "\n")
