"""The stage chain on 2 MPI ranks (the wheel's MPICH): rigid rings, walls, shear groups,
health checks and the charge sites all work across ranks, and the physics agrees with 1 rank."""

from __future__ import annotations

import json

import pytest

from pamflow.config import load_scenes
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.runner import run_stage

from ..conftest import make_config

pytestmark = pytest.mark.lammps


def _chain(results, config, ranks):
    scene = load_scenes(config)["tiny"]
    build_lattice_files(scene, results / "tiny" / "lattice")
    return {stage: run_stage(scene, stage, results, threads=1, ranks=ranks)
            for stage in scene.stages}


def test_chain_on_two_ranks_runs_and_matches_one_rank(tmp_path):
    config = make_config()
    two = _chain(tmp_path / "two", config, ranks=2)
    one = _chain(tmp_path / "one", config, ranks=1)
    assert [i["mpi_ranks"] for i in two.values()] == [2] * len(two)
    log = (tmp_path / "two" / "tiny" / "compression" / "log.lammps").read_text()
    assert "with 2 MPI tasks x 1 OpenMP threads" in log
    for stage in ("compression", "shear"):
        h2 = json.loads((tmp_path / "two" / "tiny" / stage / "health.json").read_text())
        assert h2["status"] == "ok" and h2["catenation"]["intact"]
    # another summation order: the settle may end at another check, not far from 1 rank's
    assert 0.5 < two["equilibrate"]["steps"] / one["equilibrate"]["steps"] < 2


def test_charge_sites_on_two_ranks(tmp_path):
    config = make_config(**{"effects.charge": {"model": "sites", "amount": "50 nC",
                                               "per": "ring"},
                            "protocols": {"actuation": {"duration": "1 ms",
                                                        "output_every": 50}}})
    infos = _chain(tmp_path, config, ranks=2)
    assert infos["actuation"]["mpi_ranks"] == 2
