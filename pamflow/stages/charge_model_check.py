"""How far the `sites` charge model is from every point charged, in the state the charges
come on in.

`n_sites` is numerics: a few sites per ring stand in for the paper's charged surface points.
Their error depends on how close the rings are (README "Charge models": ≈ 0.1 % in torque on
lattices as built, 0.75 % on the settled Fig. 3 J4 cube at 12 sites, 0.25 % at 14), so a stage
that writes sites measures it on its own starting state: the direct sum of
`pamflow.electrostatics` on every ring, or on as many rings as PAIR_BUDGET point pairs allow
(at least MIN_RINGS, evenly spread over the ring ids), from every charge. The numbers go to
charge_model.json beside sites.data (and from there into the stage's run.json); above BUDGET
the log says so and names the key that lowers it. It does not stop the run: the error is a
property of the model the config chose.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

import numpy as np

from pamflow.electrostatics import ring_major, sites_vs_points
from pamflow.lammps.data_file import read_data_atoms
from pamflow.scene import Scene

log = logging.getLogger(__name__)

BUDGET = 0.005  # RMS relative per-ring force and torque error the sites model is held to
PAIR_BUDGET = 3e8  # point pairs of the reference sum (seconds in numpy): all rings of a cube
MIN_RINGS = 24  # rings measured at the least (a large sample: 24 x points x all points)
CHECK_FILE = "charge_model.json"


def point_pairs_per_ring(n_rings: int, points_per_ring: int) -> int:
    """Point pairs the reference sum evaluates for one ring: its points x every point."""
    return points_per_ring * n_rings * points_per_ring


def rings_affordable(n_rings: int, points_per_ring: int) -> int:
    """How many rings the reference sum can afford: PAIR_BUDGET over the pairs per ring."""
    return max(MIN_RINGS, int(PAIR_BUDGET // point_pairs_per_ring(n_rings, points_per_ring)))


def check_rings(n_rings: int, most: int) -> np.ndarray:
    """Ring indices (0-based) the check measures: all, or `most` spread evenly over the ids."""
    if n_rings <= most:
        return np.arange(n_rings)
    return np.unique(np.linspace(0, n_rings - 1, most).round().astype(int))


def sites_error(scene: Scene, state: Path, sites: Path, most: int | None = None) -> dict:
    """The sites' per-ring force and torque errors against every point charged, with the
    points of `state` (a data file; ids up to rings x points) and the sites of `sites`, on
    `most` rings (default: rings_affordable)."""
    q = scene.charge
    assert q is not None and q.model == "sites"
    n_points = scene.lattice.points
    _, mol, q_sites, xyz_sites = read_data_atoms(sites)
    order, per = ring_major(mol)
    n_rings = len(mol) // per
    ids, _, _, xyz = read_data_atoms(state, max_id=n_rings * n_points)
    if len(ids) != n_rings * n_points:
        raise ValueError(f"{state}: {len(ids)} surface points, expected {n_rings * n_points}")
    targets = check_rings(n_rings, most or rings_affordable(n_rings, n_points))
    log.info("scene %s: checking the charge sites against every point charged on %d of %d "
             "rings (%.2g point pairs) before LAMMPS starts", scene.name, len(targets), n_rings,
             len(targets) * point_pairs_per_ring(n_rings, n_points))
    errors = sites_vs_points(xyz, n_points, xyz_sites[order], per, q_sites[order],
                             scene.lattice.R + scene.lattice.d / 2.0, q.cutoff, targets)
    within = all(not v > BUDGET for v in (errors["force_rms_rel"], errors["torque_rms_rel"]))
    return {"n_sites": per, "rings_checked": len(targets), "rings": n_rings,
            "budget_rel": BUDGET, "within_budget": within} | errors


def write_check(out: Path, scene: Scene, state: Path, sites: Path, stage: str) -> dict:
    """Measure the sites' error (sites_error), write it to `out`/charge_model.json, log it."""
    start = time.perf_counter()
    result = sites_error(scene, state, sites)
    wall = time.perf_counter() - start  # logged only: the file holds what the model is
    (out / CHECK_FILE).write_text(json.dumps(result, indent=2) + "\n")
    text = (f"scene {scene.name}, stage {stage}: {result['n_sites']} charge sites per ring are "
            f"{result['force_rms_rel']:.2%} (force) and {result['torque_rms_rel']:.2%} "
            f"(torque) off every point charged, RMS over {result['rings_checked']} of "
            f"{result['rings']} rings of the starting state ({wall:.0f} s)")
    if result["within_budget"]:
        log.info("%s", text)
    else:
        log.warning("%s: over the %.1f %% budget; more sites per ring (effects.charge.n_sites)"
                    " lower it (README 'Charge models')", text, 100 * BUDGET)
    return result
