"""A scene's `base:` names the scene it varies: its mapping with the variant's own keys
merged in, so a variant config states only what it changes."""

from __future__ import annotations

import pytest

from pamflow.config import load_config_file, load_scenes
from pamflow.errors import ConfigError
from pamflow.settings import expand_bases, merge
from tests.conftest import make_config


def with_variants(**variants) -> dict:
    config = make_config()
    config["scenes"] |= variants
    return config


def test_merge_is_snakemakes_configfile_merge():
    a = {"x": {"y": 1, "z": [1, 2]}, "w": 0}
    assert merge(a, {"x": {"z": [3]}, "v": 1}) == {"x": {"y": 1, "z": [3]}, "w": 0, "v": 1}
    assert a == {"x": {"y": 1, "z": [1, 2]}, "w": 0}  # the base is not touched


def test_a_variant_differs_from_its_base_in_its_own_keys_only():
    scenes = load_scenes(with_variants(slow={"base": "tiny", "dynamics": {"damping": "1 ms"}}))
    tiny, slow = scenes["tiny"], scenes["slow"]
    assert slow.dynamics.damping == pytest.approx(1e-3)
    assert slow.dynamics.timestep == tiny.dynamics.timestep  # kept from the base, key by key
    assert slow.lattice == tiny.lattice and slow.settle == tiny.settle
    assert slow.protocols == tiny.protocols


def test_a_base_may_have_a_base_and_a_variant_may_add_an_effect():
    scenes = load_scenes(with_variants(
        charged={"base": "tiny", "effects": {"charge": {"amount": "1 nC"}}},
        slow={"base": "charged", "dynamics": {"damping": "1 ms"}}))
    assert scenes["slow"].charge == scenes["charged"].charge
    assert scenes["slow"].charge.amount == pytest.approx(1e-9)
    assert scenes["tiny"].charge is None


def test_a_variants_rest_threshold_replaces_its_alternative():
    """settle.residual_force and settle.ke_per_ring say one thing two ways (ALTERNATIVES): a
    variant's one replaces the base's other instead of clashing with it."""
    raw = expand_bases(with_variants(loose={"base": "tiny",
                                            "settle": {"residual_force": 0.1}}))["scenes"]
    assert "ke_per_ring" in raw["tiny"]["settle"]
    assert "ke_per_ring" not in raw["loose"]["settle"]
    assert raw["loose"]["settle"]["residual_force"] == 0.1
    assert "base" not in raw["loose"]
    scenes = load_scenes(with_variants(loose={"base": "tiny", "settle": {"residual_force": 0.1}}))
    assert scenes["loose"].settle.residual_force == 0.1


@pytest.mark.parametrize("variants, key, reason", [
    ({"v": {"base": "nope"}}, "scenes.v.base", "names no scene 'nope'"),
    ({"v": {"base": 3}}, "scenes.v.base", "must name a scene"),
    ({"a": {"base": "b"}, "b": {"base": "a"}}, "scenes.b.base", "cycle: a -> b -> a"),
])
def test_a_bad_base_is_refused_with_its_key(variants, key, reason):
    with pytest.raises(ConfigError) as err:
        load_scenes(with_variants(**variants))
    assert err.value.key == key, err.value
    assert reason in str(err.value)


def test_a_base_in_an_earlier_file_is_found(tmp_path):
    (tmp_path / "a.yaml").write_text(
        "scenes:\n  tiny:\n    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm,"
        " points: 40, mass: 10 g}\n")
    (tmp_path / "b.yaml").write_text("scenes:\n  big:\n    base: tiny\n"
                                     "    lattice: {cells: [2, 1, 1]}\n")
    scenes = load_config_file(tmp_path / "a.yaml", tmp_path / "b.yaml")
    assert scenes["big"].lattice.cells == (2, 1, 1)
    assert scenes["big"].lattice.points == scenes["tiny"].lattice.points
    with pytest.raises(ConfigError, match="when both files are given"):
        load_config_file(tmp_path / "b.yaml")
