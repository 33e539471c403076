"""Integer keys are cast when integral (50.0 -> 50) or refused naming the key (50.5), and
names and quantities are anchored at their true end (a trailing newline is refused)."""

from __future__ import annotations

import copy

import pytest

from pamflow.config import load_scenes, validate
from pamflow.errors import ConfigError
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from tests.conftest import make_config

CHARGED = {"amount": "1 nC", "model": "sites"}
QS = {"increments": 4, "check_every": 100, "calm_checks": 2, "max_steps": 20000}
ACTUATION = {"output_every": 100, "dump_every": 1000}

# dotted path in the whole config -> (valid integer, config changes it needs)
INTEGER_KEYS = {
    "scenes.tiny.lattice.points": (40, {}),
    "scenes.tiny.lattice.cells.0": (1, {}),
    "scenes.tiny.lattice.boxes.0.1.2": (1, {"lattice.cells": None,
                                            "lattice.boxes": [[[0, 0, 0], [1, 1, 1]]]}),
    "scenes.tiny.dynamics.seed": (7, {}),
    "scenes.tiny.replicas": (1, {}),
    "scenes.tiny.settle.check_every": (1000, {}),
    "scenes.tiny.settle.calm_checks": (2, {}),
    "scenes.tiny.settle.min_steps": (2000, {}),
    "scenes.tiny.settle.max_steps": (200000, {}),
    "scenes.tiny.settle.dump_every": (2000, {}),
    "scenes.tiny.charging.steps": (5000, {"effects.charge": CHARGED}),
    "scenes.tiny.charging.max_steps": (200000, {"effects.charge": CHARGED}),
    "scenes.tiny.health.checkpoint_every": (20000, {}),
    "scenes.tiny.effects.charge.n_sites": (12, {"effects.charge": CHARGED}),
    "scenes.tiny.protocols.compression.output_every": (50, {}),
    "scenes.tiny.protocols.compression.dump_every": (2000, {}),
    "scenes.tiny.protocols.shear.output_every": (50, {}),
    "scenes.tiny.protocols.shear.dump_every": (2000, {}),
    **{f"scenes.tiny.protocols.compression.quasistatic.{k}": (v, {
        "protocols.compression.quasistatic": dict(QS)}) for k, v in QS.items()},
    **{f"scenes.tiny.protocols.actuation.{k}": (v, {
        "effects.charge": CHARGED, "protocols.actuation": dict(ACTUATION)})
       for k, v in ACTUATION.items()},
    "threads": (2, {}),
    "analysis.catenation_every": (1, {}),
}


def _config(path: str, value, changes: dict):
    cfg = make_config(**copy.deepcopy(changes))
    node = cfg
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
    if isinstance(node, list):
        node[int(keys[-1])] = value
    else:
        node[keys[-1]] = value
    return cfg


def _get(data, path: str):
    for k in path.split("."):
        data = data[int(k)] if isinstance(data, list) else data[k]
    return data


@pytest.mark.parametrize("path", sorted(INTEGER_KEYS))
def test_an_integral_float_is_cast_to_int(path):
    value, changes = INTEGER_KEYS[path]
    cfg = _config(path, float(value), changes)
    got = _get(validate(cfg), path)
    assert got == value and type(got) is int, path
    load_scenes(cfg)  # and the whole config passes


@pytest.mark.parametrize("path", sorted(INTEGER_KEYS))
def test_a_fractional_value_is_refused_naming_the_key(path):
    value, changes = INTEGER_KEYS[path]
    with pytest.raises(ConfigError) as err:
        load_scenes(_config(path, value + 0.5, changes))
    assert err.value.key == path, err.value
    assert str(value + 0.5) in str(err.value)


def test_output_every_50_0_is_the_scene_integer_50_and_its_deck_says_so():
    scenes = {v: load_scenes(make_config(**{"protocols.compression.output_every": v,
                                           "settle.check_every": 10 * v}))["tiny"]
              for v in (50, 50.0)}
    spec = scenes[50.0].protocols["compression"]
    assert type(spec.output_every) is int and type(scenes[50.0].settle.check_every) is int
    inp = StageInputs(source="S", n_rings=6, ring_extent=7e-3, points_per_ring=40)
    for stage in ("equilibrate", "compression"):
        text = DECK_BUILDERS[stage](scenes[50.0], inp).render()
        assert text == DECK_BUILDERS[stage](scenes[50], inp).render(), stage
    assert "  run           500 post no" in DECK_BUILDERS["equilibrate"](scenes[50.0],
                                                                          inp).render()


@pytest.mark.parametrize("name", ["x\n", "tiny\n", "a b"])
def test_a_scene_name_with_a_trailing_newline_is_refused_at_config_time(name):
    cfg = make_config()
    cfg["scenes"] = {name: cfg["scenes"]["tiny"]}
    with pytest.raises(ConfigError) as err:
        load_scenes(cfg)
    assert err.value.key == "scenes", err.value
    assert repr(name) in str(err.value)  # names the offending key


def test_a_quantity_with_a_trailing_newline_is_refused():
    with pytest.raises(ConfigError) as err:
        load_scenes(make_config(**{"lattice.R": "2.68 mm\n"}))
    assert err.value.key == "scenes.tiny.lattice.R", err.value


@pytest.mark.parametrize("where", ["presets", "study_knob"])
def test_other_names_are_anchored_at_the_true_end(where):
    cfg = make_config()
    if where == "presets":
        cfg["presets"] = {"fast\n": {"set": {"dynamics.timestep": "1 us"}}}
        key = "presets"
    else:
        cfg["study"] = {"sweeps": {"tiny": {"dt": {"key": "dynamics.timestep\n",
                                                   "values": ["1 us", "2 us"]}}}}
        key = "study.sweeps.tiny.dt.key"
    with pytest.raises(ConfigError) as err:
        load_scenes(cfg)
    assert err.value.key == key, err.value


MAP_SCENE = {
    "lattice": {"topology": "J4", "cells": [1, 1, 1], "R": "2.68 mm", "d": "0.80 mm",
                "points": 60, "mass": "10 g"},
    "effects": {"contact": {"sigma": "1.12 mm"}, "gravity": {"g": "9.81 m/s^2"}},
    "protocols": {"compression": {"strain": 0.05, "rate": "20 cm/s"}},
}


def _map_config(path: str, value) -> dict:
    """A config with a charge map whose `path` (charge_map.charge or one topology's) holds
    n_sites = value: the three n_sites keys share one schema definition ($defs/n_sites)."""
    cfg = {"scenes": {"x": copy.deepcopy(MAP_SCENE)},
           "charge_map": {"replicas": 3, "groups": [0.5],
                          "topologies": {"J4": {"scene": copy.deepcopy(MAP_SCENE),
                                                "d_over_R": [0.3]}}}}
    node = cfg
    for k in path.split(".")[:-1]:
        node = node.setdefault(k, {})
    node["n_sites"] = value
    return cfg


@pytest.mark.parametrize("path", ["charge_map.charge.n_sites",
                                  "charge_map.topologies.J4.charge.n_sites"])
def test_charge_map_sites_are_cast_through_the_shared_definition(path):
    assert _get(validate(_map_config(path, 14.0)), path) == 14
    assert type(_get(validate(_map_config(path, 14.0)), path)) is int
    assert _get(validate(_map_config(path, "auto")), path) == "auto"
    for bad in (14.5, 2, "many"):
        with pytest.raises(ConfigError) as err:
            validate(_map_config(path, bad))
        assert err.value.key == path, (bad, err.value)
