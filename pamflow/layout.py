"""Where a scene's files live: the one definition the Snakemake rules and the Python entry
points share (no heavy imports: the rules import it while building the DAG).

results/<scene>/lattice/   the built lattice (LATTICE_FILES)
results/<scene>/<stage>/   one LAMMPS run (STAGE_FILES), started from the previous stage's
                           final.restart
logs/<scene>/<stage>.log   the stage job's rule log (rule_log)
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

# What the lattice folder holds, by the names the lattice rule gives them.
LATTICE_FILES = {
    "data": "lattice.data",
    "rings": "rings.csv",
    "topology": "topology.json",
    "picture": "lattice.png",
}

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


def stage_dir(results: str | Path, scene: str, stage: str) -> Path:
    """The folder of one stage (or 'lattice') of one scene."""
    return Path(results) / scene / stage


def stage_file(results: str | Path, scene: str, stage: str, name: str) -> str:
    return str(stage_dir(results, scene, stage) / name)


def rule_log(scene: str, stage: str) -> str:
    """The rule log of one stage job (relative to the working directory, like Snakemake's
    `log:`): where the job's progress lines and its failure's cause are written."""
    return f"logs/{scene}/{stage}.log"


def stage_input_files(results: str | Path, scene: str, previous: str) -> dict[str, str]:
    """A stage's input files: the lattice data and ring table of `scene`, and unless the
    stage starts from the lattice, the restart and final state of the stage it continues
    (`previous`, of `scene`: the scene whose settle it shares, if it shares one)."""
    files = {key: stage_file(results, scene, "lattice", LATTICE_FILES[key])
             for key in ("data", "rings")}
    if previous != "lattice":
        files["restart"] = stage_file(results, scene, previous, STAGE_FILES["restart"])
        files["state"] = stage_file(results, scene, previous, STAGE_FILES["state"])
    return files


@dataclass(frozen=True)
class StagePaths:
    """The files one stage run reads and the folder it writes (a job takes them from
    snakemake.input / snakemake.output)."""

    out: Path  # the stage folder: LAMMPS' working directory
    data: Path  # lattice.data (topology and the points' types)
    rings: Path  # rings.csv (ring table with the lattice edges)
    restart: Path | None = None  # the previous stage's final.restart (None: from the lattice)
    state: Path | None = None  # the previous stage's final.data

    @property
    def lattice_dir(self) -> Path:
        return Path(self.data).parent

    @classmethod
    def of(cls, out: str | Path, files: dict[str, str]) -> StagePaths:
        return cls(out=Path(out), data=Path(files["data"]), rings=Path(files["rings"]),
                   restart=Path(files["restart"]) if files.get("restart") else None,
                   state=Path(files["state"]) if files.get("state") else None)
