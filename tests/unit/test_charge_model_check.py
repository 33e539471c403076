"""The charge and actuation stages measure the `sites` model's error on their starting state
(pamflow.stages.charge_model_check)."""

from __future__ import annotations

import json
import logging

import numpy as np
import pytest

from pamflow import electrostatics as es
from pamflow.config import load_scenes
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.sites import write_sites_data
from pamflow.lattice_files import build_lattice_files
from pamflow.stages import charge_model_check as cmc
from tests.conftest import make_config


def tiny_sites(tmp_path, n_sites: int):
    cfg = make_config(**{"effects.charge": {"model": "sites", "amount": "10 nC", "per": "ring",
                                            "cutoff": "20 cm", "n_sites": n_sites,
                                            "ring_map": {"2": 0.5}},
                         "lattice.cells": [1, 1, 2]})
    scene = load_scenes(cfg)["tiny"]
    lat = tmp_path / "lattice"
    n = build_lattice_files(scene, lat)["rings"]
    sites = tmp_path / f"sites{n_sites}.data"
    write_sites_data(sites, scene, lat / "lattice.data", lat / "lattice.data", n)
    return scene, lat / "lattice.data", sites, n


def test_the_check_finds_no_error_when_the_sites_are_the_points(tmp_path):
    # an oracle for the bookkeeping (ring order, charges, centres): sites placed on every
    # surface point, with the points' charges, are the points model itself
    scene, state, sites, n = tiny_sites(tmp_path, 12)
    ids, mol, _, xyz = read_data_atoms(state)
    q_ring = read_data_atoms(sites)[2].reshape(n, -1).sum(axis=1)
    npts = scene.lattice.points
    same = tmp_path / "same.data"
    rows = [f"{n * npts + k + 1} {mol[k]} 2 {q_ring[mol[k] - 1] / npts:.17g} "
            + " ".join(f"{c:.17g}" for c in p) for k, p in enumerate(xyz)]
    same.write_text("sites on the points\n\n" + f"{len(rows)} atoms\n\nAtoms # full\n\n"
                    + "\n".join(rows) + "\n")
    err = cmc.sites_error(scene, state, same)
    assert err["n_sites"] == npts and err["rings_checked"] == n
    assert err["force_rms_rel"] < 1e-12 and not err["torque_rms_rel"] > 1e-12


def test_fewer_sites_are_further_off_and_over_budget_the_log_names_the_key(tmp_path, caplog):
    scene3, state, sites3, n = tiny_sites(tmp_path, 3)
    scene24, _, sites24, _ = tiny_sites(tmp_path, 24)
    with caplog.at_level(logging.INFO, logger="pamflow"):
        e3 = cmc.write_check(tmp_path, scene3, state, sites3, "charge")
        assert json.loads((tmp_path / cmc.CHECK_FILE).read_text()) == pytest.approx(e3)
        e24 = cmc.write_check(tmp_path, scene24, state, sites24, "charge")
    assert e3["torque_rms_rel"] > 10 * e24["torque_rms_rel"] > 0
    assert not e3["within_budget"] and e24["within_budget"]
    warned = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warned) == 1 and "effects.charge.n_sites" in warned[0].getMessage()
    assert "3 charge sites per ring" in warned[0].getMessage()


def test_the_rings_checked_spread_over_the_sample_as_far_as_the_budget_goes():
    assert cmc.check_rings(5, 24).tolist() == [0, 1, 2, 3, 4]
    r = cmc.check_rings(192, 24)
    assert len(r) == 24 and r[0] == 0 and r[-1] == 191 and np.all(np.diff(r) > 0)
    assert cmc.rings_affordable(162, 100) >= 162  # the Fig. 3 J4 cube: every ring
    assert cmc.rings_affordable(192, 952) == cmc.MIN_RINGS  # the paper T-shape: the floor


def test_forces_on_target_rings_are_those_rows_of_the_full_sum():
    rng = np.random.default_rng(3)
    centres = rng.uniform(-0.01, 0.01, (7, 3))
    pts = es.site_positions(centres, rng.normal(size=(7, 3)), 3e-3, 5)
    q = rng.uniform(1e-10, 1e-9, len(pts))
    f, t = es.ring_forces_torques(pts, 5, q, centres)
    fs, ts = es.ring_forces_torques(pts, 5, q, centres, targets=np.array([4, 0]), chunk=3)
    assert fs == pytest.approx(f[[4, 0]], rel=1e-12) and ts == pytest.approx(t[[4, 0]], rel=1e-12)
