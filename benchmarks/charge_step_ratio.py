"""Charged `sites` step over uncharged step on one paper lattice, measured side by side.

The lattice is a paper scene of config/paper.yaml (default fig3_J4_charged: the 162-ring J4
cube, 100 points per ring, 1 nC per point equivalent, 20 cm cutoff, here on `--nq` sites per
ring) and its uncharged twin (the same scene without charge). After a short preparation
(`--prep` steps of each stage before the timed one), every round times, one after the other:

- `relax`: the uncharged equilibrate deck against the charged scene's charge deck (the first
  steps after the charges come on, the cube expanding: the most neighbour rebuilds);
- `compression`: the compression deck of each, from its own preparation state (dt 1 us, the
  paper's Eq. 1 contact; the protocol that takes 5.7e5 steps on the paper cube).

Rounds alternate the decks, so a load change on the shared machine hits both sides of a ratio
alike; the table gives the median ratio over rounds and its range, and LAMMPS' own timing
breakdown (ms/step of Pair, Neigh, Modify, ...; neighbour builds per 100 steps) of the
charged decks. Nothing is asserted.

    python benchmarks/charge_step_ratio.py [--scene fig3_J4_charged] [--nq 12] [--steps 300]
                                           [--repeat 3] [--threads 2] [--ranks 1]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from dataclasses import replace
from pathlib import Path

from timing import (  # benchmarks/timing.py
    SECTIONS,
    prepare_charged_twins,
    time_stage,
    time_stage_log,
)

from pamflow.config import AUTO_SITES, load_config_file

REPO = Path(__file__).resolve().parent.parent
PAIRS = {"relax": ("equilibrate", "charge"), "compression": ("compression", "compression")}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scene", default="fig3_J4_charged_r1")
    p.add_argument("--nq", type=int, help="sites per ring (default: the scene's own, or auto)")
    p.add_argument("--steps", type=int, default=300, help="timed steps of each deck")
    p.add_argument("--prep", type=int, default=200, help="steps of each preparation stage")
    p.add_argument("--repeat", type=int, default=3, help="rounds")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--pairs", nargs="*", default=list(PAIRS), choices=list(PAIRS))
    p.add_argument("--workdir", help="run (and keep the runs) here, not in a temporary folder")
    args = p.parse_args()
    base = load_config_file(REPO / "config" / "paper.yaml")[args.scene]
    assert base.charge is not None, f"{args.scene} is not charged"
    own = base.charge.n_sites if base.charge.model == "sites" else None
    nq = args.nq or own or AUTO_SITES[base.lattice.topology]
    charged = replace(base, name="charged",
                      charge=replace(base.charge, model="sites", n_sites=nq))
    uncharged = replace(base, name="uncharged", charge=None)
    ms: dict[str, list[tuple[float, float]]] = {k: [] for k in args.pairs}
    parts: dict[str, list[dict[str, float]]] = {k: [] for k in args.pairs}
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(args.workdir or tmp)
        prepare_charged_twins(uncharged, charged, res, args.prep, args.threads, args.ranks)
        for k in range(args.repeat):
            for name in args.pairs:
                stage_u, stage_c = PAIRS[name]
                u = time_stage(uncharged, stage_u, res, args.steps, args.threads, args.ranks)
                c, split = time_stage_log(charged, stage_c, res, args.steps, args.threads,
                                          args.ranks)
                ms[name].append((u, c))
                parts[name].append(split)
                print(f"round {k + 1} {name:11s} uncharged {u:8.3f} ms/step  charged "
                      f"{c:8.3f} ms/step  ratio {c / u:6.2f}", flush=True)
    print(f"\n{args.scene}, sites Nq={nq}: {args.ranks} rank(s) x {args.threads} thread(s), "
          f"{args.steps} steps per deck, {args.repeat} rounds")
    print(f"{'step':12s} {'uncharged':>10s} {'charged':>9s} {'ratio (median, range)':>24s}  "
          "charged breakdown, ms/step (median)")
    for name in args.pairs:
        r = sorted(c / u for u, c in ms[name])
        u_med = statistics.median(u for u, _ in ms[name])
        c_med = statistics.median(c for _, c in ms[name])
        split = {s: statistics.median(d.get(s, 0.0) for d in parts[name])
                 for s in (*SECTIONS, "builds_per_100")}
        cols = " ".join(f"{s} {split[s]:.2f}" for s in SECTIONS)
        print(f"{name:12s} {u_med:10.3f} {c_med:9.3f} {statistics.median(r):9.2f} "
              f"({r[0]:.2f}-{r[-1]:.2f})  {cols}; builds/100 steps "
              f"{split['builds_per_100']:.1f}")


if __name__ == "__main__":
    main()
