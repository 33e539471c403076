"""A settle killed mid-run (SIGKILL) resumes from its last checkpoint and reaches the same rest
state as a settle that went through; so does a charge stage (model sites: the resumed deck
must not add the sites again, the checkpoint holds them).

The same stage runs twice from the same state: straight through, and in a child process
killed (the runner and its LAMMPS, like a lost node) once the second checkpoint exists, then
run again in the same folder. A settle on a soft floor first (settle.soft_floor) is killed in
each of its two parts. The resumed run starts at a checkpoint, not at step 0, and its
chunks end at the same steps as the straight run's; its calm-check counter restarts from 0,
and it may end a few checks earlier or later.

Not bit for bit: the run that reads the checkpoint re-creates the rigid bodies, and its
first step differs from the straight run's by about one step of Langevin drag (KE differs by
~dt/TDAMP relative 10 steps after the resume; measured 2.5e-4 at TDAMP 20 ms, dt 5 us). An
underdamped settle (TDAMP 20 ms, the tiny scene's default) amplifies that into another
packing: measured 9.62 vs 10.19 mm of height. This test settles as the project's configs do,
overdamped at TDAMP 1 ms to 1 % of the weight (settle.residual_force 0.01), where both land
on the same rest state. Measured: this one-cell cube resumed at step 100000 of 592000 ends
at the same step, heights within 2e-11 m, points within 31 nm; the two-cell cube, heights
equal to 1e-9 m, points within 1.1 um; the charge stage resumed at 40000 of 176000, the same
end step and height, points within 1e-11 m, for both charge models.

Tolerances: each point within 1 % of the contact sigma (11 um) and the height within 1e-3
(10 um): at rest the rings still creep at up to residual_force x g x TDAMP ~ 0.1 mm/s, and
the two runs may stop up to 2 % of the steps (here <= 0.1 s) apart, <= 10 um; a different
packing moves rings by a sizeable fraction of sigma. Both final KE per ring are below the
threshold.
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
# weight: ~6e5 steps, ~20 s on the one-cell cube, so there is time to kill it
CHANGES = {"protocols.shear": None,
           "settle.damping": "1 ms", "settle.residual_force": 0.01,
           "settle.ke_per_ring": None, "settle.max_steps": 2000000,
           "health.checkpoint_every": 50000}
# charged on 2 sites per ring, relaxed for >= 1e5 steps (~1.8e5 in all, ~7 s)
CHARGED = CHANGES | {"effects.charge": {"model": "sites", "amount": "2 nC", "per": "ring"},
                     "charging": {"steps": 100000, "max_steps": 400000},
                     "health.checkpoint_every": 20000}
# settle.soft_floor: the first part on a 0.1 J floor at 15 us, then the true 1 J floor at 5 us;
# 20 calm checks make the second part >= 2e4 steps, with checkpoints every 5000 in it
SOFT = CHANGES | {"settle.soft_floor": {"wall_epsilon": "0.1 J", "timestep": "15 us"},
                  "settle.calm_checks": 20, "health.checkpoint_every": 5000}
CASES = {"equilibrate": CHANGES, "charge": CHARGED, "soft_floor_first_part": SOFT,
         "soft_floor_second_part": SOFT}
STAGE = {"soft_floor_first_part": "equilibrate", "soft_floor_second_part": "equilibrate"}


def _newer(a: Path, b: Path) -> bool:
    return a.exists() and b.exists() and a.stat().st_mtime_ns > b.stat().st_mtime_ns


def killable(case: str, out: Path) -> bool:
    """When to kill: both checkpoints exist (at least one of them is whole); a soft-floor
    settle in its first part before the soft-floor state is kept, in its second part once a
    checkpoint newer than that state exists."""
    soft = out / "soft_floor.restart"
    if case == "soft_floor_first_part":
        return (out / "checkpoint.b.restart").exists() and not soft.exists()
    if case == "soft_floor_second_part":
        return any(_newer(out / f"checkpoint.{k}.restart", soft) for k in "ab")
    return (out / "checkpoint.b.restart").exists()
CHILD = """
import sys
sys.path.insert(0, {repo!r})
from pamflow.config import load_scenes
from pamflow.stages.runner import run_stage
from tests.conftest import make_config
scene = load_scenes(make_config(**{changes!r}))["tiny"]
run_stage(scene, {stage!r}, {results!r})
"""


def kill_and_resume(tmp_path_factory, case: str, changes: dict):
    """Run the case's stage straight, and killed (`killable`) then run again."""
    stage = STAGE.get(case, case)
    scene = load_scenes(make_config(**changes))["tiny"]
    straight = tmp_path_factory.mktemp(f"straight_{case}")
    build_lattice_files(scene, straight / "tiny" / "lattice")
    for before in scene.stages[:scene.stages.index(stage)]:
        run_stage(scene, before, straight)
    killed = tmp_path_factory.mktemp(f"killed_{case}")
    shutil.copytree(straight / "tiny", killed / "tiny")

    out = killed / "tiny" / stage
    code = CHILD.format(repo=str(REPO), changes=changes, stage=stage, results=str(killed))
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    # kill on what the run wrote
    while not killable(case, out) and time.time() < deadline:
        if child.poll() is not None:
            break
        time.sleep(0.005)
    if child.poll() is None:
        os.killpg(child.pid, signal.SIGKILL)
    kill_time = time.time()
    child.wait()
    assert not (out / "run.json").exists(), f"the {stage} ended before it could be killed"
    rows = [ln.split()[0] for ln in (out / "series.txt").read_text().splitlines()
            if ln.strip() and not ln.startswith("#")]
    killed_at = int(rows[-1]) if rows else None  # how far the killed run had got
    # the killed run's wall: from the start its ledger recorded to the kill
    killed_wall = kill_time - json.loads((out / "parts.json").read_text())[-1]["started"]

    info_straight = run_stage(scene, stage, straight)
    info_resumed = run_stage(scene, stage, killed)
    return (scene, case, straight, killed, info_straight, info_resumed, killed_at,
            killed_wall)


@pytest.fixture(scope="module", params=list(CASES))
def twin(request, tmp_path_factory):
    return kill_and_resume(tmp_path_factory, request.param, CASES[request.param])


def test_the_killed_stage_resumes_from_a_checkpoint(twin):
    scene, case, _, killed, straight, resumed, killed_at, _ = twin
    stage = STAGE.get(case, case)
    assert straight["resumed_from_step"] is None
    start = resumed["resumed_from_step"]
    every_ckpt = CASES[case]["health.checkpoint_every"]
    assert start is not None and start > 0 and start % every_ckpt == 0
    assert resumed["steps_after_resume"] == resumed["steps"] - start
    # the kill cost what the killed run had computed past the checkpoint it resumed from
    assert killed_at is not None
    assert resumed["steps_recomputed"] == max(0, killed_at - start) < 2 * every_ckpt
    out = killed / "tiny" / stage
    assert not (out / "checkpoint.a.restart").exists()  # cleaned up after completion
    assert (out / "traj.dcd").exists()
    assert json.loads((out / "health.json").read_text())["status"] == "ok"
    series = pd.read_csv(out / "thermo.csv")
    steps = series["step"].to_numpy()
    assert (np.diff(steps) == scene.settle.check_every // 10).all()  # no gap, no repeat
    # the resumed run checks on the straight run's grid of steps; it may end a few checks
    # earlier or later (its KE differs slightly, and its calm count restarted from 0)
    assert resumed["steps"] % scene.settle.check_every == 0
    assert abs(resumed["steps"] - straight["steps"]) <= 0.02 * straight["steps"]


def test_the_resumed_stage_reaches_the_same_rest_state(twin):
    scene, case, straight_dir, killed_dir, straight, resumed, _, _ = twin
    stage = STAGE.get(case, case)
    assert straight["settled"] and resumed["settled"]
    thr = scene.settle.ke_per_ring
    assert straight["final_ke_per_ring_J"] < thr and resumed["final_ke_per_ring_J"] < thr
    assert resumed["height_m"] == pytest.approx(straight["height_m"], rel=1e-3)
    assert resumed["initial_height_m"] == straight["initial_height_m"]  # first part kept
    a = read_data_atoms(straight_dir / "tiny" / stage / "final.data")
    b = read_data_atoms(killed_dir / "tiny" / stage / "final.data")
    assert (a[0] == b[0]).all()  # the same atoms: no sites added twice
    shift = np.abs(a[3] - b[3]).max()
    assert shift < 0.01 * scene.contact.sigma, f"largest shift {shift:.3g} m"


def test_a_soft_floor_settle_resumes_in_the_part_it_was_killed_in(twin):
    """Killed before the soft-floor state was kept, the run resumes on the soft floor and
    still goes through both parts; killed after, it resumes past the soft-floor end."""
    scene, case, straight_dir, _, straight, resumed, _, _ = twin
    if not case.startswith("soft_floor"):
        pytest.skip("not a soft-floor settle")
    soft_end = straight["soft_floor_steps"]
    assert 0 < soft_end < straight["steps"]
    if case == "soft_floor_first_part":
        assert resumed["resumed_from_step"] < soft_end
        assert resumed["soft_floor_steps"] == pytest.approx(soft_end, rel=0.02)
    else:
        assert resumed["resumed_from_step"] > soft_end
    deck = (straight_dir / "tiny" / "equilibrate" / "deck.lmp").read_text()
    assert "walls.soft.table" in deck and "timestep        1.5e-05" in deck


def test_a_stage_run_in_parts_reports_the_wall_time_of_both(twin):
    """run.json's wall_time_s of a resumed stage sums its parts; the killed part is timed to
    its kill (the kill comes right after a checkpoint is written, the part's last write:
    within 0.25 s, a few polls of the killer and the file times' resolution)."""
    _, case, _, killed, straight, resumed, _, killed_wall = twin
    assert "wall_time_parts_s" not in straight  # one part: LAMMPS' own wall, as before
    parts = resumed["wall_time_parts_s"]
    assert len(parts) == 2
    assert parts[0] == pytest.approx(killed_wall, abs=0.25)
    assert resumed["wall_time_s"] == pytest.approx(sum(parts), abs=2e-3)
    assert not (killed / "tiny" / STAGE.get(case, case) / "parts.json").exists()  # done
