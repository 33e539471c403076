"""Coulomb every N contact steps (LAMMPS rRESPA): cost and error on a charged paper lattice.

A charged `sites` compression step is ~90 % Coulomb pair time (benchmarks/charge_step_ratio.py):
all site pairs within the 20 cm cutoff, every step, although the Coulomb force changes on the
time scale of ring motion, not of a contact. `run_style respa 2 N hybrid 1 2` integrates the
contacts, walls and drag every step dt (inner level) and evaluates coul/cut once per N steps
(outer level, step N dt; impulse multiple time stepping). This takes the scene's real
compression deck (default fig3_J4_charged_r1 of config/paper.yaml, 162 rings, 12 sites per
ring, after a short settle and charge relax), rewrites it into each variant, and runs each for
the same simulated time side by side in one process tree:

  every1     the deck as pamflow writes it (the reference)
  every<N>   rRESPA, Coulomb every N steps (counts and run lengths in outer steps, / N)
  dt/2       every1 at half the timestep: the size of an accepted timestep error

and the uncharged twin's compression deck for the ratio. It prints, per variant: ms per
contact step and the ratio to the uncharged step; and against every1 after the same simulated
time: the RMS difference of the surface points' positions, beside the RMS distance they moved
in every1 (the motion the difference is a part of). The run is chaotic, so differences grow
with time from any perturbation; compare every<N> with dt/2, not with 0. Nothing is asserted.

The every<N> positions are not an integration error to judge: LAMMPS' rigid-body fixes
integrate a wrong force under rRESPA, (F_outer - F_inner) / (2N) (docs/lammps_bug/README.md,
tests/lammps/test_rigid_respa.py), which is why the difference falls with N. The costs stand.

    python benchmarks/coulomb_respa.py [--scene fig3_J4_charged_r1] [--every 4 10]
                                       [--steps 3000] [--prep 200] [--threads 1] [--workdir D]
"""

from __future__ import annotations

import argparse
import re
import shutil
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
from timing import breakdown, ms_per_step, prepare_charged_twins, short_deck, time_stage

from pamflow.config import load_config_file
from pamflow.lammps.run import run_deck
from pamflow.stages.runner import prepare_stage

REPO = Path(__file__).resolve().parent.parent
COUNTS = [  # lines whose step counts scale with the step: (pattern, group of the count)
    re.compile(r"^(fix\s+\S+ all ave/time 1 )(\d+) (\d+)()(.*)$", re.M),  # every step
    re.compile(r"^(thermo\s+)(\d+)()()()$", re.M),
    re.compile(r"^(fix\s+\S+ all halt )(\d+)()()(.*)$", re.M),
    re.compile(r"^(dump\s+\S+ \S+ dcd )(\d+)()()(.*)$", re.M),
    re.compile(r"^(restart\s+)(\d+)()()(.*)$", re.M),
    re.compile(r"^(run )(\d+)()()()$", re.M),
]


def _scale_counts(text: str, factor: float) -> str:
    def one(m: re.Match) -> str:
        vals = []
        for g in (2, 3, 4):
            if m.group(g):
                v = int(m.group(g)) * factor
                if v != int(v) or v < 1:
                    raise ValueError(f"count {m.group(g)} in {m.group(0)!r} is not divisible")
                vals.append(str(int(v)))
        return m.group(1) + " ".join(vals) + m.group(5)

    for pat in COUNTS:
        text = pat.sub(one, text)
    return text


def variant(text: str, how: str, dt: float) -> str:
    """The reference deck `text` rewritten as `how`: every1, every<N> or dt/2."""
    line = re.search(r"^timestep\s+(\S+)$", text, re.M)
    assert line and float(line.group(1)) == dt, "the deck's timestep is not the scene's"
    if how == "every1":
        return text
    if how == "dt/2":
        text = text.replace(line.group(0), f"timestep        {dt / 2:.10g}")
        return _scale_counts(text, 2)
    n = int(how.removeprefix("every"))
    assert "pair_style      hybrid/overlay" in text and "coul/cut" in text, "not a sites deck"
    text = text.replace(line.group(0), f"timestep        {n * dt:.10g}\n"
                        f"run_style       respa 2 {n} hybrid 1 2")
    # contacts with the walls and the drag on the inner (contact) level, like the pairs
    for fix in ("walls", "drag"):
        m = re.search(rf"^fix\s+{fix} .*$", text, re.M)
        assert m, f"no fix {fix}"
        text = text[:m.end()] + f"\nfix_modify      {fix} respa 1" + text[m.end():]
    return _scale_counts(text, 1 / n)


def points_xyz(data: Path, n_points: int) -> np.ndarray:
    """Positions of atoms 1..n_points (the surface points) from a LAMMPS data file, with
    their image flags applied."""
    lines = data.read_text().splitlines()
    i = next(k for k, ln in enumerate(lines) if ln.startswith("Atoms"))
    box = {}
    for ln in lines[:i]:
        parts = ln.split()
        if len(parts) == 4 and parts[2].endswith("lo"):
            box[parts[2][0]] = float(parts[1]) - float(parts[0])
    rows = {}
    for ln in lines[i + 2:]:
        if not ln.strip():
            break
        f = ln.split()
        atom = int(f[0])
        if atom <= n_points:
            xyz = np.array([float(v) for v in f[4:7]])
            img = np.array([int(v) for v in f[7:10]]) if len(f) >= 10 else np.zeros(3)
            rows[atom] = xyz + img * np.array([box[a] for a in "xyz"])
    return np.array([rows[k] for k in range(1, n_points + 1)])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scene", default="fig3_J4_charged_r1")
    p.add_argument("--every", type=int, nargs="*", default=[4, 10])
    p.add_argument("--steps", type=int, default=3000, help="contact steps of every run")
    p.add_argument("--prep", type=int, default=200, help="steps of each preparation stage")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--workdir", help="run (and keep the runs) here, not in a temporary folder")
    args = p.parse_args()
    base = load_config_file(REPO / "config" / "paper.yaml")[args.scene]
    assert base.charge is not None and base.charge.model == "sites", "needs a sites scene"
    charged = replace(base, name="charged")
    uncharged = replace(base, name="uncharged", charge=None)
    hows = ["every1", *[f"every{n}" for n in args.every], "dt/2"]
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(args.workdir or tmp)
        prepare_charged_twins(uncharged, charged, res, args.prep, args.threads)
        u_ms = time_stage(uncharged, "compression", res, args.steps, args.threads)
        deck, files = prepare_stage(charged, "compression", res)
        dt = charged.timestep("compression")
        ref_text = short_deck(deck, args.steps)
        n_points = int(re.search(r"group\s+points id 1:(\d+)", ref_text).group(1))
        start = points_xyz(files.restart.parent / "final.data", n_points)
        out: dict[str, dict] = {}
        for how in hows:
            folder = files.out.parent / f"compression_{how.replace('/', '_')}"
            shutil.rmtree(folder, ignore_errors=True)
            shutil.copytree(files.out, folder,
                            ignore=shutil.ignore_patterns("*.restart", "*.dcd", "*.txt"))
            (folder / "deck.lmp").write_text(variant(ref_text, how, dt))
            run_deck(folder, threads=args.threads, scene=charged.name, stage="compression")
            log = (folder / "log.lammps").read_text()
            inner = {"every1": 1.0, "dt/2": 0.5}.get(how) or float(how.removeprefix("every"))
            # ms per contact step of dt (every<N>: one outer step is N contact steps)
            ms = ms_per_step(log) / inner if how != "dt/2" else ms_per_step(log) * 2
            out[how] = {"ms": ms, "pair": breakdown(log).get("Pair", 0.0),
                        "xyz": points_xyz(folder / "final.data", n_points)}
            print(f"{how:8s} {ms:9.3f} ms per {dt * 1e6:g} us of contact steps "
                  f"(x{ms / u_ms:.2f} the uncharged step)", flush=True)
    ref = out["every1"]
    moved = float(np.sqrt(((ref["xyz"] - start) ** 2).sum(axis=1).mean()))
    print(f"\n{args.scene}: {args.steps} steps of {dt * 1e6:g} us ({args.steps * dt * 1e3:g} ms) "
          f"from a short-settled, charged state; {args.threads} thread(s); "
          f"uncharged step {u_ms:.3f} ms; the points moved {moved:.3e} m RMS in every1")
    print(f"{'variant':8s} {'ms/step':>9s} {'x uncharged':>12s} {'RMS dx vs every1 (m)':>21s} "
          f"{'/ RMS motion':>13s}")
    for how in hows:
        o = out[how]
        dx = float(np.sqrt(((o["xyz"] - ref["xyz"]) ** 2).sum(axis=1).mean()))
        print(f"{how:8s} {o['ms']:9.3f} {o['ms'] / u_ms:12.2f} {dx:21.3e} {dx / moved:13.2e}")


if __name__ == "__main__":
    main()
