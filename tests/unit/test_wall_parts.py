"""The wall-time ledger of a stage run in parts: a killed part is closed at its last sign of
life (its last progress report or LAMMPS write), a fresh attempt forgets older parts."""

from __future__ import annotations

import os

import pytest

from pamflow.stages import wall_parts


@pytest.fixture
def clock(monkeypatch):
    """A settable clock for the ledger (epoch seconds)."""
    now = {"t": 1000.0}
    monkeypatch.setattr(wall_parts.time, "time", lambda: now["t"])
    return now


def _touch(path, t):
    path.write_text("x\n")
    os.utime(path, (t, t))


def test_a_part_that_ends_normally_is_timed_from_begin_to_close(tmp_path, clock):
    wall_parts.begin(tmp_path, fresh=True)
    clock["t"] = 1012.5
    assert wall_parts.close(tmp_path) == [(1000.0, 1012.5)]


def test_a_killed_part_ends_at_its_last_sign_of_life(tmp_path, clock):
    wall_parts.begin(tmp_path, fresh=True)
    clock["t"] = 1030.0
    wall_parts.alive(tmp_path)  # a progress report
    _touch(tmp_path / "series.txt", 1041.0)  # a later row, then the kill
    _touch(tmp_path / "deck.lmp", 1900.0)  # written by the next run: no sign of the killed one
    clock["t"] = 2000.0  # the run is started again
    wall_parts.begin(tmp_path, fresh=False)
    clock["t"] = 2100.0
    assert wall_parts.close(tmp_path) == [(1000.0, 1041.0), (2000.0, 2100.0)]


def test_reports_count_when_lammps_wrote_nothing_since(tmp_path, clock):
    _touch(tmp_path / "log.lammps", 990.0)  # an older attempt's file
    wall_parts.begin(tmp_path, fresh=True)
    clock["t"] = 1060.0
    wall_parts.alive(tmp_path)
    clock["t"] = 5000.0
    wall_parts.begin(tmp_path, fresh=False)
    clock["t"] = 5001.0
    assert wall_parts.close(tmp_path)[0] == (1000.0, 1060.0)


def test_a_fresh_attempt_forgets_earlier_parts_and_forget_removes_the_ledger(tmp_path, clock):
    wall_parts.begin(tmp_path, fresh=True)
    clock["t"] = 1100.0
    wall_parts.begin(tmp_path, fresh=True)  # e.g. the deck changed: another computation
    clock["t"] = 1105.0
    assert wall_parts.close(tmp_path) == [(1100.0, 1105.0)]
    wall_parts.forget(tmp_path)
    assert not (tmp_path / wall_parts.LEDGER).exists()
    assert wall_parts.close(tmp_path) == []
