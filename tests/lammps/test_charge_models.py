"""LAMMPS computes the charge models exactly as the direct reference does (issue 5).

The pair block of the real decks (effects.contact_block, with the sites added the way the
charge stage adds them) is evaluated with `run 0` on a built lattice, contact energy scaled
to nothing, and the per-ring Coulomb force, torque and energy compared with
pamflow.electrostatics on the same positions. How close `sites` comes to `points` is the
model error (README, "Charge models"); this test pins that LAMMPS adds none of its own."""

from __future__ import annotations

import numpy as np
import pytest

from pamflow import electrostatics as es
from pamflow.config import load_scenes
from pamflow.lammps import effects as fx
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.deck import Deck
from pamflow.lammps.run import run_deck
from pamflow.lammps.sites import site_mass, site_type, write_sites_data
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.decks import point_charge
from pamflow.stages.runner import ring_extent
from tests.conftest import make_config

pytestmark = pytest.mark.lammps


def forces_in_lammps(tmp_path, model: str, cutoff: str = "20 cm"):
    cfg = make_config(**{"effects.contact.epsilon": "1e-30 J",  # Coulomb alone
                         "effects.charge": {"model": model, "amount": "10 nC", "per": "ring",
                                            "cutoff": cutoff, "ring_map": {"2": -0.5}},
                         "lattice.cells": [1, 1, 2]})
    scene = load_scenes(cfg)["tiny"]
    lat = tmp_path / "tiny" / "lattice"
    rep = build_lattice_files(scene, lat)
    n, npts = rep["rings"], scene.lattice.points
    run = tmp_path / "run"
    run.mkdir()
    deck = Deck(["pair block of the charge stage, evaluated once"])
    stype = site_type(lat / "lattice.data") if model == "sites" else 0
    if stype:
        write_sites_data(run / "sites.data", scene, lat / "lattice.data", lat / "lattice.data", n)
    fx.system_block(deck, str(lat / "lattice.data"), False, n * npts, stype,
                    site_mass(lat / "lattice.data") if stype else 0.0,
                    add_sites="sites.data" if stype else None)
    if not stype:
        qp = point_charge(scene, n)
        deck.add("charges", f"set group all charge {qp!r}", f"set mol 2 charge {-0.5 * qp!r}")
    fx.contact_block(deck, scene, ring_extent(scene), coulomb=True, site_type=stype)
    deck.add("evaluate", "compute epot all pe pair", "thermo_style custom step c_epot",
             "run 0", "variable e equal c_epot", 'print "ENERGY ${e}"',
             "write_dump all custom forces.txt id mol q x y z fx fy fz modify sort id "
             "format float %.16g",
             'print "PAMFLOW_DONE"')
    (run / "deck.lmp").write_text(deck.render())
    run_deck(run, threads=1, scene="tiny", stage="check")
    rows = np.loadtxt(run / "forces.txt", skiprows=9)
    energy = float(next(ln.split()[1] for ln in (run / "log.lammps").read_text().splitlines()
                        if ln.startswith("ENERGY")))
    return scene, n, rows, energy


@pytest.mark.parametrize("model", ["points", "sites"])
@pytest.mark.parametrize("cutoff", ["20 cm", "8 mm"])
def test_lammps_forces_torques_and_energy_match_the_direct_sum(tmp_path, model, cutoff):
    scene, n, rows, energy = forces_in_lammps(tmp_path, model, cutoff)
    npts = scene.lattice.points
    ids, mol, q, xyz, f = rows[:, 0], rows[:, 1].astype(int), rows[:, 2], rows[:, 3:6], rows[:, 6:9]
    points = ids <= n * npts
    centres = xyz[points].reshape(n, npts, 3).mean(axis=1)
    charged = ~points if model == "sites" else points
    per = scene.charge.n_sites if model == "sites" else npts
    assert np.all(mol[charged] == np.repeat(np.arange(1, n + 1), per))  # sites join their ring
    rc = {"20 cm": 0.2, "8 mm": 0.008}[cutoff]
    f_ref, t_ref = es.ring_forces_torques(xyz[charged], per, q[charged], centres, cutoff=rc)
    e_ref = es.coulomb_energy(xyz[charged], per, q[charged], cutoff=rc)
    k = es.LAMMPS_SI_COULOMB_K / es.COULOMB_K  # LAMMPS' rounded 1/(4 pi eps0)
    f_ref, t_ref, e_ref = f_ref * k, t_ref * k, e_ref * k
    # LAMMPS per ring: every atom of the ring (points carry no force here, sites all of it)
    f_lmp = np.array([f[mol == m].sum(axis=0) for m in range(1, n + 1)])
    t_lmp = np.array([np.cross(xyz[mol == m] - centres[m - 1], f[mol == m]).sum(axis=0)
                      for m in range(1, n + 1)])
    scale_f = np.sqrt(np.mean(np.sum(f_ref**2, axis=1)))
    scale_t = np.sqrt(np.mean(np.sum(t_ref**2, axis=1)))
    assert scale_f > 0 and scale_t > 0
    assert np.max(np.abs(f_lmp - f_ref)) < 1e-6 * scale_f
    assert np.max(np.abs(t_lmp - t_ref)) < 1e-6 * scale_t
    assert energy == pytest.approx(e_ref, rel=1e-6)
    if model == "sites":
        assert np.all(q[points] == 0)
        ring_q = np.array([q[charged][k * per:(k + 1) * per].sum() for k in range(n)])
        expected = np.full(n, 10e-9)
        expected[1] = -5e-9
        assert ring_q == pytest.approx(expected)


def test_sites_follow_the_rings_pose(tmp_path):
    """Sites placed from a moved state sit on each moved ring's circle of the quadrupole radius."""
    scene, n, rows, _ = forces_in_lammps(tmp_path, "sites")
    lat = tmp_path / "tiny" / "lattice" / "lattice.data"
    ids, mol, q, xyz = read_data_atoms(lat)
    npts = scene.lattice.points
    shifted = tmp_path / "moved.data"
    text = lat.read_text().splitlines()
    start = next(i for i, ln in enumerate(text) if ln.startswith("Atoms")) + 2
    for k in range(len(ids)):  # translate ring 1 by 1 cm in x
        parts = text[start + k].split()
        if parts[1] == "1":
            parts[4] = repr(float(parts[4]) + 0.01)
        text[start + k] = " ".join(parts)
    shifted.write_text("\n".join(text) + "\n")
    out = tmp_path / "moved_sites.data"
    write_sites_data(out, scene, lat, shifted, n)
    sid, smol, _, sxyz = read_data_atoms(out)
    assert sid.min() == n * npts + 1
    c1 = xyz[mol == 1].mean(axis=0) + [0.01, 0, 0]
    r = np.linalg.norm(sxyz[smol == 1] - c1, axis=1)
    assert r == pytest.approx(es.site_radius(scene.lattice.R, scene.lattice.d), rel=1e-6)
