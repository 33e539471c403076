"""A stage killed twice (SIGKILL) keeps the rows of both its killed parts.

A long run on a shared machine or under a SLURM time limit is killed more than once: the
first part writes series.txt, every resumed part series.resume.txt. A resumed run that is
killed in turn never splices its rows onto the first part; the next resume must do that
before it starts its own, or the rows between the two resumes are lost (found on the paper's
quasi-static J4 run, 20 Dec: its 5-10 % loading branch was gone after a second resume).
Here a settle is killed once its two checkpoints exist, resumed in a child that is killed
after it wrote a checkpoint of its own and some rows, and then run to the end: the series
must run on the output grid without a gap or a repeat from its first step to its last, and
the stage still reaches the rest state of a straight run (tolerances as in
test_resume_settle.py)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pamflow.config import load_scenes
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.restart_file import restart_timestep
from pamflow.lattice_files import build_lattice_files
from pamflow.stages import resume
from pamflow.stages.runner import run_stage
from tests.conftest import make_config
from tests.lammps.test_resume_settle import CHANGES, CHILD, REPO, killable

pytestmark = pytest.mark.lammps
STAGE = "equilibrate"


def _steps(path: Path) -> list[int]:
    """The steps of a series file's whole rows (the last one may be cut short while written)."""
    if not path.exists():
        return []
    text = path.read_text()
    lines = text.splitlines() if text.endswith("\n") else text.splitlines()[:-1]
    return [int(ln.split()[0]) for ln in lines if ln and not ln.startswith("#")]


def _first_step(path: Path) -> int:
    return _steps(path)[0]


def run_child_until(results: Path, until: Callable[[float], bool]) -> None:
    """Run the stage in a child (the runner and its LAMMPS) and SIGKILL it once `until`
    (given the child's start time) holds."""
    code = CHILD.format(repo=str(REPO), changes=CHANGES, stage=STAGE, results=str(results))
    started = time.time()
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while not until(started) and time.time() < started + 300 and child.poll() is None:
        time.sleep(0.005)
    if child.poll() is None:
        os.killpg(child.pid, signal.SIGKILL)
    child.wait()
    assert not (results / "tiny" / STAGE / "run.json").exists(), "ended before the kill"


@pytest.fixture(scope="module")
def twice(tmp_path_factory):
    scene = load_scenes(make_config(**CHANGES))["tiny"]
    straight = tmp_path_factory.mktemp("straight_twice")
    build_lattice_files(scene, straight / "tiny" / "lattice")
    killed = tmp_path_factory.mktemp("killed_twice")
    shutil.copytree(straight / "tiny", killed / "tiny")
    out = killed / "tiny" / STAGE
    run_child_until(killed, lambda _: killable(STAGE, out))  # the first part

    def resumed_wrote(started: float) -> bool:
        """Rows and a whole checkpoint of its own: one written after its start, with rows
        after its step (LAMMPS writes a restart before it steps on, so it is complete)."""
        series = out / resume.RESUME_SERIES
        steps = _steps(series)
        if not steps:
            return False
        for c in (out / f"checkpoint.{k}.restart" for k in "ab"):
            step = restart_timestep(c) if c.exists() else None
            if (step is not None and c.stat().st_mtime > started + 0.5
                    and steps[0] <= step < steps[-1]):
                return True
        return False

    run_child_until(killed, resumed_wrote)  # the second part, killed in turn
    assert _steps(out / resume.RESUME_SERIES)  # its rows, never spliced by it
    second_from = _first_step(out / resume.RESUME_SERIES)  # one row after its resume step
    return (scene, straight, killed, run_stage(scene, STAGE, straight),
            run_stage(scene, STAGE, killed), second_from)


def test_a_stage_killed_twice_keeps_every_row_of_both_killed_parts(twice):
    scene, straight_dir, killed_dir, straight, resumed, second_from = twice
    out = killed_dir / "tiny" / STAGE
    # the last part starts from a checkpoint the second part wrote (which of the first part's
    # two it resumed from depends on whether the kill tore the newer one), so the second
    # part's rows before it had to be kept
    assert resumed["resumed_from_step"] >= second_from
    steps = pd.read_csv(out / "thermo.csv")["step"].to_numpy()
    every = scene.settle.check_every // 10
    assert steps[0] == every and (np.diff(steps) == every).all()  # no gap, no repeat
    assert steps[-1] == resumed["steps"]
    assert resumed["settled"]
    assert resumed["height_m"] == pytest.approx(straight["height_m"], rel=1e-3)
    a = read_data_atoms(straight_dir / "tiny" / STAGE / "final.data")
    b = read_data_atoms(out / "final.data")
    assert np.abs(a[3] - b[3]).max() < 0.01 * scene.contact.sigma
