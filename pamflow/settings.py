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
                "settle.residual_force": "ke_per_ring",
                "protocols.compression.quasistatic.ke_per_ring": "residual_force",
                "protocols.compression.quasistatic.residual_force": "ke_per_ring"}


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


def merge(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """A deep copy of `base` with `over` merged in: mappings merge key by key, anything else
    (a value, a list) is replaced. Snakemake's own merge, the one `snakemake --configfile a b`
    applies to b and a."""
    from snakemake.utils import update_config

    out = copy.deepcopy(dict(base))
    update_config(out, copy.deepcopy(dict(over)))
    return out


def _leaf_keys(raw: Mapping[str, Any], prefix: str = "") -> list[str]:
    return [k for key, value in raw.items()
            for k in ([f"{prefix}{key}"] if not isinstance(value, Mapping) or not value
                      else _leaf_keys(value, f"{prefix}{key}."))]


def expand_bases(config: Mapping[str, Any]) -> dict[str, Any]:
    """The config with every scene's `base: <scene>` replaced by that scene's mapping with
    the scene's own keys merged in (`merge`; a key of ALTERNATIVES replaces its
    alternative), so a variant states only what it changes. A base may have a base itself;
    the `base` key is dropped."""
    raw_scenes = dict(config.get("scenes") or {})
    done: dict[str, Any] = {}

    def resolve(name: str, chain: tuple[str, ...]) -> Any:
        if name in done:
            return done[name]
        raw = raw_scenes[name]
        if not isinstance(raw, Mapping) or "base" not in raw:
            done[name] = raw
            return raw
        base, key = raw["base"], f"scenes.{name}.base"
        if not isinstance(base, str):
            raise ConfigError(key, f"must name a scene, got {base!r}")
        if base not in raw_scenes:
            raise ConfigError(key, f"names no scene '{base}' (scenes: "
                              f"{', '.join(sorted(raw_scenes))}); a base in another config "
                              "file is found when both files are given (--configfile a b)")
        if base in chain:
            raise ConfigError(key, "the bases form a cycle: "
                              f"{' -> '.join((*chain, name, base)[chain.index(base):])}")
        own = {k: v for k, v in raw.items() if k != "base"}
        out = merge(resolve(base, (*chain, name)), own)
        leaves = _leaf_keys(own)
        for leaf in leaves:
            sibling, section = ALTERNATIVES.get(leaf), leaf.rpartition(".")[0]
            if sibling is not None and f"{section}.{sibling}" not in leaves:
                node = out
                for part in section.split("."):
                    node = node[part]
                node.pop(sibling, None)
        done[name] = out
        return out

    return {**config, "scenes": {name: resolve(name, ()) for name in raw_scenes}}
