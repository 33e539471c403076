"""Shared by the benchmark scripts: cut a stage deck down to one timed run, read LAMMPS' timer."""

from __future__ import annotations

from pathlib import Path

from pamflow.lammps.deck import Block, Deck
from pamflow.lammps.run import loop_times, run_deck
from pamflow.scene import Scene
from pamflow.stages.runner import prepare_stage


def _runs(block: Block) -> bool:
    """Whether a deck block advances time: it holds a LAMMPS `run`, bare or inside an `if`."""
    return any(ln.split()[0] == "run" or ' "run ' in ln for ln in block.lines if ln.strip())


def short_deck(deck: Deck, steps: int) -> str:
    """The stage deck with its settle loop / protocol runs replaced by one timed run: the
    blocks from the first that runs to the last that runs give way to `run steps`; the set-up
    before and the final-state block after stay."""
    runs = [i for i, b in enumerate(deck.blocks) if _runs(b)]
    if not runs:
        raise ValueError("the deck has no run to time")
    timed = Deck().add(f"Timed run of {steps} steps (benchmarks/timing.py)", f"run {steps}")
    blocks = deck.blocks[: runs[0]] + timed.blocks + deck.blocks[runs[-1] + 1 :]
    return Deck(list(deck.header), blocks).render()


def ms_per_step(log: str) -> float:
    """Milliseconds per step of the last run in a LAMMPS log ("Loop time of ...")."""
    t, n = loop_times(log)[-1]
    return 1e3 * t / n


def time_stage(scene: Scene, stage: str, res: Path, steps: int, threads: int = 1,
               ranks: int = 1) -> float:
    """ms/step of `steps` steps of the scene's real `stage` deck, run in res/<scene>/<stage>
    from the files earlier stages left there (the lattice must exist)."""
    deck, files = prepare_stage(scene, stage, res)
    out = files.out
    (out / "deck.lmp").write_text(short_deck(deck, steps))
    run_deck(out, threads=threads, ranks=ranks, scene=scene.name, stage=stage)
    return ms_per_step((out / "log.lammps").read_text())


SECTIONS = ("Pair", "Neigh", "Comm", "Modify", "Other")


def breakdown(log: str) -> dict[str, float]:
    """LAMMPS' timing breakdown of the last run in a log: ms/step of each section (average
    over ranks), and the neighbour list builds per 100 steps."""
    t, n = loop_times(log)[-1]
    last = log[log.rfind("Loop time of"):]
    out: dict[str, float] = {}
    for line in last.splitlines():
        head = line.split("|")
        if len(head) > 2 and head[0].strip() in SECTIONS:
            out[head[0].strip()] = 1e3 * float(head[2]) / n
        if line.startswith("Neighbor list builds ="):
            out["builds_per_100"] = 100.0 * int(line.split("=")[1]) / n
    return out


def time_stage_log(scene: Scene, stage: str, res: Path, steps: int, threads: int = 1,
                   ranks: int = 1) -> tuple[float, dict[str, float]]:
    """time_stage, and the run's LAMMPS timing breakdown (`breakdown`)."""
    ms = time_stage(scene, stage, res, steps, threads, ranks)
    return ms, breakdown((res / scene.name / stage / "log.lammps").read_text())


def prepare_charged_twins(uncharged: Scene, charged: Scene, res: Path, steps: int,
                          threads: int = 1, ranks: int = 1) -> None:
    """Lattices and short preparation states (`steps` of each settle, and of the charged
    scene's charge relax) that timed compression decks of both twins start from."""
    from pamflow.lattice_files import build_lattice_files

    for scene in (uncharged, charged):
        build_lattice_files(scene, res / scene.name / "lattice")
        time_stage(scene, "equilibrate", res, steps, threads, ranks)
    time_stage(charged, "charge", res, steps, threads, ranks)
