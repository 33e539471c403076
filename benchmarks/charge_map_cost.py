"""Project the wall time of the d/R x charge map from measured demo runs, without running it.

The map's runs are the demo cells at other d/R and charges, so their cost is taken from the
demo cells' own stage records (run.json of a `make run`: j4_cell / j4_charged and
t6_layer / t6_charged, every replica): per topology and stage, the mean step count and the
LAMMPS wall time per step. A map run's stage costs

    steps x (t_uncharged per step x N / N_ref + t_coulomb per step)

with N the points per ring (the per-step cost of the uncharged part taken proportional to
the points, an upper bound: part of it is per ring), t_coulomb the charged relax's or
loading's measured excess over the uncharged step (the sites, hence its Coulomb pairs, do not
change with d/R), plus a fixed start-up per job (Python, LAMMPS, analysis; measured on the
smoke map: 4-5 s per lattice job and per 1-s settle job). Settles a run shares (sites-charged
runs with one settle deck) count once, as Snakemake runs them. The total is spread over
`--cores`, as Snakemake fills them. Step counts of the map's other d/R and charges are
unknown until they run: the demo's are used for every point, so this is an estimate, not a
measurement.

With `--planned` it also projects the planned (paper-size) map: per stage, pamflow.resources'
measured cost per step (0.1 us per point, 10 ns per Coulomb pair, one core) times an expected
step count: the settle steps of the demo cubes (j4_cube 48 rings, t6_cube 28 rings; larger
samples may need more), the charged relax steps of the demo cells, and a compression's
loading legs. The SLURM requests (`snakemake charge_map_planned -n --executor slurm ...`)
are caps with a 3x margin and print beside it.

    python benchmarks/charge_map_cost.py --measured results [--config config/config.yaml]
                                         [--planned]
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np
import yaml

from pamflow import resources
from pamflow.charge_map import charge_map_points, charge_map_scenes
from pamflow.scene import stage_runs

REPO = Path(__file__).resolve().parent.parent
REFERENCE = {("J4", False): "j4_cell", ("J4", True): "j4_charged",
             ("T6", False): "t6_layer", ("T6", True): "t6_charged"}
JOB_OVERHEAD_S = 4.5  # measured: lattice jobs and 1-s settle jobs of the smoke map, 4-5 s


def measured(results: Path) -> dict[tuple[str, bool, str], dict[str, float]]:
    """(topology, charged, stage) -> mean steps, s per step and points per ring of the
    reference ensembles' replicas."""
    out: dict[tuple[str, bool, str], dict[str, float]] = {}
    for (topology, charged), ensemble in REFERENCE.items():
        for stage in ("equilibrate", "charge", "compression"):
            runs = [json.loads(p.read_text()) for p in
                    sorted(results.glob(f"{ensemble}_r*/{stage}/run.json"))]
            if not runs:
                continue
            data = sorted(results.glob(f"{ensemble}_r1/lattice/topology.json"))
            points = json.loads(data[0].read_text())["points_per_ring"] if data else 60
            steps = np.array([r["steps"] for r in runs], float)
            wall = np.array([r["wall_time_s"] for r in runs], float)
            out[(topology, charged, stage)] = {"steps": float(steps.mean()),
                                               "s_per_step": float(wall.sum() / steps.sum()),
                                               "points": float(points), "n": len(runs)}
    return out


def stage_seconds(ref: dict[tuple[str, bool, str], dict[str, float]], topology: str,
                  charged: bool, stage: str, points: int) -> float:
    """LAMMPS wall time of one map stage (module docstring)."""
    coulomb = charged and stage != "equilibrate"
    own = ref[(topology, charged, stage)]
    plain = ref[(topology, False, "equilibrate" if stage == "charge" else stage)]
    scale = points / plain["points"]
    excess = max(own["s_per_step"] - plain["s_per_step"], 0.0) if coulomb else 0.0
    return own["steps"] * (plain["s_per_step"] * scale + excess)


def planned_cost(config: dict, results: Path) -> None:
    """Expected and requested core-hours of the planned map (module docstring)."""
    settle = {"J4": "j4_cube", "T6": "t6_cube"}
    relax = {"J4": "j4_charged", "T6": "t6_charged"}

    def mean_steps(ensemble: str, stage: str) -> float:
        runs = [json.loads(p.read_text()) for p in
                sorted(results.glob(f"{ensemble}*/{stage}/run.json"))]
        return float(np.mean([r["steps"] for r in runs]))

    names = {p["scene"] for p in charge_map_points(config, planned=True)}
    scenes = {k: v for k, v in charge_map_scenes(config, planned=True).items()
              if v.ensemble_name in names}
    expected: dict[str, float] = defaultdict(float)
    requested: dict[str, float] = defaultdict(float)
    jobs = 0
    for name, stages in stage_runs(scenes).items():
        scene = scenes[name]
        size = resources.SceneSize.of(scene)
        top = scene.lattice.topology
        for stage in stages:
            if stage == "equilibrate":
                steps = mean_steps(settle[top], stage)
            elif stage == "charge":
                steps = mean_steps(relax[top], stage)
            else:
                steps = float(resources.stage_steps(scene, size, stage))
            expected[top] += steps * resources.step_seconds(scene, size, stage) / 3600
            requested[top] += resources.runtime_min(scene, stage, size) / 60
            jobs += 1
    for top in sorted(expected):
        print(f"planned {top}: expected {expected[top]:.0f} core-h, requested "
              f"{requested[top]:.0f} core-h")
    print(f"planned map: {len(scenes)} runs, {jobs} LAMMPS jobs, expected "
          f"{sum(expected.values()):.0f} core-h, requested {sum(requested.values()):.0f}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--measured", type=Path, required=True,
                   help="results/ of a demo run (make run)")
    p.add_argument("--config", type=Path, default=REPO / "config" / "config.yaml")
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--job-overhead", type=float, default=JOB_OVERHEAD_S)
    p.add_argument("--planned", action="store_true", help="also the planned map")
    args = p.parse_args()
    ref = measured(args.measured)
    for key, m in sorted(ref.items()):
        print(f"measured {key[0]} {'charged' if key[1] else 'uncharged':9s} {key[2]:12s} "
              f"n {m['n']}: {m['steps']:.3g} steps, {1e6 * m['s_per_step']:.0f} us/step "
              f"at {m['points']:.0f} points")
    config = yaml.safe_load(args.config.read_text())
    scenes = charge_map_scenes(config, planned=False)
    totals: dict[str, float] = defaultdict(float)
    jobs: dict[str, int] = defaultdict(int)
    for name, stages in stage_runs(scenes).items():
        scene = scenes[name]
        top = scene.lattice.topology
        for stage in stages:
            totals[top] += stage_seconds(ref, top, scene.charged, stage, scene.lattice.points)
        jobs[top] += len(stages) + 2  # + lattice and analyse
    for top in sorted(totals):
        print(f"{top}: {jobs[top]} jobs, LAMMPS {totals[top] / 3600:.2f} h, "
              f"start-up {jobs[top] * args.job_overhead / 3600:.2f} h (one core)")
    total = sum(totals.values()) + sum(jobs.values()) * args.job_overhead
    print(f"map: {len(scenes)} runs, {sum(jobs.values())} jobs, {total / 3600:.2f} core-h, "
          f"{total / args.cores / 3600:.2f} h on {args.cores} cores")
    if args.planned:
        planned_cost(config, args.measured)


if __name__ == "__main__":
    main()
