"""LAMMPS MSM for the charged rings' Coulomb sum: its error and cost against the all-pairs sum.

A charged `sites` step is ~95 % all-pairs site-site Coulomb (benchmarks/charge_step_ratio.py),
and MSM (`kspace_style msm`) is the LAMMPS solver for a non-periodic box that would replace it
by short-range pairs and a grid. MSM refuses a system with a net charge, and a PAM's charges all
have one sign, so this adds one neutralising point charge -Q at the sample centre and removes
its field again with `fix efield` (its analytic Coulomb field, atom-style variables): what is
left of it is MSM's own error on that charge's field.

On a charged run's sites (sites.data of its charge stage: the settled sample's rings) it
computes, once with `coul/cut` over all pairs (the decks' model) and once per MSM setting, the
net Coulomb force and torque on every ring (intra-ring pairs excluded like in the decks), and
prints their RMS relative errors and the wall time of the force evaluation per step (atoms held
still, `run N`), all settings in one run. The all-pairs reference is first checked against an
independent direct sum in numpy (`pamflow.electrostatics.ring_forces_torques`) on the same
sites. Nothing is asserted.

    python benchmarks/coulomb_msm.py --sites results/fig3_J4_charged_r2/charge/sites.data \
        [--cutoff 0.005 0.01 0.015] [--grid 32 64 128] [--order 8] [--steps 50] [--msm-steps 2]
"""

from __future__ import annotations

import argparse
import itertools
import re
import tempfile
from pathlib import Path

import numpy as np

from pamflow.electrostatics import (
    COULOMB_K,
    LAMMPS_SI_COULOMB_K,
    ring_forces_torques,
    ring_major,
)
from pamflow.lammps.data_file import read_data_atoms
from pamflow.lammps.effects import neighbour_lines
from pamflow.lammps.run import run_deck


def sample_centre_and_charge(sites: Path) -> tuple[np.ndarray, float]:
    """The mean position and total charge of the sites."""
    _, _, charges, xyz = read_data_atoms(sites)
    return xyz.mean(axis=0), float(charges.sum())


def deck(sites: str, centre: np.ndarray, qtot: float, msm: tuple[float, int, int] | None,
         steps: int) -> str:
    """Sites only (the Coulomb sum does not see the surface points), forces dumped, then timed."""
    cx, cy, cz = centre
    lines = ["units si", "atom_style full", "boundary f f f",
             f"read_data {sites} extra/atom/types 1", "mass * 1e-10",
             f"create_atoms 3 single {cx} {cy} {cz}", "group sites type 2", "group neut type 3",
             f"set group neut charge {-qtot if msm else 0.0}"]
    if msm is None:
        lines += ["pair_style coul/cut 0.2", "pair_coeff * *"]
    else:
        rc, mesh, order = msm
        lines += [f"pair_style coul/msm {rc}", "pair_coeff * *", "pair_modify table 0",
                  "kspace_style msm 1e-4",
                  f"kspace_modify mesh {mesh} {mesh} {mesh} order {order} cutoff/adjust no"]
        for ax, c in zip("xyz", centre, strict=True):
            lines.append(f"variable d{ax} atom {ax}-({c})")
        lines.append("variable r3 atom (v_dx*v_dx+v_dy*v_dy+v_dz*v_dz)^1.5")
        for ax in "xyz":  # minus the field of the neutraliser: + k Q (r - c) / |r - c|^3
            lines.append(f"variable e{ax} atom {LAMMPS_SI_COULOMB_K}*{qtot}*v_d{ax}/v_r3")
        lines.append("fix unneutralise sites efield v_ex v_ey v_ez")
    # the decks' neighbour settings; all pairs need ghosts out past the 0.2 m cutoff
    lines += [*neighbour_lines(0.0002, 0.21 if msm is None else None, many_pairs=True), "run 0",
              "write_dump sites custom forces.txt id mol x y z fx fy fz q modify sort id "
              "format float %.17g",
              f"run {steps} pre no post no", "print PAMFLOW_DONE"]
    return "\n".join(lines) + "\n"


def per_ring(dump: Path) -> tuple[np.ndarray, np.ndarray]:
    """Net force and torque (about the ring's site centroid) per ring from a dump of the sites."""
    a = np.loadtxt(dump, skiprows=9)
    mol = a[:, 1].astype(int)
    n = np.bincount(mol)
    sums = np.stack([np.bincount(mol, a[:, 2 + k]) for k in range(3)], 1)
    centre = sums / np.maximum(n, 1)[:, None]
    tq = np.cross(a[:, 2:5] - centre[mol], a[:, 5:8])
    force = np.stack([np.bincount(mol, a[:, 5 + k]) for k in range(3)], 1)
    torque = np.stack([np.bincount(mol, tq[:, k]) for k in range(3)], 1)
    return force[n > 0], torque[n > 0]


def direct_sum(dump: Path) -> tuple[np.ndarray, np.ndarray]:
    """Net force and torque per ring from the dumped sites' positions and charges, summed in
    numpy over all pairs of sites on distinct rings: the oracle for LAMMPS' coul/cut."""
    a = np.loadtxt(dump, skiprows=9)
    order, per = ring_major(a[:, 1])
    a = a[order]
    centres = a[:, 2:5].reshape(-1, per, 3).mean(axis=1)
    return ring_forces_torques(a[:, 2:5], per, a[:, 8], centres)


def rms_rel(x: np.ndarray, ref: np.ndarray) -> float:
    return float(np.sqrt(((x - ref) ** 2).sum(1).mean() / (ref**2).sum(1).mean()))


def run(workdir: Path, text: str, steps: int) -> tuple[np.ndarray, np.ndarray, float]:
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "deck.lmp").write_text(text)
    run_deck(workdir, threads=1)
    loops = re.findall(r"^Loop time of (\S+) on \d+ procs for (\d+) steps",
                       (workdir / "log.lammps").read_text(), re.M)
    seconds = float(loops[-1][0])
    return (*per_ring(workdir / "forces.txt"), 1e3 * seconds / steps)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", type=Path, required=True)
    ap.add_argument("--cutoff", type=float, nargs="+", default=[0.005, 0.01, 0.015])
    ap.add_argument("--grid", type=int, nargs="+", default=[32, 64])
    ap.add_argument("--order", type=int, default=8)
    ap.add_argument("--steps", type=int, default=50, help="timed evaluations, all pairs")
    ap.add_argument("--msm-steps", type=int, default=2, help="timed evaluations per MSM setting")
    ap.add_argument("--workdir", type=Path, default=None)
    args = ap.parse_args()
    top = args.workdir or Path(tempfile.mkdtemp(prefix="coulomb_msm_"))
    centre, qtot = sample_centre_and_charge(args.sites)
    sites = str(args.sites.resolve())
    f0, t0, ms0 = run(top / "allpairs", deck(sites, centre, qtot, None, args.steps), args.steps)
    print(f"{args.sites}: {len(f0)} rings, total charge {qtot:.4g} C; coul/cut over all pairs "
          f"{ms0:.1f} ms per force evaluation")
    fn, tn = direct_sum(top / "allpairs" / "forces.txt")
    k = LAMMPS_SI_COULOMB_K / COULOMB_K  # LAMMPS' qqr2e (units si) against 1/(4 pi eps0)
    print(f"coul/cut against a numpy direct sum over the same pairs: ring force "
          f"{rms_rel(f0, fn):.1e}, ring torque {rms_rel(t0, tn):.1e} (RMS rel.); with LAMMPS' "
          f"Coulomb constant {LAMMPS_SI_COULOMB_K:g}: {rms_rel(f0, k * fn):.1e}, "
          f"{rms_rel(t0, k * tn):.1e}", flush=True)
    print("| MSM cutoff (mm) | grid | order | ring force error (RMS rel.) | ring torque error "
          "(RMS rel.) | ms per evaluation | x all pairs |")
    print("|---|---|---|---|---|---|---|")
    for rc, mesh in itertools.product(args.cutoff, args.grid):
        name = f"msm_rc{rc}_m{mesh}"
        msm = (rc, mesh, args.order)
        f, t, ms = run(top / name, deck(sites, centre, qtot, msm, args.msm_steps), args.msm_steps)
        print(f"| {rc * 1e3:g} | {mesh}^3 | {args.order} | {rms_rel(f, f0):.2e} | "
              f"{rms_rel(t, t0):.2e} | {ms:.0f} | {ms / ms0:.0f} |", flush=True)


if __name__ == "__main__":
    main()
