"""Analyse one protocol stage: curve, modulus, hysteresis, shape and catenation -> files.

Reads and writes the files it is handed (pamflow.layout.ProtocolFiles): stress_strain.csv,
shape.csv and summary.json (the moduli.csv row plus the fit and catenation details).
"""

from __future__ import annotations

import json
import logging
from dataclasses import asdict
from typing import Any

import pandas as pd

from pamflow.analysis.curves import fit_modulus, stress_strain, summarize
from pamflow.analysis.tables import moduli_row
from pamflow.layout import ProtocolFiles
from pamflow.scene import Scene

log = logging.getLogger("pamflow")


def analyse_protocol(scene: Scene, protocol: str, files: ProtocolFiles, strain_max: float = 0.02,
                     onset_fraction: float = 0.1, catenation_every: int = 1) -> dict[str, Any]:
    from pamflow.analysis.contacts import RingContacts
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
    shape.to_csv(files.shape, index=False)
    row = moduli_row(scene, protocol, summary, run, catenation)
    row["contacts_per_ring"] = float(shape["contacts_per_ring"].iloc[0])  # at the start
    out = {"row": row, "fit": fit, "catenation": catenation, "summary": summary}
    files.summary.write_text(json.dumps(out, indent=2, default=float) + "\n")
    return out
