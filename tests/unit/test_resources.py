"""Cluster requests of the stage jobs (pamflow.resources) and the LAMMPS command line."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from pamflow import resources as r
from pamflow.config import load_config_file, load_scenes
from pamflow.lammps.run import lammps_command

from ..conftest import make_config

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def paper():
    return load_config_file(REPO / "config" / "paper.yaml")


def test_scene_size_counts_rings_and_points(paper):
    size = r.SceneSize.of(paper["fig3_J4_r1"])
    assert (size.rings, size.points) == (162, 16200)
    assert r.SceneSize.of(paper["fig2_J4"]).points == 384 * 952
    # 3 J4 cells high: more than 2 cells of ring centres, less than 4 cell edges
    assert 0.02 < size.height_m < 0.05


def test_compression_steps_follow_strain_height_rate_and_timestep(paper):
    scene = paper["fig3_J4_r1"]
    size = r.SceneSize.of(scene)
    steps = r.stage_steps(scene, size, "compression")
    spec = scene.protocols["compression"]
    assert steps == math.ceil(2 * spec.strain * size.height_m / (spec.rate * 1e-6))
    assert 5e5 < steps < 1e6  # README: 5.7e5 with the settled height


def test_settle_and_charge_steps_are_their_caps(paper):
    scene = paper["fig3_J4_charged_r1"]
    size = r.SceneSize.of(scene)
    assert r.stage_steps(scene, size, "equilibrate") == scene.settle.max_steps
    assert r.stage_steps(scene, size, "charge") == scene.charging.max_steps


def test_runtime_covers_the_measured_cost_with_margin(paper):
    scene = paper["fig3_J4_r1"]
    size = r.SceneSize.of(scene)
    steps = r.stage_steps(scene, size, "compression")
    measured_1core_s = steps * 1.3e-3  # benchmarks/parallel_cost.py: 1.2-1.5 ms/step, 1x1
    assert r.runtime_min(scene, "compression") * 60 > 2 * measured_1core_s


def test_coulomb_cost_depends_on_the_charge_model(paper):
    charged = paper["fig3_J4_charged_r1"]
    points = replace(charged, charge=replace(charged.charge, model="points"))
    sites = replace(charged, charge=replace(charged.charge, model="sites", n_sites=12))
    size = r.SceneSize.of(points)
    assert r.coulomb_pairs(points, size, "equilibrate") == 0  # charges come on later
    assert r.coulomb_pairs(points, size, "compression") == 16200 * 16199 / 2
    assert r.coulomb_pairs(sites, size, "compression") == 1944 * 1943 / 2
    assert r.runtime_min(points, "compression") > 20 * r.runtime_min(sites, "compression")
    assert r.mem_mb(points, "compression") > r.mem_mb(sites, "compression")
    assert r.runtime_min(sites, "compression") > r.runtime_min(paper["fig3_J4_r1"], "compression")


def test_tiny_scenes_ask_little():
    scene = load_scenes(make_config())["tiny"]
    for stage in scene.stages:
        assert r.mem_mb(scene, stage) <= 2000
        assert r.runtime_min(scene, stage) <= 60
    with pytest.raises(ValueError):
        r.runtime_min(scene, "lattice")


def test_layout_one_core_is_serial_and_never_oversubscribes(paper):
    for name in ("fig3_J4_r1", "fig3_J4_charged_r1"):
        scene = paper[name]
        for stage in scene.stages:
            assert r.lammps_layout(1, scene, stage) == (1, 1)
            for cores in (2, 4, 8):
                ranks, threads = r.lammps_layout(cores, scene, stage)
                assert ranks * threads == cores
    with pytest.raises(ValueError):
        r.lammps_layout(0, paper["fig3_J4_r1"], "compression")


def test_lammps_command_line():
    cmd = lammps_command("deck.lmp", threads=1, ranks=1)
    assert Path(cmd[0]).name == "lmp" and "-sf" not in cmd
    cmd = lammps_command("deck.lmp", threads=2, ranks=1)
    assert cmd[cmd.index("-pk") + 1 :][:2] == ["omp", "2"]
    cmd = lammps_command("deck.lmp", threads=1, ranks=2)
    assert Path(cmd[0]).name == "mpirun" and cmd[cmd.index("-np") + 1] == "2"
    assert Path(cmd[cmd.index("-np") + 2]).name == "lmp"
    with pytest.raises(ValueError):
        lammps_command("deck.lmp", threads=0)


def test_layout_follows_the_measurement(paper):
    cube, charged = paper["fig3_J4_r1"], paper["fig3_J4_charged_r1"]
    assert r.lammps_layout(2, cube, "compression") == (1, 2)  # OpenMP: a tie, kept
    assert r.lammps_layout(2, charged, "compression") == (2, 1)  # MPI: 18 % faster
    assert r.lammps_layout(2, charged, "equilibrate") == (1, 2)  # charges not on yet


def test_quasistatic_steps_are_increments_of_move_and_relaxation():
    qs = {"increments": 10, "max_steps": 50000}
    scene = load_scenes(make_config(**{"protocols.compression.quasistatic": qs}))["tiny"]
    cont = load_scenes(make_config())["tiny"]
    size = r.SceneSize.of(scene)
    spec = scene.protocols["compression"]
    dt = scene.timestep("compression")
    move = math.ceil(spec.strain / 10 * size.height_m / (spec.rate * dt) / 50) * 50
    relax = min(50000, math.ceil(r.QS_RELAX_S / dt))  # the cap: 0.1 s is 1e5 steps of 1 us
    assert r.stage_steps(scene, size, "compression") == 2 * 10 * (move + 50 + relax)
    assert r.stage_steps(scene, size, "compression") > 10 * r.stage_steps(cont, size,
                                                                         "compression")
