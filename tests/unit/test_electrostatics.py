"""The direct Coulomb reference for the charge models (per-ring force and torque)."""

from __future__ import annotations

import numpy as np
import pytest

from pamflow import electrostatics as es

R, D, NP = 2.68e-3, 0.80e-3, 100
RM = R + D / 2


def test_two_charges_obey_coulombs_law():
    pos = np.array([[0.0, 0.0, 0.0], [0.01, 0.0, 0.0]])
    f, t = es.ring_forces_torques(pos, 1, np.array([1e-9, 2e-9]), pos)
    expected = es.COULOMB_K * 2e-18 / 1e-4
    assert f[1] == pytest.approx([expected, 0, 0])
    assert f[0] == pytest.approx([-expected, 0, 0])
    assert np.allclose(t, 0)


def test_cutoff_and_same_ring_pairs_are_left_out():
    pos = np.array([[0.0, 0, 0], [0.001, 0, 0], [0.3, 0, 0]])
    f, _ = es.ring_forces_torques(pos, 1, np.ones(3) * 1e-9, pos, cutoff=0.2)
    assert np.allclose(f[2], 0) and f[1][0] > 0
    f2, _ = es.ring_forces_torques(pos[:2], 2, np.ones(2) * 1e-9, pos[:1])
    assert np.allclose(f2, 0)  # both charges on one ring: no net force on it


def test_internal_forces_cancel():
    rng = np.random.default_rng(1)
    centres = rng.uniform(-0.01, 0.01, (5, 3))
    normals = rng.normal(size=(5, 3))
    pts = es.point_positions(centres, normals, R, D, 40)
    f, _ = es.ring_forces_torques(pts, 40, np.full(len(pts), 1e-10), centres)
    assert np.abs(f.sum(axis=0)).max() < 1e-9 * np.abs(f).max()


@pytest.mark.parametrize("normal", [[0, 0, 1], [1, 0, 0], [1, 1, 1]])
def test_sites_match_points_far_apart(normal):
    centres = np.array([[0.0, 0, 0], [10 * RM, 0, 0]])
    normals = np.array([[0, 0, 1.0], normal], dtype=float)
    err = es.model_errors(centres, normals, R, D, NP, 1e-9, 12)
    assert err["force_rms_rel"] < 1e-3


def test_more_sites_are_closer_to_the_points_model():
    centres = np.array([[0.0, 0, 0], [2.5 * RM, 0.3 * RM, 0]])
    normals = np.array([[0, 0, 1.0], [0, 1.0, 0.2]])
    errs = [es.model_errors(centres, normals, R, D, NP, 1e-9, n)["force_rms_rel"]
            for n in (6, 12, 24)]
    assert errs[0] > errs[1] > errs[2]


def test_quadrupole_radius_matches_the_torus_surface_moments():
    """<2 z^2 - rho^2> of the area-weighted torus points equals -a^2 of the sites' circle."""
    from pamflow.geometry.torus import torus_points

    local = torus_points(R, D, 4000)
    moment = np.mean(2 * local[:, 2] ** 2 - (local[:, 0] ** 2 + local[:, 1] ** 2))
    assert -es.site_radius(R, D) ** 2 == pytest.approx(moment, rel=2e-4)
    assert es.site_radius(R, D, "centreline") == pytest.approx(RM)


def test_energy_of_two_charges_and_of_a_ring_pair_far_apart():
    pos = np.array([[0.0, 0, 0], [0.02, 0, 0]])
    e = es.coulomb_energy(pos, 1, np.array([1e-9, -2e-9]))
    assert e == pytest.approx(-es.COULOMB_K * 2e-18 / 0.02)
    assert es.coulomb_energy(pos, 1, np.array([1e-9, 1e-9]), cutoff=0.01) == 0.0
    assert es.coulomb_energy(pos, 2, np.array([1e-9, 1e-9])) == 0.0  # one ring: no pair
    # two rings 20 Rm apart: each acts as a point charge Q on the other
    R, d, Q = 2.68e-3, 0.8e-3, 1e-7
    centres, normals = np.array([[0, 0, 0], [0.0616, 0, 0]]), np.array([[0, 0, 1.0], [1.0, 0, 0]])
    pts = es.point_positions(centres, normals, R, d, 100)
    e = es.coulomb_energy(pts, 100, np.full(200, Q / 100))
    assert e == pytest.approx(es.COULOMB_K * Q * Q / 0.0616, rel=1e-3)


def test_the_erfc_short_kernel_is_the_force_of_erfc_r_over_r():
    alpha, r = 300.0, np.array([1e-3, 4e-3, 9e-3])
    h = 1e-9
    from scipy.special import erfc

    phi = lambda x: erfc(alpha * x) / x  # noqa: E731
    force = -(phi(r + h) - phi(r - h)) / (2 * h)  # central difference of the potential
    assert es.erfc_short(alpha)(r) * r == pytest.approx(force, rel=1e-6)


def test_a_short_long_split_sums_back_to_coulomb():
    rng = np.random.default_rng(2)
    centres = rng.uniform(-0.01, 0.01, (6, 3))
    pts = es.site_positions(centres, rng.normal(size=(6, 3)), RM, 8)
    q = np.full(len(pts), 1e-9)
    short = es.erfc_short(200.0)
    f, t = es.ring_forces_torques(pts, 8, q, centres)
    fs, ts = es.ring_forces_torques(pts, 8, q, centres, radial=short)
    fl, tl = es.ring_forces_torques(pts, 8, q, centres, radial=lambda r: r**-3.0 - short(r))
    assert fs + fl == pytest.approx(f, rel=1e-9) and ts + tl == pytest.approx(t, rel=1e-9)
    assert np.abs(fs).max() < np.abs(f).max()  # the kernel did change the sum


def test_ring_major_lists_charges_ring_by_ring_and_refuses_uneven_rings():
    order, per = es.ring_major(np.array([2, 1, 2, 1, 3, 3]))
    assert per == 2 and order.tolist() == [1, 3, 0, 2, 4, 5]
    with pytest.raises(ValueError, match="different numbers"):
        es.ring_major(np.array([1, 1, 2]))
