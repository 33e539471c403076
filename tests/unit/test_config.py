"""Bad input is refused before any job, with the key's path and the reason."""

from __future__ import annotations

import pytest

from pamflow.config import load_scenes, load_yaml
from pamflow.errors import ConfigError
from pamflow.scene import scene_params
from tests.conftest import make_config


def refuse(config, key: str, reason: str) -> None:
    with pytest.raises(ConfigError) as err:
        load_scenes(config)
    assert err.value.key == key, err.value
    assert reason in str(err.value)


def test_defaults_are_filled_and_units_parsed(tiny_config):
    scene = load_scenes(tiny_config)["tiny"]
    assert scene.lattice.R == pytest.approx(2.68e-3)
    assert scene.lattice.mass == pytest.approx(0.01)
    assert scene.contact.wall_epsilon == pytest.approx(1.0)  # schema default "1 J"
    assert scene.settle.damping == pytest.approx(20e-3)  # schema default "20 ms"
    assert scene.charge is None
    assert scene.stages == ["equilibrate", "compression", "shear"]


def test_charged_scene_has_charge_stage():
    cfg = make_config(**{"effects.charge": {"amount": "1 nC"}})
    scene = load_scenes(cfg)["tiny"]
    assert scene.stages == ["equilibrate", "charge", "compression", "shear"]
    assert scene.previous_stage("compression") == "charge"
    assert scene.charge.cutoff == pytest.approx(0.2)


def test_unknown_topology():
    refuse(make_config(**{"lattice.topology": "K7"}), "scenes.tiny.lattice.topology", "K7")


@pytest.mark.parametrize("key", ["R", "d"])
def test_zero_or_negative_size(key):
    refuse(make_config(**{f"lattice.{key}": "0 mm"}), f"scenes.tiny.lattice.{key}", "> 0")
    refuse(make_config(**{f"lattice.{key}": "-1 mm"}), f"scenes.tiny.lattice.{key}", "")


def test_d_over_R_beyond_limit():
    refuse(make_config(**{"lattice.d": "2.5 mm"}), "scenes.tiny.lattice.d", "J4 limit")


def test_wrong_dimension():
    refuse(make_config(**{"lattice.mass": "10 mm"}), "scenes.tiny.lattice.mass", "not a mass")


def test_missing_units():
    refuse(make_config(**{"lattice.R": 2.68}), "scenes.tiny.lattice.R", "")


def test_strain_at_or_above_one():
    refuse(
        make_config(**{"protocols.compression.strain": 1.0}),
        "scenes.tiny.protocols.compression.strain",
        "< 1",
    )


def test_timestep_not_positive():
    refuse(make_config(**{"dynamics.timestep": "0 us"}), "scenes.tiny.dynamics.timestep", "> 0")


def test_timestep_too_close_to_damping():
    """dt > TDAMP/5 is refused (dt = TDAMP/5 was measured accurate: README, "Accuracy and
    cost")."""
    refuse(make_config(**{"dynamics.timestep": "5 us", "dynamics.damping": "24 us"}),
           "scenes.tiny.dynamics.damping", "unstable")
    load_scenes(make_config(**{"dynamics.timestep": "5 us", "dynamics.damping": "25 us"}))


def test_unknown_effect():
    refuse(make_config(**{"effects.magnetism": {"B": "1 T"}}), "scenes.tiny.effects", "magnetism")


def test_unknown_protocol():
    refuse(
        make_config(**{"protocols.torsion": {"strain": 0.1}}), "scenes.tiny.protocols", "torsion"
    )


def test_too_few_points_for_sigma():
    refuse(make_config(**{"lattice.points": 6}), "scenes.tiny.lattice.points", "pass through")


def test_malformed_yaml(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenes:\n  a: {lattice: [1, 2\n")
    with pytest.raises(ConfigError) as err:
        load_yaml(bad)
    assert "malformed YAML" in str(err.value) and "line" in str(err.value)


def test_missing_scenes():
    with pytest.raises(ConfigError) as err:
        load_scenes({})
    assert "scenes" in str(err.value)


def test_figure_must_name_an_existing_scene():
    cfg = make_config()
    cfg["figures"] = {"figure2": {"J4": "nope"}}
    refuse(cfg, "figures.figure2.J4", "no scene named 'nope'")


def test_figure_scene_must_run_the_protocol_it_shows():
    cfg = make_config(**{"protocols.shear": None})
    cfg["figures"] = {"figure2": {"J4": "tiny"}}
    refuse(cfg, "figures.figure2.J4", "no shear protocol")


def test_figure3_roles_must_match_the_charge():
    cfg = make_config()
    cfg["figures"] = {"figure3": {"J4": {"uncharged": "tiny", "charged": "tiny"}}}
    refuse(cfg, "figures.figure3.J4.charged", "uncharged")


def test_shipped_configs_are_valid():
    """Every config the repository ships, the main ones and the overlays that README tables
    were made with, names at least one scene and passes the schema and the checks."""
    from pathlib import Path

    from pamflow.config import load_config_file, load_yaml

    folder = Path(__file__).parents[2] / "config"
    shipped = sorted(folder.glob("*.yaml"))
    assert {"config.yaml", "ci.yaml", "paper.yaml"} <= {p.name for p in shipped}
    mains = [folder / "config.yaml", folder / "paper.yaml"]
    for path in shipped:
        own = load_yaml(path)["scenes"]
        # an overlay names scenes of a main config: as the base of its variants, or as a scene
        # it changes a key of (no lattice, no base); it goes after the main config that has them
        defined = {name for name, raw in own.items() if "lattice" in raw or "base" in raw}
        needed = {raw["base"] for raw in own.values() if "base" in raw} | (set(own) - defined)
        needed -= defined
        after = [m for m in mains if m != path and needed <= set(load_yaml(m)["scenes"])]
        assert not needed or after, f"{path.name}: no main config has {sorted(needed)}"
        scenes = load_config_file(*(after[:1] + [path] if needed else [path]))
        assert set(own) <= {s.ensemble_name for s in scenes.values()}, path.name


@pytest.mark.parametrize("topology, cells, n", [("J4", [1, 1, 1], 14), ("T6", [2, 2, 1], 24)])
def test_sites_per_ring_auto_follows_the_settled_table(topology, cells, n):
    changes = {"lattice.topology": topology, "lattice.cells": cells,
               "effects.charge": {"model": "sites", "amount": "1 nC"}}
    if topology == "T6":
        changes |= {"lattice.R": "2.35 mm", "lattice.d": "0.37 mm",
                    "effects.contact.sigma": "0.5 mm", "effects.contact.wall_sigma": "0.5 mm"}
    scene = load_scenes(make_config(**changes))["tiny"]
    assert scene.charge.n_sites == n
    custom = make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC", "n_sites": 24}})
    assert load_scenes(custom)["tiny"].charge.n_sites == 24


def test_too_few_sites_refused():
    with pytest.raises(ConfigError, match="n_sites"):
        load_scenes(make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC",
                                                      "n_sites": 2}}))


def test_actuation_needs_a_charge():
    with pytest.raises(ConfigError) as err:
        load_scenes(make_config(**{"protocols": {"actuation": {"duration": "1 ms"}}}))
    assert err.value.key == "scenes.tiny.protocols.actuation"


def test_timestep_past_the_wall_stability_limit_names_the_settle_timestep():
    # a 1 g ring on the default 1 J floor: omega = 4.4e5 rad/s, omega*dt = 2.2 at 5 us
    with pytest.raises(ConfigError) as err:
        load_scenes(make_config(**{"lattice.mass": "1 g"}))
    assert err.value.key == "scenes.tiny.settle.timestep"
    assert "wall_epsilon" in err.value.reason
    load_scenes(make_config(**{"lattice.mass": "1 g", "effects.contact.wall_epsilon": "0.1 J"}))


QS = "protocols.compression.quasistatic"


def test_quasistatic_defaults_are_filled():
    spec = load_scenes(make_config(**{QS: {}}))["tiny"].protocols["compression"]
    qs = spec.quasistatic
    assert qs is not None
    assert qs.increments == 20 and qs.calm_checks == 2 and qs.max_steps == 200000
    assert qs.ke_per_ring == pytest.approx(1e-10)
    assert qs.check_every == spec.output_every  # default: the protocol's output interval
    assert qs.damping is None and spec.damping is None  # dynamics.damping


def test_continuous_compression_has_no_quasistatic_and_unchanged_params():
    scene = load_scenes(make_config())["tiny"]
    assert scene.protocols["compression"].quasistatic is None
    # a field at its default stays out of the Snakemake params (adding it reran nothing)
    params = scene_params(scene.stage_view("compression"))
    assert "quasistatic" not in params["protocols"]["compression"]


def test_quasistatic_damping_is_the_stage_damping():
    scene = load_scenes(make_config(**{QS: {"damping": "1 ms", "check_every": 200}}))["tiny"]
    assert scene.damping("compression") == pytest.approx(1e-3)
    assert scene.damping("shear") == pytest.approx(scene.dynamics.damping)
    assert scene.protocols["compression"].quasistatic.check_every == 200


def test_quasistatic_needs_two_increments():
    refuse(make_config(**{QS: {"increments": 1}}),
           "scenes.tiny.protocols.compression.quasistatic.increments", "minimum")


def test_quasistatic_damping_too_close_to_the_timestep():
    refuse(make_config(**{QS: {"damping": "4 us"}}),
           "scenes.tiny.protocols.compression.quasistatic.damping", "unstable")


def test_quasistatic_bad_threshold_refused():
    refuse(make_config(**{QS: {"ke_per_ring": "0 J"}}),
           "scenes.tiny.protocols.compression.quasistatic.ke_per_ring", "> 0")
    refuse(make_config(**{QS: {"ke_per_ring": "1 mm"}}),
           "scenes.tiny.protocols.compression.quasistatic.ke_per_ring", "")


def test_quasistatic_residual_force_uses_the_hold_damping_and_the_ring_weight():
    # a 10 g ring held at TDAMP 100 us with 1 % of its weight unbalanced: KE 0.5 m (f g TDAMP)^2
    qs = load_scenes(make_config(**{QS: {"residual_force": 0.01, "damping": "100 us"}}))[
        "tiny"].protocols["compression"].quasistatic
    assert qs.ke_per_ring == pytest.approx(0.5 * 0.01 * (0.01 * 9.81 * 100e-6) ** 2)
    assert qs.residual_force == 0.01
    # without its own damping, the hold runs at dynamics.damping, and so does the threshold
    scene = load_scenes(make_config(**{QS: {"residual_force": 0.01}}))["tiny"]
    tdamp = scene.dynamics.damping
    assert scene.protocols["compression"].quasistatic.ke_per_ring == pytest.approx(
        0.5 * 0.01 * (0.01 * 9.81 * tdamp) ** 2)


def test_quasistatic_residual_force_refuses_a_second_threshold_and_no_gravity():
    refuse(make_config(**{QS: {"residual_force": 0.01, "ke_per_ring": "1e-9 J"}}),
           "scenes.tiny.protocols.compression.quasistatic.residual_force", "not both")
    refuse(make_config(**{QS: {"residual_force": 0.01}, "effects.gravity": None}),
           "scenes.tiny.protocols.compression.quasistatic.residual_force", "no gravity")


def test_settle_ke_threshold_defaults_to_1e_10_joule():
    scene = load_scenes(make_config(**{"settle.ke_per_ring": None}))["tiny"]
    assert scene.settle.ke_per_ring == pytest.approx(1e-10)
    assert scene.settle.residual_force is None
    assert "residual_force" not in scene_params(scene.stage_view("equilibrate"))["settle"]


def test_residual_force_sets_the_ke_threshold_from_weight_and_damping():
    # a 10 g ring at TDAMP 100 us with 1 % of its weight unbalanced drifts at
    # 0.01 * 9.81 m/s^2 * 100 us = 9.81 um/s: KE = 0.5 * 0.01 kg * (9.81e-6 m/s)^2
    scene = load_scenes(make_config(**{"settle.ke_per_ring": None,
                                       "settle.residual_force": 0.01,
                                       "settle.damping": "100 us"}))["tiny"]
    assert scene.settle.ke_per_ring == pytest.approx(0.5 * 0.01 * (0.01 * 9.81 * 100e-6) ** 2)
    assert scene.settle.residual_force == 0.01
    assert scene_params(scene.stage_view("equilibrate"))["settle"]["residual_force"] == 0.01
    # ten times the damping, the same force: a hundred times the KE
    slow = load_scenes(make_config(**{"settle.ke_per_ring": None,
                                      "settle.residual_force": 0.01,
                                      "settle.damping": "1 ms"}))["tiny"]
    assert slow.settle.ke_per_ring == pytest.approx(100 * scene.settle.ke_per_ring)


def test_residual_force_refuses_a_second_threshold_and_a_weightless_scene():
    refuse(make_config(**{"settle.residual_force": 0.01}),  # TINY_SCENE gives ke_per_ring
           "scenes.tiny.settle.residual_force", "not both")
    refuse(make_config(**{"settle.ke_per_ring": None, "settle.residual_force": 0.01,
                          "effects.gravity": None}),
           "scenes.tiny.settle.residual_force", "no gravity")
    refuse(make_config(**{"settle.ke_per_ring": None, "settle.residual_force": 1.5}),
           "scenes.tiny.settle.residual_force", "")
