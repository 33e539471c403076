"""Trajectory structure analyses on a synthetic DCD (no LAMMPS): poses, shape, catenation."""

from __future__ import annotations

import json

import MDAnalysis as mda
import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.structure import (
    Catenation,
    RingPoses,
    SampleShape,
    catenation_summary,
    load_universe,
)
from pamflow.geometry import build_lattice, ring_points
from pamflow.geometry.poses import edges_from_rings_csv, ring_poses
from pamflow.geometry.torus import place_ring, torus_points
from pamflow.lammps.data_file import write_data_file

R, D, NP = 2.68e-3, 0.8e-3, 40
MOVED = 0  # the ring pulled out of the lattice in frame 2
DT, EVERY = 1e-6, 2000  # LAMMPS-like header: timestep (s) and steps between frames


@pytest.fixture(scope="module")
def lattice():
    return build_lattice("J4", R, D, cells=(1, 1, 2))


@pytest.fixture(scope="module")
def frames(lattice):
    """Three configurations: as built, rigidly translated, one ring pulled along its axis."""
    p0 = ring_points(lattice, NP)
    shift = np.array([1.5e-3, -0.7e-3, 2.0e-3])
    p1 = p0 + shift
    p2 = p1.copy()
    rows = slice(MOVED * NP, (MOVED + 1) * NP)
    p2[rows] += 3.0 * lattice.Rm * lattice.normals[MOVED]
    centres = [lattice.centres, lattice.centres + shift, lattice.centres + shift]
    centres[2] = centres[2].copy()
    centres[2][MOVED] += 3.0 * lattice.Rm * lattice.normals[MOVED]
    return [p0, p1, p2], centres


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, lattice, frames):
    """A results-like layout: lattice/{lattice.data, rings.csv} and stage/traj.dcd."""
    root = tmp_path_factory.mktemp("results")
    (root / "lattice").mkdir()
    (root / "stage").mkdir()
    points, _ = frames
    data = root / "lattice" / "lattice.data"
    write_data_file(data, points[0], NP, np.full(lattice.n_rings, 0.01), "synthetic", 0.01)
    rows = [
        {
            "ring": i + 1,
            "x_m": c[0],
            "y_m": c[1],
            "z_m": c[2],
            "nx": n[0],
            "ny": n[1],
            "nz": n[2],
            "neighbours": " ".join(str(j + 1) for j in lattice.neighbours(i)),
        }
        for i, (c, n) in enumerate(zip(lattice.centres, lattice.normals, strict=True))
    ]
    pd.DataFrame(rows).to_csv(root / "lattice" / "rings.csv", index=False)
    u = mda.Universe(str(data), atom_style="id resid type charge x y z")
    # header as LAMMPS writes it: delta = timestep, nsavc = steps per frame, istart = 0
    dt_ps = mda.units.convert(DT * EVERY, "AKMA", "ps")
    with mda.Writer(str(root / "stage" / "traj.dcd"), len(u.atoms), dt=dt_ps, nsavc=EVERY) as w:
        for p in points:
            u.atoms.positions = p
            w.write(u.atoms)
    return root


@pytest.fixture
def universe(run_dir):
    return load_universe(run_dir / "lattice" / "lattice.data", run_dir / "stage" / "traj.dcd")


def test_ring_poses_are_exact_on_built_points(lattice):
    c, n = ring_poses(ring_points(lattice, NP), NP)
    np.testing.assert_allclose(c, lattice.centres, rtol=0, atol=1e-15)
    np.testing.assert_allclose(n, lattice.normals, rtol=0, atol=1e-12)


def test_ring_poses_signs_are_deterministic():
    local = torus_points(R, D, NP)
    axes = np.array([[-1.0, 1.0, 1.0], [0.0, 0.0, -1.0], [1.0, -1.0, 1.0]])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    pts = np.concatenate([place_ring(local, np.zeros(3), a) for a in axes])
    _, n = ring_poses(pts.astype(np.float32), NP)
    # largest component positive; a three-way tie goes to x
    np.testing.assert_allclose(n, [-axes[0], -axes[1], axes[2]], atol=1e-6)
    _, n_ref = ring_poses(pts, NP, reference=axes)
    np.testing.assert_allclose(n_ref, axes, atol=1e-12)


def test_ring_poses_refuses_a_partial_ring():
    with pytest.raises(ValueError, match="points per ring"):
        ring_poses(np.zeros((41, 3)), NP)


def test_edges_from_rings_csv_match_the_lattice(run_dir, lattice):
    edges = edges_from_rings_csv(run_dir / "lattice" / "rings.csv")
    assert edges.shape == (lattice.n_edges, 2)
    assert np.all(edges[:, 0] < edges[:, 1])
    expected = sorted(map(tuple, np.sort(lattice.edges, axis=1).tolist()))
    assert list(map(tuple, edges.tolist())) == expected


def test_ring_poses_survive_the_float32_dcd(universe, lattice, frames):
    _, centres = frames
    poses = RingPoses(universe).run()
    assert poses.results.centres.shape == (3, lattice.n_rings, 3)
    scale = np.abs(np.concatenate(centres)).max()
    for k in range(3):
        np.testing.assert_allclose(poses.results.centres[k], centres[k], rtol=0, atol=1e-6 * scale)
        np.testing.assert_allclose(poses.results.normals[k], lattice.normals, rtol=0, atol=1e-6)


def test_frames_map_to_lammps_steps_and_seconds(universe):
    poses = RingPoses(universe).run()
    np.testing.assert_array_equal(poses.results.frames, [0, 1, 2])
    np.testing.assert_array_equal(poses.results.steps, [0, EVERY, 2 * EVERY])
    np.testing.assert_allclose(poses.results.times, [0.0, DT * EVERY, 2 * DT * EVERY], rtol=1e-6)


def test_catenation_holds_until_the_ring_is_pulled_out(universe, lattice):
    cat = Catenation(universe, lattice.edges, lattice.Rm).run()
    r = cat.results
    assert r.edges_total == lattice.n_edges
    np.testing.assert_array_equal(r.intact, [True, True, False])
    assert r.first_broken_frame == 2
    degree = len(lattice.neighbours(MOVED))
    np.testing.assert_array_equal(r.edges_ok, [lattice.n_edges] * 2 + [lattice.n_edges - degree])
    assert sorted(r.edges_bad[2]) == sorted(sorted([MOVED, j]) for j in lattice.neighbours(MOVED))
    assert r.max_int_deviation[:2].max() < 1e-6
    table = cat.to_frame()
    assert list(table["intact"]) == [True, True, False]
    assert {"frame", "step", "time_s", "edges_ok", "edges_total", "nonedges_linked"} <= set(
        table.columns
    )


def test_catenation_step_subsamples_frames(universe, lattice):
    cat = Catenation(universe, lattice.edges, lattice.Rm).run(step=2)
    np.testing.assert_array_equal(cat.results.frames, [0, 2])
    assert cat.results.first_broken_frame == 2  # a trajectory frame index, not a row


def test_catenation_summary(run_dir):
    s = catenation_summary(run_dir / "lattice" / "lattice.data", run_dir / "stage" / "traj.dcd",
                           run_dir / "lattice" / "rings.csv", R, D)
    assert s["frames_checked"] == 3 and s["intact"] is False and s["first_broken_frame"] == 2
    assert s["edges_total"] == 14 and s["min_edges_ok"] < 14
    assert s["broken_edges"] and all(MOVED in pair for pair in s["broken_edges"])
    json.dumps(s)  # JSON-ready


def test_sample_shape_measures_the_points(universe, frames):
    points, _ = frames
    shape = SampleShape(universe).run()
    r = shape.results
    for k, p in enumerate(points):
        assert r.height[k] == pytest.approx(p[:, 2].max() - p[:, 2].min(), rel=1e-6)
        fx = p[:, 0].max() - p[:, 0].min()
        fy = p[:, 1].max() - p[:, 1].min()
        assert r.footprint[k] == pytest.approx(fx * fy, rel=1e-6)
        # equal ring masses: centre of mass = mean of the points
        np.testing.assert_allclose(r.com[k], p.mean(axis=0), rtol=0, atol=1e-9)
    # a rigid translation changes neither height nor gyration
    assert r.height[1] == pytest.approx(r.height[0], rel=1e-6)
    np.testing.assert_allclose(r.gyration_eigenvalues[1], r.gyration_eigenvalues[0], rtol=1e-5)
    assert np.all(np.diff(r.gyration_eigenvalues, axis=1) >= 0)
    table = shape.to_frame()
    for col in ("frame", "time_s", "height_m", "footprint_m2", "com_z_m", "gyration_l1_m2"):
        assert col in table.columns
    assert len(table) == 3


def test_universe_times_are_in_seconds(universe):
    """ts.time is the simulation's time (s), not MDAnalysis' ps of a misread AKMA delta."""
    times = [ts.time for ts in universe.trajectory]
    np.testing.assert_allclose(times, [0.0, DT * EVERY, 2 * DT * EVERY], rtol=1e-6)
    assert universe.trajectory.dt == pytest.approx(DT * EVERY, rel=1e-6)


def test_open_stage_gives_rings_trajectory_and_tables(run_dir, lattice):
    import pamflow

    stage = run_dir / "stage"
    (stage / "run.json").write_text(json.dumps({"stage": "compression", "steps": 2 * EVERY}))
    pd.DataFrame({"step": [0, EVERY], "time_s": [0.0, DT * EVERY]}).to_csv(
        stage / "thermo.csv", index=False)
    st = pamflow.open_stage(stage)
    u = st.universe
    assert len(u.residues) == lattice.n_rings
    assert {len(r.atoms) for r in u.residues} == {NP}
    assert len(u.trajectory) == 3 and u.trajectory[2].time == pytest.approx(2 * DT * EVERY)
    assert set(st.tables) == {"thermo", "rings"}
    assert st["thermo"]["step"].tolist() == [0, EVERY]
    assert len(st["rings"]) == lattice.n_rings
    assert st.run["steps"] == 2 * EVERY and st.summary is None
    with pytest.raises(KeyError, match="has no table 'shape'"):
        st["shape"]
    with pytest.raises(FileNotFoundError, match="not a finished stage folder"):
        pamflow.open_stage(run_dir / "lattice")


def test_wall_contacts_count_the_rings_within_the_wall_sigma(universe, frames):
    """Against a loop over rings: a ring touches a wall when any of its points is closer
    than the wall sigma; the top wall moves with the step it is handed."""
    from pamflow.analysis.contacts import CONTACT_REACH, WallContacts

    points, _ = frames
    wall_sigma = 0.9e-3
    sigma = CONTACT_REACH * wall_sigma
    lows = [p[:, 2].min() for p in points]
    top_at = {k * EVERY: float(np.max(p[:, 2])) + 0.5 * sigma for k, p in enumerate(points)}
    got = WallContacts(universe, wall_sigma, lambda step: top_at[step]).run().to_frame()
    for k, p in enumerate(points):
        rings = p.reshape(-1, NP, 3)
        floor = sum(1 for r in rings if r[:, 2].min() < sigma)
        top = sum(1 for r in rings if (top_at[k * EVERY] - r[:, 2]).min() < sigma)
        assert (got["floor_rings"][k], got["top_wall_rings"][k]) == (floor, top)
        assert top >= 1  # the highest ring is within half a sigma of the wall
    assert lows[0] < sigma and got["floor_rings"][0] >= 1  # the lattice sits on the floor
    assert got["top_wall_rings"][2] < len(points[2]) // NP  # not every ring: a real count
    none = WallContacts(universe, wall_sigma).run().to_frame()
    assert (none["top_wall_rings"] == 0).all()


def test_the_top_wall_height_stands_at_each_series_interval_middle():
    from pamflow.analysis.protocol import top_wall_height

    # rows every 200 steps, each the mean of its steps: a wall moving 1 um per step
    steps = np.arange(200, 2001, 200)
    thermo = pd.DataFrame({"step": steps, "top_wall_z_m": 1e-2 - 1e-6 * (steps - 99.5)})
    z = top_wall_height(thermo)
    for s in (300, 1000, 1500):
        assert z(s) == pytest.approx(1e-2 - 1e-6 * s, abs=1e-12)
    assert top_wall_height(thermo.drop(columns="top_wall_z_m")) is None


def test_a_frame_maps_to_the_series_row_whose_interval_holds_it():
    from pamflow.analysis.protocol import series_rows

    series = pd.DataFrame({"step": [200, 400, 600]})  # rows written at their interval's end
    assert series_rows(series, np.array([0, 200, 201, 400, 599, 600, 900])).tolist() == \
        [0, 0, 1, 1, 2, 2, 2]


def test_the_wall_table_sigma_is_read_back_from_the_header_it_was_written_with(tmp_path):
    from pamflow.lammps.tables import wall_table_sigma, write_wall_table

    write_wall_table(tmp_path / "walls.table", "wca", 1.0, 0.89e-3)
    assert wall_table_sigma(tmp_path / "walls.table") == pytest.approx(0.89e-3, rel=1e-12)
    (tmp_path / "other.table").write_text("# some table\n\nWALL\n")
    with pytest.raises(ValueError, match="not a pamflow wall table"):
        wall_table_sigma(tmp_path / "other.table")
