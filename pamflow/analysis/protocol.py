"""Analyse one protocol stage: curve, modulus, hysteresis, shape and catenation -> files.

Writes next to the stage's own outputs: stress_strain.csv, shape.csv and summary.json (the
moduli.csv row plus the fit and catenation details).
"""

from __future__ import annotations

import json
import logging
from dataclasses import asdict
from pathlib import Path
from typing import Any

import pandas as pd

from pamflow.analysis.curves import fit_modulus, stress_strain, summarize
from pamflow.analysis.tables import moduli_row
from pamflow.scene import Scene

log = logging.getLogger("pamflow")


def analyse_protocol(scene: Scene, protocol: str, results: Path, strain_max: float = 0.02,
                     onset_fraction: float = 0.1, catenation_every: int = 1) -> dict[str, Any]:
    from pamflow.analysis.contacts import RingContacts
    from pamflow.analysis.structure import SampleShape, catenation_summary, load_universe

    stage = Path(results) / scene.name / protocol
    lattice = Path(results) / scene.name / "lattice"
    thermo = pd.read_csv(stage / "thermo.csv")
    run = json.loads((stage / "run.json").read_text())
    curve = stress_strain(thermo)
    curve.to_csv(stage / "stress_strain.csv", index=False)
    summary = summarize(thermo, protocol, strain_max=strain_max, onset_fraction=onset_fraction)
    fit = asdict(fit_modulus(curve, strain_max))
    catenation = catenation_summary(lattice, stage, scene.lattice.R, scene.lattice.d,
                                    step=catenation_every)
    if not catenation["intact"]:
        log.warning("scene %s, %s: catenation broke (first broken frame %s); the row is "
                    "flagged in every table", scene.name, protocol,
                    catenation.get("first_broken_frame"))
    universe = load_universe(lattice / "lattice.data", stage / "traj.dcd")
    shape = SampleShape(universe).run().to_frame()
    contacts = RingContacts(universe, sigma=scene.contact.sigma).run().to_frame()
    shape = shape.merge(contacts[["frame", "contact_pairs", "contacts_per_ring"]], on="frame")
    shape.to_csv(stage / "shape.csv", index=False)
    row = moduli_row(scene, protocol, summary, run, catenation)
    row["contacts_per_ring"] = float(shape["contacts_per_ring"].iloc[0])  # at the start
    out = {"row": row, "fit": fit, "catenation": catenation, "summary": summary}
    (stage / "summary.json").write_text(json.dumps(out, indent=2, default=float) + "\n")
    return out
