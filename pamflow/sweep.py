"""Sweeps of ordinary scenes: the one place that turns a sweep's points (convergence in
sample size, the d/R x charge map) into validated scenes with replicas.

A sweep point is a config scene of its own, so every replica is an ordinary scene run by the
ordinary rules (side by side locally, one SLURM job per stage under the cluster profile) and
its values pass the same checks as a hand-written scene. Replicas come from
`pamflow.config.replicas_of` (through `load_scenes`): an uncharged point and its charged
twin get the same realisation for the same replica number.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

from pamflow.config import load_scenes
from pamflow.errors import ConfigError
from pamflow.scene import Scene
from pamflow.settings import apply_settings


def point_raw(scene: Mapping[str, Any], replicas: int, where: str,
              settings: Mapping[str, Any] | None = None,
              charge: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The raw config scene of one sweep point: a copy of the sweep's `scene` with its
    dotted `settings` applied, `replicas` replicas and, for a charged point, `charge` as
    its charge effect (a setting never switches an effect on; the charge does)."""
    raw = apply_settings(scene, dict(settings or {}), where)
    raw["replicas"] = int(replicas)
    if charge is not None:
        raw.setdefault("effects", {"contact": {}, "gravity": {}})
        raw["effects"]["charge"] = copy.deepcopy(dict(charge))
    return raw


def sweep_scenes(config: Mapping[str, Any], raws: Mapping[str, Mapping[str, Any]]
                 ) -> dict[str, Scene]:
    """Every replica of the points `raws` (point name -> raw scene), validated like any
    scene with the config's presets applied, by run name."""
    if not raws:
        return {}
    return load_scenes({"scenes": dict(raws), "presets": config.get("presets", {})})


def all_sweep_scenes(config: Mapping[str, Any]) -> dict[str, Scene]:
    """The runs of every sweep section of the config (convergence, charge_map), by name;
    refuses a run named like a config scene or like another sweep's run."""
    from pamflow.charge_map import charge_map_scenes
    from pamflow.convergence import convergence_scenes

    out: dict[str, Scene] = {}
    for section, scenes in (("convergence", convergence_scenes(config)),
                            ("charge_map", charge_map_scenes(config))):
        clash = sorted((set(scenes) & set(out)) | (set(scenes) & set(config.get("scenes", {}))))
        if clash:
            raise ConfigError(section, f"its run '{clash[0]}' has the name of another scene "
                                       "or run: rename the scene")
        out |= scenes
    return out
