"""Measure what the first step of an actuation adds to the ring forces, per drag.

Builds a scene's lattice (optionally cut to one box of cells), settles it for a few steps
with pamflow's equilibrate deck, then runs the start of its actuation deck (charges on)
three ways and compares the ring forces and torques LAMMPS holds after the setup (what the
first half-step integrates):

- `none`: `fix rigid/small molecule`, no drag: the per-atom force sums, the reference;
- `keyword`: `fix rigid/small molecule langevin 0 0 TDAMP seed` (pamflow before issue 15);
- `viscous`: pamflow's drag, `fix viscous m/TDAMP` + `fix rigid/small molecule`.

At the setup the ring velocities are those of the settled state; a drag adds -M v/TDAMP
to them, but the keyword's own drag is not applied at the setup (its array is filled from the
first step on), so every `keyword` component must equal `none` exactly: any difference is
what its per-body array held. Then one step, and the fastest point of each. With
`--perturb N` glibc's MALLOC_PERTURB_=N fills every new allocation with the byte ~N.

    python benchmarks/rigid_langevin_setup.py --config config/paper.yaml --scene T_shape
    python benchmarks/rigid_langevin_setup.py --config config/paper.yaml --scene T_shape \\
        --box 0 0 0 1 1 1 --perturb 165
"""

from __future__ import annotations

import argparse
import os
import subprocess
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
from timing import short_deck  # benchmarks/timing.py

from pamflow.config import contact_omega, load_config_file
from pamflow.lammps.run import lmp_executable
from pamflow.lattice_files import build_lattice_files
from pamflow.layout import stage_dir
from pamflow.scene import Scene
from pamflow.stages.runner import prepare_stage

DIAGNOSTICS = """
# diagnostics: ring force and torque after the setup, then one step
compute         rl all rigid/local rings mol fx fy fz tqx tqy tqz inertiax inertiay inertiaz
dump            rl all local 1 rigid.dump c_rl[*]
dump_modify     rl format float %.17g
variable        v2 atom vx*vx+vy*vy+vz*vz
compute         v2max points reduce max v_v2
# the other suspects at the start: closest point pair, largest pair and per-atom force
compute         pf points pair/local dist force
compute         pfext all reduce min c_pf[1] inputs local
compute         pfmax all reduce max c_pf[2] inputs local
variable        fa2 atom fx*fx+fy*fy+fz*fz
compute         fa2max points reduce max v_fa2
thermo_style    custom step c_v2max c_pfext c_pfmax c_fa2max
thermo_modify   lost ignore format float %.17g
thermo          1
run             1
"""


def stage_deck(scene: Scene, stage: str, res: Path, steps: int | None) -> Path:
    """Write `stage`'s deck for `scene` under res (cut to `steps` steps, or up to its run)."""
    deck, files = prepare_stage(scene, stage, res)
    text = short_deck(deck, steps if steps is not None else 0)
    if steps is None:  # everything up to the run: set-up only
        text = text[: text.index("\nrun 0")]
    (files.out / "deck.lmp").write_text(text + "\n")
    return files.out


def lammps(workdir: Path, deck: str, perturb: int | None) -> str:
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if perturb is not None:
        env["MALLOC_PERTURB_"] = str(perturb)
    subprocess.run(["nice", "-n", "10", lmp_executable(), "-in", deck, "-log", "diag.log",
                    "-nocite"], cwd=workdir, env=env, capture_output=True, text=True)
    return (workdir / "diag.log").read_text()


def setup_rows(path: Path) -> np.ndarray:
    """Rows of the first (setup) frame of the rigid/local dump, by ring id."""
    frame = path.read_text().split("ITEM: TIMESTEP")[1].strip().splitlines()[8:]
    rows = np.array([[float(x) for x in ln.split()] for ln in frame])
    return rows[np.argsort(rows[:, 0])]


def setup_forces(path: Path) -> np.ndarray:
    """Ring id, force and torque (the body's fcm and torque) after the setup."""
    return setup_rows(path)[:, :7]


def forces_inertia(path: Path) -> np.ndarray:
    """The rings' principal moments of inertia (kg m^2) as rigid/small computed them."""
    return setup_rows(path)[:, 7:10]


def eq1_force(scene: Scene, r: float) -> float:
    """Eq. 1's force 12 eps sigma^12 / r^13 at r < sigma (0 beyond)."""
    c = scene.contact
    return 12 * c.epsilon * c.sigma**12 / r**13 if r < c.sigma else 0.0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default="config/paper.yaml")
    p.add_argument("--scene", default="T_shape")
    p.add_argument("--box", type=int, nargs=6, help="keep one box of cells (lo hi)")
    p.add_argument("--settle-steps", type=int, default=100)
    p.add_argument("--perturb", type=int)
    args = p.parse_args()
    scene = load_config_file(args.config)[args.scene]
    if args.box:
        box = (tuple(args.box[:3]), tuple(args.box[3:]))
        scene = replace(scene, lattice=replace(scene.lattice, boxes=(box,)))
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(tmp)
        rep = build_lattice_files(scene, stage_dir(res, scene.name, "lattice"))
        print(f"{scene.name}: {rep['rings']} rings x {rep['points_per_ring']} points, "
              f"contact {scene.contact.law}, settle {args.settle_steps} steps "
              f"({scene.for_stage('equilibrate').contact.law}), perturb {args.perturb}")
        eq = stage_deck(scene, "equilibrate", res, args.settle_steps)
        lammps(eq, "deck.lmp", None)
        act = stage_deck(scene, "actuation", res, None)
        base = (act / "deck.lmp").read_text()
        drag = next(ln for ln in base.splitlines() if ln.startswith("fix             drag"))
        tdamp = scene.damping("actuation")
        variants = {
            "none": base.replace(drag + "\n", ""),
            "keyword": base.replace(drag + "\n", "").replace(
                "rigid/small molecule", f"rigid/small molecule langevin 0 0 {tdamp:g} 12349"),
            "viscous": base,
        }
        forces, vmax = {}, {}
        for name, text in variants.items():
            (act / f"{name}.lmp").write_text(text + DIAGNOSTICS)
            log = lammps(act, f"{name}.lmp", args.perturb)
            forces[name] = setup_forces(act / "rigid.dump")
            steps = [ln.split() for ln in log.splitlines()
                     if ln.split()[:1] in (["0"], ["1"]) and len(ln.split()) == 5]
            if name == "none":
                rmin, fpair, fatom = (float(x) for x in steps[0][2:])
                inertia = forces_inertia(act / "rigid.dump")
                sigma = scene.contact.sigma
                omega = contact_omega(scene)
                dt = scene.timestep("actuation")
                closest = (f"closest point pair {rmin:.6g} m = {rmin / sigma:.4f} sigma (Eq. 1 "
                           f"force there {eq1_force(scene, rmin):.4g} N); largest pair force "
                           f"{fpair:.4g} N" if rmin < sigma else "no point pair within sigma")
                print(f"  start: {closest}; per-atom force {fatom ** 0.5:.4g} N at most; ring "
                      f"inertia {inertia.min():.4g} .. {inertia.max():.4g} kg m^2; "
                      f"dt/TDAMP {dt / tdamp:.3g}; omega dt ring {omega['ring'] * dt:.3g}, "
                      f"wall {omega['wall'] * dt:.3g}")
            # reduce max skips NaN: all-NaN speeds leave its start value, a negative number
            vmax[name] = [float(s[1]) ** 0.5 if float(s[1]) >= 0 else float("nan")
                          for s in steps]
            err = [ln for ln in log.splitlines() if ln.startswith("ERROR")]
            print(f"  {name:8s} max point speed at step 0, 1: "
                  + ", ".join(f"{v:.6g}" for v in vmax[name]) + " m/s"
                  + (f"  ({err[0]})" if err else ""))
        ref, kw = forces["none"][:, 1:], forces["keyword"][:, 1:]
        bad = ~(kw == ref)
        rings = sorted({int(forces["none"][i, 0]) for i in np.argwhere(bad)[:, 0]})
        diff = np.abs(kw - ref)[bad & np.isfinite(kw)]
        print(f"  keyword vs none after the setup: {int(bad.sum())} of {bad.size} force/torque "
              f"components differ, on rings {rings}; {int((~np.isfinite(kw)).sum())} NaN/inf; "
              f"largest finite difference {diff.max() if diff.size else 0:.6g}")


if __name__ == "__main__":
    main()
