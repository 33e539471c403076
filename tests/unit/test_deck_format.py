"""DECK_FORMAT cannot be forgotten: the commands of a fixed set of decks are kept in a file.

Snakemake reruns a stage when its params (the stage view of its scene) or its script change,
not when the deck writers in the package change. A change to them that can change results
must bump `DECK_FORMAT` (pamflow/stages/decks.py, a param of every LAMMPS stage rule), so
that old results rerun. This test fails whenever the rendered commands of these decks
change, so each change is a decision: bump DECK_FORMAT if results can change (comments are
not compared), then rewrite the file:

    python -m tests.unit.test_deck_format
"""

from __future__ import annotations

import difflib
import sys
from pathlib import Path

from pamflow.config import load_scenes
from pamflow.stages.decks import DECK_BUILDERS, DECK_FORMAT, StageInputs
from pamflow.stages.runner import ring_extent
from tests.conftest import make_config

GOLDEN = Path(__file__).with_name("deck_commands.txt")
VARIANTS = {  # label: make_config changes of the tiny scene
    "wca": {},
    "eq1": {"effects.contact.law": "eq1"},
    "points": {"effects.charge": {"model": "points", "amount": "1 nC"}},
    "sites": {"effects.charge": {"model": "sites", "amount": "1 nC"}},
    "quasistatic": {"protocols.compression.quasistatic": {"increments": 4},
                    "protocols.shear": None},
    "residual_force": {"settle.ke_per_ring": None, "settle.residual_force": 0.01,
                       "protocols.shear": None},
}


def rendered() -> str:
    """DECK_FORMAT, then the commands of every stage deck of every variant."""
    out = [f"DECK_FORMAT {DECK_FORMAT}"]
    for label, changes in VARIANTS.items():
        scene = load_scenes(make_config(**changes))["tiny"]
        for stage in scene.stages:
            inp = StageInputs(source="SOURCE", n_rings=6, ring_extent=ring_extent(scene),
                              top_rings=(5, 6), bottom_rings=(1, 2),
                              points_per_ring=scene.lattice.points, site_type=2,
                              site_mass=1e-9,
                              sites_file="sites.data" if stage == "charge" else None)
            view = scene.stage_view(stage).for_stage(stage)
            out.append(f"## {label} {stage}")
            out.extend(" ".join(c.split()) for c in DECK_BUILDERS[stage](view, inp).commands())
    return "\n".join(out) + "\n"


def test_deck_commands_change_only_with_a_decision():
    now, kept = rendered(), GOLDEN.read_text()
    kept_format = kept.splitlines()[0]
    if kept_format != f"DECK_FORMAT {DECK_FORMAT}":
        raise AssertionError(f"DECK_FORMAT is {DECK_FORMAT}, {GOLDEN.name} was written at "
                             f"'{kept_format}': rewrite it (python -m tests.unit.test_deck_format)")
    if now != kept:
        diff = "\n".join(list(difflib.unified_diff(kept.splitlines(), now.splitlines(),
                                                   "kept", "now", lineterm="", n=1))[:60])
        raise AssertionError(
            "the deck commands changed. If results can change, bump DECK_FORMAT in "
            "pamflow/stages/decks.py (old results then rerun); either way rewrite "
            f"{GOLDEN.name} with `python -m tests.unit.test_deck_format`.\n{diff}")


if __name__ == "__main__":
    GOLDEN.write_text(rendered())
    print(f"wrote {GOLDEN} (DECK_FORMAT {DECK_FORMAT})", file=sys.stderr)
