"""Presets and dotted settings: what they change, what they must never switch on."""

from __future__ import annotations

import pytest

from pamflow.config import load_scenes
from pamflow.errors import ConfigError
from pamflow.settings import apply_settings
from tests.conftest import make_config

PRESETS = {
    "paper": {"set": {"dynamics.timestep": "0.1 us", "effects.charge.model": "points"}},
    "balanced": {"set": {"dynamics.timestep": "1 us", "effects.charge.model": "sites",
                         "effects.charge.n_sites": "auto"}},
}


def test_apply_settings_sets_nested_keys_on_a_copy():
    raw = {"dynamics": {"timestep": "1 us"}, "lattice": {"points": 40}}
    out = apply_settings(raw, {"dynamics.timestep": "2 us", "settle.damping": "1 ms"}, "x")
    assert out == {"dynamics": {"timestep": "2 us"}, "lattice": {"points": 40},
                   "settle": {"damping": "1 ms"}}
    assert raw["dynamics"]["timestep"] == "1 us"  # the input is untouched


def test_settings_never_switch_on_an_effect_or_a_protocol():
    raw = {"effects": {"contact": {}}, "protocols": {"shear": {}}}
    out = apply_settings(raw, {"effects.charge.model": "sites",
                               "protocols.compression.rate": "1 cm/s"}, "x")
    assert out == raw


def test_a_rest_threshold_setting_replaces_the_other_kind():
    raw = {"settle": {"residual_force": 0.002, "damping": "100 us"}}
    out = apply_settings(raw, {"settle.ke_per_ring": "1e-9 J"}, "x")
    assert out["settle"] == {"ke_per_ring": "1e-9 J", "damping": "100 us"}
    back = apply_settings(out, {"settle.residual_force": 0.01}, "x")
    assert back["settle"] == {"residual_force": 0.01, "damping": "100 us"}
    # a preset with the KE threshold loads on a scene that rests on residual_force
    config = make_config(**{"settle.ke_per_ring": None, "settle.residual_force": 0.002,
                            "preset": "loose"})
    config["presets"] = {"loose": {"set": {"settle.ke_per_ring": "1e-9 J"}}}
    settle = load_scenes(config)["tiny"].settle
    assert settle.ke_per_ring == pytest.approx(1e-9) and settle.residual_force is None


def test_a_setting_through_a_value_is_refused_with_its_key():
    with pytest.raises(ConfigError) as err:
        apply_settings({"lattice": {"points": 40}}, {"lattice.points.n": 3}, "presets.p.set")
    assert err.value.key == "presets.p.set.lattice.points.n"


def test_preset_replaces_the_scene_values_it_lists():
    cfg = make_config(**{"effects.charge": {"amount": "1 nC", "model": "points"},
                         "preset": "balanced", "dynamics.damping": "10 us"})
    cfg["presets"] = PRESETS
    scene = load_scenes(cfg)["tiny"]
    assert scene.dynamics.timestep == pytest.approx(1e-6)
    assert scene.charge.model == "sites" and scene.charge.n_sites == 14  # auto on J4
    assert scene.dynamics.damping == pytest.approx(10e-6)  # not in the preset: the scene's


def test_preset_keeps_an_uncharged_scene_uncharged():
    cfg = make_config(preset="paper", **{"dynamics.damping": "10 us"})
    cfg["presets"] = PRESETS
    scene = load_scenes(cfg)["tiny"]
    assert scene.charge is None
    assert scene.dynamics.timestep == pytest.approx(1e-7)


def test_unknown_preset_is_refused_with_the_scene_key():
    cfg = make_config(preset="quick")
    cfg["presets"] = PRESETS
    with pytest.raises(ConfigError) as err:
        load_scenes(cfg)
    assert err.value.key == "scenes.tiny.preset"
    assert "balanced, paper" in str(err.value)


def test_preset_values_pass_the_physics_checks():
    """A preset's timestep is checked against the scene's damping like any other."""
    cfg = make_config(preset="balanced", **{"dynamics.damping": "2 us"})
    cfg["presets"] = PRESETS
    with pytest.raises(ConfigError) as err:
        load_scenes(cfg)
    assert err.value.key == "scenes.tiny.dynamics.damping"


def test_demo_config_presets_load():
    from pamflow.config import REPO_ROOT, load_yaml

    cfg = load_yaml(REPO_ROOT / "config" / "config.yaml")
    assert {"paper", "balanced", "fast"} <= set(cfg["presets"])
    for name in cfg["presets"]:
        scene = dict(cfg["scenes"]["j4_charged"], preset=name)
        scene["dynamics"] = {"timestep": "1 us", "damping": "10 us"}
        load_scenes({"scenes": {"s": scene}, "presets": cfg["presets"]})
