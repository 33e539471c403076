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
With --settled, the ring poses of finished settles (results/<run>/equilibrate/final.data) are
added: the state a charge stage starts from, e.g. the collapsed T6 sample, whose rings sit
closer and less regularly than the built lattice.

    python benchmarks/charge_model_errors.py [--nq 6 12 24 48]
    python benchmarks/charge_model_errors.py --nq 12 14 16 18 --only T6 \
        --config config/paper.yaml --settled fig3_T6_r2
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from pamflow import electrostatics as es
from pamflow.config import load_config_file
from pamflow.geometry.lattice import build_lattice
from pamflow.lammps.data_file import state_ring_poses
from pamflow.layout import stage_dir
from pamflow.scene import shared_settles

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


def settled(config: str, results: str, runs: list[str]
            ) -> list[tuple[tuple[float, float, int], str, np.ndarray, np.ndarray]]:
    """(R, d, points), label, centres and normals of each run's settled state."""
    scenes = load_config_file(Path(config))
    settles = shared_settles(scenes)  # a run that shares a settle reads its donor's
    out = []
    for run in runs:
        lat = scenes[run].lattice
        state = stage_dir(results, settles[run], "equilibrate") / "final.data"
        centres, normals = state_ring_poses(state, stage_dir(results, run, "lattice"), lat.points)
        out.append(((lat.R, lat.d, lat.points), f"{run} settled, {len(centres)} rings",
                    centres, normals))
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--nq", nargs="*", type=int, default=[6, 12, 24, 48])
    p.add_argument("--only", help="only the built configurations of this ring (J4, T6, "
                                  "T-shape); the settled states are always run")
    p.add_argument("--radius", nargs="*", default=["quadrupole", "centreline", "centroid"])
    p.add_argument("--config", default="config/paper.yaml")
    p.add_argument("--results", default="results")
    p.add_argument("--settled", nargs="*", default=[], help="runs whose settled state to add")
    args = p.parse_args()
    print(f"{'configuration':32s} {'Nq':>4s} {'radius':>10s} {'energy':>10s} "
          f"{'force RMS':>10s} {'torque RMS':>10s} {'s':>6s}")
    cases = [(RINGS[topo], label, c, n) for topo, label, c, n in configurations()
             if args.only in (None, topo)]
    for (R, d, Np), label, centres, normals in cases + settled(args.config, args.results,
                                                               args.settled):
        for nq in args.nq:
            for radius in args.radius:
                t0 = time.perf_counter()
                e = es.model_errors(centres, normals, R, d, Np, 1e-7, nq, radius=radius)
                print(f"{label:32s} {nq:4d} {radius:>10s} {e['energy_rel']:10.2e} "
                      f"{e['force_rms_rel']:10.2e} "
                      f"{e['torque_rms_rel']:10.2e} {time.perf_counter() - t0:6.1f}",
                      flush=True)


if __name__ == "__main__":
    main()
