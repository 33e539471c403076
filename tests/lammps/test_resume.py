"""A loading stage killed mid-run (SIGKILL) resumes from its last checkpoint.

The same stage is run twice from the same settled state: once straight through, once killed
after two checkpoints (strain ~0.01, inside the modulus fit window) and run again. The resumed
run must recompute fewer steps than a restart from scratch and end with the same moduli.

Not bit for bit: re-creating the rigid bodies from the checkpoint changes the last digits,
and the contact dynamics amplify that (forces differ by ~1e-4 relative 500 steps after the
resume); moduli, peak stress and hysteresis agree to ~1e-6, far inside the 1e-3 of the CI
regression."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from pamflow.analysis.protocol import analyse_protocol
from pamflow.config import load_scenes
from pamflow.lattice_files import build_lattice_files
from pamflow.layout import ProtocolFiles
from pamflow.stages.runner import run_stage
from tests.conftest import make_config

pytestmark = pytest.mark.lammps
REPO = Path(__file__).resolve().parents[2]

# Slow loading (0.5 cm/s): ~2.4e5 steps, ~10 s, so there is time to kill it half way.
CHANGES = {"lattice.cells": [1, 1, 2], "protocols.shear": None,
           "protocols.compression.rate": "0.5 cm/s", "protocols.compression.output_every": 500,
           "protocols.compression.dump_every": 5000, "health.checkpoint_every": 10000}
CHILD = """
import sys
sys.path.insert(0, {repo!r})
from pamflow.config import load_scenes
from pamflow.stages.runner import run_stage
from tests.conftest import make_config
scene = load_scenes(make_config(**{changes!r}))["tiny"]
run_stage(scene, "compression", {results!r})
"""


def _last_step(series: Path) -> int:
    try:
        rows = [ln for ln in series.read_text().splitlines() if ln and not ln.startswith("#")]
    except OSError:
        return 0
    return int(rows[-1].split()[0]) if rows else 0


@pytest.fixture(scope="module")
def twin_runs(tmp_path_factory):
    scene = load_scenes(make_config(**CHANGES))["tiny"]
    straight = tmp_path_factory.mktemp("straight")
    build_lattice_files(scene, straight / "tiny" / "lattice")
    run_stage(scene, "equilibrate", straight)
    killed = tmp_path_factory.mktemp("killed")
    shutil.copytree(straight / "tiny", killed / "tiny")

    code = CHILD.format(repo=str(REPO), changes=CHANGES, results=str(killed))
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    series = killed / "tiny" / "compression" / "series.txt"
    deadline = time.time() + 300
    while _last_step(series) < 25000 and child.poll() is None and time.time() < deadline:
        time.sleep(0.05)
    assert child.poll() is None, "the stage ended before it could be killed"
    killed_at = _last_step(series)
    os.killpg(child.pid, signal.SIGKILL)  # the runner and its LAMMPS, like a lost node
    child.wait()

    info_straight = run_stage(scene, "compression", straight)
    info_resumed = run_stage(scene, "compression", killed)
    return scene, straight, killed, info_straight, info_resumed, killed_at


def test_resumed_run_starts_from_a_checkpoint(twin_runs):
    _, _, killed, straight, resumed, killed_at = twin_runs
    assert straight["resumed_from_step"] is None
    start = resumed["resumed_from_step"]
    assert start is not None and 0 < start <= killed_at
    assert start % 10000 == 0  # checkpoint_every
    assert resumed["steps"] == straight["steps"]
    assert resumed["steps_after_resume"] == resumed["steps"] - start < straight["steps"]
    # the kill cost the steps from the checkpoint to where the killed run's series had got
    # (it may have written a row or two between the test's look and the kill)
    output_every = CHANGES["protocols.compression.output_every"]
    assert killed_at - start <= resumed["steps_recomputed"] <= killed_at - start + 2 * output_every
    out = killed / "tiny" / "compression"
    assert not (out / "checkpoint.a.restart").exists()  # cleaned up after completion
    assert json.loads((out / "health.json").read_text())["status"] == "ok"


def test_resumed_run_gives_the_same_results(twin_runs):
    scene, straight, killed, *_ = twin_runs
    a = pd.read_csv(straight / "tiny" / "compression" / "thermo.csv")
    b = pd.read_csv(killed / "tiny" / "compression" / "thermo.csv")
    assert list(a["step"]) == list(b["step"])  # every output step once, in order
    start = twin_runs[4]["resumed_from_step"]
    before = a["step"] < start
    pd.testing.assert_frame_equal(a[before], b[before])  # the first part is kept as it was
    sa = analyse_protocol(scene, "compression",
                          ProtocolFiles.in_layout(straight, scene.name, "compression"))
    sb = analyse_protocol(scene, "compression",
                          ProtocolFiles.in_layout(killed, scene.name, "compression"))
    assert sa["fit"]["n_points"] > 0 and start < a.loc[a["strain"] > 0.02, "step"].min()
    for key in ("modulus_MPa", "peak_stress_MPa", "hysteresis_kJ_m3", "max_strain"):
        assert sb["row"][key] == pytest.approx(sa["row"][key], rel=1e-3), key
    assert sb["row"]["catenation_intact"]
