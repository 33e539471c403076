"""`pamflow status` on a half-finished run: a stage done, one failed, one running then killed,
one out of date after a config edit, and stages not started, each shown as what it is.

Real Snakemake and LAMMPS on three one-cell J4 scenes (~1 min on 2 shared cores):
- `done`: settle and compression finish; then its compression rate is edited, so Snakemake
  (not pamflow) says the compression is out of date (params) and the settle is not;
- `capped`: its settle cannot reach a KE of 1e-30 J in 2000 steps and fails (health.json);
- `slow`: starts from `done`'s settle (same lattice and settle: shared), then runs a compression
  far too slow to finish; the status is taken while it runs (progress reports every second),
  and again after the whole run is SIGKILLed."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pamflow.cli import main
from pamflow.status import status
from tests.workflow.test_snakemake import snakemake, snakemake_cmd

pytestmark = pytest.mark.workflow

CONFIG = """
x-cell: &cell
  lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
scenes:
  done:
    <<: *cell
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
  capped:
    <<: *cell
    settle: {timestep: 5 us, check_every: 500, min_steps: 500, max_steps: 2000,
             ke_per_ring: 1e-30 J}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
  slow:
    <<: *cell
    protocols:
      compression: {strain: 0.05, rate: 0.001 cm/s, output_every: 1000}
"""
EDIT = ("compression: {strain: 0.05, rate: 20 cm/s", "compression: {strain: 0.05, rate: 10 cm/s")


def table(rows) -> dict[tuple[str, str], object]:
    return {(r.scene, r.stage): r for r in rows}


def wait_for(path: Path, text: str, timeout: float) -> None:
    end = time.time() + timeout
    while time.time() < end:
        if path.exists() and text in path.read_text(errors="replace"):
            return
        time.sleep(0.5)
    raise AssertionError(f"{text!r} not in {path} after {timeout} s")


@pytest.fixture(scope="module")
def half_finished(tmp_path_factory):
    wd = tmp_path_factory.mktemp("status")
    (wd / "run.yaml").write_text(CONFIG)
    targets = [f"results/{s}/compression/run.json" for s in ("done", "capped")]
    # targets before --configfile, which takes every argument after it
    proc = snakemake(wd, *targets, "-k", "--configfile", str(wd / "run.yaml"))
    assert proc.returncode != 0  # capped's settle fails, done finishes (-k)
    assert "not settled" in (wd / "logs" / "capped" / "equilibrate.log").read_text()
    edited = wd / "edited.yaml"
    edited.write_text(CONFIG.replace(*EDIT, 1))
    cmd = snakemake_cmd(wd, "results/slow/compression/run.json", "--configfile", str(edited),
                        cores=1)
    run = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           start_new_session=True,
                           env={**os.environ, "PAMFLOW_PROGRESS_EVERY": "1"})
    try:
        wait_for(wd / "logs" / "slow" / "compression.log", "stage compression: ", 180)
        running = subprocess.run([sys.executable, "-m", "pamflow.cli", "status",
                                  "--directory", str(wd), "--configfile", str(edited)],
                                 capture_output=True, text=True, timeout=300)
    finally:
        os.killpg(run.pid, signal.SIGKILL)  # the whole run, LAMMPS included, as a node loss
        run.wait()
    time.sleep(3)
    killed = status(wd, edited, stale_after=2)
    return wd, running, killed


def test_status_while_running_shows_every_state(half_finished):
    _, proc, _ = half_finished
    assert proc.returncode == 0, proc.stderr[-2000:]
    print(proc.stdout)  # the table as the README shows it (pytest -s)
    lines = {tuple(line.split()[:2]): line for line in proc.stdout.splitlines()[1:-1]}
    assert " done " in lines[("done", "equilibrate")]  # the rate edit does not touch it
    assert " out of date " in lines[("done", "compression")]
    assert "params changed" in lines[("done", "compression")]
    assert " failed " in lines[("capped", "equilibrate")]
    assert "not settled after 2000 steps" in lines[("capped", "equilibrate")]
    assert " not started " in lines[("capped", "compression")]
    row = lines[("slow", "compression")]
    assert " running " in row and "% done" in row and "ETA" in row and "strain" in row
    assert "1 running" in proc.stdout.splitlines()[-1]


def test_status_after_the_run_is_killed(half_finished):
    _, _, rows = half_finished
    t = table(rows)
    assert t[("slow", "compression")].state == "failed"
    assert "killed" in t[("slow", "compression")].detail
    assert "% done" in t[("slow", "compression")].detail  # its last progress report
    assert t[("slow", "equilibrate")].state == "done"  # done's settle, shared
    assert "shared" in t[("slow", "equilibrate")].detail
    assert t[("done", "equilibrate")].wall_s > 0  # from run.json
    assert t[("done", "compression")].state == "out of date"
    assert t[("capped", "equilibrate")].state == "failed"
    assert "running" not in {r.state for r in rows}


def test_status_of_a_bad_config_names_the_key(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(CONFIG.replace("mass: 10 g", "mass: 10 mm"))
    assert main(["status", "--directory", str(tmp_path), "--configfile", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "lattice.mass" in err and "not a mass" in err
