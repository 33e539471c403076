"""The lattice data file has the layout the rigid-body runs need."""

from __future__ import annotations

import numpy as np
import pytest

from pamflow.config import load_scenes
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lattice_files import build_lattice_files
from tests.conftest import make_config


@pytest.fixture(scope="module")
def lattice_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("lattice")
    scene = load_scenes(make_config())["tiny"]
    build_lattice_files(scene, out)
    return out, scene


def test_ring_i_owns_consecutive_ids(lattice_dir):
    out, scene = lattice_dir
    ids, mol, q, xyz = read_data_atoms(out / "lattice.data")
    np_ = scene.lattice.points
    n = len(ids) // np_
    assert len(ids) == n * np_ and n == 6
    for i in range(1, n + 1):
        sel = ids[mol == i]
        assert sel.tolist() == list(range((i - 1) * np_ + 1, i * np_ + 1))
    assert np.all(q == 0)


def test_mass_split_evenly_and_floor_gap(lattice_dir):
    out, scene = lattice_dir
    text = (out / "lattice.data").read_text()
    masses = text.split("Masses")[1].split("Atoms")[0].split()
    assert masses[0] == "1"
    assert float(masses[1]) == pytest.approx(scene.lattice.mass / scene.lattice.points)
    _, _, _, xyz = read_data_atoms(out / "lattice.data")
    # lowest point one wall sigma above the floor: no first-step wall kick
    assert xyz[:, 2].min() == pytest.approx(scene.contact.wall_sigma, rel=1e-6)


def test_points_lie_on_their_torus(lattice_dir):
    from pamflow.lammps.data_file import POSITION_GRID

    out, scene = lattice_dir
    import pandas as pd

    rings = pd.read_csv(out / "rings.csv")
    _, mol, _, xyz = read_data_atoms(out / "lattice.data")
    rm = scene.lattice.R + scene.lattice.d / 2
    for _, r in rings.iterrows():
        p = xyz[mol == r["ring"]] - r[["x_m", "y_m", "z_m"]].to_numpy(float)
        n = r[["nx", "ny", "nz"]].to_numpy(float)
        axial = p @ n
        radial = np.linalg.norm(p - np.outer(axial, n), axis=1)
        tube = np.hypot(radial - rm, axial)
        # positions are written on a 1 nm grid (the same file on every CPU)
        np.testing.assert_allclose(tube, scene.lattice.d / 2, rtol=0, atol=POSITION_GRID)


def test_topology_report_written(lattice_dir):
    import json

    out, _ = lattice_dir
    report = json.loads((out / "topology.json").read_text())
    assert report["rings"] == 6 and report["linking"]["ok"] is True
    assert (out / "lattice.png").stat().st_size > 10_000
