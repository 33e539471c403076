"""Analyse one protocol stage: curve, modulus, hysteresis, shape and catenation -> files.

Reads and writes the files it is handed (pamflow.layout.ProtocolFiles): stress_strain.csv,
shape.csv and summary.json (the moduli.csv row plus the fit and catenation details).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from dataclasses import asdict
from typing import Any

import numpy as np
import pandas as pd

from pamflow.analysis.curves import fit_modulus, stress_strain, summarize
from pamflow.analysis.tables import moduli_row
from pamflow.layout import ProtocolFiles
from pamflow.scene import Scene

log = logging.getLogger("pamflow")


def top_wall_height(thermo: pd.DataFrame) -> Callable[[int], float] | None:
    """The top wall's height (m) at a LAMMPS step, from the series (None if it has no top
    wall). A row is the mean over the steps of its interval, so it stands at the interval's
    middle; between rows the wall moves at most one interval's travel (1 um at 1 cm/s)."""
    if "top_wall_z_m" not in thermo or len(thermo) == 0:
        return None
    steps = thermo["step"].to_numpy(dtype=float)
    interval = float(np.median(np.diff(steps))) if len(steps) > 1 else 1.0
    mid = steps - 0.5 * (interval - 1.0)
    z = thermo["top_wall_z_m"].to_numpy(dtype=float)
    return lambda step: float(np.interp(step, mid, z))


def series_rows(series: pd.DataFrame, steps: np.ndarray) -> np.ndarray:
    """The index of the series row whose output interval holds each frame step (a row is
    written at its interval's last step; frames past the last row get the last)."""
    row = np.searchsorted(series["step"].to_numpy(), np.asarray(steps))
    return np.minimum(row, len(series) - 1)


def spliced_frames(parts: list[pd.DataFrame]) -> pd.DataFrame:
    """Per-frame tables of a stage's trajectory parts (`resume.trajectory_parts` order) as one,
    sorted by step: the resumed part's frames replace the first part's from its first step on
    (the steps between its checkpoint and the kill were computed twice)."""
    if len(parts) > 1:
        parts = [parts[0][parts[0]["step"] < parts[-1]["step"].min()], *parts[1:]]
    return pd.concat(parts).sort_values("step")


def _log_wall_rings(scene: Scene, protocol: str, shape: pd.DataFrame, thermo: pd.DataFrame,
                    strain_max: float, n_rings: int) -> None:
    """Log how many rings carry the top wall's load in the modulus' fit window: a handful
    means the modulus measures a rough top seating on the sample, not its bulk."""
    if "strain" not in thermo or not shape["top_wall_rings"].any():
        return
    row = series_rows(thermo, shape["step"].to_numpy())
    strain = thermo["strain"].to_numpy()[row]
    loading = thermo["leg"].to_numpy()[row] == 1 if "leg" in thermo else True
    window = shape[loading & (strain > 0) & (strain <= strain_max + 1e-12)]
    if window.empty:
        return
    n = window["top_wall_rings"]
    log.info("scene %s, %s: the top wall touches %d-%d of %d rings in the fit window "
             "(strain <= %g; shape.csv top_wall_rings)", scene.name, protocol, int(n.min()),
             int(n.max()), n_rings, strain_max)


def analyse_protocol(scene: Scene, protocol: str, files: ProtocolFiles, strain_max: float = 0.02,
                     onset_fraction: float = 0.1, catenation_every: int = 1) -> dict[str, Any]:
    from pamflow.analysis.contacts import RingContacts, WallContacts
    from pamflow.analysis.structure import SampleShape, catenation_summary, load_universe

    thermo = pd.read_csv(files.thermo)
    run = json.loads(files.run.read_text())
    curve = stress_strain(thermo)
    curve.to_csv(files.curve, index=False)
    summary = summarize(thermo, protocol, strain_max=strain_max, onset_fraction=onset_fraction)
    fit = asdict(fit_modulus(curve, strain_max))
    catenation = catenation_summary(files.data, files.traj, files.rings, scene.lattice.R,
                                    scene.lattice.d, step=catenation_every)
    if not catenation["intact"]:
        log.warning("scene %s, %s: catenation broke (first broken frame %s); the row is "
                    "flagged in every table", scene.name, protocol,
                    catenation.get("first_broken_frame"))
    universe = load_universe(files.data, files.traj)
    shape = SampleShape(universe).run().to_frame()
    contacts = RingContacts(universe, sigma=scene.contact.sigma).run().to_frame()
    shape = shape.merge(contacts[["frame", "contact_pairs", "contacts_per_ring"]], on="frame")
    walls = WallContacts(universe, scene.contact.wall_sigma, top_wall_height(thermo)).run()
    shape = shape.merge(walls.to_frame()[["frame", "floor_rings", "top_wall_rings"]], on="frame")
    shape.to_csv(files.shape, index=False)
    _log_wall_rings(scene, protocol, shape, thermo, strain_max, len(universe.residues))
    row = moduli_row(scene, protocol, summary, run, catenation)
    row["contacts_per_ring"] = float(shape["contacts_per_ring"].iloc[0])  # at the start
    out = {"row": row, "fit": fit, "catenation": catenation, "summary": summary}
    files.summary.write_text(json.dumps(out, indent=2, default=float) + "\n")
    return out
