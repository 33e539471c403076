"""A settle continued from a softened floor: same rest state for fewer steps?

An overdamped settle's timestep is capped by its stiffest contact, the floor wall (1 J over
0.89 mm in the paper configs: omega dt = 0.70 at 5 us on the Fig. 3 J4 rings, and 10 us did
not settle). The ring-on-ring contacts are about ten times softer. `settle.soft_floor`
settles first on a floor softened to `--soft-wall-epsilon` at a `--soft-timestep` that only
the soft floor allows, then finishes at the true floor and timestep in the same run. This
compares it with the settle at the true floor from the start, on the same built lattice:

- steps and wall time of each settle (and of the soft-floor part);
- the rest state: height, floor force, RMS distance between the two ring-centre sets, and the
  modulus, peak stress and hysteresis of one compression cycle at the paper's loading
  physics (TDAMP 10 us, 1 cm/s) from each rest state.

The settle tolerance study ("Rest state" in the README, docs/tables/settle_tolerance.csv) is
the yardstick: stopping at 1 % instead of 0.2 % residual force moved the J4 cell's modulus
by 1.2e-5 and the T6 layer's by 0.98 %. Nothing is asserted.

    python benchmarks/settle_continuation.py [--scene j4_cell] [--soft-wall-epsilon 0.1]
        [--soft-timestep 15e-6] [--tight 0.002] [--workdir DIR] [--out CSV]
    # scenes of config/settle_tolerance.yaml
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pamflow.analysis.curves import fit_modulus, hysteresis, peak_stress, stress_strain
from pamflow.config import load_yaml, scene_from_config, validate
from pamflow.lammps.data_file import state_ring_poses
from pamflow.lattice_files import build_lattice_files
from pamflow.scene import Scene
from pamflow.settings import apply_settings
from pamflow.stages.runner import run_stage

REPO = Path(__file__).resolve().parent.parent
# the loading physics of the tolerance study (its study.set), and its default tolerance
LOADING = {"dynamics.damping": "10 us", "protocols.compression.rate": "1 cm/s",
           "settle.residual_force": 0.01}


def scene(config: dict[str, Any], name: str, new: str, settings: dict[str, Any]) -> Scene:
    raw = apply_settings(config["scenes"][name], {**LOADING, **settings}, "benchmark")
    full = validate({**config, "scenes": {new: raw}})
    return scene_from_config(new, full["scenes"][new])


def centres(res: Path, sc: Scene) -> np.ndarray:
    """Ring centres of a settled state (the package's own pose fit)."""
    return state_ring_poses(res / sc.name / "equilibrate" / "final.data",
                            res / sc.name / "lattice", sc.lattice.points)[0]


def stage(sc: Scene, name: str, res: Path) -> dict:
    """run.json of a stage, run unless a previous call of this benchmark (--workdir) did."""
    done = res / sc.name / name / "run.json"
    return json.loads(done.read_text()) if done.exists() else run_stage(sc, name, res)


def compress(sc: Scene, res: Path) -> dict[str, float]:
    info = stage(sc, "compression", res)
    curve = stress_strain(pd.read_csv(res / sc.name / "compression" / "thermo.csv"))
    fit = fit_modulus(curve)
    return {"modulus_Pa": fit.modulus_Pa, "r2": fit.r2, "peak_Pa": peak_stress(curve),
            "hysteresis_J_m3": hysteresis(curve)["area_J_m3"], "compression_wall_s":
            info["wall_time_s"]}


def settle_row(info: dict) -> dict[str, Any]:
    return {"steps": info["steps"], "soft_floor_steps": info.get("soft_floor_steps"),
            "wall_s": info["wall_time_s"], "settled": info["settled"],
            "height_m": info["height_m"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--config", default=str(REPO / "config" / "settle_tolerance.yaml"))
    p.add_argument("--scene", default="j4_cell")
    p.add_argument("--soft-wall-epsilon", type=float, default=0.1, help="J")
    p.add_argument("--soft-timestep", type=float, default=15e-6, help="s")
    p.add_argument("--tight", type=float,
                   help="also settle at the true floor to this residual force (e.g. 0.002): "
                        "is the soft-floor state nearer the tighter rest?")
    p.add_argument("--workdir", help="run (and keep the runs) here, not in a temporary folder")
    p.add_argument("--out", help="also write the table here (csv)")
    args = p.parse_args()
    config = load_yaml(args.config)
    true = scene(config, args.scene, "true", {})
    soft = scene(config, args.scene, "true", {"settle.soft_floor": {
        "wall_epsilon": f"{args.soft_wall_epsilon} J", "timestep": f"{args.soft_timestep} s"}})
    rows: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.workdir or tmp)
        runs = {"reference": (true, work / "reference"), "soft_floor": (soft, work / "soft_floor")}
        if args.tight:
            tight = scene(config, args.scene, "true", {"settle.residual_force": args.tight})
            runs[f"reference_f{args.tight:g}"] = (tight, work / f"reference_f{args.tight:g}")
        for name, (sc, res) in runs.items():
            build_lattice_files(sc, res / sc.name / "lattice")
            rows[name] = settle_row(stage(sc, "equilibrate", res))
            print(f"{name} settle:", rows[name], flush=True)
        c_ref = centres(work / "reference", true)
        for name, (sc, res) in runs.items():
            c = centres(res, sc)
            rows[name]["centre_rms_vs_reference_m"] = float(
                np.sqrt(((c_ref - c) ** 2).sum(axis=1).mean()))
        for name, (sc, res) in runs.items():
            rows[name] |= compress(sc, res)
            print(name, rows[name], flush=True)
    table = pd.DataFrame(rows).T
    r = table.loc["reference"]
    for col in ("height_m", "modulus_Pa", "peak_Pa", "hysteresis_J_m3"):
        table[f"{col}_rel_err"] = table[col].astype(float) / float(r[col]) - 1
    table["step_ratio"] = float(r["steps"]) / table["steps"].astype(float)
    print(f"\n{args.scene}: soft floor {args.soft_wall_epsilon} J at dt {args.soft_timestep:g} s, "
          f"then the true floor ({true.contact.wall_epsilon:g} J) at dt "
          f"{true.timestep('equilibrate'):g} s; settle TDAMP {true.settle.damping:g} s, "
          f"residual force {true.settle.residual_force}")
    print(table.to_string())
    if args.out:
        table.to_csv(args.out, index_label="settle")


if __name__ == "__main__":
    main()
