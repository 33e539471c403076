"""Structure analyses on a real LAMMPS trajectory: catenation kept, heights as the deck saw."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pamflow.analysis.structure import SampleShape, catenation_summary, load_universe
from tests.conftest import make_config, run_chain

pytestmark = pytest.mark.lammps


@pytest.fixture(scope="module")
def chain(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    # a frame every 1000 steps: at least 3 per cycle whatever the settled height
    cfg = make_config(**{"lattice.cells": [1, 1, 2], "protocols.shear": None,
                         "protocols.compression.dump_every": 1000})
    scene, infos = run_chain(results, cfg)
    return results / "tiny", scene, infos


@pytest.fixture(scope="module")
def compression(chain):
    root, _, _ = chain
    return load_universe(root / "lattice" / "lattice.data", root / "compression" / "traj.dcd")


def test_catenation_intact_through_compression(chain):
    root, scene, _ = chain
    s = catenation_summary(root / "lattice" / "lattice.data", root / "compression" / "traj.dcd",
                           root / "lattice" / "rings.csv", scene.lattice.R, scene.lattice.d)
    assert s["frames_checked"] > 2
    assert s["intact"] is True and s["first_broken_frame"] is None, s
    assert s["edges_total"] == 14 and s["min_edges_ok"] == 14
    assert s["max_int_deviation"] < 1e-3


def test_catenation_intact_through_equilibration(chain):
    root, scene, _ = chain
    s = catenation_summary(root / "lattice" / "lattice.data", root / "equilibrate" / "traj.dcd",
                           root / "lattice" / "rings.csv", scene.lattice.R, scene.lattice.d)
    assert s["intact"] is True, s


def test_first_frame_shape_is_the_protocol_start(chain, compression):
    root, _, _ = chain
    proto = json.loads((root / "compression" / "run.json").read_text())["protocol"]
    shape = SampleShape(compression).run(stop=1)
    # float32 DCD coordinates against the deck's double-precision bounds
    assert shape.results.height[0] == pytest.approx(proto["h0"], rel=1e-6)
    assert shape.results.footprint[0] == pytest.approx(proto["area0"], rel=1e-6)
    assert shape.results.zmin[0] == pytest.approx(proto["zmin0"], rel=1e-6)


def test_frames_map_to_steps_and_seconds(chain, compression):
    root, scene, _ = chain
    info = json.loads((root / "compression" / "run.json").read_text())
    every = scene.protocols["compression"].dump_every
    shape = SampleShape(compression).run()
    steps = shape.results.steps
    assert steps[0] == 0
    np.testing.assert_array_equal(np.diff(steps), every)
    assert steps[-1] <= info["steps"]
    np.testing.assert_allclose(shape.results.times, steps * info["timestep_s"], rtol=1e-6)
    assert shape.n_rings == 12 and shape.points_per_ring == scene.lattice.points
