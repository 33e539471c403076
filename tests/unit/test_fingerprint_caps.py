"""A stage's fingerprint leaves out its relax caps, so a run that failed at a cap continues
from its checkpoints when the cap is raised, while any change of what it computes still
starts it afresh."""

from __future__ import annotations

from pamflow.config import load_scenes
from pamflow.stages.decks import DECK_BUILDERS
from pamflow.stages.runner import uncapped
from tests.conftest import make_config
from tests.unit.test_decks import inputs

QS = {"increments": 2, "ke_per_ring": "1e-9 J", "check_every": 100}
CAPPED = ("equilibrate", "charge", "compression")  # the stages with a relax loop
CHARGE = {"amount": "1 nC", "cutoff": "20 cm"}


def _scene(cap: int, **changes):
    config = make_config(**{"protocols.compression.quasistatic": {**QS, "max_steps": cap},
                            "settle.max_steps": cap, "charging.max_steps": cap,
                            "effects.charge": CHARGE, **changes})
    return load_scenes(config)["tiny"]


def _deck(scene, stage: str) -> str:
    return DECK_BUILDERS[stage](scene, inputs(scene)).render()


def test_the_caps_are_in_the_decks_but_not_in_what_is_fingerprinted():
    low, high = _scene(5000), _scene(80000)
    assert set(low.stages) >= set(CAPPED)
    for stage in CAPPED:
        assert _deck(low, stage) != _deck(high, stage), stage  # the decks do stop elsewhere
        assert _deck(uncapped(low), stage) == _deck(uncapped(high), stage), stage


def test_what_a_stage_computes_still_changes_its_fingerprint():
    base = _scene(5000)
    tighter = _scene(5000, **{"settle.ke_per_ring": "1e-12 J",
                              "protocols.compression.quasistatic.ke_per_ring": "1e-12 J"})
    for stage in ("equilibrate", "compression"):
        assert _deck(uncapped(base), stage) != _deck(uncapped(tighter), stage), stage
