"""ms per step of a stage deck with its series averaged over every step vs sampled once.

The series fix (pamflow.lammps.effects.series_block) writes the mean over every step of each
output interval (`fix ave/time 1 N N`). Evaluating the series every step costs: the variables
(bounds, rigid-body KE, wall force) every step, and for the settling stages `compute pe`,
which makes LAMMPS tally energies (pair, walls) on every step. This runs the same short deck
(the stage's own deck, its loop cut to one timed run) three ways, side by side in one process
tree, and prints ms/step and the ratios to the instantaneous series; nothing is asserted:

  instant    `ave/time N 1 N`: one sample per interval (pamflow before issue 15)
  averaged   `ave/time 1 N N`: every value averaged (pamflow now)
  pe-instant the same, but v_pe sampled once per interval in a second fix (stages with v_pe)

    python benchmarks/series_average_cost.py [--scene j4_cube] [--config config/config.yaml]
                                             [--law eq1] [--steps 3000] [--repeat 2]
                                             [--stages equilibrate compression] [--threads 1]
"""

from __future__ import annotations

import argparse
import re
import resource
import tempfile
from dataclasses import replace
from pathlib import Path

from timing import ms_per_step, short_deck  # benchmarks/timing.py

from pamflow.config import load_config_file
from pamflow.lammps.run import run_deck
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.runner import prepare_stage

REPO = Path(__file__).resolve().parent.parent
FIX = re.compile(r"^fix\s+series all ave/time 1 (\d+) (\d+) (.*) file (\S+)$", re.M)


def variant(text: str, how: str) -> str:
    m = FIX.search(text)
    assert m, "no averaged series fix in the deck"
    n, values, name = m.group(1), m.group(3), m.group(4)
    if how == "instant":
        line = f"fix             series all ave/time {n} 1 {n} {values} file {name}"
    elif how == "pe-instant":
        rest = " ".join(v for v in values.split() if v != "v_pe")
        line = (f"fix             series all ave/time 1 {n} {n} {rest} file {name}\n"
                f"fix             seriespe all ave/time {n} 1 {n} v_pe file pe.txt")
    else:
        return text
    return text[:m.start()] + line + text[m.end():]


def time_variant(scene, stage: str, res: Path, steps: int, how: str, threads: int) -> float:
    deck, files = prepare_stage(scene, stage, res)
    out = files.out
    text = short_deck(deck.render(), steps)
    (out / "deck.lmp").write_text(variant(text, how))
    cpu0 = _child_cpu()
    run_deck(out, threads=threads, scene=scene.name, stage=stage)
    cpu = 1e3 * (_child_cpu() - cpu0) / steps
    log = (out / "log.lammps").read_text()
    return ms_per_step(log), sections(log, steps) | {"cpu": cpu}


def _child_cpu() -> float:
    """CPU seconds (user + system) of finished child processes: unlike the loop's wall time,
    hardly moved by other jobs sharing the cores (includes LAMMPS' start-up)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def sections(log: str, steps: int) -> dict[str, float]:
    """ms/step of Pair and Modify (fixes: rigid, walls, ave/time) in the last run's timing
    breakdown: less sensitive to other jobs on the machine than the loop time."""
    last = log[log.rindex("MPI task timing breakdown"):]
    return {k: 1e3 * float(re.search(rf"^{k}\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)",
                                      last, re.M).group(1)) / steps
            for k in ("Pair", "Modify")}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--config", default=str(REPO / "config" / "config.yaml"))
    p.add_argument("--scene", default="j4_cube")
    p.add_argument("--law", default="eq1", help="contact law of rings and walls (all stages)")
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--repeat", type=int, default=2, help="rounds of all variants, interleaved")
    p.add_argument("--stages", nargs="*", default=["equilibrate", "compression"])
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--workdir", help="keep the runs here (default: a temporary folder)")
    args = p.parse_args()
    scene = load_config_file(Path(args.config))[args.scene]
    scene = replace(scene, contact=replace(scene.contact, law=args.law),
                    settle=replace(scene.settle, contact_law=None))
    print(f"scene {args.scene}, law {args.law}, {args.steps} steps per run, "
          f"{args.threads} thread(s)")
    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        res = Path(tmp)
        build_lattice_files(scene, res / scene.name / "lattice")
        for stage in args.stages:
            hows = ["instant", "averaged"] + (["pe-instant"] if stage in ("equilibrate",
                                                                          "charge") else [])
            runs: dict[str, list] = {h: [] for h in hows}
            for _ in range(args.repeat):
                for how in hows:  # the equilibrate run also leaves the compression's restart
                    runs[how].append(time_variant(scene, stage, res, args.steps, how,
                                                  args.threads))
            best = {h: min(r, key=lambda x: x[0]) for h, r in runs.items()}
            base = best["instant"]
            cpu0 = min(x[1]["cpu"] for x in runs["instant"])
            for how in hows:
                t, sec = best[how]
                print(f"{stage:12s} {how:10s} {t:8.4f} ms/step (runs: "
                      + ", ".join(f"{x[0]:.4f}" for x in runs[how])
                      + f")  ratio to instant {t / base[0]:.3f};  best run's Pair "
                      f"{sec['Pair']:.4f} ({sec['Pair'] / base[1]['Pair']:.3f}x), Modify "
                      f"{sec['Modify']:.4f} ({sec['Modify'] / base[1]['Modify']:.3f}x) ms/step;"
                      f"  CPU (min over runs) {min(x[1]['cpu'] for x in runs[how]):.4f} ms/step "
                      f"({min(x[1]['cpu'] for x in runs[how]) / cpu0:.3f}x)",
                      flush=True)


if __name__ == "__main__":
    main()
