"""Dotted-key settings on raw scene configs: what presets and the accuracy-cost study vary.

A setting is a path into a scene's config section and a value, e.g.
``{"dynamics.timestep": "1 us", "effects.charge.model": "sites"}``. They are applied to the
raw YAML mapping before validation, so every value passes the same schema, unit and physics
checks as a hand-written scene.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

from pamflow.errors import ConfigError

# Keys that say one thing two ways: setting one drops the other from the scene, so a preset's
# `settle.ke_per_ring` replaces a scene's `settle.residual_force` (and back) instead of
# clashing with it.
ALTERNATIVES = {"settle.ke_per_ring": "residual_force",  # dotted key -> sibling it replaces
                "settle.residual_force": "ke_per_ring"}


def apply_settings(raw_scene: Mapping[str, Any], settings: Mapping[str, Any],
                   where: str) -> dict[str, Any]:
    """A deep copy of `raw_scene` with each dotted key set to its value.

    Missing intermediate sections are created ({}), except an effect or a protocol: a
    setting never switches on what the scene does not have (an uncharged scene stays
    uncharged, a compression setting gives a shear-only scene no compression). A key of
    ALTERNATIVES replaces its alternative.
    `where` names the settings in errors (e.g. 'presets.balanced.set')."""
    out = copy.deepcopy(dict(raw_scene))
    for key, value in settings.items():
        parts = key.split(".")
        node: dict[str, Any] = out
        for depth, part in enumerate(parts[:-1]):
            if part not in node:
                if depth == 1 and parts[0] in ("effects", "protocols"):
                    node = {}  # absent effect or protocol: the setting does not apply
                    break
                node[part] = {}
            if not isinstance(node[part], dict):
                raise ConfigError(f"{where}.{key}",
                                  f"'{'.'.join(parts[:depth + 1])}' is not a section")
            node = node[part]
        node[parts[-1]] = copy.deepcopy(value)
        sibling = ALTERNATIVES.get(key)
        if sibling is not None and f"{key.rsplit('.', 1)[0]}.{sibling}" not in settings:
            node.pop(sibling, None)
    return out


def expand_presets(config: Mapping[str, Any]) -> dict[str, Any]:
    """The config with every scene's `preset` applied (the preset's values win) and the
    `preset` key kept, so a scene still says which preset made it."""
    presets = config.get("presets") or {}
    out = dict(config)
    scenes = {}
    for name, raw in (config.get("scenes") or {}).items():
        preset = raw.get("preset") if isinstance(raw, Mapping) else None
        if preset is None:
            scenes[name] = raw
            continue
        if preset not in presets:
            raise ConfigError(f"scenes.{name}.preset",
                              f"no preset named '{preset}' (presets: "
                              f"{', '.join(sorted(presets)) or 'none defined'})")
        scenes[name] = apply_settings(raw, presets[preset].get("set", {}),
                                      f"presets.{preset}.set")
    out["scenes"] = scenes
    return out
