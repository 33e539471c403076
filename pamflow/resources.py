"""What a stage job asks a scheduler for (cores, memory, wall time), and how LAMMPS uses the
cores it gets (MPI ranks x OpenMP threads).

The cost model is measured, not guessed (README "Running on a cluster"; the numbers come from
`python benchmarks/parallel_cost.py` and `python benchmarks/paper_cost.py` on the 2-core
development machine), and the requests carry a generous margin: a job killed at its time
limit costs more than one that waited a little longer in the queue.

- per step, one core: `POINT_STEP_S` per surface point (contacts + rigid integration, which
  dominates uncharged runs) plus `PAIR_STEP_S` per Coulomb pair of charged atoms (all pairs:
  the 20 cm cutoff covers the paper's samples). Measured: 0.076 us per point per step on the
  162-ring J4 cube (1.23 ms/step, 16 200 points), 7.4 ns per pair with 12 sites per ring
  (14.4 ms/step over the uncharged cost, 1.9e6 site pairs), 7 ns per pair with every point
  charged (945 ms/step for 1.3e8 pairs);
- steps of a stage: the step cap of a settle or relax (settle.max_steps, charging.max_steps:
  the stage fails loudly there, so it never runs longer), the loading legs of a protocol
  (2 x strain x height / (rate x dt); 3 legs for a shear to failure: the probe comes first),
  or an actuation's duration / dt. A quasi-static compression: 2 x increments x (move
  steps + one output chunk + relaxation), the relaxation `QS_RELAX_S` of simulated time
  but never more than quasistatic.max_steps (the stage fails there). Height: the unsettled
  lattice (an upper bound);
- runtime = `MARGIN` x steps x cost per step on one core (no credit for threads) + `STARTUP_MIN`;
- memory: `BASE_MB` (Python, LAMMPS, MPI) + `ATOM_KB` per atom + 8 bytes per Coulomb pair
  (a neighbour list entry, with `MARGIN`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from pamflow.scene import LatticeSpec, Scene

POINT_STEP_S = 0.1e-6  # s per surface point per step, one core (measured 0.076 us)
PAIR_STEP_S = 10e-9  # s per Coulomb pair per step, one core (measured 7-7.4 ns)
MARGIN = 3.0  # on every estimate
STARTUP_MIN = 10  # minutes: Python, snakemake, deck writing, analysis of the series
BASE_MB = 1000
ATOM_KB = 8.0

# Simulated time an increment of a quasi-static compression takes to relax: measured on
# j4_cell (6 rings, TDAMP 10 us, dt 0.25 us, strain steps of 0.005, KE per ring < 1e-10 J):
# 0.06-0.13 s per loading increment (overdamped creep of the stress); unloading is faster.
QS_RELAX_S = 0.1

LAMMPS_STAGES = ("equilibrate", "charge", "compression", "shear", "actuation")


@dataclass(frozen=True)
class SceneSize:
    rings: int
    points: int  # surface points, all rings
    height_m: float  # unsettled sample height (bound of the settled one)

    @classmethod
    def of(cls, scene: Scene) -> SceneSize:
        return _size(scene.lattice)


@functools.cache
def _size(spec: LatticeSpec) -> SceneSize:
    from pamflow.geometry import lattice_from_spec  # ring centres only: milliseconds

    z = np.asarray(lattice_from_spec(spec).centres)[:, 2]
    height = float(z.max() - z.min()) + 2 * (spec.R + spec.d / 2) + spec.d
    return SceneSize(rings=len(z), points=len(z) * spec.points, height_m=height)


def charged_in(scene: Scene, stage: str) -> bool:
    """Whether Coulomb acts in `stage` (charges come on in the charge or actuation stage)."""
    return scene.charged and stage not in ("lattice", "equilibrate")


def coulomb_pairs(scene: Scene, size: SceneSize, stage: str) -> float:
    if not charged_in(scene, stage):
        return 0.0
    assert scene.charge is not None
    n = size.points if scene.charge.model == "points" else size.rings * scene.charge.n_sites
    return n * (n - 1) / 2


def stage_steps(scene: Scene, size: SceneSize, stage: str) -> int:
    """The most steps `stage` can run (its cap, its loading legs or its duration)."""
    if stage == "equilibrate":
        return scene.settle.max_steps
    if stage == "charge":
        return scene.charging.max_steps
    spec = scene.protocols[stage]
    dt = scene.timestep(stage)
    if stage == "actuation":
        return math.ceil(spec.duration / dt)
    qs = getattr(spec, "quasistatic", None)
    if qs is not None:
        every = spec.output_every
        move = math.ceil(spec.strain / qs.increments * size.height_m / (spec.rate * dt) / every)
        relax = min(qs.max_steps, math.ceil(QS_RELAX_S / dt))
        return 2 * qs.increments * (move * every + every + relax)
    legs = 3 if getattr(spec, "to_failure", False) else 2
    return math.ceil(legs * spec.strain * size.height_m / (spec.rate * dt))


def step_seconds(scene: Scene, size: SceneSize, stage: str) -> float:
    """Estimated s per step of `stage` on one core."""
    return size.points * POINT_STEP_S + coulomb_pairs(scene, size, stage) * PAIR_STEP_S


def runtime_min(scene: Scene, stage: str, size: SceneSize | None = None) -> int:
    """Wall-time request of a stage job, minutes."""
    if stage not in LAMMPS_STAGES:
        raise ValueError(f"{stage!r} is not a LAMMPS stage")
    size = size or SceneSize.of(scene)
    seconds = MARGIN * stage_steps(scene, size, stage) * step_seconds(scene, size, stage)
    return STARTUP_MIN + math.ceil(seconds / 60)


def mem_mb(scene: Scene, stage: str, size: SceneSize | None = None) -> int:
    """Memory request of a stage job, MB (rounded up to 100 MB)."""
    size = size or SceneSize.of(scene)
    atoms = size.points
    if charged_in(scene, stage) and scene.charge is not None and scene.charge.model == "sites":
        atoms += size.rings * scene.charge.n_sites
    mb = BASE_MB + MARGIN * (atoms * ATOM_KB / 1e3 + coulomb_pairs(scene, size, stage) * 8 / 1e6)
    return int(100 * math.ceil(mb / 100))


# Fastest way to spend a stage job's cores, measured on the 162-ring J4 cube on 2 cores
# (README "Running on a cluster", `python benchmarks/parallel_cost.py`, best of 3, quiet
# machine): uncharged, 1 rank x 2 threads 0.92 ms/step, 2 ranks x 1 thread 0.95 (1 x 1:
# 1.35): a tie, threads kept; charged with 12 sites per ring, 2 x 1 9.8 ms/step against
# 1 x 2 11.9 (1 x 1: 15.7): ranks.
FASTEST = {"uncharged": "threads", "charged": "ranks"}


def lammps_layout(cores: int, scene: Scene, stage: str) -> tuple[int, int]:
    """(MPI ranks, OpenMP threads per rank) for a stage job that holds `cores` cores of one
    node. One core is 1 x 1 (bit-reproducible, as the CI config asks with threads: 1)."""
    if cores < 1:
        raise ValueError(f"a job needs at least one core (got {cores})")
    kind = "charged" if charged_in(scene, stage) else "uncharged"
    return (cores, 1) if FASTEST[kind] == "ranks" else (1, cores)
