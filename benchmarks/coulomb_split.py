"""A near/far split of the charged rings' Coulomb sum: its error and how many pairs it keeps.

The Ewald idea without a periodic box: 1/r = erfc(a r)/r + erf(a r)/r. The first part is short
ranged and summed over the fine sites (the decks' `n_sites` per ring) within a cutoff rc where
erfc(a rc) is small; the second is smooth on the scale 1/a, so fewer coarse sites per ring
(the same circle, the same charge) carry it over all pairs. In LAMMPS this would be
`pair_style hybrid/scaled` (scale factors +1 and -1) over the fine and the coarse site types.
Before building that, this measures what it could buy, on a charged run's
settled sites (sites.data of its charge stage), in numpy (`pamflow.electrostatics`):

- the RMS relative error of the net Coulomb force and torque per ring against the fine sites'
  all-pairs sum (what the decks compute), for each cutoff and coarse-site count;
- the pair evaluations it needs over the all-pairs count: a lower bound on its cost relative
  to the decks' Coulomb (an erfc pair costs more than a plain Coulomb pair, and every pair
  style of a hybrid has its own neighbour list).

Two splits are compared. `erfc`: fine erfc(a r)/r within rc plus coarse erf(a r)/r over all
pairs (coarse pairs counted twice: `coul/cut` minus `coul/dsf`). `sharp`: fine `coul/cut` rc
plus coarse `coul/cut` over all pairs minus coarse `coul/cut` rc (plain Coulomb pairs only).

Deterministic numerics on one sample; nothing is asserted.

    python benchmarks/coulomb_split.py --sites results/fig3_J4_charged_r2/charge/sites.data \
        [--cutoff 0.005 0.01 0.015] [--coarse 3 4 6] [--erfc 1e-4]
"""

from __future__ import annotations

import argparse
import itertools
from pathlib import Path

import numpy as np
from scipy import special

from pamflow.electrostatics import (
    erfc_short,
    ring_forces_torques,
    ring_major,
    site_positions,
)
from pamflow.lammps.data_file import read_data_atoms


def rings_of_sites(sites: Path
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int, float]:
    """Fine site positions and charges ring by ring, and each ring's centre, normal and the
    radius of its sites' circle, from a charge stage's sites.data."""
    _, mol, q, xyz = read_data_atoms(sites)
    keep = q != 0  # the sites; the surface points carry no charge
    order, per = ring_major(mol[keep])
    q, xyz = q[keep][order], xyz[keep][order]
    ring = xyz.reshape(-1, per, 3)
    centres = ring.mean(axis=1)
    normals = np.array([np.linalg.svd(r - c)[2][-1] for r, c in zip(ring, centres, strict=True)])
    radius = float(np.linalg.norm(ring - centres[:, None], axis=2).mean())
    return xyz, q, centres, normals, per, radius


def rms_rel(x: np.ndarray, ref: np.ndarray) -> float:
    return float(np.sqrt(((x - ref) ** 2).sum(1).mean() / (ref**2).sum(1).mean()))


def pairs_within(xyz: np.ndarray, per: int, rc: float, chunk: int = 512) -> int:
    """Pairs of charges on distinct rings closer than rc."""
    ring = np.arange(len(xyz)) // per
    n = 0
    for s in range(0, len(xyz), chunk):
        a = slice(s, min(s + chunk, len(xyz)))
        d2 = ((xyz[a, None, :] - xyz[None, :, :]) ** 2).sum(-1)
        n += int(((d2 < rc * rc) & (ring[a, None] != ring[None, :])).sum())
    return n // 2


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", type=Path, required=True)
    ap.add_argument("--cutoff", type=float, nargs="+", default=[0.005, 0.01, 0.015])
    ap.add_argument("--coarse", type=int, nargs="+", default=[3, 4, 6])
    ap.add_argument("--erfc", type=float, default=1e-4,
                    help="erfc(a rc): the short part's size at the cutoff, sets a")
    args = ap.parse_args()
    xyz, q, centres, normals, per, radius = rings_of_sites(args.sites)
    n_rings = len(centres)
    qring = q.reshape(n_rings, per).sum(axis=1)
    f0, t0 = ring_forces_torques(xyz, per, q, centres)
    all_pairs = n_rings * (n_rings - 1) // 2 * per * per
    x = float(special.erfcinv(args.erfc))  # a rc
    print(f"{args.sites}: {n_rings} rings x {per} sites on a {radius * 1e3:.3f} mm circle, "
          f"{all_pairs:.3g} pairs of distinct rings; a = {x:.3g} / rc (erfc(a rc) = "
          f"{args.erfc:g})")
    print("| split | cutoff rc (mm) | coarse sites per ring | ring force error (RMS rel.) | "
          "ring torque error (RMS rel.) | fine pairs < rc | coarse pairs | evaluated / all "
          "pairs |")
    print("|---|---|---|---|---|---|---|---|")
    for rc, nc in itertools.product(args.cutoff, args.coarse):
        near = pairs_within(xyz, per, rc)
        coarse = site_positions(centres, normals, radius, nc)
        qc = np.repeat(qring / nc, nc)
        far = n_rings * (n_rings - 1) // 2 * nc * nc
        # sharp: fine coul/cut rc + coarse coul/cut (all) - coarse coul/cut rc
        fs, ts = ring_forces_torques(xyz, per, q, centres, cutoff=rc)
        fl, tl = ring_forces_torques(coarse, nc, qc, centres)
        fn, tn = ring_forces_torques(coarse, nc, qc, centres, cutoff=rc)
        both = near + far + pairs_within(coarse, nc, rc)
        print(f"| sharp | {rc * 1e3:g} | {nc} | {rms_rel(fs + fl - fn, f0):.2e} | "
              f"{rms_rel(ts + tl - tn, t0):.2e} | {near:.3g} | {far:.3g} | "
              f"{both / all_pairs:.2f} |", flush=True)
        # erfc: fine erfc(a r)/r within rc + coarse erf(a r)/r (all)
        short = erfc_short(x / rc)
        fs, ts = ring_forces_torques(xyz, per, q, centres, cutoff=rc, radial=short)
        fl, tl = ring_forces_torques(coarse, nc, qc, centres,
                                     radial=lambda r, s=short: r**-3.0 - s(r))
        print(f"| erfc | {rc * 1e3:g} | {nc} | {rms_rel(fs + fl, f0):.2e} | "
              f"{rms_rel(ts + tl, t0):.2e} | {near:.3g} | {far:.3g} | "
              f"{(near + 2 * far) / all_pairs:.2f} |", flush=True)

if __name__ == "__main__":
    main()
