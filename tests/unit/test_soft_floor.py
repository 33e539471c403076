"""settle.soft_floor: its config checks, its deck, and where a killed soft-floor settle
picks up (tests/lammps/test_resume_settle.py kills real ones)."""

from __future__ import annotations

import json
import os

import pytest

from pamflow.config import load_scenes
from pamflow.errors import ConfigError
from pamflow.stages import resume
from pamflow.stages.decks import StageInputs, equilibrate_deck
from tests.conftest import make_config

SOFT = {"wall_epsilon": "0.1 J", "timestep": "15 us"}


def _scene(**changes):
    return load_scenes(make_config(**changes))["tiny"]


def test_a_soft_floor_is_parsed_in_si():
    soft = _scene(**{"settle.soft_floor": SOFT}).settle.soft_floor
    assert soft.wall_epsilon == pytest.approx(0.1) and soft.timestep == pytest.approx(15e-6)
    assert _scene().settle.soft_floor is None


@pytest.mark.parametrize("changes, key, reason", [
    ({"settle.soft_floor": {**SOFT, "wall_epsilon": "2 J"}},
     "settle.soft_floor.wall_epsilon", "not softer than the floor"),
    ({"settle.soft_floor": {**SOFT, "timestep": "30 us"}, "settle.damping": "100 us"},
     "settle.soft_floor.timestep", "Langevin term is unstable"),
    ({"settle.soft_floor": {**SOFT, "timestep": "19 us", "wall_epsilon": "0.9 J"},
      "settle.damping": "1 ms"},  # omega dt = 2.5 on a 0.9 J floor at 19 us
     "settle.soft_floor.timestep", "stability limit of the wall contact"),
    ({"settle.soft_floor": SOFT, "effects.gravity": None},
     "settle.soft_floor", "no floor to soften"),
    ({"settle.soft_floor": {"wall_epsilon": "0.1 J"}}, "settle.soft_floor", "timestep"),
])
def test_a_bad_soft_floor_is_refused_naming_its_key(changes, key, reason):
    with pytest.raises(ConfigError) as err:
        _scene(**changes)
    assert err.value.key.endswith(key) and reason in str(err.value)


def _inputs(point: resume.ResumeFrom | None = None) -> StageInputs:
    return StageInputs(source="../lattice/lattice.data", n_rings=6, ring_extent=0.007,
                       points_per_ring=40, site_type=2, site_mass=1e-10, resume=point)


def test_the_deck_settles_on_the_soft_floor_then_on_the_true_one():
    scene = _scene(**{"settle.soft_floor": SOFT})
    deck = equilibrate_deck(scene, _inputs()).render()
    lines = [ln.strip() for ln in deck.splitlines()]
    order = [lines.index(ln) for ln in (
        "fix             walls points wall/table linear 2000 zlo 0.0 walls.soft.table WALL "
        "0.00089", "timestep        1.5e-05", "label           soft_loop",
        "label           soft_settled", f"shell           mv {resume.SOFT_FLOOR_PARTIAL} "
        f"{resume.SOFT_FLOOR_RESTART}",
        "fix             walls points wall/table linear 2000 zlo 0.0 walls.table WALL 0.00089",
        "timestep        5e-06", "label           settle_loop", "label           settled")]
    assert order == sorted(order)
    # the speed monitor follows the timestep: 0.05 sigma per step
    assert "halt 100 v_vmax > 3.733333333" in deck and "halt 100 v_vmax > 11.2" in deck
    # two loop variables: LAMMPS ignores a redefined loop variable that is not exhausted
    assert "variable        soft_chunk loop" in deck and "variable        chunk loop" in deck


def test_resumed_past_the_soft_floor_the_deck_has_the_true_floor_only():
    scene = _scene(**{"settle.soft_floor": SOFT})
    point = resume.ResumeFrom(checkpoint=resume.SOFT_FLOOR_RESTART, measured={},
                              soft_floor_done=True)
    deck = equilibrate_deck(scene, _inputs(point)).render()
    assert "walls.soft.table" not in deck and "soft_loop" not in deck
    assert f"read_restart    {resume.SOFT_FLOOR_RESTART}" in deck
    assert "timestep        5e-06" in deck and "reset_timestep" not in deck
    assert "run           $(1000*(floor(step/1000)+1)) upto post no" in deck
    resumed_first = equilibrate_deck(scene, _inputs(resume.ResumeFrom(
        checkpoint="checkpoint.a.restart", measured={}))).render()
    assert "walls.soft.table" in resumed_first and "label           settled" in resumed_first


def _attempt(tmp_path, *names: str) -> None:
    (tmp_path / resume.FINGERPRINT).write_text(json.dumps({"fingerprint": "fp"}))
    (tmp_path / resume.SERIES).write_text("# series\n")
    for k, name in enumerate(names):  # written in this order, one second apart
        (tmp_path / name).write_bytes(b"restart")
        os.utime(tmp_path / name, ns=(k * 10**9, k * 10**9))


def test_past_the_soft_floor_only_later_checkpoints_count(tmp_path):
    _attempt(tmp_path, "checkpoint.a.restart", "checkpoint.b.restart")
    point = resume.resume_point(tmp_path, "equilibrate", "fp")
    assert point.checkpoint == "checkpoint.b.restart" and not point.soft_floor_done
    # killed after the soft-floor state was kept: both checkpoints are from before it
    _attempt(tmp_path, "checkpoint.a.restart", "checkpoint.b.restart", resume.SOFT_FLOOR_RESTART)
    point = resume.resume_point(tmp_path, "equilibrate", "fp")
    assert point.checkpoint == resume.SOFT_FLOOR_RESTART and point.soft_floor_done
    assert resume.older_checkpoint(tmp_path, point.checkpoint) is None
    # one checkpoint written after it: that one, and the soft-floor state if it is torn
    _attempt(tmp_path, "checkpoint.b.restart", resume.SOFT_FLOOR_RESTART, "checkpoint.a.restart")
    point = resume.resume_point(tmp_path, "equilibrate", "fp")
    assert point.checkpoint == "checkpoint.a.restart" and point.soft_floor_done
    assert resume.older_checkpoint(tmp_path, "checkpoint.a.restart") == resume.SOFT_FLOOR_RESTART


def test_fresh_start_and_finish_remove_the_soft_floor_state(tmp_path):
    _attempt(tmp_path, resume.SOFT_FLOOR_RESTART, resume.SOFT_FLOOR_PARTIAL)
    resume.start_fresh(tmp_path, "new")
    assert not list(tmp_path.glob("*.restart"))
    _attempt(tmp_path, resume.SOFT_FLOOR_RESTART, "final.restart")
    resume.finish(tmp_path)
    assert [p.name for p in tmp_path.glob("*.restart")] == ["final.restart"]
