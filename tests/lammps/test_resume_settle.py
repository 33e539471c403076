"""A settle killed mid-run (SIGKILL) resumes from its last checkpoint and reaches the same
rest state as a settle that went through.

The same equilibrate stage runs twice from the same lattice: straight through, and in a child
process killed (the runner and its LAMMPS, like a lost node) once the second checkpoint
exists, then run again in the same folder. The resumed run starts at a checkpoint, not at
step 0, and its chunks end at the same steps as the straight run's; its calm-check counter
restarts from 0, and it may end a few checks earlier or later.

Not bit for bit: the run that reads the checkpoint re-creates the rigid bodies, and its first
step differs from the straight run's by about one step of Langevin drag (KE differs by
~dt/TDAMP relative 10 steps after the resume; measured 2.5e-4 at TDAMP 20 ms, dt 5 us). An
underdamped settle (TDAMP 20 ms, the tiny scene's default) amplifies that into another
packing: measured 9.62 vs 10.19 mm of height. This test settles as the project's configs do,
overdamped at TDAMP 1 ms to 1 % of the weight (settle.residual_force 0.01), where both land
on the same rest state (measured: this one-cell cube resumed at step 100000 of 592000 ends
at the same step, heights within 2e-11 m, points within 31 nm; the two-cell cube, heights
equal to 1e-9 m, points within 1.1 um). Tolerances: each point within 1 % of the contact
sigma (11 um) and the height within 1e-3 (10 um): at rest the rings still creep at up to
residual_force x g x TDAMP ~ 0.1 mm/s, and the two runs may stop up to 2 % of the steps
(here <= 0.1 s) apart, <= 10 um; a different packing moves rings by a sizeable fraction of
sigma. Both final KE per ring are below the threshold.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pamflow.config import load_scenes
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lattice_files import build_lattice_files
from pamflow.stages.runner import run_stage
from tests.conftest import make_config

pytestmark = pytest.mark.lammps
REPO = Path(__file__).resolve().parents[2]

# the project's rest state (config/config.yaml): overdamped at TDAMP 1 ms down to 1 % of the
# weight: ~1e6 steps, ~20 s on the one-cell cube, so there is time to kill it
CHANGES = {"protocols.shear": None,
           "settle.damping": "1 ms", "settle.residual_force": 0.01,
           "settle.ke_per_ring": None, "settle.max_steps": 2000000,
           "health.checkpoint_every": 50000}
CHILD = """
import sys
sys.path.insert(0, {repo!r})
from pamflow.config import load_scenes
from pamflow.stages.runner import run_stage
from tests.conftest import make_config
scene = load_scenes(make_config(**{changes!r}))["tiny"]
run_stage(scene, "equilibrate", {results!r})
"""


@pytest.fixture(scope="module")
def twin_settles(tmp_path_factory):
    scene = load_scenes(make_config(**CHANGES))["tiny"]
    straight = tmp_path_factory.mktemp("straight")
    build_lattice_files(scene, straight / "tiny" / "lattice")
    killed = tmp_path_factory.mktemp("killed")
    shutil.copytree(straight / "tiny", killed / "tiny")

    out = killed / "tiny" / "equilibrate"
    code = CHILD.format(repo=str(REPO), changes=CHANGES, results=str(killed))
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    # kill on what the run wrote: both checkpoints exist (at least one of them is whole)
    while not (out / "checkpoint.b.restart").exists() and time.time() < deadline:
        if child.poll() is not None:
            break
        time.sleep(0.02)
    if child.poll() is None:
        os.killpg(child.pid, signal.SIGKILL)
    child.wait()
    assert not (out / "run.json").exists(), "the settle ended before it could be killed"

    info_straight = run_stage(scene, "equilibrate", straight)
    info_resumed = run_stage(scene, "equilibrate", killed)
    return scene, straight, killed, info_straight, info_resumed


def test_the_killed_settle_resumes_from_a_checkpoint(twin_settles):
    scene, _, killed, straight, resumed = twin_settles
    assert straight["resumed_from_step"] is None
    start = resumed["resumed_from_step"]
    assert start is not None and start > 0 and start % 50000 == 0  # checkpoint_every
    assert resumed["steps_recomputed"] == resumed["steps"] - start
    out = killed / "tiny" / "equilibrate"
    assert not (out / "checkpoint.a.restart").exists()  # cleaned up after completion
    assert (out / "traj.dcd").exists()
    assert json.loads((out / "health.json").read_text())["status"] == "ok"
    series = pd.read_csv(out / "thermo.csv")
    steps = series["step"].to_numpy()
    assert (np.diff(steps) > 0).all()  # every output step once, in order
    every = scene.settle.check_every // 10
    assert (np.diff(steps) == every).all()  # no gap at the splice
    # the resumed run checks on the straight run's grid of steps; it ends a few checks
    # earlier or later (its KE differs slightly, and its calm count restarted from 0)
    assert resumed["steps"] % scene.settle.check_every == 0
    assert abs(resumed["steps"] - straight["steps"]) <= 0.02 * straight["steps"]


def test_the_resumed_settle_reaches_the_same_rest_state(twin_settles):
    scene, straight_dir, killed_dir, straight, resumed = twin_settles
    assert straight["settled"] and resumed["settled"]
    thr = scene.settle.ke_per_ring
    assert straight["final_ke_per_ring_J"] < thr and resumed["final_ke_per_ring_J"] < thr
    assert resumed["height_m"] == pytest.approx(straight["height_m"], rel=1e-3)
    assert resumed["initial_height_m"] == straight["initial_height_m"]  # first part kept
    a = read_data_atoms(straight_dir / "tiny" / "equilibrate" / "final.data")
    b = read_data_atoms(killed_dir / "tiny" / "equilibrate" / "final.data")
    assert (a[0] == b[0]).all()
    shift = np.abs(a[3] - b[3]).max()
    assert shift < 0.01 * scene.contact.sigma, f"largest shift {shift:.3g} m"
