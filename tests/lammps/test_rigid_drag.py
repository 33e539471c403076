"""The rings' drag: no uninitialised memory in the first step, the physics of -m v / TDAMP.

`fix rigid/small ... langevin` (LAMMPS 22 Jul 2025 U4) adds a per-body array it has not
yet written to the ring forces and torques of the first step: heap leftovers, which gave
NaN velocities on the paper T-shape with Eq. 1 (README "Electrostatic actuation",
docs/lammps_bug/README.md). pamflow's drag is `fix viscous` instead. glibc's MALLOC_PERTURB_
fills every new allocation with one byte pattern, so a read of unwritten memory shows the
same way on every run (1.78e127 for 165), not only when the heap happens to hold a NaN.
"""

from __future__ import annotations

import math
import os
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pamflow.config import load_config_file
from pamflow.lammps.deck import Block, Deck
from pamflow.lammps.run import lmp_executable
from pamflow.lattice_files import build_lattice_files
from pamflow.layout import stage_dir
from pamflow.scene import ActuationSpec, Scene
from pamflow.stages.runner import prepare_stage

pytestmark = pytest.mark.lammps

REPO = Path(__file__).resolve().parents[2]
REPRODUCER = REPO / "docs" / "lammps_bug" / "rigid_small_langevin_setup.lmp"
PERTURB = "165"  # MALLOC_PERTURB_: new memory filled with 0x5a bytes, 1.78e127 as a double


def lmp(workdir: Path, deck: str, *args: str, perturb: bool = True) -> tuple[int, str]:
    """Run LAMMPS on one thread (MALLOC_PERTURB_ set); return its exit code and its log."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if perturb:
        env["MALLOC_PERTURB_"] = PERTURB
    proc = subprocess.run([lmp_executable(), "-in", deck, "-log", "test.log", "-nocite", *args],
                          cwd=workdir, env=env, capture_output=True, text=True, timeout=300)
    return proc.returncode, (workdir / "test.log").read_text() + proc.stdout


def printed(log: str, key: str) -> list[float]:
    line = next(ln for ln in log.splitlines() if ln.startswith(key + " "))
    return [float(x) for x in line.split()[1:]]


def test_the_lammps_reproducer_still_reads_unwritten_memory(tmp_path):
    """Two 3-atom bodies, no force at all: the setup's body forces must be 0. If this fails
    because they are 0 with `langevin` too, LAMMPS fixed it (and the keyword could return)."""
    _, with_keyword = lmp(tmp_path, str(REPRODUCER), "-var", "lang", "yes")
    _, without = lmp(tmp_path, str(REPRODUCER), "-var", "lang", "no")
    assert printed(without, "BODY_FT_MAX") == [0.0] * 6
    assert min(printed(with_keyword, "BODY_FT_MAX")) > 1e120  # the 0x5a... fill, as forces
    assert "Lost atoms" in with_keyword  # and the first step integrates it


def t_shape_lattice(tmp_path: Path) -> Scene:
    """The paper T-shape (config/paper.yaml) cut to one J4 cell: 6 of its rings, built."""
    scene = load_config_file(REPO / "config" / "paper.yaml")["T_shape"]
    scene = replace(scene, lattice=replace(scene.lattice, boxes=(((0, 0, 0), (1, 1, 1)),)))
    build_lattice_files(scene, stage_dir(tmp_path, scene.name, "lattice"))
    return scene


def t_shape_rings(tmp_path: Path, settle_steps: int = 100) -> tuple[Scene, Path]:
    """The paper T-shape's rings (R 6.2 mm, d 3.7 mm, 952 points, 2 g, Eq. 1, 1 uC per ring
    on 12 sites), one J4 cell of them (6 rings), settled `settle_steps` steps (wca); returns
    the scene and the folder of its actuation deck (20 steps)."""
    scene = t_shape_lattice(tmp_path)
    assert scene.contact.law == "eq1"
    act = replace(scene.protocols["actuation"], duration=20e-6, output_every=10,
                  dump_every=10)
    assert isinstance(act, ActuationSpec)
    scene = replace(scene, protocols={"actuation": act})
    eq = write_deck(scene, "equilibrate", tmp_path, settle_steps)
    rc, log = lmp(eq, "deck.lmp", perturb=False)
    assert rc == 0 and "PAMFLOW_DONE" in log
    return scene, write_deck(scene, "actuation", tmp_path)


def write_deck(scene: Scene, stage: str, results: Path, steps: int | None = None) -> Path:
    """The stage's real deck in its folder; with `steps`, its runs cut to one run of that many
    steps (a settle loop would run to its threshold)."""
    deck, files = prepare_stage(scene, stage, results)
    if steps is not None:
        runs = [i for i, b in enumerate(deck.blocks) if any(
            ln.split()[:1] == ["run"] or ' "run ' in ln for ln in b.lines if ln.strip())]
        deck = Deck(list(deck.header), deck.blocks[: runs[0]]
                    + [Block("Cut: a fixed number of steps", [f"run {steps}"])]
                    + deck.blocks[runs[-1] + 1:])
    speed = 'print           "VMAX $(v_vmax)"'  # the health block's fastest point, m/s
    text = deck.render().replace('print           "PAMFLOW_DONE"', speed + "\n"
                                 'print           "PAMFLOW_DONE"')
    (files.out / "deck.lmp").write_text(text)
    return files.out


def test_paper_t_shape_rings_start_their_actuation_with_finite_bounded_speeds(tmp_path):
    """Six of the paper T-shape's rings, Eq. 1, charges on: 20 steps of pamflow's actuation
    deck stay finite and slow (they start at ~0.6 m/s from the short settle; the health
    monitor's limit is 56 m/s); the same deck with the old `langevin` keyword does not."""
    _, act = t_shape_rings(tmp_path)
    rc, log = lmp(act, "deck.lmp")
    assert rc == 0 and "PAMFLOW_DONE" in log, log[-2000:]
    (vmax,) = printed(log, "VMAX")
    assert math.isfinite(vmax) and 0 < vmax < 5.0
    old = (act / "deck.lmp").read_text()
    drag = next(ln for ln in old.splitlines() if ln.startswith("fix             drag"))
    old = old.replace(drag + "\n", "").replace(
        "rigid/small molecule", "rigid/small molecule langevin 0 0 1e-05 12349")
    (act / "old.lmp").write_text(old)
    rc_old, log_old = lmp(act, "old.lmp")
    assert rc_old != 0 and "ERROR" in log_old  # stopped: NaN/huge positions or speeds


def one_ring_deck(lattice_data: Path, drag: str, motion: str, n: int, dt: float) -> str:
    """One free ring of the lattice (no contact, no gravity) moving with `motion` (a
    velocity command), `drag` lines, and its rotational energy and x velocity after the
    setup and after n steps."""
    return "\n".join([
        "units si", "atom_style full", "atom_modify map array", "boundary f f f",
        f"read_data {lattice_data}",
        "group keep molecule 1", "group gone subtract all keep", "delete_atoms group gone",
        "pair_style zero 0.001", "pair_coeff * *", "comm_modify cutoff 0.03",
        "variable cx equal xcm(all,x)", "variable cy equal xcm(all,y)",
        "variable cz equal xcm(all,z)",
        "variable vx atom 500*(z-v_cz)-700*(y-v_cy)", "variable vy atom 700*(x-v_cx)-300*(z-v_cz)",
        "variable vz atom 300*(y-v_cy)-500*(x-v_cx)", motion, *drag.split("\n"),
        "compute ker all erotate/rigid rings", "variable vcx equal vcm(all,x)",
        f"timestep {dt!r}", "thermo_style custom step c_ker v_vcx", f"thermo {n}",
        "run 0", 'print "STATE $(c_ker:%.15g) $(v_vcx:%.15g)"',
        f"run {n}", 'print "STATE $(c_ker:%.15g) $(v_vcx:%.15g)"', ""])


SPIN = "velocity all set v_vx v_vy v_vz"  # omega = (300, 500, 700) rad/s, tilted to the ring
GLIDE = "velocity all set 1.0 0.5 0.2"  # m/s


def ring_states(tmp_path: Path, scene: Scene, drag: str, motion: str, n: int, dt: float,
                perturb: bool = False) -> list[list[float]]:
    lattice = stage_dir(tmp_path, scene.name, "lattice") / "lattice.data"
    (tmp_path / "ring.lmp").write_text(one_ring_deck(lattice, drag, motion, n, dt))
    env_perturb = "255" if perturb else None  # 255: new memory zero-filled
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if env_perturb:
        env["MALLOC_PERTURB_"] = env_perturb
    proc = subprocess.run([lmp_executable(), "-in", "ring.lmp", "-log", "ring.log", "-nocite"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    log = (tmp_path / "ring.log").read_text()
    assert proc.returncode == 0, log[-2000:]
    return [[float(x) for x in ln.split()[1:]] for ln in log.splitlines()
            if ln.startswith("STATE ")]


def test_the_viscous_drag_stops_a_spinning_ring_at_the_rate_one_over_tdamp(tmp_path):
    """A free ring spinning about a tilted axis: with dL/dt = -L/TDAMP its rotational energy
    falls as exp(-2t/TDAMP) whatever the axis (velocity Verlet: to O(dt/TDAMP))."""
    scene = t_shape_lattice(tmp_path)
    tdamp, dt, n = 1e-4, 1e-6, 100
    drag = f"fix drag all viscous {scene.lattice.mass / scene.lattice.points / tdamp!r}\n" \
           "fix rings all rigid/small molecule"
    (e0, _), (e1, _) = ring_states(tmp_path, scene, drag, SPIN, n, dt)
    assert e1 / e0 == pytest.approx(np.exp(-2 * n * dt / tdamp), rel=2 * dt / tdamp)


@pytest.mark.parametrize("motion", [SPIN, GLIDE])
def test_the_viscous_drag_integrates_like_the_keyword_after_the_first_step(tmp_path, motion):
    """The keyword with its array zeroed (MALLOC_PERTURB_=255) against `fix viscous`: the
    ratio of their speeds is the same after 100 and 300 steps (to 1e-6), i.e. they differ
    only in the first half-step, where the keyword has no drag yet (a factor 1 - dt/2TDAMP
    in speed)."""
    scene = t_shape_lattice(tmp_path)
    tdamp, dt = 1e-4, 1e-6
    viscous = f"fix drag all viscous {scene.lattice.mass / scene.lattice.points / tdamp!r}\n" \
              "fix rings all rigid/small molecule"
    keyword = f"fix rings all rigid/small molecule langevin 0 0 {tdamp!r} 12349"
    col = 0 if motion == SPIN else 1  # rotational energy, or the x velocity
    ratios = []
    for n in (100, 300):
        v = ring_states(tmp_path, scene, viscous, motion, n, dt)[1][col]
        k = ring_states(tmp_path, scene, keyword, motion, n, dt, perturb=True)[1][col]
        ratios.append(v / k)
    power = 2 if motion == SPIN else 1  # energy ~ speed^2
    assert ratios[0] == pytest.approx((1 - dt / (2 * tdamp)) ** power, rel=1e-4)
    assert ratios[1] == pytest.approx(ratios[0], rel=1e-6)
