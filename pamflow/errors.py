"""Errors a user should read: each names what was wrong and where."""

from __future__ import annotations


class PamflowError(Exception):
    """Base of every error pamflow raises on purpose."""


class ConfigError(PamflowError, ValueError):
    """A config value is invalid; `key` is its dotted path in the config."""

    def __init__(self, key: str, reason: str) -> None:
        self.key = key
        self.reason = reason
        super().__init__(f"config key '{key}': {reason}")


class StageError(PamflowError, RuntimeError):
    """A LAMMPS stage failed; names the scene, the stage and the cause."""

    def __init__(self, scene: str, stage: str, cause: str) -> None:
        self.scene = scene
        self.stage = stage
        self.cause = cause
        super().__init__(f"scene '{scene}', stage '{stage}' failed: {cause}")
