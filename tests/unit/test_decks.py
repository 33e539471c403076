"""The generated decks hold exactly the commands of the effects a scene asks for.

The decks are rendered from inputs the runner could have built for the 'tiny' scene (6 J4
rings of 40 points: `points_per_ring` is the scene's, so the `points` group the walls,
health checks and trajectory act on holds all 240 points), and every check reads a deck by
content: which commands it holds and the values they carry, never the line a command is on.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from pamflow.config import load_scenes
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from pamflow.stages.runner import ring_extent
from tests.conftest import make_config

N_RINGS = 6  # the tiny scene's J4 1x1x1 lattice (build_lattice_files reports 6 rings)


def inputs(scene, **changes) -> StageInputs:
    """The inputs of a stage of `scene` as `runner.build_inputs` makes them for its lattice."""
    base = StageInputs(source="SOURCE", n_rings=N_RINGS, ring_extent=ring_extent(scene),
                       top_rings=(5, 6), bottom_rings=(1, 2),
                       points_per_ring=scene.lattice.points)
    return replace(base, **changes)


def decks(config) -> dict[str, list[str]]:
    scene = load_scenes(config)["tiny"]
    return {stage: DECK_BUILDERS[stage](scene, inputs(scene)).commands()
            for stage in scene.stages}


def words(cmds: list[str]) -> list[list[str]]:
    return [c.split() for c in cmds]


def lines(cmds: list[str]) -> list[str]:
    """The commands with their whitespace normalised (one space between words)."""
    return [" ".join(w) for w in words(cmds)]


def commands(cmds: list[str], *head: str) -> list[list[str]]:
    """The words of every command whose first words are `head`."""
    return [w for w in words(cmds) if w[: len(head)] == list(head)]


def one(cmds: list[str], *head: str) -> list[str]:
    found = commands(cmds, *head)
    assert len(found) == 1, (head, found)
    return found[0]


def has(cmds: list[str], *head: str) -> bool:
    return bool(commands(cmds, *head))


def fix_styles(cmds: list[str]) -> dict[str, list[str]]:
    """fix ID -> [group, style, args...]."""
    return {w[1]: w[2:] for w in commands(cmds, "fix")}


def drag_time(cmds: list[str], scene) -> float:
    """TDAMP of the deck's drag: fix drag ... viscous gamma, gamma = point mass / TDAMP."""
    drag = fix_styles(cmds)["drag"]
    assert drag[1] == "viscous", drag
    return scene.lattice.mass / scene.lattice.points / float(drag[2])


def test_every_deck_acts_on_all_the_points_of_all_the_rings():
    for config in (make_config(), make_config(**{"effects.charge": {"amount": "1 nC"}})):
        for stage, cmds in decks(config).items():
            assert one(cmds, "group", "points") == ["group", "points", "id", "1:240"], stage
            walls = fix_styles(cmds).get("walls")
            assert walls is None or walls[:2] == ["points", "wall/table"], stage
            # KE per ring over the rings that move: all 6, or in a shear the 2 not held
            moving = N_RINGS - (4 if stage == "shear" else 0)
            assert one(cmds, "variable", "ke_ring")[3] == f"(c_ket+c_ker)/{moving}", stage


def test_uncharged_scene_has_no_coulomb_and_no_charge_stage():
    d = decks(make_config())
    assert "charge" not in d
    for stage, cmds in d.items():
        assert not any("coul" in c for c in cmds), stage
        assert not has(cmds, "set"), stage


def charges_set(cmds: list[str]) -> dict[tuple[str, str], float]:
    """(group|mol, which) -> charge of every `set ... charge q` command."""
    return {(w[1], w[2]): float(w[4]) for w in commands(cmds, "set") if w[3] == "charge"}


def test_charged_scene_adds_coulomb_after_the_charges_go_on():
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "cutoff": "20 cm"}}))
    assert list(d) == ["equilibrate", "charge", "compression", "shear"]
    assert not any("coul" in c for c in d["equilibrate"])  # charges come in the charge stage
    for stage in ("charge", "compression", "shear"):
        style = one(d[stage], "pair_style")
        assert style[1] == "hybrid/overlay", stage
        cut = style.index("coul/cut")
        assert float(style[cut + 1]) == pytest.approx(0.2), stage
        assert one(d[stage], "pair_coeff", "*", "*", "coul/cut"), stage
    assert charges_set(d["charge"]) == {("group", "all"): pytest.approx(1e-9)}
    for stage in ("compression", "shear"):  # the charges come with the restart
        assert not has(d[stage], "set"), stage


@pytest.mark.parametrize(
    "per, expected", [("point", 1e-9), ("ring", 1e-9 / 40), ("total", 1e-9 / (40 * N_RINGS))]
)
def test_charge_per_point_ring_or_total(per, expected):
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "per": per}}))
    assert charges_set(d["charge"]) == {("group", "all"): pytest.approx(expected)}


def test_ring_map_sets_per_ring_charges():
    d = decks(make_config(**{"effects.charge": {"amount": "1 nC", "ring_map": {"3": 2.0}}}))
    assert charges_set(d["charge"]) == {("group", "all"): pytest.approx(1e-9),
                                        ("mol", "3"): pytest.approx(2e-9)}
    # the ring's own charge is set after the uniform one, or it would be overwritten
    sets = lines(d["charge"])
    assert sets.index("set mol 3 charge 2e-09") > sets.index("set group all charge 1e-09")


@pytest.mark.parametrize("gravity", [None, {"g": "0 m/s^2"}])
def test_no_gravity_means_no_gravity_fix_and_no_floor(gravity):
    d = decks(make_config(**{"effects.gravity": gravity}))
    for stage, cmds in d.items():
        assert "gravity" not in [args[1] for args in fix_styles(cmds).values()], stage
    assert not any("wall/table" in c for c in d["equilibrate"])
    assert not any("wall/table" in c for c in d["shear"])
    # the compression still has its two walls
    walls = fix_styles(d["compression"])["walls"]
    assert "zlo" in walls and walls[walls.index("zhi") + 1] == "v_ztop"


def test_gravity_fix_and_floor_when_gravity_is_on():
    d = decks(make_config())
    g = fix_styles(d["equilibrate"])["gravity"]
    assert g[:2] == ["all", "gravity"] and float(g[2]) == pytest.approx(9.81)
    assert g[3:] == ["vector", "0", "0", "-1"]
    floor = fix_styles(d["equilibrate"])["walls"]
    assert float(floor[floor.index("zlo") + 1]) == 0.0 and "zhi" not in floor


def test_compression_only_scene_has_no_shear_groups():
    d = decks(make_config(**{"protocols.shear": None}))
    assert list(d) == ["equilibrate", "compression"]
    for cmds in d.values():
        groups = [w[1] for w in commands(cmds, "group")]
        assert groups == ["points"] and not any(" move " in c for c in cmds)


def test_shear_has_held_layers_and_no_top_wall():
    d = decks(make_config())["shear"]
    assert "group top molecule 5 6" in lines(d)
    assert "group bottom molecule 1 2" in lines(d)
    assert fix_styles(d)["rings"][:3] == ["mobile", "rigid/small", "molecule"]
    assert not any("zhi" in c for c in d)


def test_stages_chain_through_restarts():
    scene = load_scenes(make_config(**{"effects.charge": {"amount": "1 nC"}}))["tiny"]
    assert scene.previous_stage("equilibrate") == "lattice"
    assert scene.previous_stage("charge") == "equilibrate"
    assert scene.previous_stage("compression") == "charge"
    assert scene.previous_stage("shear") == "charge"
    for stage in ("charge", "compression", "shear"):
        d = DECK_BUILDERS[stage](scene, inputs(scene)).commands()
        assert one(d, "read_restart") == ["read_restart", "SOURCE"], stage
        assert not has(d, "read_data"), stage
    eq = DECK_BUILDERS["equilibrate"](scene, inputs(scene)).commands()
    assert one(eq, "read_data") == ["read_data", "SOURCE"] and not has(eq, "read_restart")


def test_contact_laws():
    wca = decks(make_config())["equilibrate"]
    style = one(wca, "pair_style")
    assert style[1] == "lj/cut" and float(style[2]) == pytest.approx(1.12e-3)
    # sigma_LJ = sigma / 2^(1/6): the LJ minimum, where the shifted potential is cut
    coeff = one(wca, "pair_coeff")
    assert float(coeff[3]) == pytest.approx(0.01)
    assert float(coeff[4]) == pytest.approx(1.12e-3 / 2 ** (1 / 6), rel=1e-9)
    assert one(wca, "pair_modify") == ["pair_modify", "shift", "yes"]
    eq1 = decks(make_config(**{"effects.contact.law": "eq1"}))["equilibrate"]
    style = one(eq1, "pair_style")
    assert style[1] == "lepton" and float(style[2]) == pytest.approx(1.12e-3)
    assert "eps*(sig/r)^12" in " ".join(one(eq1, "pair_coeff"))
    assert not has(eq1, "pair_modify")  # the paper's law is not shifted


def test_rigid_rings_without_intra_ring_pairs():
    for stage, cmds in decks(make_config()).items():
        assert "exclude molecule/intra all" in " ".join(one(cmds, "neigh_modify")), stage
        rings = fix_styles(cmds)["rings"]
        # no langevin keyword: its first step reads an uninitialised per-body array
        assert rings[1:] == ["rigid/small", "molecule"], stage
        drag = fix_styles(cmds)["drag"]  # the drag on the same atoms, -m v / TDAMP
        assert drag[0] == rings[0] and drag[1] == "viscous", stage
        assert drag_time(cmds, load_scenes(make_config())["tiny"]) > 0, stage


def test_settle_loop_fails_loudly_at_the_step_cap():
    eq = decks(make_config())["equilibrate"]
    assert any(w[0] == "print" and "PAMFLOW_FAIL" in " ".join(w) for w in words(eq))
    assert one(eq, "quit") == ["quit", "3"]


def test_residual_force_threshold_reaches_the_settle_loop():
    eq = decks(make_config(**{"settle.ke_per_ring": None, "settle.residual_force": 0.01,
                              "settle.damping": "100 us"}))["equilibrate"]
    ke = 0.5 * 0.01 * (0.01 * 9.81 * 100e-6) ** 2  # 4.81e-13 J
    tests = [c for c in eq if c.lstrip().startswith('if "${ke_ring} <')]
    assert len(tests) == 1
    assert float(tests[0].split("<")[1].split('"')[0]) == pytest.approx(ke, rel=1e-6)


def sites_decks(config) -> dict[str, list[str]]:
    scene = load_scenes(config)["tiny"]
    out = {}
    for stage in scene.stages:
        inp = inputs(scene, site_type=2, site_mass=1e-9,
                     sites_file="sites.data" if stage in ("charge", "actuation") else None)
        out[stage] = DECK_BUILDERS[stage](scene, inp).commands()
    return out


def test_sites_model_reserves_a_type_then_adds_sites_with_coulomb_between_sites_only():
    d = sites_decks(make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC"}}))
    eq, ch = d["equilibrate"], d["charge"]
    assert one(eq, "read_data") == ["read_data", "SOURCE", "extra/atom/types", "1"]
    mass = one(eq, "mass")
    assert mass[1] == "2" and float(mass[2]) == pytest.approx(1e-9)
    assert not any("coul" in c for c in eq)  # uncharged until the charge stage
    assert one(ch, "read_data") == ["read_data", "sites.data", "add", "merge", "group", "sites"]
    assert not has(ch, "set")  # the points stay uncharged
    assert one(ch, "pair_coeff", "2", "2") == ["pair_coeff", "2", "2", "coul/cut"]
    assert one(ch, "pair_coeff", "1*1", "2") == ["pair_coeff", "1*1", "2", "none"]
    assert one(ch, "neighbor")[2] == "multi"
    assert float(one(ch, "neighbor")[1]) == pytest.approx(2e-4)
    assert "exclude type 1 2" in " ".join(one(ch, "neigh_modify", "exclude"))
    for stage, cmds in d.items():  # walls, trajectory and health act on the points only
        assert one(cmds, "group", "points") == ["group", "points", "id", "1:240"], stage
        assert [w[2] for w in commands(cmds, "dump")] == ["points"], stage
    assert fix_styles(ch)["walls"][0] == "points"
    # the protocols start from the charge stage's restart, which holds the sites
    assert not any("sites.data" in c for c in d["compression"])


def test_an_uncharged_settle_reserves_the_sites_type_so_charged_twins_share_it():
    plain = sites_decks(make_config())["equilibrate"]
    sites = sites_decks(make_config(**{"effects.charge": {"model": "sites",
                                                          "amount": "1 nC"}}))["equilibrate"]
    assert one(plain, "read_data") == ["read_data", "SOURCE", "extra/atom/types", "1"]
    assert plain == sites
    assert one(plain, "pair_coeff") == ["pair_coeff", "*", "*", *one(plain, "pair_coeff")[3:]]


def test_points_model_keeps_one_neighbour_list_for_all():
    d = decks(make_config(**{"effects.charge": {"model": "points", "amount": "1 nC"}}))
    assert not any("multi" in c for c in d["charge"])
    assert charges_set(d["charge"]) == {("group", "all"): pytest.approx(1e-9)}


def test_actuation_inserts_the_charges_itself_from_the_settled_state():
    cfg = make_config(**{"effects.charge": {"model": "sites", "amount": "1 nC", "per": "ring"},
                         "protocols": {"actuation": {"duration": "1 ms", "output_every": 100}}})
    scene = load_scenes(cfg)["tiny"]
    assert scene.stages == ["equilibrate", "actuation"]
    assert scene.previous_stage("actuation") == "equilibrate"
    act = sites_decks(cfg)["actuation"]
    assert one(act, "read_data") == ["read_data", "sites.data", "add", "merge", "group", "sites"]
    assert one(act, "run") == ["run", "1000"]  # 1 ms at the 1 us timestep
    assert one(act, "compute", "gyr")[1:] == ["gyr", "points", "gyration"]
    assert fix_styles(act)["rings"] == ["all", "rigid/small", "molecule"]
    assert drag_time(act, scene) == pytest.approx(1e-4)  # dynamics.damping 100 us
    drag = fix_styles(act)["drag"]  # the sites' gamma scaled by their mass (type 2)
    m_point = scene.lattice.mass / scene.lattice.points
    assert drag[3:5] == ["scale", "2"]
    assert float(drag[5]) == pytest.approx(1e-9 / m_point, rel=1e-9)  # site mass 1e-9 kg
    assert not any("zhi" in c for c in act)  # no walls but the floor


QS = {"increments": 4, "ke_per_ring": "1e-9 J", "max_steps": 5000, "check_every": 100}


def test_quasistatic_deck_loops_relaxes_and_fails_loudly():
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    deck = DECK_BUILDERS["compression"](scene, inputs(scene))
    cmds = lines(deck.commands())
    text = deck.render()
    for name in ("load", "unload"):  # one increment loop per leg, unique labels
        assert f"variable k{name} loop 4" in cmds
        assert f"label qs_{name}_step" in cmds and f"jump SELF qs_{name}_step" in cmds
        assert cmds.count(f"label qs_{name}_relax") == 1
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
    series = fix_styles(deck.commands())["series"]
    assert "v_relaxed" in series and "v_leg" in series
    assert "variable leg equal 1" in cmds and "variable leg equal -1" in cmds
    assert "relaxed" in text.lower() and "drag" in text  # the why, for a LAMMPS reader


def test_continuous_compression_deck_has_no_quasistatic_commands():
    d = decks(make_config())["compression"]
    assert not any("relaxed" in c or "loop" in c or "jump" in c for c in d)
    runs = [" ".join(w) for w in commands(d, "run")]
    assert runs == ["run ${nleg} upto", "run $(2*v_nleg) upto"]  # load, then unload
    assert fix_styles(d)["rings"] == ["all", "rigid/small", "molecule"]
    assert drag_time(d, load_scenes(make_config())["tiny"]) == pytest.approx(1e-4)


def test_quasistatic_damping_sets_the_drag():
    qs = {**QS, "damping": "1 ms"}
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": qs}))["tiny"]
    cmds = DECK_BUILDERS["compression"](scene, inputs(scene)).commands()
    assert drag_time(cmds, scene) == pytest.approx(1e-3)


def test_quasistatic_residual_force_is_the_deck_threshold_and_says_so():
    qs = {k: v for k, v in QS.items() if k != "ke_per_ring"} | {"residual_force": 0.01,
                                                                 "damping": "100 us"}
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": qs}))["tiny"]
    deck = DECK_BUILDERS["compression"](scene, inputs(scene))
    ke = 0.5 * scene.lattice.mass * (0.01 * scene.gravity.g * 1e-4) ** 2
    thr = scene.protocols["compression"].quasistatic.ke_per_ring
    assert thr == pytest.approx(ke)
    cmds = lines(deck.commands())
    assert sum(c.startswith('if "${ke_ring} < ') and f"< {thr:.10g}" in c for c in cmds) == 2
    assert "quasistatic.residual_force 0.01" in deck.render()


def test_quasistatic_deck_resumes_only_after_a_relaxed_increment():
    from pamflow.stages.resume import ResumeFrom

    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    build = DECK_BUILDERS["compression"]
    with pytest.raises(ValueError, match="relaxed increment"):  # a periodic checkpoint
        build(scene, inputs(scene, resume=ResumeFrom("checkpoint.a.restart", {"h0": 0.01})))
    measured = {"h0": 0.01, "zmin0": 0.0, "zmax0": 0.01, "area0": 1e-4, "ztop0": 0.0109,
                "dz": 2.5e-5, "steps_per_move": 500}

    def resumed(leg: str, k: int) -> list[str]:
        r = ResumeFrom(f"qs.{leg}.{k}.restart", measured, (leg, k))
        return lines(build(scene, inputs(scene, resume=r)).commands())

    cmds = resumed("load", 2)  # the rest of the loading leg, then the whole unloading leg
    assert "read_restart qs.load.2.restart" in cmds
    assert "variable kload loop 3 4" in cmds and "variable kunload loop 4" in cmds
    assert "variable ztop equal $(v_ztop0-2*v_dz)" in cmds  # held after 2 increments down
    assert "variable nmove equal 500" in cmds and "variable ztop0 equal 0.0109" in cmds
    assert not any("protocol.json" in c for c in cmds)  # the first attempt's is kept
    assert "variable qsprev string qs.load.2.restart" in cmds  # removed once the next is kept
    assert fix_styles(build(scene, inputs(scene, resume=ResumeFrom(
        "qs.load.2.restart", measured, ("load", 2)))).commands())["series"][-1] \
        == "series.resume.txt"
    cmds = resumed("load", 4)  # loading done: unloading only, from the peak
    assert not any(c.startswith("variable kload") for c in cmds)
    assert "variable kunload loop 4" in cmds and "variable ztop equal $(v_ztop0-4*v_dz)" in cmds
    cmds = resumed("unload", 3)
    assert "variable kunload loop 4 4" in cmds and "variable ztop equal $(v_ztop0-1*v_dz)" in cmds
    cmds = resumed("unload", 4)  # killed before the final state was written: only that
    assert not any("loop" in c and c.startswith("variable k") for c in cmds)
    assert "write_restart final.restart" in cmds


def test_quasistatic_deck_resumes_in_a_relaxing_increment():
    from pamflow.stages.resume import ResumeFrom

    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    build = DECK_BUILDERS["compression"]
    measured = {"h0": 0.01, "zmin0": 0.0, "zmax0": 0.01, "area0": 1e-4, "ztop0": 0.0109,
                "dz": 2.5e-5, "steps_per_move": 500}
    chunks = -(-scene.protocols["compression"].quasistatic.max_steps
               // scene.protocols["compression"].quasistatic.check_every)

    def resumed(leg: str, k: int, chunk: int, kept: str | None) -> list[str]:
        r = ResumeFrom(f"qs.{leg}.{k}.relax.{chunk}.restart", measured, (leg, k), chunk=chunk,
                       kept=kept)
        return lines(build(scene, inputs(scene, resume=r)).commands())

    cmds = resumed("load", 2, 7, "qs.load.1.restart")
    assert "read_restart qs.load.2.relax.7.restart" in cmds
    assert "variable kload loop 2 4" in cmds  # increment 2 again: it has not relaxed yet
    assert "variable ztop equal $(v_ztop0-2*v_dz)" in cmds  # at increment 2's target
    i = cmds.index(f"variable chunk loop 8 {chunks}")  # the chunks after the kept one
    assert cmds[i - 1] == "variable calm equal 0" and cmds[i + 1] == "jump SELF qs_load_relax"
    assert cmds.index("variable kload loop 2 4") < i < cmds.index("label qs_load_step")
    assert "variable qsprev string qs.load.1.restart" in cmds and "variable qskept equal 1" in cmds
    assert "variable qsrelax string qs.load.2.relax.7.restart" in cmds  # removed when replaced
    assert "variable kunload loop 4" in cmds and not any(
        c.startswith("variable chunk loop ") and "qs_unload" in c for c in cmds)
    cmds = resumed("load", 1, 3, None)  # the first increment: no relaxed state yet
    assert "variable qskept equal 0" in cmds and "variable kload loop 1 4" not in cmds
    cmds = resumed("unload", 2, 5, "qs.unload.1.restart")  # unloading: loading is done
    assert not any(c.startswith("variable kload") for c in cmds)
    assert "variable kunload loop 2 4" in cmds and "variable ztop equal $(v_ztop0-2*v_dz)" in cmds
    assert cmds.index(f"variable chunk loop 6 {chunks}") < cmds.index("label qs_unload_step")


def test_quasistatic_deck_keeps_each_relaxed_increment_under_a_new_name():
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": QS}))["tiny"]
    cmds = lines(DECK_BUILDERS["compression"](scene, inputs(scene)).commands())
    for leg in ("load", "unload"):
        i = cmds.index(f"shell mv qs.partial.restart qs.{leg}.${{k{leg}}}.restart")
        assert cmds[i - 1] == "write_restart qs.partial.restart"  # renamed once written
        assert cmds[i + 1] == 'if "${qskept} > 0" then "shell rm ${qsprev}"'
