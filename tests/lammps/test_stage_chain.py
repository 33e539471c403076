"""Real LAMMPS on tiny scenes (a few rings, 40 points each): each stage runs in seconds."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pandas as pd
import pytest

from pamflow.config import load_scenes
from pamflow.errors import FailureKind, StageError
from pamflow.layout import STAGE_FILES
from pamflow.stages.runner import run_stage
from tests.conftest import make_config, past_the_config_check, run_chain

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def uncharged(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    # a frame every 1000 steps: at least 3 per cycle whatever the settled height
    scene, infos = run_chain(results, make_config(**{"lattice.cells": [1, 1, 2],
                                                     "protocols.compression.dump_every": 1000}))
    return results, scene, infos


def test_every_stage_folder_is_complete(uncharged):
    results, scene, _ = uncharged
    for stage in scene.stages:
        for name in STAGE_FILES.values():
            assert (results / "tiny" / stage / name).stat().st_size > 0, (stage, name)


def test_equilibrium_sits_on_the_floor_below_the_ke_threshold(uncharged):
    results, scene, infos = uncharged
    info = infos["equilibrate"]
    assert info["settled"] is True
    assert info["final_ke_per_ring_J"] < scene.settle.ke_per_ring
    thermo = pd.read_csv(results / "tiny" / "equilibrate" / "thermo.csv")
    assert {"step", "time_s", "ke_per_ring_J", "zmin_m", "floor_force_N"} <= set(thermo.columns)
    # resting on the floor: lowest point near the wall sigma, floor carries the weight
    assert thermo["zmin_m"].iloc[-1] == pytest.approx(scene.contact.wall_sigma, rel=0.05)
    weight = 12 * scene.lattice.mass * 9.81
    tail = thermo["floor_force_N"].iloc[-20:].mean()
    assert -tail == pytest.approx(weight, rel=0.3)
    assert info["height_m"] < info["initial_height_m"]  # it settled, not floated
    # the initial height is the built lattice's (an independent read of lattice.data)
    from pamflow.lammps.data_file import read_data_atoms

    z = read_data_atoms(results / "tiny" / "lattice" / "lattice.data")[3][:, 2]
    assert info["initial_height_m"] == pytest.approx(z.max() - z.min(), rel=1e-12)


def test_protocol_decks_start_from_the_previous_restart(uncharged):
    results, _, _ = uncharged
    for stage in ("compression", "shear"):
        deck = (results / "tiny" / stage / "deck.lmp").read_text()
        assert "read_restart    ../equilibrate/final.restart" in deck
    assert (
        "read_data       ../lattice/lattice.data"
        in (results / "tiny" / "equilibrate" / "deck.lmp").read_text()
    )


def test_compression_cycle_reaches_target_strain_and_returns(uncharged):
    results, scene, infos = uncharged
    t = pd.read_csv(results / "tiny" / "compression" / "thermo.csv")
    target = scene.protocols["compression"].strain
    assert t["strain"].max() == pytest.approx(target, rel=0.02)
    # the last row is the mean over the last interval: half an interval's strain above 0
    step = abs(t["strain"].iloc[-2] - t["strain"].iloc[-1])
    assert abs(t["strain"].iloc[-1]) == pytest.approx(step / 2, rel=0.05)
    loading = t[t["leg"] == 1]
    assert loading["stress_Pa"].iloc[-1] > 0  # compressive stress is positive
    assert np.isfinite(t.to_numpy(float)).all()
    proto = infos["compression"]["protocol"]
    assert proto["h0"] > 0 and proto["area0"] > 0


def test_shear_cycle_moves_the_top_layer_and_back(uncharged):
    results, scene, infos = uncharged
    t = pd.read_csv(results / "tiny" / "shear" / "thermo.csv")
    target = scene.protocols["shear"].strain
    assert t["strain"].max() == pytest.approx(target, rel=0.02)
    # the last row is the mean over the last interval: half an interval's strain above 0
    step = abs(t["strain"].iloc[-2] - t["strain"].iloc[-1])
    assert abs(t["strain"].iloc[-1]) == pytest.approx(step / 2, rel=0.05)
    assert infos["shear"]["top_rings"] and infos["shear"]["bottom_rings"]
    assert np.isfinite(t.to_numpy(float)).all()


def test_run_json_records_what_ran(uncharged):
    results, _, _ = uncharged
    info = json.loads((results / "tiny" / "compression" / "run.json").read_text())
    for key in ("lammps", "seed", "steps", "simulated_time_s", "wall_time_s", "exit_state"):
        assert key in info
    assert info["exit_state"] == "completed" and info["steps"] > 0
    assert "22 Jul 2025" in info["lammps"]


def test_trajectory_reads_with_mdanalysis(uncharged):
    import MDAnalysis as mda

    results, scene, _ = uncharged
    u = mda.Universe(
        str(results / "tiny" / "lattice" / "lattice.data"),
        str(results / "tiny" / "compression" / "traj.dcd"),
        format="DCD",
        atom_style="id resid type charge x y z",
    )
    assert len(u.residues) == 12 and len(u.atoms) == 12 * scene.lattice.points
    assert len(u.trajectory) > 2


def test_charged_chain_inserts_charges_and_expands(tmp_path):
    cfg = make_config(
        **{"effects.charge": {"amount": "0.3 nC"}, "protocols.shear": None, "charging.steps": 2000}
    )
    scene, infos = run_chain(tmp_path, cfg)
    assert list(infos) == ["equilibrate", "charge", "compression"]
    from pamflow.lammps.data_file import read_data_atoms

    _, _, q, _ = read_data_atoms(tmp_path / "tiny" / "charge" / "final.data")
    assert q == pytest.approx(np.full(len(q), 0.3e-9))
    # like charges repel: the charged equilibrium stands taller
    assert infos["charge"]["height_m"] > infos["equilibrate"]["height_m"]
    # the charge relax starts from the settled state: its initial height is the settle's
    # final state's, not the mean over its own first output interval (already swelling)
    z = read_data_atoms(tmp_path / "tiny" / "equilibrate" / "final.data")[3][:, 2]
    assert infos["charge"]["initial_height_m"] == pytest.approx(z.max() - z.min(), rel=1e-12)
    assert "coul/cut" in (tmp_path / "tiny" / "compression" / "deck.lmp").read_text()


def test_broken_run_fails_with_a_diagnosis_and_keeps_earlier_stages(tmp_path):
    good = make_config(**{"protocols.shear": None})
    scene, _ = run_chain(tmp_path, good, stages=["equilibrate"])
    before = {
        p.name: hashlib.sha256(p.read_bytes()).hexdigest()
        for p in (tmp_path / "tiny" / "equilibrate").iterdir()
    }
    # a timestep far past the wall contact's stability limit (omega*dt = 2.8), which the
    # config check refuses; set behind its back to see LAMMPS fail and the runner diagnose
    bad = past_the_config_check(load_scenes(
        make_config(
            **{
                "protocols.shear": None,
                "dynamics.damping": "10 ms",
                "protocols.compression.rate": "2 m/s",
            }
        )
    )["tiny"], "compression", 20e-6)
    with pytest.raises(StageError) as err:
        run_stage(bad, "compression", tmp_path)
    msg = str(err.value)
    assert "scene 'tiny'" in msg and "stage 'compression'" in msg
    # a blow-up, diagnosed as one (formerly any message containing "error" passed, which
    # every LAMMPS failure's does)
    blow_ups = {FailureKind.HEALTH_TRIP, FailureKind.WALL_REACHED, FailureKind.LEFT_BOX,
                FailureKind.LOST_ATOMS, FailureKind.NON_FINITE}
    assert err.value.kind in blow_ups, (err.value.kind, msg)
    after = {
        p.name: hashlib.sha256(p.read_bytes()).hexdigest()
        for p in (tmp_path / "tiny" / "equilibrate").iterdir()
    }
    assert before == after
