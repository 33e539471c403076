"""Errors a user should read: each names what was wrong and where."""

from __future__ import annotations

from enum import Enum


class PamflowError(Exception):
    """Base of every error pamflow raises on purpose."""


class ConfigError(PamflowError, ValueError):
    """A config value is invalid; `key` is its dotted path in the config."""

    def __init__(self, key: str, reason: str) -> None:
        self.key = key
        self.reason = reason
        super().__init__(f"config key '{key}': {reason}")


class FailureKind(Enum):
    """Why a stage failed, for code to branch on (the message is for people)."""

    HEALTH_TRIP = "health_trip"  # a fix halt monitor (distance, speed) stopped the run
    WALL_REACHED = "wall_reached"  # a point reached a wall (LAMMPS fix wall error)
    LEFT_BOX = "left_box"  # a rigid ring left the simulation box
    LOST_ATOMS = "lost_atoms"  # LAMMPS lost atoms
    NOT_SETTLED = "not_settled"  # a settle or relaxation loop ran out of steps (FAIL_MARK)
    WALL_TIME = "wall_time"  # LAMMPS ran past the time limit pamflow gave it
    TORN_CHECKPOINT = "torn_checkpoint"  # LAMMPS could not read a restart (torn by a kill)
    NO_CHECKPOINT = "no_checkpoint"  # no readable checkpoint left to resume from
    NON_FINITE = "non_finite"  # NaN or inf in the thermo output
    INCOMPLETE = "incomplete"  # LAMMPS stopped before the end of the deck
    EXIT_CODE = "exit_code"  # LAMMPS exited non-zero without saying why
    LAMMPS_ERROR = "lammps_error"  # any other LAMMPS ERROR line
    CATENATION_BROKEN = "catenation_broken"  # the final state has a ring through another
    NO_STRAIN = "no_strain"  # a shear to failure sustained no strain before failing
    SETUP = "setup"  # the stage cannot be set up (not a stage of the scene, bad layers)


class StageError(PamflowError, RuntimeError):
    """A LAMMPS stage failed; names the scene, the stage and the cause, and says its `kind`."""

    def __init__(self, scene: str, stage: str, cause: str,
                 kind: FailureKind = FailureKind.LAMMPS_ERROR) -> None:
        self.scene = scene
        self.stage = stage
        self.cause = cause
        self.kind = kind
        super().__init__(f"scene '{scene}', stage '{stage}' failed: {cause}")
