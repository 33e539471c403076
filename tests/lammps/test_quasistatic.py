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
from pamflow.lammps.restart_file import restart_timestep
from pamflow.stages.runner import run_stage
from tests.conftest import make_config, run_chain

pytestmark = pytest.mark.lammps

INCREMENTS = 4
KE = 1e-9  # J: loose (the tiny scene settles to 1e-9 J too)


def qs_config(changes: dict | None = None, **qs):
    """The tiny scene, quasi-static (`qs`: quasistatic keys), with make_config `changes`."""
    return make_config(**{"protocols.shear": None, "protocols.compression.quasistatic":
                          {"increments": INCREMENTS, "ke_per_ring": f"{KE} J", **qs},
                          **(changes or {})})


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
run_stage(load_scenes(qs_config({changes!r}))["tiny"], "compression", {results!r}, threads=1)
"""
# relaxing states kept every 500 steps: loading increment 2 relaxes for ~2.6e4 steps
KEEP_RELAXING = {"health.checkpoint_every": 500}


def _kill_and_rerun(qs_run, tmp_path_factory, name: str, until, changes: dict | None = None):
    """The qs_run's compression again from the same settle, SIGKILLed (runner and LAMMPS,
    like a lost node) once `until(out)` holds, then run again; the states kept at the kill
    (name: step)."""
    import os
    import shutil
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    results = qs_run[0]
    killed = tmp_path_factory.mktemp(name)
    for stage in ("lattice", "equilibrate"):
        shutil.copytree(results / "tiny" / stage, killed / "tiny" / stage)
    repo = Path(__file__).resolve().parents[2]
    code = CHILD.format(repo=str(repo), results=str(killed), changes=changes or {})
    child = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = killed / "tiny" / "compression"
    deadline = time.time() + 300
    while not until(out) and child.poll() is None and time.time() < deadline:
        time.sleep(0.01)
    assert child.poll() is None, "the stage ended before it could be killed"
    os.killpg(child.pid, signal.SIGKILL)
    child.wait()
    kept = {p.name: restart_timestep(p) for p in sorted(out.glob("qs.*.restart"))
            if p.name != "qs.partial.restart"}  # a torn one, being written at the kill
    scene = load_scenes(qs_config(changes))["tiny"]
    info = run_stage(scene, "compression", killed, threads=1)
    return out, kept, info


@pytest.fixture(scope="module")
def killed_qs(qs_run, tmp_path_factory):
    """Killed once the second loading increment has relaxed."""
    return _kill_and_rerun(qs_run, tmp_path_factory, "killed",
                           lambda out: (out / "qs.load.2.restart").exists())


@pytest.fixture(scope="module")
def killed_relaxing(qs_run, tmp_path_factory):
    """Killed while the second loading increment relaxes, once it kept a relaxing state."""
    return _kill_and_rerun(qs_run, tmp_path_factory, "killed_relaxing",
                           lambda out: any(out.glob("qs.load.2.relax.*.restart")),
                           changes=KEEP_RELAXING)


def test_killed_quasistatic_stage_resumes_after_its_last_relaxed_increment(qs_run, killed_qs):
    _, _, infos, thermo = qs_run
    out, kept, info = killed_qs
    assert list(kept) == ["qs.load.2.restart"]  # the previous increment's file went when it came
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


def test_killed_while_relaxing_resumes_in_the_relaxation(qs_run, killed_relaxing):
    """Killed mid-increment: the run continues from the relaxing state it kept, not from the
    last relaxed increment, and computes the same series bit for bit (the state is kept
    between two `run`s of the relaxation loop, after a check that reset the calm count, so
    the resumed loop is where the straight one was; the series rows end at the chunk ends)."""
    _, _, infos, thermo = qs_run
    out, kept, info = killed_relaxing
    names = list(kept)
    assert names[0] == "qs.load.1.restart" and len(names) == 2, names  # one relaxing state
    assert resume_qs_relax(names[1])[:2] == ("load", 2), names
    relaxed = thermo[thermo["relaxed"] == 1]
    first, second = (int(s) for s in relaxed[relaxed["leg"] == 1]["step"].iloc[:2])
    assert first < kept[names[1]] < second
    assert info["resumed_from_step"] == kept[names[1]]
    assert "Resumed in loading increment 2" in (out / "deck.resume.lmp").read_text()
    pd.testing.assert_frame_equal(thermo, pd.read_csv(out / "thermo.csv"), check_exact=True)
    assert info["steps"] == infos["compression"]["steps"]
    assert not list(out.glob("qs.*.restart")) and not (out / "checkpoint.json").exists()


def resume_qs_relax(name: str) -> tuple[str, int, int]:
    from pamflow.stages.resume import QS_RELAX

    m = QS_RELAX.fullmatch(name)
    assert m is not None, name
    return m.group(1), int(m.group(2)), int(m.group(3))
