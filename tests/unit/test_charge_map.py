"""The d/R x charge map: its plan (similar rings, one charge group, the d/R limit), its
scenes, and its table, each against an oracle of its own where one exists."""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import constants

from pamflow.analysis.charge_map import charge_map_table, start_heights
from pamflow.charge_map import (
    charge_for_group,
    charge_map_points,
    charge_map_scenes,
    coulomb_group,
    d_over_R_limit,
)
from pamflow.config import load_scenes
from pamflow.errors import ConfigError
from pamflow.geometry import build_lattice, max_d_over_R, mean_point_spacing

SCENE = {
    "lattice": {"topology": "J4", "cells": [1, 1, 1], "R": "2.68 mm", "d": "0.80 mm",
                "points": 60, "mass": "10 g"},
    "effects": {"contact": {"sigma": "1.12 mm"}, "gravity": {"g": "9.81 m/s^2"}},
    "protocols": {"compression": {"strain": 0.05, "rate": "20 cm/s"}},
}


def small_config(**over) -> dict:
    config = {"scenes": {"x": copy.deepcopy(SCENE)},
              "charge_map": {"replicas": 3, "groups": [0.5, 2],
                             "topologies": {"J4": {"scene": copy.deepcopy(SCENE),
                                                   "d_over_R": [0.3, 0.16],
                                                   "planned_cells": [2, 2, 2]}}}}
    config["charge_map"] |= over
    return config


@pytest.fixture(scope="module")
def demo():
    return yaml.safe_load(open("config/config.yaml"))


def test_the_demo_map_has_four_d_over_R_and_the_same_groups_at_each(demo):
    points = charge_map_points(demo)
    for topology in ("J4", "T6"):
        mine = [p for p in points if p["topology"] == topology]
        by_x: dict[float, set[float]] = {}
        for p in mine:
            by_x.setdefault(p["d_over_R"], set()).add(p["group"])
        assert len(by_x) >= 4
        groups = set(by_x.values().__iter__().__next__())
        assert all(g == groups for g in by_x.values()) and 0.0 in groups and len(groups) >= 4


def test_the_group_is_the_coulomb_push_of_linked_rings_over_the_weight():
    """Oracle: the centre distance of two linked rings measured on the built lattice, and
    Coulomb's law with scipy's epsilon_0."""
    for p in charge_map_points(small_config()):
        if p["role"] != "charged":
            continue
        lat = build_lattice("J4", 2.68e-3, p["d_m"], cells=(1, 1, 1))
        i, j = lat.edges[0]
        spacing = float(np.linalg.norm(lat.centres[i] - lat.centres[j]))
        assert p["spacing_m"] == pytest.approx(spacing, rel=1e-6)
        force = p["charge_C"] ** 2 / (4 * np.pi * constants.epsilon_0 * spacing**2)
        assert force / (p["mass_kg"] * p["g_m_s2"]) == pytest.approx(p["group"], rel=1e-6)


def test_charge_for_group_inverts_coulomb_group():
    q = charge_for_group(3.0, 4e-3, 0.01, 9.81)
    assert coulomb_group(q, 4e-3, 0.01, 9.81) == pytest.approx(3.0, rel=1e-12)
    assert charge_for_group(0.0, 4e-3, 0.01, 9.81) == 0.0


def test_rings_stay_similar_sigma_over_d_epsilon_over_sigma_and_spacing_over_sigma_held():
    points = charge_map_points(small_config())
    ref_spacing = mean_point_spacing(2.68e-3, 0.80e-3, 60) / 1.12e-3
    for p in points:
        assert p["sigma_m"] / p["d_m"] == pytest.approx(1.12 / 0.80, rel=1e-12)
        # the schema's default contact epsilon, 0.01 J, at the reference sigma 1.12 mm
        assert p["epsilon_J"] / p["sigma_m"] == pytest.approx(0.01 / 1.12e-3, rel=1e-12)
        ratio = mean_point_spacing(2.68e-3, p["d_m"], p["points"]) / p["sigma_m"]
        # the smallest point count whose spacing / sigma is at most the reference's
        assert ratio <= ref_spacing * (1 + 1e-9)
        assert mean_point_spacing(2.68e-3, p["d_m"], p["points"] - 1) / p["sigma_m"] > \
            ref_spacing
    thin = [p for p in points if p["d_over_R"] == 0.16][0]
    assert thin["points"] > 60  # thinner tubes, smaller sigma: more points


def test_scenes_carry_the_point_values_and_pair_the_replicas():
    config = small_config()
    scenes = charge_map_scenes(config, planned=False)
    points = {p["scene"]: p for p in charge_map_points(config)}
    assert len(scenes) == 3 * len(points)
    for name, p in points.items():
        sc = scenes[f"{name}_r2"]
        assert sc.lattice.d == pytest.approx(p["d_m"]) and sc.lattice.points == p["points"]
        assert sc.contact.sigma == pytest.approx(p["sigma_m"])
        assert sc.contact.epsilon == pytest.approx(p["epsilon_J"])
        assert sc.contact.wall_sigma == pytest.approx(0.89e-3)  # the walls stay
        if p["role"] == "charged":
            assert sc.charge.per == "ring" and sc.charge.model == "sites"
            assert sc.charge.amount == pytest.approx(p["charge_C"], rel=1e-12)
            twin = scenes[f"{p['uncharged_scene']}_r2"]
            assert twin.charge is None and twin.lattice == sc.lattice  # same realisation
    planned = charge_map_scenes(config, planned=True)
    big = [s for s in planned.values() if s.lattice.cells == (2, 2, 2)]
    assert len(big) == 5 * len(points)  # planned_replicas default


def test_a_topology_charge_overrides_the_section_key_by_key():
    plain = charge_map_scenes(small_config(charge={"cutoff": "5 cm"}), planned=False)
    config = small_config(charge={"cutoff": "5 cm"})
    config["charge_map"]["topologies"]["J4"]["charge"] = {"n_sites": 12}
    pinned = charge_map_scenes(config, planned=False)
    charged = [n for n, sc in pinned.items() if sc.charge is not None]
    assert charged
    for name in charged:
        assert plain[name].charge.n_sites == 14  # auto on J4
        assert pinned[name].charge.n_sites == 12
        assert pinned[name].charge.cutoff == pytest.approx(0.05)  # the section's, kept


def test_the_demo_map_keeps_the_sites_it_ran_with(demo):
    sites = {sc.lattice.topology: sc.charge.n_sites
             for sc in charge_map_scenes(demo, planned=False).values() if sc.charge is not None}
    assert sites == {"J4": 12, "T6": 18}


def test_a_reference_scene_without_effects_still_gets_the_point_contact():
    """The default contact must follow d too (a setting never creates an effect)."""
    config = small_config()
    del config["charge_map"]["topologies"]["J4"]["scene"]["effects"]
    points = {p["scene"]: p for p in charge_map_points(config)}
    for sc in charge_map_scenes(config, planned=False).values():
        p = points[sc.ensemble_name]
        assert sc.contact.sigma == pytest.approx(p["sigma_m"])
        assert sc.contact.epsilon == pytest.approx(p["epsilon_J"])
        assert sc.gravity is not None
    thin = next(p for p in points.values() if p["d_over_R"] == 0.16)
    assert thin["sigma_m"] == pytest.approx(0.16 * 2.68e-3 * 1.4)  # not the default 1.12 mm


def test_the_limit_is_where_the_config_starts_refusing_the_start_gap():
    """Oracle: pamflow.config's own start-gap check on a scene at sigma = 1.4 d."""
    k = 1.4
    limit = d_over_R_limit("J4", k)
    assert d_over_R_limit("J4", 0.0) == pytest.approx(max_d_over_R("J4"), rel=1e-12)

    def load(x):
        raw = copy.deepcopy(SCENE)
        raw["lattice"]["d"] = f"{x * 2.68} mm"
        raw["lattice"]["points"] = 400
        raw["effects"]["contact"]["sigma"] = f"{k * x * 2.68} mm"
        return load_scenes({"scenes": {"s": raw}})

    load(limit * (1 - 1e-3))
    with pytest.raises(ConfigError, match="start with surfaces"):
        load(limit * (1 + 1e-3))


def test_a_d_over_R_beyond_the_limit_names_its_key():
    config = small_config()
    config["charge_map"]["topologies"]["J4"]["d_over_R"] = [0.2, 0.33]
    with pytest.raises(ConfigError) as err:
        charge_map_points(config)
    assert err.value.key == "charge_map.topologies.J4.d_over_R.1"
    assert "0.32" in err.value.reason


@pytest.mark.parametrize("edit, key", [
    (lambda c: c["charge_map"].update(groups=[2, 2]), "charge_map.groups"),
    (lambda c: c["charge_map"].update(groups=[-1]), "charge_map.groups.0"),
    (lambda c: c["charge_map"]["topologies"]["J4"]["scene"]["effects"].pop("gravity"),
     "charge_map.topologies.J4.scene.effects.gravity"),
    (lambda c: c["charge_map"]["topologies"]["J4"]["scene"]["lattice"].update(R="2 kg"),
     "charge_map.topologies.J4.scene.lattice.R"),
    (lambda c: c["charge_map"]["charge"].update(amount="1 nC") if "charge" in c["charge_map"]
     else c["charge_map"].update(charge={"amount": "1 nC"}), "charge_map.charge"),
    (lambda c: c["charge_map"]["topologies"]["J4"].update(charge={"n_sites": 2}),
     "charge_map.topologies.J4.charge.n_sites"),
])
def test_bad_input_names_the_key(edit, key):
    config = small_config()
    edit(config)
    with pytest.raises(ConfigError) as err:
        charge_map_points(config)
    assert err.value.key == key


def _table_inputs(n_charged: int = 4):
    rng = np.random.default_rng(1)
    points = [{"topology": "J4", "d_over_R": 0.3, "group": g, "role": r, "scene": s,
               "uncharged_scene": "u", "charge_C": q, "points": 60, "sigma_m": 1.12e-3}
              for g, r, s, q in ((0.0, "uncharged", "u", 0.0), (2.0, "charged", "c", 2e-8))]
    # charged replica k starts from uncharged replica k's settle (as shared_stages pairs
    # them); that settle's wall time, 10 k s, tells whose settle a replica was charged for
    rows, runs, shared = [], [], {}
    for scene, mean, n in (("u", 2.0, 4), ("c", 6.0, n_charged)):
        for k in range(1, n + 1):
            run = f"{scene}_r{k}"
            rows.append({"scene": scene, "run": run, "replica": k, "protocol": "compression",
                         "rings": 6, "modulus_MPa": mean + 0.2 * rng.normal(),
                         "modulus_r2": 0.9, "peak_stress_MPa": 1.0, "hysteresis_kJ_m3": 1.0,
                         "max_strain": 0.05, "catenation_intact": True,
                         "contacts_per_ring": 3.0 if scene == "u" else 2.0})
            if scene == "u":
                shared[run] = {"equilibrate": run}
                runs.append({"scene": run, "ensemble": scene, "stage": "equilibrate",
                             "height_m": 0.007, "wall_time_s": 10.0 * k, "steps": 100})
            else:
                shared[run] = {"equilibrate": f"u_r{k}", "charge": run}
                runs.append({"scene": run, "ensemble": scene, "stage": "charge",
                             "height_m": 0.009 + 1e-4 * k, "wall_time_s": 5.0, "steps": 100})
            runs.append({"scene": run, "ensemble": scene, "stage": "compression",
                         "wall_time_s": 1.0, "steps": 100})
    return pd.DataFrame(rows), points, runs, shared


def test_table_ratio_height_and_verdict_against_direct_numbers():
    moduli, points, runs, shared = _table_inputs()
    table = charge_map_table(moduli, points, runs, shared).set_index("scene")
    un, ch = moduli[moduli["scene"] == "u"], moduli[moduli["scene"] == "c"]
    ratio = ch["modulus_MPa"].mean() / un["modulus_MPa"].mean()
    assert table.loc["c", "stiffening_ratio"] == pytest.approx(ratio, rel=1e-12)
    assert table.loc["c", "ratio_ci_low"] < ratio < table.loc["c", "ratio_ci_high"]
    assert table.loc["c", "resolved"] and table.loc["c", "n"] == 4
    assert table.loc["c", "charge_nC"] == pytest.approx(20.0)
    # the charged start state is the charged relax's, not the settle's
    assert table.loc["c", "settled_height_mm"] == pytest.approx(9.25)
    assert table.loc["u", "settled_height_mm"] == pytest.approx(7.0)
    assert table.loc["u", "contacts_per_ring"] == 3.0 and np.isnan(table.loc["u",
                                                                           "stiffening_ratio"])
    # per replica: its own relax and compression plus its uncharged twin's settle
    assert table.loc["c", "wall_s_per_replica"] == pytest.approx(25.0 + 5.0 + 1.0)
    assert table.loc["u", "wall_s_per_replica"] == pytest.approx(25.0 + 1.0)


def test_the_uncharged_note_says_whether_its_modulus_is_resolved():
    moduli, points, runs, shared = _table_inputs()
    assert "excludes 0 (resolved)" in charge_map_table(moduli, points, runs, shared).set_index(
        "scene").loc["u", "note"]
    noisy = moduli.assign(modulus_MPa=np.where(moduli["scene"] == "u",
                                               [-3.0, 3.0, -2.0, 2.5] + [0] * 4,
                                               moduli["modulus_MPa"]))
    row = charge_map_table(noisy, points, runs, shared).set_index("scene").loc["u"]
    assert not row["resolved"] and "includes 0 (not resolved)" in row["note"]


def test_two_replicas_give_no_ci_and_no_verdict():
    moduli, points, runs, shared = _table_inputs(n_charged=2)
    row = charge_map_table(moduli, points, runs, shared).set_index("scene").loc["c"]
    assert np.isnan(row["ratio_ci_low"]) and not row["resolved"] and row["note"]


def test_start_heights_prefer_the_charge_stage_whatever_the_order():
    runs = [{"scene": "a", "stage": "charge", "height_m": 2.0, "wall_time_s": 1.0},
            {"scene": "a", "stage": "equilibrate", "height_m": 1.0, "wall_time_s": 1.0}]
    assert start_heights(runs)["height_m"].iloc[0] == 2.0
    assert start_heights(runs[::-1])["height_m"].iloc[0] == 2.0


def test_the_map_figure_is_drawn(tmp_path):
    from pamflow.plots.charge_map import plot_charge_map

    moduli, points, runs, shared = _table_inputs()
    path = tmp_path / "map.png"
    plot_charge_map(charge_map_table(moduli, points, runs, shared), path)
    assert path.stat().st_size > 10_000


def test_the_smoke_map_plans_one_d_over_R_two_charges_two_replicas():
    config = yaml.safe_load(open("config/charge_map_smoke.yaml"))
    scenes = charge_map_scenes(config, planned=True)
    assert sorted(scenes) == [f"cmap_J4_1x1x1_dR0p24_G{g}_r{k}" for g in ("0", "2")
                              for k in (1, 2)]
