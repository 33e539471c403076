"""Which rings keep a settle or a quasi-static relax from ending: KE per ring at a checkpoint.

A settle ends when the *mean* kinetic energy per ring stays below ½ m (f g TDAMP)² (README
"Rest state"). In a large sample a few rings can hold the mean up. This reads the newest
checkpoint of a running or stopped settle (`checkpoint.a/b.restart` of its equilibrate
stage), writes its atoms with LAMMPS (`write_dump`), and prints: the mean KE per ring over
the threshold, the share of the KE the most energetic rings carry, what the mean would be
without them, and per ring its KE over the threshold, the residual force its drift speed
means (|v| / (g TDAMP), in ring weights), its centre, its height in the sample and its
number of links in the net. With both checkpoints readable it also tells creep from
rattle: per ring, how far its centre moved between the older and the newer checkpoint against
its speed times the time between them, and the cosine between its two velocities. A ring that
creeps (slides or tips under a steady unbalanced force) moves about |v| dt with its velocity
kept (cosine near 1); one that rattles moves much less than |v| dt and turns its velocity
round. Nothing is asserted; n = 1 (one or two checkpoints of one replica).

`--stage compression` reads a quasi-static compression's checkpoints instead, against its
increments' relax threshold (`quasistatic.ke_per_ring`, at the relax's TDAMP).

    python benchmarks/settle_tail_rings.py --config config/paper.yaml fig3_J4_r1 [--top 10]
    python benchmarks/settle_tail_rings.py --stage compression fig3_T6_qs_calm_fit_r2
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.config import load_config_file
from pamflow.lammps.run import lammps_command
from pamflow.layout import stage_dir
from pamflow.stages.health import CHECKPOINTS, last_checkpoint

DUMP_COLUMNS = ["id", "mol", "type", "mass", "x", "y", "z", "vx", "vy", "vz"]


def checkpoint_atoms(restart: Path) -> tuple[int, float, pd.DataFrame]:
    """The step and simulated time of a restart file and its atoms (ids, molecule, mass,
    position, velocity), via LAMMPS."""
    with tempfile.TemporaryDirectory() as tmp:
        deck = Path(tmp) / "dump.lmp"
        deck.write_text(
            "units           si\n"
            f"read_restart    {restart.resolve()}\n"
            f"write_dump      all custom atoms.dump {' '.join(DUMP_COLUMNS)} modify sort id\n"
            'print           "$(time:%.12g)" file time.txt\n'
        )
        subprocess.run(lammps_command(deck.name) + ["-log", "none", "-screen", "none"],
                       cwd=tmp, check=True)
        lines = (Path(tmp) / "atoms.dump").read_text().splitlines()
        time = float((Path(tmp) / "time.txt").read_text().split()[0])
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    start = lines.index(next(ln for ln in lines if ln.startswith("ITEM: ATOMS"))) + 1
    return step, time, pd.DataFrame(np.loadtxt(lines[start:]), columns=DUMP_COLUMNS)


def ring_table(atoms: pd.DataFrame, g: float, tdamp: float, links: pd.Series) -> pd.DataFrame:
    """Per ring: mass, KE (translation + rotation, from the atoms), centre and drift force."""
    atoms = atoms.assign(ke=0.5 * atoms["mass"] * (atoms[["vx", "vy", "vz"]] ** 2).sum(axis=1))
    for c in ("x", "y", "z", "vx", "vy", "vz"):
        atoms[c + "m"] = atoms[c] * atoms["mass"]
    per = atoms.groupby(atoms["mol"].astype(int)).sum(numeric_only=True)
    out = pd.DataFrame({"mass_kg": per["mass"], "ke_J": per["ke"]})
    for c in ("x", "y", "z"):
        out[c + "_mm"] = 1e3 * per[c + "m"] / per["mass"]
    speed = np.sqrt(sum((per[f"v{c}m"] / per["mass"]) ** 2 for c in "xyz"))
    out["drift_force_per_weight"] = speed / (g * tdamp)
    out["links"] = links.reindex(out.index).to_numpy()
    for c in "xyz":
        out[f"v{c}"] = per[f"v{c}m"] / per["mass"]
    return out


def creep_or_rattle(old: pd.DataFrame, new: pd.DataFrame, dt: float) -> pd.DataFrame:
    """Per ring: centre displacement between two checkpoints dt apart over its mean speed
    times dt (about 1 for creep, << 1 for rattle), and the cosine between its velocities."""
    move = 1e-3 * np.sqrt(sum((new[f"{c}_mm"] - old[f"{c}_mm"]) ** 2 for c in "xyz"))
    v_old = np.sqrt(sum(old[f"v{c}"] ** 2 for c in "xyz"))
    v_new = np.sqrt(sum(new[f"v{c}"] ** 2 for c in "xyz"))
    dot = sum(old[f"v{c}"] * new[f"v{c}"] for c in "xyz")
    return pd.DataFrame({"move_um": 1e6 * move,
                         "move_over_v_dt": move / (0.5 * (v_old + v_new) * dt),
                         "cos_v": dot / (v_old * v_new),
                         "dz_um": 1e3 * (new["z_mm"] - old["z_mm"])})


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/paper.yaml")
    ap.add_argument("--results", default="results")
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--stage", choices=("equilibrate", "compression"), default="equilibrate")
    ap.add_argument("scene")
    args = ap.parse_args()
    scene = load_config_file(Path(args.config))[args.scene]
    out = stage_dir(args.results, args.scene, args.stage)
    newest = last_checkpoint(out)
    if newest is None:
        raise SystemExit(f"no checkpoint in {out}: the stage has not written one yet")
    restart = out / newest
    relax = scene.settle
    tdamp = relax.damping
    if args.stage == "compression":
        relax = scene.protocols["compression"].quasistatic
        if relax is None:
            raise SystemExit(f"{args.scene}: its compression is not quasi-static (no relax)")
        tdamp = relax.damping or scene.dynamics.damping
    g, f, threshold = scene.gravity.g, relax.residual_force, relax.ke_per_ring
    rings_csv = pd.read_csv(stage_dir(args.results, args.scene, "lattice") / "rings.csv",
                            index_col="ring")
    links = rings_csv["neighbours"].astype(str).str.split().str.len()
    try:
        step, time, atoms = checkpoint_atoms(restart)
    except subprocess.CalledProcessError:  # caught mid-write by the running settle
        restart = next(out / n for n in CHECKPOINTS if n != newest)
        step, time, atoms = checkpoint_atoms(restart)
    rings = ring_table(atoms, g, tdamp, links)
    older = None
    other = next(out / n for n in CHECKPOINTS if out / n != restart)
    if other.exists():
        try:
            o_step, o_time, o_atoms = checkpoint_atoms(other)
            if o_step < step:
                older = (o_step, creep_or_rattle(ring_table(o_atoms, g, tdamp, links), rings,
                                                 time - o_time), time - o_time)
        except subprocess.CalledProcessError:
            pass
    pts = rings["ke_J"].sort_values(ascending=False)
    zlo, zhi = rings["z_mm"].min(), rings["z_mm"].max()
    print(f"{args.scene}, {args.stage}: checkpoint {restart.name} at step {step}, {len(rings)} "
          f"rings, threshold {threshold:.3g} J (f = {f}, TDAMP {tdamp * 1e6:g} us)")
    print(f"mean KE per ring {pts.mean():.3g} J = {pts.mean() / threshold:.2f} x threshold; "
          f"{(pts > threshold).sum()} rings above it")
    for k in (1, 4, 10):
        share = pts.iloc[:k].sum() / pts.sum()
        rest = pts.iloc[k:].mean() / threshold
        print(f"  top {k:2d} rings carry {100 * share:5.1f} % of the KE; "
              f"the other {len(pts) - k} average {rest:.2f} x threshold")
    extra = ""
    if older is not None:
        print(f"since the checkpoint at step {older[0]} ({older[2]:.3g} s earlier): move = its "
              "centre's displacement, move/(v dt) ~ 1 and cos(v) ~ 1 for creep, << 1 for rattle")
        extra = f" {'move (um)':>9} {'move/(v dt)':>11} {'cos(v)':>6} {'dz (um)':>8}"
    print(f"{'ring':>5} {'KE/thr':>8} {'force/weight':>12} {'links':>5} "
          f"{'centre x, y, z (mm)':>24} {'height in sample':>16}{extra}")
    for ring in pts.index[: args.top]:
        r = rings.loc[ring]
        line = (f"{ring:5d} {r['ke_J'] / threshold:8.1f} {r['drift_force_per_weight']:12.3f} "
                f"{int(r['links']):5d} {r['x_mm']:8.2f}{r['y_mm']:8.2f}{r['z_mm']:8.2f} "
                f"{(r['z_mm'] - zlo) / (zhi - zlo):16.2f}")
        if older is not None:
            c = older[1].loc[ring]
            line += (f" {c['move_um']:9.1f} {c['move_over_v_dt']:11.2f} {c['cos_v']:6.2f}"
                     f" {c['dz_um']:8.1f}")
        print(line)


if __name__ == "__main__":
    main()
