"""Run one stage of a scene: write its deck and tables into results/<scene>/<stage>/.

The stage folder is the LAMMPS working directory; the deck refers to the previous stage's
restart by a relative path, so the folder tree can be moved and rerun by hand.
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow import __version__
from pamflow.errors import StageError
from pamflow.geometry.torus import centreline_radius
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.effects import WALL_TABLE, eq1_hint
from pamflow.lammps.run import lammps_version, run_deck
from pamflow.lammps.tables import write_wall_table
from pamflow.scene import Scene, ShearSpec
from pamflow.stages import health
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from pamflow.stages.series import read_series

# What every stage folder holds, by the names the Snakemake rules give them.
STAGE_FILES = {
    "deck": "deck.lmp",
    "lammps_log": "log.lammps",
    "thermo": "thermo.csv",
    "traj": "traj.dcd",
    "restart": "final.restart",
    "state": "final.data",
    "run": "run.json",
}


def stage_dir(results: Path, scene: str, stage: str) -> Path:
    return Path(results) / scene / stage


def ring_extent(scene: Scene) -> float:
    """Largest distance between two points of one ring (outer diameter of the torus)."""
    return 2.0 * centreline_radius(scene.lattice.R, scene.lattice.d) + scene.lattice.d


def shear_layers(
    data_file: Path, points_per_ring: int, layer: float
) -> tuple[list[int], list[int]]:
    """Ring (molecule) ids held rigid in a shear: those whose centres lie in the top and the
    bottom `layer` fraction of the span of ring-centre heights."""
    _, mol, _, xyz = read_data_atoms(data_file)
    rings = np.unique(mol)
    cz = np.array([xyz[mol == m, 2].mean() for m in rings])
    lo, hi = cz.min(), cz.max()
    span = hi - lo
    top = [int(m) for m, z in zip(rings, cz, strict=True) if z >= hi - layer * span]
    bottom = [int(m) for m, z in zip(rings, cz, strict=True) if z <= lo + layer * span]
    return top, bottom


def build_inputs(scene: Scene, stage: str, results: Path) -> StageInputs:
    lattice_dir = stage_dir(results, scene.name, "lattice")
    n_rings = len(pd.read_csv(lattice_dir / "rings.csv"))
    prev = scene.previous_stage(stage)
    source = "../lattice/lattice.data" if prev == "lattice" else f"../{prev}/final.restart"
    top: list[int] = []
    bottom: list[int] = []
    if stage == "shear":
        spec = scene.protocols["shear"]
        assert isinstance(spec, ShearSpec)
        top, bottom = shear_layers(
            stage_dir(results, scene.name, prev) / "final.data", scene.lattice.points, spec.layer
        )
        if not top or not bottom or len(top) + len(bottom) >= n_rings:
            raise StageError(
                scene.name,
                stage,
                f"shear layer {spec.layer:g} leaves top={len(top)}, "
                f"bottom={len(bottom)} of {n_rings} rings: choose another layer",
            )
    return StageInputs(
        source=source,
        n_rings=n_rings,
        ring_extent=ring_extent(scene),
        top_rings=tuple(top),
        bottom_rings=tuple(bottom),
    )


def _last_state(out: Path) -> str:
    """Where a failed stage got to, from its series (step, and strain in a protocol)."""
    try:
        last = read_series(out / "series.txt").iloc[-1]
    except Exception:  # no series yet: the failure came before the first output
        return ""
    where = f"; last recorded step {int(last['step'])}"
    if "strain" in last:
        where += f", strain {last['strain']:.4g}"
    return where


def _record_failure(out: Path, record: dict, cause: str) -> None:
    """health.json of a failed stage: the cause, the monitor that tripped, the last good state.

    Written outside Snakemake's outputs, so it survives the removal of the failed job's
    files; the alternating checkpoints stay beside it."""
    log_text = ""
    for name in ("log.lammps", "lammps.out"):
        if (out / name).exists():
            log_text += (out / name).read_text(errors="replace")
    try:
        record |= health.series_extremes(read_series(out / "series.txt"))
    except Exception:  # no series yet: the failure came before the first output
        pass
    record |= {"status": "failed", "cause": cause, "tripped": health.tripped(log_text),
               "last_good_restart": health.last_checkpoint(out)}
    health.write_health(out, record)


def run_stage(scene: Scene, stage: str, results: Path, threads: int = 1) -> dict:
    """Write the deck, run LAMMPS, convert the series, write run.json; return run.json."""
    if stage not in scene.stages:
        raise StageError(scene.name, stage, f"not a stage of this scene ({scene.stages})")
    scene = scene.for_stage(stage)
    out = stage_dir(results, scene.name, stage)
    out.mkdir(parents=True, exist_ok=True)
    inputs = build_inputs(scene, stage, results)
    deck = DECK_BUILDERS[stage](scene, inputs)
    (out / "deck.lmp").write_text(deck.render())
    c = scene.contact
    write_wall_table(out / WALL_TABLE, c.law, c.wall_epsilon, c.wall_sigma)
    started = time.time()
    record: dict = {"scene": scene.name, "stage": stage,
                    "limits": health.limits(scene, scene.timestep(stage))}
    try:
        result = run_deck(out, threads=threads, scene=scene.name, stage=stage)
    except StageError as err:
        cause = err.cause
        hint = eq1_hint(scene, scene.timestep(stage))
        if hint and hint not in cause:
            cause += " " + hint
        _record_failure(out, record, cause)
        raise StageError(scene.name, stage, cause + _last_state(out)) from None
    series = read_series(out / "series.txt")
    series.to_csv(out / "thermo.csv", index=False)
    record |= health.series_extremes(series)
    record["catenation"] = health.final_catenation(
        scene, stage_dir(results, scene.name, "lattice"), out / "final.data")
    if not record["catenation"]["intact"]:
        c = record["catenation"]
        cause = (f"catenation broke: {c['edges_total'] - c['edges_linked']} of "
                 f"{c['edges_total']} lattice edges unlinked (rings {c['broken_edges'][:5]}), "
                 f"{len(c['unexpected_links'])} new links; a ring passed through another "
                 "(too few points per ring for sigma, or contacts overrun)")
        _record_failure(out, record, cause)
        raise StageError(scene.name, stage, cause + _last_state(out))
    record["status"] = "ok"
    health.write_health(out, record)
    info = {
        "scene": scene.name,
        "stage": stage,
        "pamflow": __version__,
        "lammps": lammps_version(),
        "python": platform.python_version(),
        "seed": scene.dynamics.seed,
        "threads": threads,
        "timestep_s": scene.timestep(stage),
        "steps": int(series["step"].iloc[-1]),
        "simulated_time_s": float(series["time_s"].iloc[-1]),
        "wall_time_s": round(result.wall_time, 3),
        "started": time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(started)),
        "exit_state": "completed",
        "n_rings": inputs.n_rings,
        "source": inputs.source,
        "final_ke_per_ring_J": float(series["ke_per_ring_J"].iloc[-1]),
    }
    if stage in ("equilibrate", "charge"):
        info["ke_threshold_J"] = scene.settle.ke_per_ring
        info["settled"] = info["final_ke_per_ring_J"] < scene.settle.ke_per_ring
        info["height_m"] = float(series["zmax_m"].iloc[-1] - series["zmin_m"].iloc[-1])
        info["initial_height_m"] = float(series["zmax_m"].iloc[0] - series["zmin_m"].iloc[0])
    if (out / "protocol.json").exists():
        info["protocol"] = json.loads((out / "protocol.json").read_text())
    info["catenation_intact"] = record["catenation"]["intact"]
    if stage == "shear":
        info["top_rings"] = list(inputs.top_rings)
        info["bottom_rings"] = list(inputs.bottom_rings)
    (out / "run.json").write_text(json.dumps(info, indent=2) + "\n")
    return info
