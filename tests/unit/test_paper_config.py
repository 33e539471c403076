"""config/paper.yaml builds the paper's samples: ring counts of Table 1 / Figs. 2-3."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from pamflow.config import load_scenes
from pamflow.geometry import lattice_from_spec

PAPER = Path(__file__).resolve().parents[2] / "config" / "paper.yaml"
# The paper's counts; T6 Fig. 3 reports 198 rings, the 3a x 3a x 3.5a trim of the net gives 195
# (the nearest trims give 124 or 195; the 3 rings' difference is stated in config/paper.yaml).
EXPECTED_RINGS = {"fig2_J4": 384, "fig2_T6": 543, "fig3_J4_r1": 162, "fig3_J4_charged_r1": 162,
                  "fig3_T6_r1": 195, "fig3_T6_charged_r1": 195, "T_shape": 192, "ladder": 540}


@pytest.fixture(scope="module")
def scenes():
    return load_scenes(yaml.safe_load(PAPER.read_text()))


@pytest.mark.parametrize("name", sorted(EXPECTED_RINGS))
def test_paper_scene_ring_count(scenes, name):
    assert len(lattice_from_spec(scenes[name].lattice).centres) == EXPECTED_RINGS[name]


@pytest.mark.parametrize("name", ["fig2_T6", "fig3_T6_r1"])
def test_paper_trims_are_not_on_a_lattice_plane(scenes, name):
    """A trim bound on a plane of ring centres makes the count hinge on rounding."""
    spec = scenes[name].lattice
    lo, hi = spec.trim
    for factor in (0.998, 1.002):
        moved = dataclasses.replace(spec, trim=(lo, tuple(h * factor for h in hi)))
        assert len(lattice_from_spec(moved).centres) == EXPECTED_RINGS[name], factor
