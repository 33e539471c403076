"""Replica realisations: each ring's points turned about its own axis, each centre jittered
within a fraction of the gap; catenation and spacing checks hold; seeded."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from pamflow.config import load_scenes
from pamflow.geometry import build_lattice, ring_points, verify_lattice
from pamflow.geometry.lattice import min_interring_point_distance, realise
from pamflow.lattice_files import build_lattice_files
from tests.conftest import make_config


@pytest.fixture(scope="module")
def lattice():
    return build_lattice("J4", 2.68e-3, 0.80e-3, cells=(2, 2, 1))


def test_phases_turn_points_about_the_ring_axis(lattice):
    """An independent check: a turn about the axis keeps each point's distance to the
    centre and its height along the normal, and moves it within the ring's plane."""
    n = lattice.n_rings
    phases = np.linspace(0.1, 3.0, n)
    a = ring_points(lattice, 40).reshape(n, 40, 3) - lattice.centres[:, None]
    b = ring_points(lattice, 40, phases).reshape(n, 40, 3) - lattice.centres[:, None]
    np.testing.assert_allclose(np.linalg.norm(a, axis=2), np.linalg.norm(b, axis=2), atol=1e-15)
    np.testing.assert_allclose(np.einsum("nkj,nj->nk", a, lattice.normals),
                               np.einsum("nkj,nj->nk", b, lattice.normals), atol=1e-15)
    assert np.abs(a - b).max() > 1e-4  # they did move
    # the first point of ring 0 turned by exactly phases[0] in the plane
    nrm = lattice.normals[0]
    pa, pb = a[0, 0] - a[0, 0] @ nrm * nrm, b[0, 0] - b[0, 0] @ nrm * nrm
    angle = np.arctan2(np.cross(pa, pb) @ nrm, pa @ pb)
    assert angle == pytest.approx(phases[0], abs=1e-12)


def test_realisations_are_seeded_and_keep_the_gap(lattice):
    r1, r1_again, r2 = (realise(lattice, 40, s, 0.2) for s in (7, 7, 8))
    np.testing.assert_array_equal(r1.phases, r1_again.phases)
    np.testing.assert_array_equal(r1.shifts, r1_again.shifts)
    assert not np.allclose(r1.shifts, r2.shifts)
    gap = min_interring_point_distance(ring_points(lattice, 40, r1.phases), 40)
    assert np.linalg.norm(r1.shifts, axis=1).max() <= 0.1 * gap + 1e-15
    moved = dataclasses.replace(lattice, centres=lattice.centres + r1.shifts)
    report = verify_lattice(moved, 40, r1.phases)  # raises if a link broke
    assert report["min_point_distance_m"] >= 0.8 * gap


def test_jitter_outside_zero_to_one_is_refused(lattice):
    from pamflow.geometry.errors import GeometryError

    with pytest.raises(GeometryError, match="jitter"):
        realise(lattice, 40, 1, 1.0)


def test_replica_lattice_files_record_the_realisation(tmp_path):
    scenes = load_scenes(make_config(replicas=2))
    built = {}
    for name in ("tiny_r1", "tiny_r2"):
        build_lattice_files(scenes[name].stage_view("lattice"), tmp_path / name)
        built[name] = json.loads((tmp_path / name / "topology.json").read_text())
    assert built["tiny_r1"]["replica"]["replica"] == 1
    assert built["tiny_r1"]["replica"]["seed"] != built["tiny_r2"]["replica"]["seed"]
    assert (tmp_path / "tiny_r1" / "lattice.data").read_text() != \
        (tmp_path / "tiny_r2" / "lattice.data").read_text()
