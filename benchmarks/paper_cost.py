"""Measure LAMMPS ms/step of the paper's scenes (config/paper.yaml) and project full-run cost.

For each scene: build its lattice, run a short piece of its equilibrate deck (contacts,
gravity, floor, rigid rings) and, for charged scenes, of its charge deck (+ Coulomb on every
point), time them with LAMMPS' own loop timer, and multiply by the protocol's step count
(2 legs x strain x height / (rate x dt); an actuation: duration / dt). Prints a table; nothing
is asserted.

    python benchmarks/paper_cost.py [--steps 200] [--threads 2] [--scenes fig3_J4 ...]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from timing import ms_per_step, short_deck  # benchmarks/timing.py

from pamflow.config import load_config_file
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.run import run_deck
from pamflow.lattice_files import build_lattice_files
from pamflow.scene import ActuationSpec
from pamflow.stages.decks import DECK_BUILDERS
from pamflow.stages.runner import build_inputs, write_stage_files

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
                scene_s = scene.for_stage(stage)  # settle.contact_law in preparation stages
                out = res / name / stage
                out.mkdir(parents=True)
                inp = build_inputs(scene_s, stage, res)
                steps = args.steps if stage == "equilibrate" else max(5, args.steps // 20)
                deck = short_deck(DECK_BUILDERS[stage](scene_s, inp).render(), steps)
                (out / "deck.lmp").write_text(deck)
                write_stage_files(scene_s, stage, res, inp)
                run_deck(out, threads=args.threads, scene=name, stage=stage)
                ms = ms_per_step((out / "log.lammps").read_text())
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
