"""Where two charge relaxes of one settled sample come to rest, side by side (n = 1 per pair).

Each pair `A:B` names two charged scenes whose settle is the same run (say the 100 us and the
1 ms relax of `fig3_J4_charged_relax1ms` against `fig3_J4_charged`). For each relax it gives
the cost (steps, simulated and wall time, from run.json) and the rest state: height, floor
force over the weight, contacts per ring (a point within CONTACT_REACH sigma of another
ring), and the ring poses. Then B against A: the RMS and largest difference of the ring
centres, the RMS angle between the ring normals, and the contact pairs the two share; beside
them the same measures for A against the settle it started from, which is how far the relax
moved the rings. A difference far below the relax's own motion is one rest state reached two
ways; one of its order is another rest state. Nothing is asserted.

    python benchmarks/charge_relax_states.py --config config/paper.yaml \
        config/fig3_more_replicas.yaml --out docs/tables/charge_relax_1ms.csv \
        fig3_J4_charged_r5:fig3_J4_charged_relax1ms_r5
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.analysis.contacts import CONTACT_REACH, ring_pair_gaps
from pamflow.config import load_config_file
from pamflow.geometry.poses import ring_poses
from pamflow.lammps.data_file import surface_point_positions
from pamflow.layout import stage_dir
from pamflow.scene import Scene, shared_stages
from pamflow.stages.resume import spliced_series
from pamflow.stages.series import parse_series


def rest_state(results: str, scene: Scene, donors: dict[str, str], stage: str) -> dict:
    """Ring poses, contact pairs and summary numbers of one settle stage's final state."""
    run = donors.get(stage, scene.name)
    out = stage_dir(results, run, stage)
    lattice = stage_dir(results, donors["equilibrate"], "lattice")
    points = surface_point_positions(out / "final.data", lattice, scene.lattice.points)
    centres, normals = ring_poses(points, scene.lattice.points)
    pairs, _ = ring_pair_gaps(points, scene.lattice.points,
                              CONTACT_REACH * scene.contact.sigma)
    info = json.loads((out / "run.json").read_text())
    series = parse_series(spliced_series(out)[0])  # a resumed relax's parts, joined
    weight = scene.lattice.mass * scene.gravity.g * len(centres)
    return {"run": run, "centres": centres, "normals": normals,
            "pairs": {tuple(p) for p in pairs},
            "steps": info["steps"], "simulated_s": info["simulated_time_s"],
            "wall_s": info["wall_time_s"], "settled": info.get("settled"),
            "damping_s": scene.damping(stage), "ke_threshold_J": info.get("ke_threshold_J"),
            "height_mm": 1e3 * (points[:, 2].max() - points[:, 2].min()),
            "floor_force_over_weight": (abs(series["floor_force_N"].iloc[-1]) / weight
                                        if "floor_force_N" in series else np.nan),
            "pe_J": float(series["pe_J"].iloc[-1]),
            "contacts_per_ring": 2 * len(pairs) / len(centres)}


def difference(a: dict, b: dict, ring_radius: float) -> dict:
    """B against A: ring centres (RMS, largest; mm and in ring radii), normals (RMS angle,
    deg; a ring's normal has no sign), and the contact pairs they share."""
    d = np.linalg.norm(b["centres"] - a["centres"], axis=1)
    cos = np.clip(np.abs(np.sum(a["normals"] * b["normals"], axis=1)), 0.0, 1.0)
    union = a["pairs"] | b["pairs"]
    return {"centre_rms_mm": 1e3 * float(np.sqrt(np.mean(d ** 2))),
            "centre_max_mm": 1e3 * float(d.max()),
            "centre_rms_over_R": float(np.sqrt(np.mean(d ** 2)) / ring_radius),
            "normal_rms_deg": float(np.degrees(np.sqrt(np.mean(np.arccos(cos) ** 2)))),
            "shared_contacts": len(a["pairs"] & b["pairs"]) / len(union) if union else 1.0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", nargs="+", default=["config/paper.yaml"])
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", required=True)
    ap.add_argument("pairs", nargs="+", help="A:B, two charged scenes on one settle")
    args = ap.parse_args()
    scenes = load_config_file(*map(Path, args.config))
    donors = shared_stages(scenes)
    rows = []
    for pair in args.pairs:
        names = pair.split(":")
        if len(names) != 2:
            ap.error(f"{pair!r} is not A:B")
        a_scene, b_scene = (scenes[n] for n in names)
        if donors[names[0]]["equilibrate"] != donors[names[1]]["equilibrate"]:
            ap.error(f"{pair}: the two scenes do not share their settle")
        start = rest_state(args.results, a_scene, donors[names[0]], "equilibrate")
        a, b = (rest_state(args.results, s, donors[n], "charge")
                for s, n in zip((a_scene, b_scene), names, strict=True))
        radius = a_scene.lattice.R
        for label, x, ref in (("relax A vs its settle", a, start),
                              ("relax B vs its settle", b, start),
                              ("relax B vs relax A", b, a)):
            row = {"pair": pair, "compare": label, "run": x["run"], "against": ref["run"]}
            row |= {k: x[k] for k in ("damping_s", "steps", "simulated_s", "wall_s", "settled",
                                      "ke_threshold_J", "height_mm", "pe_J",
                                      "floor_force_over_weight", "contacts_per_ring")}
            row |= {"against_height_mm": ref["height_mm"],
                    "against_contacts_per_ring": ref["contacts_per_ring"]}
            row |= difference(ref, x, radius)
            rows.append(row)
            print(f"{pair}: {label}: centres differ by {row['centre_rms_mm']:.4g} mm RMS "
                  f"({row['centre_rms_over_R']:.3g} R; largest {row['centre_max_mm']:.3g} mm), "
                  f"normals by {row['normal_rms_deg']:.3g} deg RMS, contacts shared "
                  f"{row['shared_contacts']:.3f}; height {row['height_mm']:.4f} against "
                  f"{row['against_height_mm']:.4f} mm")
    table = pd.DataFrame(rows)
    table.to_csv(args.out, index=False)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
