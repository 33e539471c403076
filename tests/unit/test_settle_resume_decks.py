"""A settle or charge deck resumed from a checkpoint continues the settle loop there."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from pamflow.config import load_scenes
from pamflow.stages import resume
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from pamflow.stages.resume import ResumeFrom
from tests.conftest import make_config

CHARGED = {"effects.charge": {"model": "sites", "amount": "1 nC"}}
INPUTS = StageInputs(source="SOURCE", n_rings=6, ring_extent=7e-3, points_per_ring=40,
                     site_type=2, site_mass=1e-9)
AT = ResumeFrom("checkpoint.b.restart", {})


def _deck(stage: str, resumed: bool) -> list[str]:
    scene = load_scenes(make_config(**CHARGED))["tiny"]
    inp = replace(INPUTS, sites_file="sites.data" if stage == "charge" else None,
                  resume=AT if resumed else None)
    return [c.strip() for c in DECK_BUILDERS[stage](scene, inp).commands()]


@pytest.mark.parametrize("stage", ["equilibrate", "charge"])
def test_a_resumed_settle_reads_the_checkpoint_and_keeps_the_step_count(stage):
    fresh, resumed = _deck(stage, False), _deck(stage, True)
    assert "read_restart    checkpoint.b.restart" in resumed
    assert not any(c.startswith("read_data") for c in resumed)  # the sites are in it
    assert "reset_timestep  0" in fresh and "reset_timestep  0" not in resumed
    assert any(c.endswith("file series.resume.txt") for c in resumed)
    assert any(c.endswith("traj.resume.dcd") for c in resumed)
    # the chunks end on the straight run's check steps (multiples of check_every), and the
    # loop fails at the same max_steps: 200 chunks of 1000 in all
    assert "run           $(1000*(floor(step/1000)+1)) upto post no" in resumed
    assert any(c.startswith("variable        chunk loop $(ternary(")
               and "200-floor(step/1000)" in c for c in resumed)
    assert "run           1000 post no" in fresh


def test_settles_and_actuations_resume_without_a_protocol_file(tmp_path):
    (tmp_path / resume.FINGERPRINT).write_text(json.dumps({"fingerprint": "abc"}))
    (tmp_path / "checkpoint.a.restart").write_text("")
    (tmp_path / resume.SERIES).write_text("")
    for stage in ("equilibrate", "charge", "actuation"):
        point = resume.resume_point(tmp_path, stage, "abc")
        assert point == ResumeFrom("checkpoint.a.restart", {})
        assert resume.resume_point(tmp_path, stage, "other deck") is None
    assert resume.resume_point(tmp_path, "compression", "abc") is None  # needs protocol.json
    assert resume.resume_point(tmp_path, "actuation", "abc") is not None


def test_a_resumed_actuation_runs_up_to_the_same_last_step():
    scene = load_scenes(make_config(**CHARGED, **{
        "protocols": {"actuation": {"duration": "1 ms", "output_every": 100}}}))["tiny"]
    inp = replace(INPUTS, sites_file="sites.data")
    fresh = [c.strip() for c in DECK_BUILDERS["actuation"](scene, inp).commands()]
    resumed = [c.strip() for c in
               DECK_BUILDERS["actuation"](scene, replace(inp, resume=AT)).commands()]
    assert "run             1000" in fresh and "reset_timestep  0" in fresh
    assert "run             1000 upto" in resumed and "reset_timestep  0" not in resumed
    assert "read_restart    checkpoint.b.restart" in resumed
    assert not any(c.startswith("read_data") for c in resumed)
    assert any(c.endswith("file series.resume.txt") for c in resumed)
