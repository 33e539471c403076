"""A stage's view of its scene holds everything the stage reads: its deck rendered from the
view equals the one rendered from the whole scene, for every scene of the shipped configs."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest
import yaml

from pamflow.config import load_scenes
from pamflow.scene import scene_from_params, scene_params, stage_key
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from tests.conftest import make_config

MAIN_CONFIGS = [Path("config") / n for n in ("config.yaml", "ci.yaml", "paper.yaml")]


def inputs(scene, stage) -> StageInputs:
    sites = scene.charge is not None and scene.charge.model == "sites"
    return StageInputs(source="SOURCE", n_rings=6, ring_extent=7e-3, top_rings=(5, 6),
                       bottom_rings=(1, 2), points_per_ring=scene.lattice.points,
                       site_type=2, site_mass=1e-9,  # every scene reserves the sites' type
                       sites_file="sites.data" if sites and stage in ("charge", "actuation")
                       else None)


def scenes_of(path: Path):
    return load_scenes(yaml.safe_load(path.read_text())).values()


@pytest.mark.parametrize("path", MAIN_CONFIGS, ids=str)
def test_deck_from_the_view_equals_the_deck_from_the_scene(path):
    n = 0
    for scene in scenes_of(path):
        for stage in scene.stages:
            full = DECK_BUILDERS[stage](scene.for_stage(stage), inputs(scene, stage)).render()
            view = scene.stage_view(stage)
            assert DECK_BUILDERS[stage](view, inputs(scene, stage)).render() == full, \
                (scene.name, stage)
            n += 1
    assert n > 0


@pytest.mark.parametrize("path", MAIN_CONFIGS, ids=str)
def test_params_round_trip_to_the_same_view(path):
    for scene in scenes_of(path):
        for stage in ["lattice", *scene.stages]:
            view = scene.stage_view(stage)
            params = pickle.loads(pickle.dumps(scene_params(view)))  # as a script receives them
            assert repr(scene_from_params(params)) == repr(view), (scene.name, stage)


def tiny(**overrides):
    return load_scenes(make_config(**overrides))["tiny"]


def test_wall_sigma_is_a_lattice_input():
    """The floor gap defaults to the wall sigma, so the lattice depends on it."""
    a, b = tiny(), tiny(**{"effects.contact.wall_sigma": "1.0 mm"})
    assert scene_params(a.stage_view("lattice")) != scene_params(b.stage_view("lattice"))


def test_the_contact_law_and_strength_are_no_lattice_input():
    """The builder places rings by the contact's sigma and the wall's sigma only, so an Eq. 1
    scene and its wca twin build one lattice and, both settling with wca, share a settle."""
    from pamflow.scene import shared_settles

    eq1 = tiny(**{"effects.contact.law": "eq1", "settle.contact_law": "wca"})
    wca = tiny(**{"effects.contact.law": "wca", "settle.contact_law": "wca"})
    stronger = tiny(**{"effects.contact.wall_epsilon": "2 J"})
    lattice = {repr(scene_params(s.stage_view("lattice"))) for s in (eq1, wca, stronger)}
    assert len(lattice) == 1
    assert shared_settles({"eq1": eq1, "wca": wca}) == {"eq1": "eq1", "wca": "eq1"}
    assert scene_params(eq1.stage_view("compression")) != \
        scene_params(wca.stage_view("compression"))


def test_the_charge_is_no_settle_input_but_a_charge_stage_input():
    """Every settle reserves the sites' atom type, so neither the model nor the amount
    changes a settle: uncharged, points- and sites-charged scenes settle alike."""
    plain = tiny()
    points = tiny(**{"effects.charge": {"amount": "1 nC", "model": "points"}})
    sites = tiny(**{"effects.charge": {"amount": "1 nC", "model": "sites"}})
    more = tiny(**{"effects.charge": {"amount": "2 nC", "model": "points"}})
    settle = {repr(scene_params(s.stage_view("equilibrate"))) for s in (plain, points, sites,
                                                                         more)}
    assert len(settle) == 1
    assert scene_params(points.stage_view("charge")) != scene_params(more.stage_view("charge"))
    assert scene_params(points.stage_view("charge")) != scene_params(sites.stage_view("charge"))


def test_a_protocol_edit_leaves_the_settle_params_alone():
    a, b = tiny(), tiny(**{"protocols.compression.rate": "3 cm/s"})
    assert scene_params(a.stage_view("equilibrate")) == scene_params(b.stage_view("equilibrate"))
    assert scene_params(a.stage_view("compression")) != scene_params(b.stage_view("compression"))
    assert scene_params(a.stage_view("shear")) == scene_params(b.stage_view("shear"))


def test_the_loading_drag_and_timestep_are_no_settle_inputs():
    """A settle runs at settle.damping (and settle.timestep when set), so scenes that differ
    only in their protocols' TDAMP or timestep share one settle and one charge relax."""
    charge = {"effects.charge": {"amount": "1 nC", "model": "sites"}}
    a = tiny(**charge)
    drag = tiny(**charge, **{"dynamics.damping": "1 ms"})
    dt = tiny(**charge, **{"dynamics.timestep": "2 us"})
    for stage in ("equilibrate", "charge"):
        assert stage_key(a, stage) == stage_key(drag, stage) == stage_key(dt, stage), stage
    assert scene_params(a.stage_view("compression")) != \
        scene_params(drag.stage_view("compression"))
    assert scene_params(a.stage_view("compression")) != scene_params(dt.stage_view("compression"))
    # without a settle timestep of its own, the settle runs at dynamics.timestep
    own = {**charge, "settle.timestep": None}
    assert stage_key(tiny(**own), "equilibrate") != \
        stage_key(tiny(**own, **{"dynamics.timestep": "2 us"}), "equilibrate")
    assert stage_key(tiny(**own), "equilibrate") == \
        stage_key(tiny(**own, **{"dynamics.damping": "1 ms"}), "equilibrate")


def test_a_deck_reading_a_part_the_view_leaves_out_fails():
    """The guard that makes a view complete by construction: a left-out part is None, so a
    deck that reads it stops instead of rendering a value its params do not hold."""
    scene = tiny()
    lattice_view = scene.stage_view("lattice")
    assert lattice_view.settle is None and lattice_view.dynamics is None
    with pytest.raises((AttributeError, TypeError)):  # None has no fields, formats as no number
        DECK_BUILDERS["equilibrate"](lattice_view, inputs(scene, "equilibrate"))
    settle_view = scene.stage_view("equilibrate")
    with pytest.raises(KeyError):
        DECK_BUILDERS["compression"](settle_view, inputs(scene, "compression"))


def test_settle_view_has_no_charge():
    scene = tiny(**{"effects.charge": {"amount": "1 nC", "model": "sites"}})
    assert scene.stage_view("equilibrate").charge is None
    assert scene.stage_view("charge").charge == scene.charge


def test_charged_twins_of_either_model_share_the_uncharged_settle():
    from pamflow.scene import shared_settles, stage_runs

    config = make_config()
    tiny_scene = config["scenes"]["tiny"]
    config["scenes"]["points"] = {**tiny_scene, "effects": {
        **tiny_scene["effects"], "charge": {"amount": "1 nC", "model": "points"}}}
    config["scenes"]["sites"] = {**tiny_scene, "effects": {
        **tiny_scene["effects"], "charge": {"amount": "1 nC", "model": "sites"}}}
    config["scenes"]["other"] = {**tiny_scene, "settle": {**tiny_scene["settle"],
                                                          "calm_checks": 3}}
    scenes = load_scenes(config)
    assert shared_settles(scenes) == {"tiny": "tiny", "points": "tiny", "sites": "tiny",
                                      "other": "other"}
    assert "equilibrate" not in stage_runs(scenes)["points"]
    assert stage_runs(scenes)["sites"][:1] == ["charge"]


def test_replicas_are_distinct_seeded_scenes_paired_across_twins():
    config = make_config(**{"replicas": 3})
    config["scenes"]["twin"] = {**config["scenes"]["tiny"], "effects": {
        **config["scenes"]["tiny"]["effects"], "charge": {"amount": "1 nC"}}}
    scenes = load_scenes(config)
    assert [n for n in scenes if n.startswith("tiny")] == ["tiny_r1", "tiny_r2", "tiny_r3"]
    seeds = {scenes[f"tiny_r{i}"].lattice.replica_seed for i in (1, 2, 3)}
    assert len(seeds) == 3
    assert scenes["tiny_r2"].ensemble_name == "tiny" and scenes["tiny_r2"].replica == 2
    assert scenes["twin_r2"].lattice == scenes["tiny_r2"].lattice  # the same realisation
    from pamflow.scene import shared_settles
    assert shared_settles(scenes)["twin_r2"] == "tiny_r2"


def test_the_charged_relax_may_have_its_own_rest_threshold():
    base = {"effects.charge": {"amount": "1 nC", "model": "sites"},
            "settle.ke_per_ring": None, "settle.residual_force": 0.01}
    same = tiny(**base)
    own = tiny(**base, **{"charging.residual_force": 0.05})
    m, g, tdamp = 0.01, 9.81, same.settle.damping
    assert own.charging.ke_per_ring == pytest.approx(0.5 * m * (0.05 * g * tdamp) ** 2)
    relax = DECK_BUILDERS["charge"](own, inputs(own, "charge")).render()
    assert "charging.residual_force 0.05" in relax
    assert f'if "${{ke_ring}} < {own.charging.ke_per_ring:.7g}' in relax.replace("e-0", "e-0")
    # the settle is untouched; the charge stage's params hold the new threshold
    assert scene_params(own.stage_view("equilibrate")) == \
        scene_params(same.stage_view("equilibrate"))
    assert scene_params(own.stage_view("charge")) != scene_params(same.stage_view("charge"))


def test_the_charged_relax_may_have_its_own_damping():
    """charging.damping: the relax's drag and, with a settle criterion in residual force,
    that force at the relax's damping; the settle and its deck stay as they were."""
    from pamflow.config import ConfigError
    from pamflow.stages.progress import target_for

    base = {"effects.charge": {"amount": "1 nC", "model": "sites"},
            "settle.ke_per_ring": None, "settle.residual_force": 0.01}
    same, own = tiny(**base), tiny(**base, **{"charging.damping": "1 ms"})
    m, g = 0.01, 9.81
    assert same.settle.damping != 1e-3
    relax = DECK_BUILDERS["charge"](own, inputs(own, "charge")).render()
    assert "settle.residual_force 0.01" in relax
    assert own.damping("charge") == pytest.approx(1e-3)
    assert own.damping("equilibrate") == same.damping("equilibrate") == same.settle.damping
    key, ke, residual = own.rest_threshold("charge")
    assert (key, residual) == ("settle", 0.01)  # the settle's criterion, at 1 ms
    assert ke == pytest.approx(0.5 * m * (0.01 * g * 1e-3) ** 2)
    assert own.charging.ke_per_ring is None
    assert same.rest_threshold("charge") == ("settle", same.settle.ke_per_ring, 0.01)
    for scene, tdamp in ((same, same.settle.damping), (own, 1e-3)):
        relax = DECK_BUILDERS["charge"](scene, inputs(scene, "charge")).commands()
        drag = next(c.split() for c in relax if c.startswith("fix") and " viscous " in c)
        assert m / scene.lattice.points / float(drag[4]) == pytest.approx(tdamp)
        # the progress line reads the relax's own threshold, as its deck does
        assert target_for(scene, "charge").ke_threshold == scene.rest_threshold("charge")[1]
    settle = [DECK_BUILDERS["equilibrate"](s, inputs(s, "equilibrate")).render()
              for s in (same, own)]
    assert settle[0] == settle[1]
    assert scene_params(own.stage_view("equilibrate")) == \
        scene_params(same.stage_view("equilibrate"))
    assert "damping" not in scene_params(same.stage_view("charge"))["charging"]
    assert scene_params(own.stage_view("charge")) != scene_params(same.stage_view("charge"))
    with pytest.raises(ConfigError, match=r"scenes\.tiny\.charging\.damping"):
        tiny(**base, **{"charging.damping": "20 us"})  # < 5 x the 5 us settle timestep


def test_the_charged_relax_may_check_its_rest_more_often():
    """charging.check_every: the relax's chunks, series and health checks; the settle's stay."""
    base = {"effects.charge": {"amount": "1 nC", "model": "sites"}}
    same, own = tiny(**base), tiny(**base, **{"charging.check_every": 200})
    assert same.check_every("charge") == same.settle.check_every == 1000
    assert own.check_every("charge") == 200 and own.check_every("equilibrate") == 1000
    relax = DECK_BUILDERS["charge"](own, inputs(own, "charge")).commands()
    assert "run           200 post no" in relax
    series = next(c.split() for c in relax if c.startswith("fix") and " ave/time " in c)
    assert series[4:7] == ["1", "20", "20"]
    assert DECK_BUILDERS["equilibrate"](own, inputs(own, "equilibrate")).render() == \
        DECK_BUILDERS["equilibrate"](same, inputs(same, "equilibrate")).render()
    assert "check_every" not in scene_params(same.stage_view("charge"))["charging"]
    from pamflow.stages.progress import target_for

    assert target_for(own, "charge").calm_steps == own.settle.calm_checks * 200


def test_the_progress_line_of_a_charge_relax_uses_its_own_threshold():
    from pamflow.stages.progress import target_for

    own = tiny(**{"effects.charge": {"amount": "1 nC", "model": "sites"},
                  "settle.ke_per_ring": None, "settle.residual_force": 0.01,
                  "charging.residual_force": 0.05})
    assert own.charging.ke_per_ring != own.settle.ke_per_ring
    assert target_for(own, "charge").ke_threshold == own.charging.ke_per_ring
    assert target_for(own, "equilibrate").ke_threshold == own.settle.ke_per_ring


def test_a_charge_relax_is_shared_only_by_scenes_whose_charge_and_settle_are_the_same():
    from pamflow.scene import shared_stages, stage_runs

    config = make_config()
    tiny = config["scenes"]["tiny"]
    charged = {**tiny, "effects": {**tiny["effects"],
                                   "charge": {"amount": "1 nC", "model": "sites"}}}
    config["scenes"] |= {
        "sites": charged,
        # the same charge relax, another protocol and a paper figure (which no preparation
        # stage reads): takes the relax of `sites`
        "sites_slow": {**charged, "paper": "figure3", "protocols": {"compression": {
            **tiny["protocols"]["compression"], "rate": "1 cm/s"}}},
        # another charge (amount), or another relax (charging): their own
        "sites_2nC": {**charged, "effects": {**tiny["effects"], "charge": {
            "amount": "2 nC", "model": "sites"}}},
        "sites_long": {**charged, "charging": {"max_steps": 123456}},
    }
    scenes = load_scenes(config)
    shared = shared_stages(scenes)
    assert shared["sites_slow"] == {"equilibrate": "tiny", "charge": "sites"}
    assert shared["sites_2nC"]["charge"] == "sites_2nC"
    assert shared["sites_long"]["charge"] == "sites_long"
    assert stage_runs(scenes)["sites_slow"] == ["compression"]
    assert stage_runs(scenes)["sites"] == ["charge", *tiny["protocols"]]
