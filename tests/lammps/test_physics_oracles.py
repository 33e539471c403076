"""Physics oracles: pamflow's deck pieces on real LAMMPS against closed-form physics.

Each test builds a small system from what pamflow writes (its data files, its wall table,
its effect blocks: system, contact, gravity, walls, rigid rings with Langevin drag) and
compares what LAMMPS does with a value computed here from the physics, not from pamflow's
output nor from another pamflow module:

- a rigid ring falling under its drag (-m v / TDAMP per point) reaches g*TDAMP, along
  v(t) = g TDAMP (1 - exp(-t/TDAMP));
- rings pushed by a constant force F drift at F*TDAMP/m (the drag is m v / TDAMP);
- the wall force at distance r < sigma_wall is -dU/dr of Eq. 1, 12 eps sigma^12 / r^13,
  and zero from sigma on, on the floor and on the top wall;
- two charged rings held apart feel Coulomb's law summed over point pairs of distinct
  rings, and, far apart, k Q1 Q2 / D^2.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pamflow.config import load_scenes
from pamflow.geometry.torus import place_rings, torus_points
from pamflow.lammps import effects as fx
from pamflow.lammps.data_file import write_data_file
from pamflow.lammps.deck import Deck, num
from pamflow.lammps.run import run_deck
from pamflow.lammps.tables import write_wall_table
from pamflow.stages.runner import ring_extent
from tests.conftest import make_config

pytestmark = pytest.mark.lammps

EPS0 = 8.8541878128e-12  # F/m, CODATA 2018
K_COULOMB = 1.0 / (4.0 * math.pi * EPS0)
DT = 1e-6  # s, the tiny scene's timestep


def rings_data(path, scene, centres, normals, masses, charges=None):
    """pamflow's data file of rings of the scene's points (ring i: ids i*Np+1 .. (i+1)*Np)."""
    lat = scene.lattice
    local = torus_points(lat.R, lat.d, lat.points)
    points = place_rings(local, np.asarray(centres, float), np.asarray(normals, float))
    write_data_file(path, points, lat.points, np.asarray(masses, float), "oracle",
                    margin=0.02, charges=charges)
    return points


def run(workdir, deck: Deck, stage: str) -> str:
    deck.add("End", 'print           "PAMFLOW_DONE"')
    (workdir / "deck.lmp").write_text(deck.render())
    return run_deck(workdir, threads=1, scene="oracle", stage=stage).log


def printed(log: str, key: str) -> list[float]:
    """The numbers after `key` on every line the deck printed as `key v1 v2 ...`."""
    return [[float(x) for x in ln.split()[1:]] for ln in log.splitlines()
            if ln.startswith(key + " ")]


def rigid_deck(scene, n_points: int, tdamp: float, ring_masses) -> Deck:
    """Rings of `ring_masses` (kg; rings_data gives each distinct point mass a type, in
    increasing order) with pamflow's rigid block and drag."""
    deck = Deck(["physics oracle: rigid rings of pamflow's data file"])
    fx.system_block(deck, "rings.data", False, n_points)
    fx.contact_block(deck, scene, ring_extent(scene), coulomb=False)
    fx.gravity_block(deck, scene)
    types = np.unique(np.asarray(ring_masses, float) / scene.lattice.points)
    fx.rigid_block(deck, scene, tdamp, masses=[float(m) for m in types])
    fx.timestep_block(deck, DT)
    return deck


@pytest.mark.parametrize("tdamp", [50e-6, 200e-6])
def test_a_falling_ring_reaches_the_terminal_speed_g_tdamp(tmp_path, tdamp):
    scene = load_scenes(make_config())["tiny"]
    g, m = scene.gravity.g, scene.lattice.mass
    # a ring 2 cm above the floor, tilted: it falls ~g TDAMP^2 (< 1 um) before the end
    rings_data(tmp_path / "rings.data", scene, [[0, 0, 0.02]], [[0.3, 0.2, 1.0]], [m])
    write_wall_table(tmp_path / fx.WALL_TABLE, scene.contact.law, scene.contact.wall_epsilon,
                     scene.contact.wall_sigma)
    deck = rigid_deck(scene, scene.lattice.points, tdamp, [m])
    fx.floor_block(deck, scene)
    n_tau = int(round(tdamp / DT))  # steps per TDAMP
    deck.add("Centre-of-mass velocity after 1, 2 and 30 TDAMP",
             f"run             {n_tau}", 'print "VCM $(vcm(all,x)) $(vcm(all,y)) $(vcm(all,z))"',
             f"run             {n_tau}", 'print "VCM $(vcm(all,x)) $(vcm(all,y)) $(vcm(all,z))"',
             f"run             {28 * n_tau}",
             'print "VCM $(vcm(all,x)) $(vcm(all,y)) $(vcm(all,z))"')
    v = np.array(printed(run(tmp_path, deck, "fall"), "VCM"))
    terminal = g * tdamp
    # at the steady state weight and drag balance exactly, whatever the integrator: the
    # measured speed is g TDAMP to ~1e-13
    assert v[-1, 2] == pytest.approx(-terminal, rel=1e-6)
    assert np.abs(v[:, :2]).max() < 1e-9 * terminal  # straight down
    # on the way, the exponential approach with time constant TDAMP, to O(dt/TDAMP): off by
    # 0.29 dt/TDAMP after one TDAMP (0.58 % at TDAMP = 50 dt); a time constant 2 dt/TDAMP off
    # would fail
    for row, t in zip(v[:2], (tdamp, 2 * tdamp), strict=True):
        assert row[2] == pytest.approx(-terminal * (1 - math.exp(-t / tdamp)), rel=DT / tdamp)


def test_rings_pushed_by_a_constant_force_drift_at_f_tdamp_over_m(tmp_path):
    scene = load_scenes(make_config(**{"effects.gravity": None}))["tiny"]
    tdamp, npts = 100e-6, scene.lattice.points
    masses = np.array([0.01, 0.03])  # kg: the drag is m v / TDAMP, so the speed goes as 1/m
    force = np.array([2e-3, -1e-3, 5e-4])  # N on each ring, spread evenly over its points
    rings_data(tmp_path / "rings.data", scene, [[0, 0, 0.01], [0, 0.03, 0.01]],
               [[0, 0, 1], [1, 0, 1]], masses)
    deck = rigid_deck(scene, 2 * npts, tdamp, masses)
    f = force / npts
    deck.add("A constant force on every point; 30 TDAMP to the steady drift",
             f"fix             push all addforce {num(f[0])} {num(f[1])} {num(f[2])}",
             "group           r1 molecule 1", "group           r2 molecule 2",
             f"run             {30 * int(round(tdamp / DT))}",
             'print "V1 $(vcm(r1,x)) $(vcm(r1,y)) $(vcm(r1,z))"',
             'print "V2 $(vcm(r2,x)) $(vcm(r2,y)) $(vcm(r2,z))"')
    log = run(tmp_path, deck, "push")
    assert "gravity" not in (tmp_path / "deck.lmp").read_text()
    for key, m in zip(("V1", "V2"), masses, strict=True):
        (v,) = printed(log, key)
        # steady drift: the push F balances the drag m v / TDAMP (measured to ~1e-13)
        assert np.array(v) == pytest.approx(force * tdamp / m, rel=1e-6)


def test_the_wall_force_is_minus_the_derivative_of_eq1(tmp_path):
    scene = load_scenes(make_config(**{"effects.contact.law": "eq1"}))["tiny"]
    c = scene.contact
    eps, sigma = c.wall_epsilon, c.wall_sigma
    ztop = 0.02
    fractions = np.array([0.45, 0.6, 0.8, 0.95, 0.999, 1.001, 1.2, 2.0])  # r / sigma
    r = fractions * sigma
    # one point per "ring" (its own molecule), 5 mm apart sideways: no contacts between them,
    # half near the floor (z = r), half below the top wall (z = ztop - r)
    n = len(r)
    xyz = np.zeros((2 * n, 3))
    xyz[:, 0] = 5e-3 * np.arange(2 * n)
    xyz[:n, 2] = r
    xyz[n:, 2] = ztop - r
    write_data_file(tmp_path / "points.data", xyz, 1, np.full(2 * n, 1e-3), "wall oracle",
                    margin=0.01)
    write_wall_table(tmp_path / fx.WALL_TABLE, c.law, eps, sigma)
    deck = Deck(["physics oracle: points held at known distances from the walls"])
    fx.system_block(deck, "points.data", False, 2 * n)
    fx.contact_block(deck, scene, 1e-3, coulomb=False)
    deck.add("Top wall", f"variable        ztop equal {num(ztop)}")
    wall = fx.floor_block(deck, scene, top_variable="ztop")
    deck.add("Forces at the held positions",
             "run             0",
             f'print "WALL $({"f_" + wall}) $(f_{wall}[1]) $(f_{wall}[2])"',
             "write_dump all custom forces.txt id x z fx fy fz modify sort id format float %.16g")
    log = run(tmp_path, deck, "walls")
    rows = np.loadtxt(tmp_path / "forces.txt", skiprows=9)
    z, fz = rows[:, 2], rows[:, 5]
    # the positions are the held ones (data file on a 1 nm grid)
    dist = np.concatenate([z[:n], ztop - z[n:]])
    assert np.abs(dist - np.tile(r, 2)).max() < 1e-9
    inside = dist < sigma
    f_eq1 = np.where(inside, 12 * eps * sigma**12 / dist**13, 0.0)  # -dU/dr of eps (s/r)^12
    assert inside.sum() == 2 * 5 and f_eq1.max() > 1e4 * 12 * eps / sigma  # a stiff range
    assert fz[:n] == pytest.approx(f_eq1[:n], rel=1e-4, abs=0)  # the floor pushes up
    assert fz[n:] == pytest.approx(-f_eq1[n:], rel=1e-4, abs=0)  # the top wall pushes down
    assert np.all(rows[:, 3:5] == 0)
    (energy, f_floor, f_top), = printed(log, "WALL")
    # LAMMPS shifts a wall's energy to zero at its cutoff (fix wall docs), so each point in
    # range counts U(r) - U(sigma) = eps [(sigma/r)^12 - 1]; the force is not shifted
    u_eq1 = np.where(inside, eps * ((sigma / dist) ** 12 - 1.0), 0.0)
    assert energy == pytest.approx(u_eq1.sum(), rel=1e-4)
    # f_walls[k]: the force of the points on face k, as the decks read it (stress, floor)
    assert f_floor == pytest.approx(-f_eq1[:n].sum(), rel=1e-4)
    assert f_top == pytest.approx(f_eq1[n:].sum(), rel=1e-4)


def coulomb_forces(xyz: np.ndarray, q: np.ndarray, mol: np.ndarray) -> np.ndarray:
    """Coulomb's law summed directly over pairs of points of distinct rings."""
    d = xyz[:, None, :] - xyz[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    other = mol[:, None] != mol[None, :]
    w = np.zeros_like(r2)
    w[other] = K_COULOMB * (q[:, None] * q[None, :])[other] / r2[other] ** 1.5
    return np.einsum("ij,ijk->ik", w, d)


@pytest.mark.parametrize("separation", [0.012, 0.25], ids=["close", "far"])
def test_two_charged_rings_held_apart_obey_coulombs_law(tmp_path, separation):
    scene = load_scenes(make_config(**{"effects.charge": {"amount": "1 nC", "cutoff": "2 m"},
                                       "effects.gravity": None}))["tiny"]
    npts = scene.lattice.points
    q_ring = np.array([1e-9, -2.5e-9])  # C per ring, spread evenly over its points
    q = np.repeat(q_ring / npts, npts)
    centres = np.array([[0, 0, 0.01], [separation, 0.004, 0.013]])
    rings_data(tmp_path / "rings.data", scene, centres, [[0, 0, 1], [1, 1, 0.5]],
               [scene.lattice.mass] * 2, charges=q)
    deck = Deck(["physics oracle: two charged rings held apart"])
    fx.system_block(deck, "rings.data", False, 2 * npts)
    fx.contact_block(deck, scene, ring_extent(scene), coulomb=True)
    deck.add("Forces at the held positions", "run             0",
             "write_dump all custom forces.txt id mol q x y z fx fy fz modify sort id "
             "format float %.16g")
    run(tmp_path, deck, "coulomb")
    rows = np.loadtxt(tmp_path / "forces.txt", skiprows=9)
    mol, xyz, f = rows[:, 1].astype(int), rows[:, 3:6], rows[:, 6:9]
    assert rows[:, 2] == pytest.approx(q, rel=1e-9)  # the charges pamflow's data file holds
    expected = coulomb_forces(xyz, q, mol)
    scale = np.linalg.norm(expected, axis=1).max()
    # per point (LAMMPS' SI k is 8.9876e9, 5e-6 above 1/(4 pi eps0)): pairs within a ring
    # would add forces of the order of the whole ring's charge at 1 mm
    assert np.abs(f - expected).max() < 2e-5 * scale
    total = np.array([f[mol == m].sum(axis=0) for m in (1, 2)])
    assert total[0] == pytest.approx(-total[1], rel=1e-9, abs=1e-12 * scale)  # action-reaction
    # the total-charge approximation k Q1 Q2 / D^2 along the centre line, off by O((R/D)^2)
    dvec = xyz[mol == 1].mean(axis=0) - xyz[mol == 2].mean(axis=0)
    dist = np.linalg.norm(dvec)
    point = K_COULOMB * q_ring[0] * q_ring[1] * dvec / dist**3
    err = np.linalg.norm(total[0] - point) / np.linalg.norm(point)
    ratio = (scene.lattice.R / dist) ** 2
    if separation > 0.1:
        assert err < 3 * ratio  # (R/D)^2 = 1.2e-4 here
    else:  # 12 mm apart the rings' shape matters: the approximation misses by ~5 %, so
        assert err > 0.01  # the far check above is one that a wrong force law would fail
