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

# Snakemake's benchmark of a stage job (wall and CPU time, memory), in the stage folder.
BENCHMARK_FILE = "benchmark.tsv"

# What the analysis of a compression or shear stage writes into the stage folder.
PROTOCOL_ANALYSIS_FILES = {
    "curve": "stress_strain.csv",
    "shape": "shape.csv",
    "summary": "summary.json",
}

# What the analysis of an actuation stage writes into the stage folder.
ACTUATION_ANALYSIS_FILES = {
    "metrics": "metrics.csv",
    "times": "actuation_times.csv",
    "summary": "summary.json",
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


def analysis_input_files(results: str | Path, scene: str, stage: str) -> dict[str, str]:
    """What the analysis of a stage reads: the stage's series, run.json and trajectory, and
    the lattice's data file and ring table."""
    files = {key: stage_file(results, scene, stage, STAGE_FILES[key])
             for key in ("thermo", "run", "traj")}
    files |= {key: stage_file(results, scene, "lattice", LATTICE_FILES[key])
              for key in ("data", "rings")}
    return files


def _analysis_files(results: str | Path, scene: str, stage: str,
                    written: dict[str, str]) -> dict[str, str]:
    return analysis_input_files(results, scene, stage) | {
        key: stage_file(results, scene, stage, name) for key, name in written.items()}


def _paths(cls, files: dict[str, str | Path]):  # type: ignore[no-untyped-def]
    return cls(**{k: Path(v) for k, v in files.items() if k in cls.__dataclass_fields__})


@dataclass(frozen=True)
class ProtocolFiles:
    """What the analysis of one compression or shear stage reads and writes (the analyse
    rule's input and output; a job takes them from snakemake.input / snakemake.output)."""

    thermo: Path  # the stage's series
    run: Path  # its run.json
    traj: Path  # its trajectory
    data: Path  # the lattice's data file (the trajectory's topology)
    rings: Path  # the lattice's ring table (the catenation check's edges)
    curve: Path  # written: stress_strain.csv
    shape: Path  # written: shape.csv (sample shape and contacts per frame)
    summary: Path  # written: summary.json

    @classmethod
    def of(cls, files: dict[str, str | Path]) -> ProtocolFiles:
        return _paths(cls, files)

    @classmethod
    def in_layout(cls, results: str | Path, scene: str, protocol: str) -> ProtocolFiles:
        """The files under `results` in the standard layout (for tests and benchmarks)."""
        return cls.of(_analysis_files(results, scene, protocol, PROTOCOL_ANALYSIS_FILES))


@dataclass(frozen=True)
class ActuationFiles:
    """What the analysis of an actuation stage reads and writes (rule analyse_actuation)."""

    thermo: Path
    run: Path
    traj: Path
    data: Path
    rings: Path
    metrics: Path  # written: shape metrics against time
    times: Path  # written: actuation times per metric
    summary: Path  # written: summary.json

    @classmethod
    def of(cls, files: dict[str, str | Path]) -> ActuationFiles:
        return _paths(cls, files)

    @classmethod
    def in_layout(cls, results: str | Path, scene: str) -> ActuationFiles:
        return cls.of(_analysis_files(results, scene, "actuation", ACTUATION_ANALYSIS_FILES))
