"""Checkpoint order comes from the step LAMMPS stored in each restart file, not from file times.

LAMMPS writes alternating checkpoints (`restart 20 checkpoint.a.restart checkpoint.b.restart`)
during a 50-step run started at step 1000: a at 1020, b at 1040. The oracle is that schedule;
the file times are then made equal (a restore that does not keep them) or reversed."""

from __future__ import annotations

import os

import pytest

from pamflow.lammps.deck import Deck
from pamflow.lammps.restart_file import restart_timestep
from pamflow.lammps.run import run_deck
from pamflow.stages import health

pytestmark = pytest.mark.lammps

A, B = health.CHECKPOINTS


def deck() -> str:
    d = Deck(["two alternating checkpoints of one free point"])
    d.add("System", "units           si", "atom_style      atomic", "boundary        f f f",
          "region          box block -1 1 -1 1 -1 1", "create_box      1 box",
          "create_atoms    1 single 0 0 0", "mass            1 1e-3",
          "velocity        all set 0.001 0 0", "fix             nve all nve",
          "timestep        1e-6", "reset_timestep  1000")
    d.add("Checkpoints", f"restart         20 {A} {B}")
    d.add("Run", "run             50", 'print           "PAMFLOW_DONE"')
    return d.render()


@pytest.fixture(scope="module")
def checkpoints(tmp_path_factory):
    out = tmp_path_factory.mktemp("restart")
    (out / "deck.lmp").write_text(deck())
    run_deck(out, threads=1)
    return out


def test_the_header_holds_the_step_lammps_wrote_it_at(checkpoints):
    assert restart_timestep(checkpoints / A) == 1020
    assert restart_timestep(checkpoints / B) == 1040


def test_not_a_restart_or_cut_short_is_unknown(checkpoints, tmp_path):
    assert restart_timestep(checkpoints / "deck.lmp") is None
    assert restart_timestep(tmp_path / "missing.restart") is None
    cut = tmp_path / "cut.restart"
    cut.write_bytes((checkpoints / B).read_bytes()[:40])  # ends inside the header
    assert restart_timestep(cut) is None


@pytest.mark.parametrize("times", ["equal", "reversed"])
def test_newest_checkpoint_is_the_later_step_whatever_the_file_times(checkpoints, times):
    t_a, t_b = (5_000_000_000, 5_000_000_000) if times == "equal" else \
        (6_000_000_000, 5_000_000_000)
    os.utime(checkpoints / A, ns=(t_a, t_a))
    os.utime(checkpoints / B, ns=(t_b, t_b))
    assert health.last_checkpoint(checkpoints) == B
    assert health.newest_restart(checkpoints, [A, B], newer_than=checkpoints / B) is None
    assert health.newest_restart(checkpoints, [B], newer_than=checkpoints / A) == B
