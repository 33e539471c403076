"""Coulomb force and torque per ring for two charge models, computed directly (all pairs).

- ``points``: the paper's model, every surface point of a ring carries Q_ring / Np;
- ``sites``: Nq charges Q_ring / Nq evenly spaced on a circle in the ring plane, of radius
  ``quadrupole`` = sqrt(Rm^2 + r^2 / 2) (default), the circle whose traceless quadrupole
  <2 z^2 - rho^2> equals that of charge spread uniformly by area on the torus surface
  (<rho^2> = Rm^2 + 3 r^2 / 2, <z^2> = r^2 / 2); or the ``centreline`` (Rm), or the
  ``centroid`` circle Rm + r^2 / (2 Rm) (the points' mean distance from the axis).

This is the reference the LAMMPS implementation of a faster model is verified against
(issue 5): per-ring net force and torque (about the ring centre) from all pairs of charges on
distinct rings within a cutoff, in plain float64 numpy, chunked to bound memory. Not used in
any dynamics: every trajectory comes from LAMMPS.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from scipy import special

from pamflow.geometry.torus import place_rings, torus_points

COULOMB_K = 8.9875517923e9  # N m^2 / C^2, 1/(4 pi eps0)
# LAMMPS `units si` rounds it (qqr2e = 8.9876e9): its Coulomb forces are 5.4e-6 larger
LAMMPS_SI_COULOMB_K = 8.9876e9


def site_positions(centres: np.ndarray, normals: np.ndarray, radius: float, n_sites: int,
                   phase: float = 0.0) -> np.ndarray:
    """(N * Nq, 3) positions of Nq sites per ring on a circle of `radius` in the ring plane."""
    t = phase + 2.0 * np.pi * np.arange(n_sites) / n_sites
    local = np.column_stack((np.cos(t), np.sin(t), np.zeros_like(t))) * radius
    return place_rings(local, centres, normals)


def point_positions(centres: np.ndarray, normals: np.ndarray, R: float, d: float,
                    n_points: int) -> np.ndarray:
    """(N * Np, 3) surface points of every ring, as the lattice builder places them."""
    return place_rings(torus_points(R, d, n_points), centres, normals)


def site_radius(R: float, d: float, radius: str = "quadrupole") -> float:
    """Radius of the sites' circle for a ring of inner radius R and tube thickness d."""
    Rm, r = R + d / 2.0, d / 2.0
    if radius == "quadrupole":
        return float(np.sqrt(Rm * Rm + r * r / 2.0))
    if radius == "centroid":
        return charge_centroid_radius(R, d)
    if radius == "centreline":
        return Rm
    raise ValueError(f"unknown site radius {radius!r}")


def charge_centroid_radius(R: float, d: float) -> float:
    """Mean distance from the ring axis of charge spread uniformly by area on the torus."""
    Rm, r = R + d / 2.0, d / 2.0
    return Rm + r * r / (2.0 * Rm)


def ring_major(mol: np.ndarray) -> tuple[np.ndarray, int]:
    """The order that lists charges ring by ring (molecule ids ascending, stable within a
    ring), the layout `ring_forces_torques` reads, and the charges per ring; ValueError if
    the rings hold different numbers."""
    mol = np.asarray(mol)
    counts = np.unique(mol, return_counts=True)[1]
    if len(set(counts.tolist())) != 1:
        raise ValueError(f"rings hold different numbers of charges: {sorted(set(counts))}")
    return np.argsort(mol, kind="stable"), int(counts[0])


PAIRS_PER_CHUNK = 4_000_000  # pair vectors held at once (~100 MB of float64)


def ring_forces_torques(positions: np.ndarray, per_ring: int, charges: np.ndarray,
                        centres: np.ndarray, cutoff: float = np.inf, chunk: int = 256,
                        radial: Callable[[np.ndarray], np.ndarray] | None = None,
                        targets: np.ndarray | None = None,
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Net Coulomb force (N, 3) and torque about each centre (N, 3) on every ring.

    `positions` (N * per_ring, 3), ring i owning rows i*per_ring .. (i+1)*per_ring - 1;
    `charges` per charge (N * per_ring,). Pairs on the same ring are excluded (rigid), and
    pairs farther apart than `cutoff` (coul/cut) are left out. `radial(r)` is the pair force
    over k q_i q_j r (1/r^3 for Coulomb, the default): another kernel, such as one part of
    a short/long split (`erfc_short`), sums the same pairs. With `targets` (ring indices)
    only those rings' force and torque, from every charge, in that order."""
    pos = np.asarray(positions, float)
    q = np.asarray(charges, float)
    ring = np.arange(len(pos)) // per_ring
    rings = np.arange(len(pos) // per_ring) if targets is None else np.asarray(targets, int)
    rows = (rings[:, None] * per_ring + np.arange(per_ring)).ravel()
    chunk = max(1, min(chunk, PAIRS_PER_CHUNK // max(1, len(pos))))
    force = np.zeros((len(rows), 3))
    for start in range(0, len(rows), chunk):
        a = slice(start, min(start + chunk, len(rows)))
        r_a = rows[a]
        d = pos[r_a, None, :] - pos[None, :, :]  # (A, M, 3), from every charge to a's
        r2 = np.einsum("amk,amk->am", d, d)
        keep = (ring[r_a, None] != ring[None, :]) & (r2 <= cutoff * cutoff)
        r2 = np.where(keep, r2, np.inf)
        kern = 1.0 / (r2 * np.sqrt(r2)) if radial is None else radial(np.sqrt(r2))
        w = COULOMB_K * q[r_a, None] * q[None, :] * np.where(keep, kern, 0.0)
        force[a] = np.einsum("am,amk->ak", w, d)
    per_force = force.reshape(len(rings), per_ring, 3)
    arm = pos[rows].reshape(len(rings), per_ring, 3) - np.asarray(centres, float)[rings, None, :]
    return per_force.sum(axis=1), np.cross(arm, per_force).sum(axis=1)


def erfc_short(alpha: float) -> Callable[[np.ndarray], np.ndarray]:
    """The short-range part of 1/r split at 1/alpha, as a `radial` kernel: the force of the
    potential erfc(alpha r)/r over r (the Ewald split; 1/r^3 minus it is the smooth long-range
    part erf(alpha r)/r)."""
    def radial(r: np.ndarray) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            f = (special.erfc(alpha * r) / r
                 + 2.0 * alpha / np.sqrt(np.pi) * np.exp(-(alpha * r) ** 2)) / (r * r)
        return np.where(np.isfinite(r), f, 0.0)
    return radial


def coulomb_energy(positions: np.ndarray, per_ring: int, charges: np.ndarray,
                   cutoff: float = np.inf, chunk: int = 256) -> float:
    """Coulomb energy (J) of all pairs of charges on distinct rings within `cutoff`
    (unshifted, as LAMMPS coul/cut)."""
    pos = np.asarray(positions, float)
    q = np.asarray(charges, float)
    ring = np.arange(len(pos)) // per_ring
    total = 0.0
    for start in range(0, len(pos), chunk):
        a = slice(start, min(start + chunk, len(pos)))
        d = pos[a, None, :] - pos[None, :, :]
        r = np.sqrt(np.einsum("amk,amk->am", d, d))
        keep = (ring[a, None] != ring[None, :]) & (r <= cutoff)
        total += float(np.sum(np.where(keep, q[a, None] * q[None, :] / np.where(keep, r, 1.0),
                                       0.0)))
    return 0.5 * COULOMB_K * total


def model_errors(centres: np.ndarray, normals: np.ndarray, R: float, d: float, n_points: int,
                 ring_charge: float, n_sites: int, radius: str = "quadrupole",
                 cutoff: float = np.inf) -> dict[str, float]:
    """RMS per-ring force and torque error of `sites` against `points`, relative to the RMS
    per-ring force (torque) of `points`; and the largest per-ring relative force error;
    rings posed by `centres` and `normals` (the builder's points)."""
    n = len(centres)
    pts = point_positions(centres, normals, R, d, n_points)
    q_pts = np.full(len(pts), ring_charge / n_points)
    sites = site_positions(centres, normals, site_radius(R, d, radius), n_sites)
    q_sites = np.full(n * n_sites, ring_charge / n_sites)
    errors = sites_vs_points(pts, n_points, sites, n_sites, q_sites, R + d / 2.0, cutoff)
    e_ref = coulomb_energy(pts, n_points, q_pts, cutoff)
    e = coulomb_energy(sites, n_sites, q_sites, cutoff)
    return {"energy_rel": abs(e - e_ref) / abs(e_ref)} | errors


def sites_vs_points(points: np.ndarray, n_points: int, sites: np.ndarray, n_sites: int,
                    site_charges: np.ndarray, ring_radius: float, cutoff: float = np.inf,
                    targets: np.ndarray | None = None) -> dict[str, float]:
    """Per-ring force and torque errors of charge `sites` (ring by ring, `site_charges`)
    against the same rings' charge spread evenly over their surface `points`: RMS relative
    to the points' RMS force (torque), and the largest force error over the largest force.
    Torques about each ring's point centroid; with `targets` (ring indices) on those rings
    only, from every charge."""
    n = len(points) // n_points
    centres = np.asarray(points, float).reshape(n, n_points, 3).mean(axis=1)
    q_ring = np.asarray(site_charges, float).reshape(n, n_sites).sum(axis=1)
    f_ref, t_ref = ring_forces_torques(points, n_points, np.repeat(q_ring / n_points, n_points),
                                       centres, cutoff, targets=targets)
    f, t = ring_forces_torques(sites, n_sites, site_charges, centres, cutoff, targets=targets)

    def rms(x: np.ndarray) -> float:
        return float(np.sqrt(np.mean(np.einsum("ij,ij->i", x, x))))

    fnorm = np.linalg.norm(f_ref, axis=1)
    # a torque below 1e-3 force x ring radius is the points' discreteness around a symmetric
    # configuration whose smooth-charge torque is zero: no relative error to quote
    torque_scale = rms(f_ref) * ring_radius
    return {"force_rms_rel": rms(f - f_ref) / rms(f_ref),
            "torque_rms_rel": (rms(t - t_ref) / rms(t_ref) if rms(t_ref) > 1e-3 * torque_scale
                               else float("nan")),
            "force_max_rel": float(np.max(np.linalg.norm(f - f_ref, axis=1) / fnorm.max())),
            "ref_force_rms_N": rms(f_ref), "ref_torque_rms_Nm": rms(t_ref)}
