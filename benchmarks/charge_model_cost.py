"""ms per step of each charge model on the same charged lattice, measured in one run.

The lattice is a paper scene of config/paper.yaml (default fig3_J4_charged: the 162-ring J4
cube, 100 points per ring, 1 nC per point, 20 cm cutoff). For each model (`points`, and
`sites` at each Nq asked for) it builds the lattice, runs a short piece of the equilibrate
deck (uncharged) and then times a piece of the real charge-stage deck with LAMMPS' own loop
timer; the uncharged cost of the same lattice is printed for reference, and every model's
speed-up against `points`. Nothing is asserted. For the charged/uncharged ratio of one
model measured in alternating rounds, with LAMMPS' timing breakdown, see
benchmarks/charge_step_ratio.py.

    python benchmarks/charge_model_cost.py [--scene fig3_J4_charged] [--nq 12 18]
                                           [--steps 200] [--threads 2]
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import replace
from pathlib import Path

from timing import time_stage  # benchmarks/timing.py

from pamflow.config import AUTO_SITES, load_config_file
from pamflow.lattice_files import build_lattice_files

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scene", default="fig3_J4_charged_r1")
    p.add_argument("--nq", nargs="*", type=int, help="sites per ring (default: auto)")
    p.add_argument("--steps", type=int, default=200, help="timed steps of the sites models")
    p.add_argument("--points-steps", type=int, default=10, help="timed steps of `points`")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--models", nargs="*", default=["points", "sites"])
    p.add_argument("--workdir", help="keep the runs here (default: a temporary folder)")
    args = p.parse_args()
    base = load_config_file(REPO / "config" / "paper.yaml")[args.scene]
    assert base.charge is not None, f"{args.scene} is not charged"
    nqs = args.nq or [AUTO_SITES[base.lattice.topology]]
    models = []
    if "points" in args.models:
        models.append(("points", replace(base.charge, model="points", n_sites=0),
                       args.points_steps))
    if "sites" in args.models:
        models += [(f"sites Nq={n}", replace(base.charge, model="sites", n_sites=n), args.steps)
                   for n in nqs]
    rows = []
    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        for k, (label, charge, steps) in enumerate(models):
            scene = replace(base, name=f"m{k}", charge=charge)
            res = Path(tmp)
            build_lattice_files(scene, res / scene.name / "lattice")
            eq = time_stage(scene, "equilibrate", res, 200, args.threads)
            ms = time_stage(scene, "charge", res, steps, args.threads)
            rows.append((label, eq, ms))
            print(f"{label:14s} uncharged {eq:8.3f} ms/step  charged {ms:9.3f} ms/step",
                  flush=True)
    ref = rows[0][2]
    print(f"\n{args.scene}: {args.threads} threads")
    print(f"{'model':14s} {'ms/step':>9s} {'speed-up vs points':>19s}")
    for label, _, ms in rows:
        print(f"{label:14s} {ms:9.3f} {ref / ms:19.1f}")


if __name__ == "__main__":
    main()
