"""The health record: which monitor tripped, the newest checkpoint, catenation of a state."""

from __future__ import annotations

import os

import pytest

from pamflow.config import load_scenes
from pamflow.lammps.run import MONITORS, tripped
from pamflow.lattice_files import build_lattice_files
from pamflow.stages import health
from tests.conftest import make_config

HALT = ("ERROR: Fix halt condition for fix-id health_speed met on step 150 with value "
        "5.9184546300087755 (src/src/fix_halt.cpp:274)")


def test_tripped_names_the_monitor_step_and_value():
    t = tripped("some log\n" + HALT + "\n")
    assert t == {"monitor": "max_speed", "step": 150, "value": pytest.approx(5.9184546),
                 "reason": MONITORS["health_speed"][1]}
    assert tripped("Loop time of 1 on 1 procs") is None


def test_last_checkpoint_is_the_newer_file(tmp_path):
    assert health.last_checkpoint(tmp_path) is None
    a, b = (tmp_path / name for name in health.CHECKPOINTS)
    a.write_text("a")
    b.write_text("b")
    os.utime(a, ns=(2_000_000_000, 2_000_000_000))
    os.utime(b, ns=(1_000_000_000, 1_000_000_000))
    assert health.last_checkpoint(tmp_path) == a.name


@pytest.fixture(scope="module")
def lattice(tmp_path_factory):
    scene = load_scenes(make_config(**{"lattice.cells": [1, 1, 2]}))["tiny"]
    out = tmp_path_factory.mktemp("lat") / "tiny" / "lattice"
    build_lattice_files(scene, out)
    return scene, out


def test_catenation_of_the_built_lattice_is_intact(lattice):
    scene, out = lattice
    c = health.final_catenation(scene, out, out / "lattice.data")
    assert c["intact"] and c["edges_linked"] == c["edges_total"] > 0


def test_a_ring_pulled_out_of_its_links_is_caught(lattice, tmp_path):
    """What a ring slipping through another (too few points for sigma) leaves behind."""
    scene, out = lattice
    lines = (out / "lattice.data").read_text().splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith("Atoms")) + 2
    for i in range(start, len(lines)):
        parts = lines[i].split()
        if not parts:
            break
        if parts[1] == "1":  # molecule 1 = ring 1: move it 5 cm sideways
            parts[4] = repr(float(parts[4]) + 0.05)
            lines[i] = " ".join(parts)
    moved = tmp_path / "moved.data"
    moved.write_text("\n".join(lines) + "\n")
    c = health.final_catenation(scene, out, moved)
    assert not c["intact"]
    assert c["broken_edges"] and all(1 in edge for edge in c["broken_edges"])
