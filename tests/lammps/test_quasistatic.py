"""Quasi-static compression on real LAMMPS: a tiny J4 cell in 4 strain steps per leg."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.curves import stress_strain, summarize
from pamflow.config import load_scenes
from pamflow.errors import StageError
from pamflow.stages.runner import run_stage
from tests.conftest import make_config, run_chain

pytestmark = pytest.mark.lammps

INCREMENTS = 4
KE = 1e-9  # J: loose (the tiny scene settles to 1e-9 J too)


def qs_config(**qs):
    return make_config(**{"protocols.shear": None, "protocols.compression.quasistatic":
                          {"increments": INCREMENTS, "ke_per_ring": f"{KE} J", **qs}})


@pytest.fixture(scope="module")
def qs_run(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    scene, infos = run_chain(results, qs_config())
    thermo = pd.read_csv(results / "tiny" / "compression" / "thermo.csv")
    return results, scene, infos, thermo


def test_relaxed_rows_are_calm_and_at_the_increment_strains(qs_run):
    _, scene, infos, thermo = qs_run
    strain = scene.protocols["compression"].strain
    relaxed = thermo[thermo["relaxed"] == 1]
    assert len(relaxed) == 2 * INCREMENTS
    assert (relaxed["ke_per_ring_J"] < KE).all()
    loading = relaxed[relaxed["leg"] == 1]["strain"].to_numpy()
    unloading = relaxed[relaxed["leg"] == -1]["strain"].to_numpy()
    k = np.arange(1, INCREMENTS + 1)
    assert loading == pytest.approx(k * strain / INCREMENTS, abs=1e-9)
    assert unloading == pytest.approx((INCREMENTS - k) * strain / INCREMENTS, abs=1e-9)
    assert infos["compression"]["protocol"]["increments"] == INCREMENTS


def test_analysis_of_the_relaxed_states(qs_run):
    _, _, _, thermo = qs_run
    curve = stress_strain(thermo)
    assert len(curve) == 1 + 2 * INCREMENTS  # the start state and the relaxed states
    s = summarize(thermo, "compression", strain_max=0.05)
    assert math.isfinite(s["modulus_Pa"]) and s["fit_points"] == 1 + INCREMENTS
    assert math.isfinite(s["peak_stress_Pa"]) and math.isfinite(s["hysteresis_J_m3"])


def test_increment_that_does_not_relax_fails_the_stage(tmp_path):
    scene, _ = run_chain(tmp_path, qs_config(), stages=["equilibrate"])
    tight = load_scenes(qs_config(max_steps=200, check_every=50))["tiny"]
    with pytest.raises(StageError, match="did not relax") as err:
        run_stage(tight, "compression", tmp_path, threads=1)
    assert "loading increment 1 of 4" in str(err.value)
    assert not (tmp_path / "tiny" / "compression" / "run.json").exists()


def test_a_periodic_checkpoint_alone_is_no_resume_point(qs_run):
    """Killed before an increment relaxed: the periodic checkpoint is mid-increment, where the
    increment loops cannot pick up, so the stage starts from scratch."""
    import shutil

    from pamflow.stages import resume

    results, scene, infos, thermo = qs_run
    out = results / "tiny" / "compression"
    fp = resume.fingerprint((out / "deck.lmp").read_text(), out / "../equilibrate/final.restart")
    (out / resume.FINGERPRINT).write_text(json.dumps({"fingerprint": fp}) + "\n")
    shutil.copy(out / "final.restart", out / "checkpoint.a.restart")  # a mid-cycle checkpoint
    assert resume.resume_point(out, "compression", fp) is not None  # a loading cycle would
    assert resume.resume_point(out, "compression", fp, quasistatic=True) is None
    info = run_stage(scene, "compression", results, threads=1)
    assert info["resumed_from_step"] is None
    assert not (out / "deck.resume.lmp").exists()
    again = pd.read_csv(out / "thermo.csv")
    assert again["step"].iloc[-1] == thermo["step"].iloc[-1]  # the whole cycle, from step 0
    assert infos["compression"]["steps"] == info["steps"]
    assert not list(out.glob("qs.*.restart")) and not list(out.glob("checkpoint.*"))


CHILD = """
import sys
sys.path.insert(0, {repo!r})
from pamflow.config import load_scenes
from pamflow.stages.runner import run_stage
from tests.lammps.test_quasistatic import qs_config
run_stage(load_scenes(qs_config())["tiny"], "compression", {results!r}, threads=1)
"""


@pytest.fixture(scope="module")
def killed_qs(qs_run, tmp_path_factory):
    """The qs_run's compression again from the same settle, SIGKILLed (runner and LAMMPS,
    like a lost node) once the second loading increment has relaxed, then run again."""
    import os
    import shutil
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    results = qs_run[0]
    killed = tmp_path_factory.mktemp("killed")
    for stage in ("lattice", "equilibrate"):
        shutil.copytree(results / "tiny" / stage, killed / "tiny" / stage)
    repo = Path(__file__).resolve().parents[2]
    code = CHILD.format(repo=str(repo), results=str(killed))
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = killed / "tiny" / "compression"
    deadline = time.time() + 300
    while (not (out / "qs.load.2.restart").exists() and child.poll() is None
           and time.time() < deadline):
        time.sleep(0.01)
    assert child.poll() is None, "the stage ended before it could be killed"
    os.killpg(child.pid, signal.SIGKILL)
    child.wait()
    kept = sorted(p.name for p in out.glob("qs.*.restart"))
    info = run_stage(qs_run[1], "compression", killed, threads=1)
    return out, kept, info


def test_killed_quasistatic_stage_resumes_after_its_last_relaxed_increment(qs_run, killed_qs):
    _, _, infos, thermo = qs_run
    out, kept, info = killed_qs
    assert kept == ["qs.load.2.restart"]  # the previous increment's file went when it came
    relaxed = thermo[thermo["relaxed"] == 1]
    second = int(relaxed[relaxed["leg"] == 1]["step"].iloc[1])  # end of loading increment 2
    assert info["resumed_from_step"] == second
    assert info["steps"] == infos["compression"]["steps"]
    assert not list(out.glob("qs.*.restart")) and not (out / "checkpoint.json").exists()
    assert (out / "deck.resume.lmp").exists()


def test_resumed_quasistatic_stage_gives_the_same_series(qs_run, killed_qs):
    """Bit for bit: a straight run also sets its rigid bodies up anew at every `run` of its
    increment loops, and the restart holds the state in full precision, so reading the kept
    increment's state and running the next increment is the same computation (a continuous
    cycle resumed mid-run is not: tests/lammps/test_resume.py)."""
    _, _, _, thermo = qs_run
    out, _, info = killed_qs
    again = pd.read_csv(out / "thermo.csv")
    assert info["resumed_from_step"] < again["step"].iloc[-1]
    assert (again["relaxed"] == 1).sum() == 2 * INCREMENTS
    pd.testing.assert_frame_equal(thermo, again, check_exact=True)
