"""A stage failure carries its kind, read once from LAMMPS' output; the runner branches on
the kind, not on the words of the message."""

from __future__ import annotations

import pytest

from pamflow.config import load_scenes
from pamflow.errors import FailureKind, StageError
from pamflow.lammps import run as lammps_run
from pamflow.lammps.run import DONE_MARK, FAIL_MARK, failure
from pamflow.stages import runner
from pamflow.stages.decks import StageInputs
from pamflow.stages.resume import ResumeFrom
from tests.conftest import make_config

HALT = ("ERROR: Fix halt condition for fix-id health_speed met on step 150 with value "
        "5.9 (src/src/fix_halt.cpp:274)")
CASES = [
    (0, f"{FAIL_MARK} not settled after 9000 steps", FailureKind.NOT_SETTLED,
     "not settled after 9000 steps"),
    (1, HALT, FailureKind.HEALTH_TRIP, "health check tripped: "),
    (1, "ERROR: Particle on or inside fix wall surface (src/fix_wall_table.cpp:1)",
     FailureKind.WALL_REACHED, "a point reached a wall"),
    (1, "ERROR: Rigid body atoms 3 missing on proc 0 at step 10 (src/fix_rigid_small.cpp:1)",
     FailureKind.LEFT_BOX, "a ring left the simulation box"),
    (1, "ERROR: Unexpected end of restart file (src/read_restart.cpp:1007)",
     FailureKind.TORN_CHECKPOINT, "LAMMPS ERROR: Unexpected end of restart file"),
    (1, "ERROR: Lost atoms: original 240 current 239 (src/thermo.cpp:488)",
     FailureKind.LOST_ATOMS, "LAMMPS ERROR: Lost atoms"),
    (0, f"WARNING: Lost atoms ...\n{DONE_MARK}", FailureKind.LOST_ATOMS, "LAMMPS lost atoms"),
    (1, "ERROR: Unknown command: foo (src/input.cpp:1)", FailureKind.LAMMPS_ERROR,
     "LAMMPS ERROR: Unknown command"),
    (9, "", FailureKind.EXIT_CODE, "LAMMPS exited with code 9"),
    (0, "Step Temp\n", FailureKind.INCOMPLETE, "LAMMPS stopped before the end of the deck"),
    (0, f"100 1.0 nan\n{DONE_MARK}", FailureKind.NON_FINITE, "NaN or inf in the thermo"),
]


@pytest.mark.parametrize("code, text, kind, words", CASES, ids=[c[2].name for c in CASES])
def test_failure_reads_the_kind_and_keeps_the_words(code, text, kind, words):
    got_kind, cause = failure(code, text)
    assert got_kind is kind
    assert cause.startswith(words), cause


def test_a_clean_run_is_no_failure():
    assert failure(0, f"100 1.0 2.0\n{DONE_MARK}\n") is None


def test_stage_error_keeps_its_message_and_adds_the_kind():
    err = StageError("s", "shear", "why", FailureKind.HEALTH_TRIP)
    assert str(err) == "scene 's', stage 'shear' failed: why"
    assert err.kind is FailureKind.HEALTH_TRIP


MEASURED = {"h0": 0.01, "zmin0": 0.0, "zmax0": 0.01, "area0": 1e-4, "ztop0": 0.011,
            "steps_per_leg": 1000}


def _resume_with(monkeypatch, tmp_path, first: StageError):
    """Run _run_resumed with LAMMPS replaced: the first attempt raises `first`."""
    scene = load_scenes(make_config())["tiny"].for_stage("compression")
    for name in ("checkpoint.a.restart", "checkpoint.b.restart"):
        (tmp_path / name).write_text("")
    tried = []

    def fake_run_deck(out, deck, **kw):
        tried.append((out / deck).read_text().split("read_restart")[1].split()[0])
        if len(tried) == 1:
            raise first
        return "result"

    monkeypatch.setattr(runner, "run_deck", fake_run_deck)
    inputs = StageInputs(source="../equilibrate/final.restart", n_rings=6, ring_extent=7e-3,
                         points_per_ring=40)
    point = ResumeFrom("checkpoint.a.restart", MEASURED)
    result = runner._run_resumed(scene, "compression", inputs, tmp_path, point, threads=1)
    return result, tried


def test_a_torn_checkpoint_tries_the_other_one_whatever_the_message(monkeypatch, tmp_path):
    torn = StageError("tiny", "compression", "some words", FailureKind.TORN_CHECKPOINT)
    result, tried = _resume_with(monkeypatch, tmp_path, torn)
    assert result == ("result", None)
    assert tried == ["checkpoint.a.restart", "checkpoint.b.restart"]


def test_other_failures_of_a_resumed_run_are_raised_even_if_they_mention_a_restart(
        monkeypatch, tmp_path):
    other = StageError("tiny", "compression", "could not read restart", FailureKind.LAMMPS_ERROR)
    with pytest.raises(StageError) as err:
        _resume_with(monkeypatch, tmp_path, other)
    assert err.value is other


def test_run_deck_raises_with_the_kind(monkeypatch, tmp_path):
    class Proc:
        returncode = 1

    def fake_run(cmd, cwd, stdout, **kw):
        stdout.write(HALT + "\n")
        return Proc()

    monkeypatch.setattr(lammps_run.subprocess, "run", fake_run)
    monkeypatch.setattr(lammps_run, "lmp_executable", lambda: "lmp")
    with pytest.raises(StageError) as err:
        lammps_run.run_deck(tmp_path, scene="tiny", stage="shear")
    assert err.value.kind is FailureKind.HEALTH_TRIP
    assert err.value.cause.startswith("health check tripped")
