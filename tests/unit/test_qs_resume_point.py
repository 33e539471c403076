"""Where a killed quasi-static compression picks up: its last relaxed increment's state."""

from __future__ import annotations

import json

from pamflow.stages import resume


def _attempt(tmp_path, *names: str) -> None:
    (tmp_path / resume.FINGERPRINT).write_text(json.dumps({"fingerprint": "fp"}))
    (tmp_path / "protocol.json").write_text(json.dumps({"h0": 0.01}))
    (tmp_path / resume.SERIES).write_text("# series\n")
    for name in names:
        (tmp_path / name).write_bytes(b"restart")


def test_the_latest_increment_is_by_leg_then_number(tmp_path):
    assert resume.last_relaxed_increment(tmp_path) is None
    _attempt(tmp_path, "qs.load.9.restart", "qs.load.10.restart", "qs.partial.restart")
    assert resume.last_relaxed_increment(tmp_path) == ("load", 10)  # 10 after 9, not "1..."
    (tmp_path / "qs.unload.1.restart").write_bytes(b"restart")
    assert resume.last_relaxed_increment(tmp_path) == ("unload", 1)  # unloading comes later


def test_a_quasistatic_stage_resumes_from_its_increment_only(tmp_path):
    _attempt(tmp_path, "checkpoint.a.restart")
    assert resume.resume_point(tmp_path, "compression", "fp", quasistatic=True) is None
    (tmp_path / "qs.load.3.restart").write_bytes(b"restart")
    point = resume.resume_point(tmp_path, "compression", "fp", quasistatic=True)
    assert point is not None and point.checkpoint == "qs.load.3.restart"
    assert point.increment == ("load", 3) and point.measured == {"h0": 0.01}
    assert resume.resume_point(tmp_path, "compression", "other deck", quasistatic=True) is None
    assert resume.older_checkpoint(tmp_path, point.checkpoint) is None  # no torn one to skip
    continuous = resume.resume_point(tmp_path, "compression", "fp")
    assert continuous is not None and continuous.checkpoint == "checkpoint.a.restart"
    assert continuous.increment is None


def test_fresh_start_and_finish_remove_the_increment_states(tmp_path):
    _attempt(tmp_path, "qs.load.3.restart", "qs.partial.restart", "checkpoint.b.restart")
    resume.start_fresh(tmp_path, "new")
    assert not list(tmp_path.glob("*.restart")) and not (tmp_path / "protocol.json").exists()
    _attempt(tmp_path, "qs.unload.2.restart", "final.restart")
    resume.finish(tmp_path)
    assert [p.name for p in tmp_path.glob("*.restart")] == ["final.restart"]


def test_a_relaxing_state_after_the_last_relaxed_increment_is_resumed_from(tmp_path):
    _attempt(tmp_path, "qs.load.1.relax.40.restart")  # killed in the first increment
    point = resume.resume_point(tmp_path, "compression", "fp", quasistatic=True)
    assert point is not None and point.checkpoint == "qs.load.1.relax.40.restart"
    assert point.increment == ("load", 1) and point.chunk == 40 and point.kept is None
    _attempt(tmp_path, "qs.load.1.restart", "qs.load.2.relax.3.restart",
             "qs.load.2.relax.12.restart")  # 12 chunks after 3, not "1..."
    point = resume.resume_point(tmp_path, "compression", "fp", quasistatic=True)
    assert point.checkpoint == "qs.load.2.relax.12.restart" and point.chunk == 12
    assert point.kept == "qs.load.1.restart"
    _attempt(tmp_path, "qs.load.2.restart")  # killed before the relaxing states were removed
    point = resume.resume_point(tmp_path, "compression", "fp", quasistatic=True)
    assert point.checkpoint == "qs.load.2.restart" and point.chunk is None
    _attempt(tmp_path, "qs.unload.1.relax.2.restart")  # a later leg
    point = resume.resume_point(tmp_path, "compression", "fp", quasistatic=True)
    assert point.increment == ("unload", 1) and point.kept == "qs.load.2.restart"
    resume.finish(tmp_path)
    assert not list(tmp_path.glob("*.restart"))
