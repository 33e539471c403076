"""Shared by the benchmark scripts: cut a stage deck down to one timed run, read LAMMPS' timer."""

from __future__ import annotations

from pathlib import Path

from pamflow.lammps.run import loop_times, run_deck
from pamflow.scene import Scene
from pamflow.stages.decks import DECK_BUILDERS
from pamflow.stages.runner import build_inputs, write_stage_files


def short_deck(text: str, steps: int) -> str:
    """The stage deck with its settle loop / protocol runs replaced by one timed run."""
    lines, out, skipping = text.splitlines(), [], False
    for ln in lines:
        if ln.startswith(("variable        calm equal 0", "# Protocol geometry", "# Free motion")):
            skipping = True
            out.append(f"run {steps}")
        if ln.startswith("# Final state"):
            skipping = False
        if not skipping:
            out.append(ln)
    return "\n".join(out) + "\n"


def ms_per_step(log: str) -> float:
    """Milliseconds per step of the last run in a LAMMPS log ("Loop time of ...")."""
    t, n = loop_times(log)[-1]
    return 1e3 * t / n


def time_stage(scene: Scene, stage: str, res: Path, steps: int, threads: int = 1,
               ranks: int = 1) -> float:
    """ms/step of `steps` steps of the scene's real `stage` deck, run in res/<scene>/<stage>
    from the files earlier stages left there (the lattice must exist)."""
    scene_s = scene.for_stage(stage)  # settle.contact_law in preparation stages
    out = res / scene.name / stage
    out.mkdir(parents=True, exist_ok=True)
    inp = build_inputs(scene_s, stage, res)
    write_stage_files(scene_s, stage, res, inp)
    (out / "deck.lmp").write_text(short_deck(DECK_BUILDERS[stage](scene_s, inp).render(), steps))
    run_deck(out, threads=threads, ranks=ranks, scene=scene.name, stage=stage)
    return ms_per_step((out / "log.lammps").read_text())
