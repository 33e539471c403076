"""Actuation times of scenes that differ in one model choice, side by side: the rest state
(settle residual force), the points per ring, the drag time TDAMP of the actuation. One row per
scene, n = 1 each: each row is another system or start, and the table says how far the
actuation times move with that choice. Reads each scene's equilibrate run.json and its
actuation_times.csv under a results root in the standard layout (the settle of the scene it
shares its settle with, as the workflow ran it); the first scene is the reference of the ratio
columns. Nothing is asserted.

    python benchmarks/actuation_rest_table.py --config config/config.yaml \
        --config config/t_shape_rest.yaml t_shape t_shape_rest10 t_shape_rest30 \
        --out docs/tables/t_shape_rest_tolerance.csv
"""

from __future__ import annotations

import argparse
import json
from datetime import date
from pathlib import Path

import pandas as pd

from pamflow.config import load_config_file
from pamflow.layout import stage_dir
from pamflow.scene import shared_settles

METRICS = ("rg_m", "com_z_m", "gyration_l3_m2")  # the ones that stop changing in the demo


def row(results: str, scene, settled_in: str, reference: dict | None) -> dict:
    settle = json.loads((stage_dir(results, settled_in, "equilibrate") / "run.json").read_text())
    times = pd.read_csv(stage_dir(results, scene.name, "actuation") / "actuation_times.csv")
    times = times.set_index("metric")
    r = {"scene": scene.name, "settle_residual_force": scene.settle.residual_force,
         "points_per_ring": scene.lattice.points,
         "actuation_tdamp_us": 1e6 * scene.damping("actuation"),
         "settle_steps": settle["steps"], "settle_wall_s": settle["wall_time_s"],
         "settled_height_mm": 1e3 * settle["height_m"]}
    for m in METRICS:
        r[f"t_{m}_ms"] = 1e3 * times.loc[m, "t_actuation_s"]
        r[f"{m}_change"] = times.loc[m, "relative_change"]
        r[f"{m}_stopped"] = bool(times.loc[m, "settled"])
    if reference is not None:
        for m in METRICS:
            r[f"t_{m}_over_ref"] = r[f"t_{m}_ms"] / reference[f"t_{m}_ms"]
        r["settle_steps_over_ref"] = r["settle_steps"] / reference["settle_steps"]
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", action="append", help="config file; repeat to add more "
                    "(later ones merge onto earlier ones, as snakemake --configfile merges them)")
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", type=Path)
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    configs = args.config or ["config/config.yaml"]
    scenes = load_config_file(*configs)
    settles = shared_settles(scenes)
    rows: list[dict] = []
    for name in args.scenes:
        rows.append(row(args.results, scenes[name], settles[name], rows[0] if rows else None))
    table = pd.DataFrame(rows)
    print(table.T.to_string(header=False, float_format=lambda x: f"{x:.4g}"))
    if args.out:
        args.out.write_text(f"# python benchmarks/actuation_rest_table.py --config "
                            f"{' --config '.join(configs)} {' '.join(args.scenes)}\n"
                            f"# {date.today()}; n = 1 per scene; wall times of 1 thread "
                            "on the shared 2-core machine\n"
                            + table.to_csv(index=False))


if __name__ == "__main__":
    main()
