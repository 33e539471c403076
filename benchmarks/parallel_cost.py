"""ms per step of MPI ranks x OpenMP threads mixes on one paper lattice, uncharged and charged.

For each mix (default 1x1, 1x2, 2x1 on the 2-core machine) it builds the lattice of `--scene`
(default fig3_J4_r1: the 162-ring J4 cube, 100 points per ring), times a piece of its
equilibrate deck (contacts, gravity, floor, rigid rings) and then, from that restart, a piece
of the charge deck of the same lattice charged as `--charged-scene` with the `sites` model
(default fig3_J4_charged; `--nq` sites per ring, default auto's 14), with LAMMPS' own loop
timer. Each mix is repeated `--repeat` times, the mixes interleaved (the table prints the best
and, in brackets, the worst; other load on the machine only ever slows a run down). Nothing is
asserted.

    python benchmarks/parallel_cost.py [--mixes 1x1 1x2 2x1] [--steps 2000]
                                       [--charged-steps 300] [--repeat 2] [--nq 12]
"""

from __future__ import annotations

import argparse
import os
import tempfile
from dataclasses import replace
from pathlib import Path

from timing import time_stage  # benchmarks/timing.py

from pamflow.config import AUTO_SITES, load_config_file
from pamflow.lattice_files import build_lattice_files

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scene", default="fig3_J4_r1")
    p.add_argument("--charged-scene", default="fig3_J4_charged_r1")
    p.add_argument("--mixes", nargs="*", default=["1x1", "1x2", "2x1"],
                   help="RANKSxTHREADS")
    p.add_argument("--steps", type=int, default=2000, help="timed uncharged steps")
    p.add_argument("--charged-steps", type=int, default=300, help="timed charged steps")
    p.add_argument("--repeat", type=int, default=2)
    p.add_argument("--nq", type=int, help="sites per ring of the charged deck (default: auto)")
    args = p.parse_args()
    scenes = load_config_file(REPO / "config" / "paper.yaml")
    charged = scenes[args.charged_scene]
    assert charged.charge is not None, f"{args.charged_scene} is not charged"
    nq = args.nq or AUTO_SITES[charged.lattice.topology]
    scene = replace(charged, name="bench",
                    charge=replace(charged.charge, model="sites", n_sites=nq))
    assert scene.lattice == scenes[args.scene].lattice, "scenes differ in lattice"
    rows = []
    for k in range(args.repeat):  # mixes interleaved: a busy spell hits all of them alike
        for mix in args.mixes:
            ranks, threads = (int(v) for v in mix.split("x"))
            with tempfile.TemporaryDirectory() as tmp:
                res = Path(tmp)
                build_lattice_files(scene, res / scene.name / "lattice")
                eq = time_stage(scene, "equilibrate", res, args.steps, threads, ranks)
                ch = time_stage(scene, "charge", res, args.charged_steps, threads, ranks)
            rows.append((mix, eq, ch))
            print(f"{mix} run {k + 1}: uncharged {eq:7.3f} ms/step, charged (sites Nq={nq}) "
                  f"{ch:7.3f} ms/step (load average {os.getloadavg()[0]:.2f})", flush=True)
    print(f"\n{args.scene} lattice; uncharged = equilibrate deck ({args.steps} steps), charged "
          f"= charge deck, sites Nq={nq} ({args.charged_steps} steps)")
    print(f"{'ranks x threads':15s} {'uncharged ms/step':>20s} {'charged ms/step':>20s}")
    for mix in args.mixes:
        eqs = [r[1] for r in rows if r[0] == mix]
        chs = [r[2] for r in rows if r[0] == mix]
        print(f"{mix:15s} {min(eqs):10.3f} ({max(eqs):7.3f}) {min(chs):10.3f} ({max(chs):7.3f})")


if __name__ == "__main__":
    main()
