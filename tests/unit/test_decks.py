"""The generated decks hold exactly the commands of the effects a scene asks for."""

from __future__ import annotations

import pytest

from pamflow.config import load_scenes
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from tests.conftest import make_config

INPUTS = StageInputs(
    source="SOURCE", n_rings=6, ring_extent=7e-3, top_rings=(5, 6), bottom_rings=(1, 2)
)


def decks(config) -> dict[str, list[str]]:
    scene = load_scenes(config)["tiny"]
    return {stage: DECK_BUILDERS[stage](scene, INPUTS).commands() for stage in scene.stages}


def has(commands: list[str], prefix: str) -> bool:
    return any(c.startswith(prefix) for c in commands)


def test_uncharged_scene_has_no_coulomb_and_no_charge_stage():
    d = decks(make_config())
    assert "charge" not in d
    for stage, cmds in d.items():
        assert not any("coul" in c for c in cmds), stage
        assert not has(cmds, "set "), stage


def test_charged_scene_adds_coulomb_after_the_charges_go_on():
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "cutoff": "20 cm"}}))
    assert list(d) == ["equilibrate", "charge", "compression", "shear"]
    assert not any("coul" in c for c in d["equilibrate"])  # charges come in the charge stage
    for stage in ("charge", "compression", "shear"):
        assert any(c.startswith("pair_style") and "coul/cut 0.2" in c for c in d[stage]), stage
    assert (
        "set             group all charge 1e-09".split()
        == next(c for c in d["charge"] if c.startswith("set")).split()
    )


@pytest.mark.parametrize(
    "per, expected", [("point", 1e-9), ("ring", 1e-9 / 40), ("total", 1e-9 / (40 * 6))]
)
def test_charge_per_point_ring_or_total(per, expected):
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "per": per}}))
    line = next(c for c in d["charge"] if c.startswith("set"))
    assert float(line.split()[-1]) == pytest.approx(expected)


def test_ring_map_sets_per_ring_charges():
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "ring_map": {"3": 2.0}}}))
    assert "set mol 3 charge 2e-09" in [" ".join(c.split()) for c in d["charge"]]


@pytest.mark.parametrize("gravity", [None, {"g": "0 m/s^2"}])
def test_no_gravity_means_no_gravity_fix_and_no_floor(gravity):
    d = decks(make_config(**{"effects.gravity": gravity}))
    for stage, cmds in d.items():
        assert not any("gravity" in c.split()[2:3] for c in cmds if c.startswith("fix")), stage
    assert not any("wall/table" in c for c in d["equilibrate"])
    assert not any("wall/table" in c for c in d["shear"])
    # the compression still has its two walls
    walls = next(c for c in d["compression"] if "wall/table" in c)
    assert "zlo" in walls and "zhi v_ztop" in walls


def test_gravity_fix_and_floor_when_gravity_is_on():
    d = decks(make_config())
    assert has(d["equilibrate"], "fix             gravity all gravity 9.81 vector 0 0 -1")
    floor = next(c for c in d["equilibrate"] if "wall/table" in c)
    assert "zlo 0.0" in floor and "zhi" not in floor


def test_compression_only_scene_has_no_shear_groups():
    d = decks(make_config(**{"protocols.shear": None}))
    assert list(d) == ["equilibrate", "compression"]
    for cmds in d.values():
        groups = [c.split()[1] for c in cmds if c.startswith("group")]
        assert groups == ["points"] and not any(" move " in c for c in cmds)


def test_shear_has_held_layers_and_no_top_wall():
    d = decks(make_config())["shear"]
    assert "group top molecule 5 6" in [" ".join(c.split()) for c in d]
    assert "group bottom molecule 1 2" in [" ".join(c.split()) for c in d]
    assert any("rigid/small" in c and c.split()[2] == "mobile" for c in d)
    assert not any("zhi" in c for c in d)


def test_stages_chain_through_restarts():
    scene = load_scenes(make_config(**{"effects.charge": {"amount": "1 nC"}}))["tiny"]
    assert scene.previous_stage("equilibrate") == "lattice"
    assert scene.previous_stage("charge") == "equilibrate"
    assert scene.previous_stage("compression") == "charge"
    assert scene.previous_stage("shear") == "charge"
    d = DECK_BUILDERS["compression"](scene, INPUTS).commands()
    assert d[1].split() == ["read_restart", "SOURCE"]
    eq = DECK_BUILDERS["equilibrate"](scene, INPUTS).commands()
    assert "read_data" in eq[4] and not has(eq, "read_restart")


def test_contact_laws():
    wca = decks(make_config())["equilibrate"]
    assert has(wca, "pair_style      lj/cut 0.00112") and has(wca, "pair_modify     shift yes")
    eq1 = decks(make_config(**{"effects.contact.law": "eq1"}))["equilibrate"]
    style = next(c for c in eq1 if c.startswith("pair_style"))
    coeff = next(c for c in eq1 if c.startswith("pair_coeff"))
    assert "lepton 0.00112" in style and "eps*(sig/r)^12" in coeff
    assert not has(eq1, "pair_modify")  # the paper's law is not shifted


def test_rigid_rings_without_intra_ring_pairs():
    for cmds in decks(make_config()).values():
        assert has(cmds, "neigh_modify    exclude molecule/intra all")
        assert any("rigid/small molecule langevin 0 0" in c for c in cmds)


def test_settle_loop_fails_loudly_at_the_step_cap():
    eq = decks(make_config())["equilibrate"]
    assert any(c.startswith("print") and "PAMFLOW_FAIL" in c for c in eq)
    assert "quit            3" in eq


def test_residual_force_threshold_reaches_the_settle_loop():
    eq = decks(make_config(**{"settle.ke_per_ring": None, "settle.residual_force": 0.01,
                              "settle.damping": "100 us"}))["equilibrate"]
    ke = 0.5 * 0.01 * (0.01 * 9.81 * 100e-6) ** 2  # 4.81e-13 J
    tests = [c for c in eq if c.lstrip().startswith('if "${ke_ring} <')]
    assert len(tests) == 1
    assert float(tests[0].split("<")[1].split('"')[0]) == pytest.approx(ke, rel=1e-6)


SITES_INPUTS = StageInputs(source="SOURCE", n_rings=6, ring_extent=7e-3, points_per_ring=40,
                           top_rings=(5, 6), bottom_rings=(1, 2),
                           site_type=2, site_mass=1e-9)


def sites_decks(config) -> dict[str, list[str]]:
    from dataclasses import replace

    scene = load_scenes(config)["tiny"]
    out = {}
    for stage in scene.stages:
        inp = replace(SITES_INPUTS, sites_file="sites.data"
                      if stage in ("charge", "actuation") else None)
        out[stage] = DECK_BUILDERS[stage](scene, inp).commands()
    return out


def test_sites_model_reserves_a_type_then_adds_sites_with_coulomb_between_sites_only():
    d = sites_decks(make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC"}}))
    eq, ch = d["equilibrate"], d["charge"]
    assert any(c.startswith("read_data") and c.endswith("extra/atom/types 1") for c in eq)
    assert has(eq, "mass            2 1e-09")
    assert not any("coul" in c for c in eq)  # uncharged until the charge stage
    assert "read_data       sites.data add merge group sites" in ch
    assert not has(ch, "set ")  # the points stay uncharged
    assert "pair_coeff      2 2 coul/cut" in ch
    assert "pair_coeff      1*1 2 none" in ch
    assert has(ch, "neighbor        0.0002 multi")
    assert any("exclude type 1 2" in c for c in ch)
    for stage, cmds in d.items():  # walls, trajectory and health act on the points only
        assert "group           points id 1:240" in cmds, stage
        assert not any(c.startswith("dump") and " all " in c for c in cmds), stage
    assert any(c.startswith("fix             walls points") for c in ch)
    # the protocols start from the charge stage's restart, which holds the sites
    assert not any("sites.data" in c for c in d["compression"])


def test_points_model_keeps_one_neighbour_list_for_all():
    d = decks(make_config(**{"effects.charge": {"model": "points", "amount": "1 nC"}}))
    assert not any("multi" in c for c in d["charge"])
    assert has(d["charge"], "set             group all charge 1e-09")


def test_actuation_inserts_the_charges_itself_from_the_settled_state():
    cfg = make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC", "per": "ring"},
                         "protocols": {"actuation": {"duration": "1 ms", "output_every": 100}}})
    scene = load_scenes(cfg)["tiny"]
    assert scene.stages == ["equilibrate", "actuation"]
    assert scene.previous_stage("actuation") == "equilibrate"
    act = sites_decks(cfg)["actuation"]
    assert "read_data       sites.data add merge group sites" in act
    assert "run             1000" in act
    assert has(act, "compute         gyr points gyration")
    assert has(act, "fix             rings all rigid/small molecule langevin 0 0 0.0001")
    assert not any("zhi" in c for c in act)  # no walls but the floor


QS = {"increments": 4, "ke_per_ring": "1e-9 J", "max_steps": 5000, "check_every": 100}


def test_quasistatic_deck_loops_relaxes_and_fails_loudly():
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    deck = DECK_BUILDERS["compression"](scene, INPUTS)
    cmds = [" ".join(c.split()) for c in deck.commands()]
    text = deck.render()
    for name in ("load", "unload"):  # one increment loop per leg, unique labels
        assert f"variable k{name} loop 4" in cmds
        assert f"label qs_{name}_step" in cmds and f"jump SELF qs_{name}_step" in cmds
        assert text.count(f"label           qs_{name}_relax\n") == 1
    assert cmds.count("variable chunk loop 50") == 2  # ceil(max_steps / check_every) chunks
    assert cmds.count("run 100 post no") == 2  # relaxation chunks of check_every steps
    assert any(c.startswith('if "${ke_ring} < 1e-09" then') for c in cmds)
    assert any(c.startswith('if "${calm} >= 2" then "jump SELF qs_load_calm"') for c in cmds)
    fails = [c for c in cmds if c.startswith("print") and "PAMFLOW_FAIL" in c]
    assert len(fails) == 2 and all("did not relax" in c for c in fails)
    assert cmds.count("quit 3") == 2
    # the wall is held (frozen) after each move; the relaxed flag is in the series
    assert cmds.count("variable ztop equal $(v_ztarget)") == 2
    assert "variable relaxed equal v_sample*(v_ke_ring<1e-09)" in cmds
    series = next(c for c in cmds if c.startswith("fix series"))
    assert "v_relaxed" in series and "v_leg" in series
    assert "variable leg equal 1" in cmds and "variable leg equal -1" in cmds
    assert "relaxed" in text.lower() and "drag" in text  # the why, for a LAMMPS reader


def test_continuous_compression_deck_has_no_quasistatic_commands():
    d = decks(make_config())["compression"]
    assert not any("relaxed" in c or "loop" in c or "jump" in c for c in d)
    runs = [" ".join(c.split()) for c in d if c.startswith("run")]
    assert runs == ["run ${nleg} upto", "run $(2*v_nleg) upto"]
    assert "fix rings all rigid/small molecule langevin 0 0 0.0001 12347" in [
        " ".join(c.split()) for c in d]


def test_quasistatic_damping_sets_the_langevin_drag():
    qs = {**QS, "damping": "1 ms"}
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": qs}))["tiny"]
    cmds = DECK_BUILDERS["compression"](scene, INPUTS).commands()
    assert has(cmds, "fix             rings all rigid/small molecule langevin 0 0 0.001 ")


def test_quasistatic_deck_refuses_a_mid_loop_resume():
    from dataclasses import replace

    from pamflow.stages.resume import ResumeFrom

    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    resume = ResumeFrom("checkpoint.a.restart", {"h0": 0.01})
    with pytest.raises(ValueError, match="cannot resume"):
        DECK_BUILDERS["compression"](scene, replace(INPUTS, resume=resume))
