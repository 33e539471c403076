"""moduli.csv: one row per run (replica) and protocol, with the paper's value beside it.

A row whose stage broke its catenation is kept but flagged (catenation_intact = False); the
ensemble statistics (pamflow.analysis.ensemble: summary.csv, stiffening.csv) leave it out:
broken rings never pass as a result.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from pamflow.scene import Scene
from pamflow.units import to_si

PAPER_VALUES = Path(__file__).resolve().parent.parent / "data" / "paper_values.yaml"

MODULI_COLUMNS = [
    "scene", "replica", "run", "topology", "charged", "protocol", "rings", "points_per_ring",
    "contacts_per_ring", "modulus_MPa", "modulus_stderr_MPa", "modulus_r2", "fit_points",
    "peak_stress_MPa",
    "max_strain", "hysteresis_kJ_m3", "loss_ratio", "onset_strain", "catenation_intact",
    "paper_modulus_MPa", "steps", "wall_time_s",
]


@lru_cache(maxsize=1)
def paper_values() -> dict[str, Any]:
    return yaml.safe_load(PAPER_VALUES.read_text())


def paper_modulus(scene: Scene, protocol: str) -> float:
    """The paper's reported compression modulus for this scene (Pa), NaN where none exists."""
    if scene.paper != "figure3" or protocol != "compression":
        return float("nan")
    entry = paper_values()["figure3"].get(scene.lattice.topology, {})
    key = "modulus_charged" if scene.charged else "modulus_uncharged"
    return to_si(entry[key], "pressure", f"paper figure3.{scene.lattice.topology}.{key}") \
        if key in entry else float("nan")


def paper_actuation_time(scene: Scene) -> float:
    """The paper's actuation time for its T-shape or ladder scene (s), NaN for others."""
    entry = paper_values()["actuation"].get(scene.paper or "", None)
    if not isinstance(entry, dict) or "actuation_time" not in entry:
        return float("nan")
    return to_si(entry["actuation_time"], "time", f"paper actuation.{scene.paper}.actuation_time")


def moduli_row(scene: Scene, protocol: str, summary: dict[str, Any],
               run: dict[str, Any], catenation: dict[str, Any]) -> dict[str, Any]:
    """One moduli.csv row from a protocol's curve summary, run.json and catenation check."""
    mpa = 1e-6
    return {
        "scene": scene.ensemble_name,  # the config scene: replicas share it
        "replica": scene.replica or 1,
        "run": scene.name,  # the results folder
        "topology": scene.lattice.topology,
        "charged": scene.charged,
        "protocol": protocol,
        "rings": run.get("n_rings"),
        "points_per_ring": scene.lattice.points,
        "modulus_MPa": summary["modulus_Pa"] * mpa,
        "modulus_stderr_MPa": summary["modulus_stderr_Pa"] * mpa,
        "modulus_r2": summary["modulus_r2"],
        "fit_points": summary["fit_points"],
        "peak_stress_MPa": summary["peak_stress_Pa"] * mpa,
        "max_strain": summary["max_strain"],
        "hysteresis_kJ_m3": summary["hysteresis_J_m3"] * 1e-3,
        "loss_ratio": summary["loss_ratio"],
        "onset_strain": summary["onset_strain"] if protocol == "shear" else float("nan"),
        "catenation_intact": bool(catenation["intact"]),
        "paper_modulus_MPa": paper_modulus(scene, protocol) * mpa,
        "steps": run.get("steps"),
        "wall_time_s": run.get("wall_time_s"),
    }


def moduli_table(summary_files: list[Path]) -> pd.DataFrame:
    rows = [json.loads(Path(f).read_text())["row"] for f in summary_files]
    return pd.DataFrame(rows, columns=MODULI_COLUMNS)
