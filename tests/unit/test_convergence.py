"""Convergence plan (runs are ordinary scenes, twins share settles) and its table."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import yaml

from pamflow.analysis.convergence import convergence_table, sites_errors, stage_costs
from pamflow.convergence import convergence_points, convergence_scenes
from pamflow.scene import shared_settles, shared_stages, stage_runs


@pytest.fixture(scope="module")
def config():
    return yaml.safe_load(open("config/config.yaml"))


def test_plan_has_sizes_roles_and_replicas(config):
    points = convergence_points(config)
    planned = convergence_points(config, planned=True)
    assert len(planned) > len(points) > 0
    scenes = convergence_scenes(config)
    name = points[0]["scene"]
    assert {f"{name}_r{k}" for k in (1, 2, 3)} <= set(scenes)
    first = scenes[f"{name}_r1"]
    assert first.lattice.cells == tuple(points[0]["cells"]) and first.lattice.points == 100
    # uncharged and charged replica k are the same realisation (paired), and the charged
    # replica starts from the uncharged one's settle (one run: charges come later)
    charged = next(p["scene"] for p in points if p["role"] == "charged")
    uncharged = charged.replace("_charged", "_uncharged")
    assert scenes[f"{charged}_r2"].lattice == scenes[f"{uncharged}_r2"].lattice
    assert shared_settles(scenes)[f"{charged}_r2"] == f"{uncharged}_r2"


def test_table_means_ratio_and_cost():
    rng = np.random.default_rng(0)
    points = [{"topology": "J4", "cells": [1, 1, 1], "role": r, "scene": f"c_{r}"}
              for r in ("uncharged", "charged")]
    rows, runs = [], []
    for role, mean in (("uncharged", 2.0), ("charged", 8.0)):
        for k in range(1, 5):
            run = f"c_{role}_r{k}"
            rows.append({"scene": f"c_{role}", "run": run, "replica": k, "protocol": "compression",
                         "rings": 6, "modulus_MPa": mean + 0.1 * rng.normal(),
                         "modulus_r2": 0.9, "peak_stress_MPa": 1.0, "hysteresis_kJ_m3": 1.0,
                         "max_strain": 0.1, "catenation_intact": True, "contacts_per_ring": 3.0,
                         "paper_modulus_MPa": np.nan})
            stages = ["equilibrate", "compression"] if role == "uncharged" else \
                ["charge", "compression"]
            runs += [{"scene": run, "ensemble": f"c_{role}", "stage": st, "wall_time_s": 10.0,
                      "steps": 100} for st in stages]
            if role == "charged":  # the charge stage's own check of the sites model
                runs[-2]["charge_model_error"] = {"n_sites": 14, "force_rms_rel": 1e-4 * k,
                                                  "torque_rms_rel": 1e-3 * k}
    shared = {f"c_charged_r{k}": {"equilibrate": f"c_uncharged_r{k}"} for k in range(1, 5)}
    table = convergence_table(pd.DataFrame(rows), points, stage_costs(runs), shared,
                              sites=sites_errors(runs))
    row = table.iloc[0]
    assert row["rings"] == 6 and row["uncharged_n"] == 4
    assert row["ratio_ci_low"] < 4.0 < row["ratio_ci_high"] and row["ratio_resolved"]
    assert row["uncharged_wall_s_per_replica"] == pytest.approx(20.0)
    # the charged replica is charged for the settle it shares: 10 + 10 + 10
    assert row["charged_wall_s_per_replica"] == pytest.approx(30.0)
    # the worst replica's charge-model error, not the mean: replica 4's
    assert row["charged_n_sites"] == 14
    assert row["charged_sites_torque_err_max"] == pytest.approx(4e-3)
    assert row["charged_sites_force_err_max"] == pytest.approx(4e-4)


def test_sites_errors_without_charged_runs_is_empty():
    runs = [{"scene": "u_r1", "stage": "equilibrate", "wall_time_s": 1.0, "steps": 1}]
    assert sites_errors(runs).empty


def test_a_quasistatic_spec_adds_relaxed_twins_that_share_the_settle(config):
    import copy

    cfg = copy.deepcopy(config)
    for spec in cfg["convergence"]["topologies"].values():
        spec["quasistatic"] = {"strain": 0.03, "relax": {
            "increments": 5, "residual_force": 0.01, "check_every": 500, "max_steps": 100000}}
    points = convergence_points(cfg)
    for spec in cfg["convergence"]["topologies"].values():
        spec.pop("quasistatic")
    assert len(points) == 2 * len(convergence_points(cfg))
    for spec in cfg["convergence"]["topologies"].values():
        spec["quasistatic"] = {"strain": 0.03, "relax": {
            "increments": 5, "residual_force": 0.01, "check_every": 500, "max_steps": 100000}}
    assert {p["protocol"] for p in points} == {"rate", "quasistatic"}
    scenes = convergence_scenes(cfg, planned=False)
    qs = next(p["scene"] for p in points if p["protocol"] == "quasistatic"
              and p["role"] == "charged")
    assert qs.endswith("_charged_qs")
    rate = qs.removesuffix("_qs")
    spec = scenes[f"{qs}_r1"].protocols["compression"]
    assert spec.quasistatic is not None and spec.quasistatic.increments == 5
    assert spec.strain == 0.03
    assert scenes[f"{rate}_r1"].protocols["compression"].quasistatic is None
    assert scenes[f"{rate}_r1"].protocols["compression"].strain == 0.1
    # the same lattice and settle: both start from the uncharged rate run's settle
    donors = shared_settles(scenes)
    settled = rate.replace("_charged", "_uncharged") + "_r1"
    assert donors[f"{qs}_r1"] == donors[f"{rate}_r1"] == settled
    assert donors[qs.replace("_charged", "_uncharged") + "_r1"] == donors[f"{rate}_r1"]
    # and the charge relax of the rate twin: the quasi-static run starts from it
    assert shared_stages(scenes)[f"{qs}_r1"]["charge"] == f"{rate}_r1"
    assert stage_runs(scenes)[f"{qs}_r1"] == ["compression"]
    assert stage_runs(scenes)[f"{rate}_r1"] == ["charge", "compression"]


def test_table_has_a_row_per_protocol_and_shared_settles_are_charged_to_each():
    points = [{"topology": "J4", "cells": [1, 1, 1], "role": r, "protocol": p,
               "scene": f"c_{r}{'_qs' if p == 'quasistatic' else ''}"}
              for p in ("rate", "quasistatic") for r in ("uncharged", "charged")]
    rows, runs = [], []
    for pt, mean in zip(points, (2.0, 8.0, 0.2, 0.1), strict=True):
        for k in (1, 2, 3):
            run = f"{pt['scene']}_r{k}"
            rows.append({"scene": pt["scene"], "run": run, "replica": k,
                         "protocol": "compression", "rings": 6,
                         "modulus_MPa": mean * (1 + 0.01 * k), "modulus_r2": 0.9,
                         "peak_stress_MPa": 1.0, "hysteresis_kJ_m3": 1.0, "max_strain": 0.1,
                         "catenation_intact": True, "contacts_per_ring": 3.0,
                         "paper_modulus_MPa": np.nan})
            own = ["equilibrate"] if pt["scene"] == "c_uncharged" else []
            own += ["charge"] if pt["scene"] == "c_charged" else []  # the qs twin shares it
            runs += [{"scene": run, "ensemble": pt["scene"], "stage": st,
                      "wall_time_s": 10.0, "steps": 100} for st in [*own, "compression"]]
            if "charge" in own:
                runs[-2]["charge_model_error"] = {"n_sites": 14, "force_rms_rel": 1e-4,
                                                  "torque_rms_rel": 2e-3}
    shared = {}
    for k in (1, 2, 3):
        settle = {"equilibrate": f"c_uncharged_r{k}"}
        shared |= {f"c_charged_r{k}": settle, f"c_uncharged_qs_r{k}": settle,
                   f"c_charged_qs_r{k}": settle | {"charge": f"c_charged_r{k}"}}
    table = convergence_table(pd.DataFrame(rows), points, stage_costs(runs), shared,
                              sites=sites_errors(runs))
    assert list(table["protocol"]) == ["rate", "quasistatic"]
    rate, qs = table.iloc[0], table.iloc[1]
    assert rate["stiffening_ratio"] > 1 > qs["stiffening_ratio"]
    assert rate["uncharged_wall_s_per_replica"] == pytest.approx(20.0)  # its own settle
    assert qs["uncharged_wall_s_per_replica"] == pytest.approx(20.0)  # the shared one
    assert qs["charged_wall_s_per_replica"] == pytest.approx(30.0)  # + the shared relax
    # the shared relax's charge-model check is the quasi-static row's too
    assert qs["charged_sites_torque_err_max"] == rate["charged_sites_torque_err_max"] == 2e-3
    assert rate["charged_wall_s_per_replica"] == pytest.approx(30.0)  # + the shared settle


def test_replica_walls_charge_each_replica_its_own_donors_run(config):
    """With the config's own sharing (pamflow.scene.shared_stages) and a different wall time
    for every run and stage, each replica's cost is the sum over all the stages it needs of
    whichever run ran them: here, stage walls are chosen so that the sum says which ran."""
    from pamflow.analysis.convergence import replica_walls
    from pamflow.convergence import convergence_scenes

    scenes = convergence_scenes(config)
    donors, own = shared_stages(scenes), stage_runs(scenes)
    names = sorted(scenes)
    # a run's stage costs 1000^(stage index) * (1 + run index): the sum identifies each term
    stages = ["equilibrate", "charge", "compression"]
    runs = [{"scene": n, "ensemble": scenes[n].ensemble_name, "stage": st,
             "wall_time_s": float(1000 ** stages.index(st) * (1 + names.index(n))), "steps": 1}
            for n in names for st in own[n]]
    shared = {n: {st: d for st, d in donors[n].items() if d != n} for n in names}
    walls = replica_walls(stage_costs(runs), shared)
    qs = next(n for n in names if n.endswith("_charged_qs_r2"))
    rate = qs.replace("_qs", "")
    settle = rate.replace("_charged", "_uncharged")
    assert walls[qs] == (1 + names.index(settle)) + 1000 * (1 + names.index(rate)) \
        + 1e6 * (1 + names.index(qs))
    assert walls[settle] == (1 + names.index(settle)) + 1e6 * (1 + names.index(settle))
    # a donor whose record is missing is an error, not a silently cheaper replica
    with pytest.raises(ValueError, match=f"{qs} shares charge of {rate}"):
        replica_walls(stage_costs([r for r in runs if not (r["scene"] == rate
                                                          and r["stage"] == "charge")]), shared)
