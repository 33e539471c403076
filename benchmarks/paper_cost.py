"""Measure LAMMPS ms/step of the paper's scenes (config/paper.yaml) and project full-run cost.

For each scene: build its lattice, run a short piece of its equilibrate deck (contacts,
gravity, floor, rigid rings) and, for charged scenes, of its charge deck (+ Coulomb on every
point), time them with LAMMPS' own loop timer, and multiply by the protocol's step count
(2 legs x strain x height / (rate x dt); an actuation: duration / dt). Prints a table; nothing
is asserted.

    python benchmarks/paper_cost.py [--steps 200] [--threads 2] [--scenes fig3_J4_r1 ...]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from timing import time_stage  # benchmarks/timing.py

from pamflow.config import load_config_file
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lattice_files import build_lattice_files
from pamflow.scene import ActuationSpec

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--scenes", nargs="*")
    args = p.parse_args()
    scenes = load_config_file(REPO / "config" / "paper.yaml")
    print(f"{'scene':18s} {'rings':>5s} {'points':>7s} {'stage':>11s} {'ms/step':>9s} "
          f"{'protocol steps':>15s} {'projected h':>11s}")
    for name, scene in scenes.items():
        if args.scenes and name not in args.scenes:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            res = Path(tmp)
            rep = build_lattice_files(scene, res / name / "lattice")
            _, _, _, xyz = read_data_atoms(res / name / "lattice" / "lattice.data")
            height = float(xyz[:, 2].max() - xyz[:, 2].min())
            # the charged stage timed: charge (loading scenes) or actuation (its own charges)
            stages = ["equilibrate"] + [st for st in ("charge", "actuation") if st in scene.stages]
            for stage in stages:
                steps = args.steps if stage == "equilibrate" else max(5, args.steps // 20)
                ms = time_stage(scene, stage, res, steps, args.threads)
                total = 0
                for proto, spec in scene.protocols.items():
                    if isinstance(spec, ActuationSpec):
                        total += int(np.ceil(spec.duration / scene.timestep(proto)))
                    else:
                        total += int(np.ceil(2 * spec.strain * height
                                             / (spec.rate * scene.timestep(proto))))
                hours = total * ms / 3.6e6
                print(f"{name:18s} {rep['rings']:5d} {rep['points']:7d} {stage:>11s} "
                      f"{ms:9.3f} {total:15.3g} {hours:11.3g}", flush=True)


if __name__ == "__main__":
    main()
