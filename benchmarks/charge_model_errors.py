"""Error of the `sites` charge model against the paper's `points` model, per ring.

For each configuration (two rings at several distances and orientations, a linked pair, and
whole lattices: the 162-ring J4 cube of Fig. 3, a T6 cube and a block of the paper's fat
T-shape rings with 300 reference points, as built), prints the relative error of the Coulomb
energy and the RMS per-ring force and torque error of Nq sites per ring relative to the RMS
per-ring force (torque) of the all-pairs per-point reference (pamflow.electrostatics), for
sites on the
quadrupole-matched circle, the centreline and the charge-centroid circle. Direct sums, no
cutoff. Nothing is asserted.
A torque error is "nan" where the reference torque is symmetry noise (< 1e-3 F Rm).

    python benchmarks/charge_model_errors.py [--nq 6 12 24 48]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from pamflow import electrostatics as es
from pamflow.geometry.lattice import build_lattice

RINGS = {"J4": (2.68e-3, 0.80e-3, 100), "T6": (2.35e-3, 0.37e-3, 95),  # Fig. 3 geometry
         "T-shape": (6.2e-3, 3.7e-3, 300)}  # the paper's fat T-shape rings (d/R 0.6)


def configurations() -> list[tuple[str, str, np.ndarray, np.ndarray]]:
    R, d, _ = RINGS["J4"]
    Rm = R + d / 2
    out = []
    for dist in (2.5, 3.0, 6.0):  # centres 2 Rm apart in one plane would touch
        for name, n2 in (("parallel", [0, 0, 1.0]), ("perpendicular", [1.0, 0, 0])):
            out.append(("J4", f"pair {dist:g} Rm {name}",
                        np.array([[0, 0, 0], [dist * Rm, 0, 0]], float),
                        np.array([[0, 0, 1.0], n2])))
    lat = build_lattice("J4", R, d, cells=(1, 1, 1))
    i, j = lat.edges[0]
    out.append(("J4", "linked pair", lat.centres[[i, j]], lat.normals[[i, j]]))
    lat = build_lattice("J4", R, d, cells=(3, 3, 3))
    out.append(("J4", f"J4 cube, {len(lat.centres)} rings", lat.centres, lat.normals))
    R6, d6, _ = RINGS["T6"]
    lat = build_lattice("T6", R6, d6, cells=(3, 3, 3))
    out.append(("T6", f"T6 cube, {len(lat.centres)} rings", lat.centres, lat.normals))
    R, d, _ = RINGS["T-shape"]
    lat = build_lattice("J4", R, d, cells=(2, 2, 2))
    out.append(("T-shape", f"J4 T-shape rings, {len(lat.centres)}", lat.centres, lat.normals))
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--nq", nargs="*", type=int, default=[6, 12, 24, 48])
    args = p.parse_args()
    print(f"{'configuration':32s} {'Nq':>4s} {'radius':>10s} {'energy':>10s} "
          f"{'force RMS':>10s} {'torque RMS':>10s} {'s':>6s}")
    for topo, label, centres, normals in configurations():
        R, d, Np = RINGS[topo]
        for nq in args.nq:
            for radius in ("quadrupole", "centreline", "centroid"):
                t0 = time.perf_counter()
                e = es.model_errors(centres, normals, R, d, Np, 1e-7, nq, radius=radius)
                print(f"{label:32s} {nq:4d} {radius:>10s} {e['energy_rel']:10.2e} "
                      f"{e['force_rms_rel']:10.2e} "
                      f"{e['torque_rms_rel']:10.2e} {time.perf_counter() - t0:6.1f}",
                      flush=True)


if __name__ == "__main__":
    main()
