"""State of running or finished settles, as a markdown table (one row per scene, n = 1 each).

Reads each scene's equilibrate series and rule log under a results root in the standard layout:
steps, simulated time, wall time so far, height start -> now, floor force over the sample's
weight, and the residual force per ring over its weight in the last 0.25 s (the drift-speed
reading of settle.residual_force). Nothing is asserted.

    python benchmarks/settle_state_table.py --config config/paper.yaml fig3_J4_r1 fig3_T6_r1
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.config import load_config_file
from pamflow.layout import rule_log, stage_dir
from pamflow.scene import shared_settles
from pamflow.stages.series import read_series


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/paper.yaml")
    ap.add_argument("--results", default="results")
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    scenes = load_config_file(Path(args.config))
    settles = shared_settles(scenes)  # a scene that shares a settle reads its donor's
    print("| sample | rings × points | settle dt | steps so far | simulated time | wall so far "
          "(1 core) | height, start → now | floor force / weight | residual force / weight, "
          "last 0.25 s |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in args.scenes:
        scene = scenes[name]
        out = stage_dir(args.results, settles[name], "equilibrate")
        s = read_series(out / "series.txt")
        if (out / "series.resume.txt").exists():  # a resumed run, not yet spliced on
            r = read_series(out / "series.resume.txt")
            s = pd.concat([s[s["step"] < r["step"].iloc[0]], r], ignore_index=True)
        last, first = s.iloc[-1], s.iloc[0]
        rings = int(re.search(r"(\d+) rings", scene.description).group(1))
        m, g, tdamp = scene.lattice.mass, scene.gravity.g, scene.settle.damping
        tail = s[s["time_s"] > last["time_s"] - 0.25]
        res = np.sqrt(2 * np.clip(tail["ke_per_ring_J"].to_numpy(), 0, None) / m) / (g * tdamp)
        log = Path(rule_log(settles[name], "equilibrate")).read_text().strip().splitlines()[-1]
        wall = re.search(r"equilibrate: ([\d.]+ \w+) wall", log)
        print(f"| `{name}` | {rings} × {scene.lattice.points} | "
              f"{scene.settle.timestep * 1e6:g} µs | {int(last['step']):.3g} | "
              f"{last['time_s']:.1f} s | {wall.group(1) if wall else '—'} | "
              f"{1e3 * (first['zmax_m'] - first['zmin_m']):.1f} → "
              f"{1e3 * (last['zmax_m'] - last['zmin_m']):.1f} mm | "
              f"{abs(last['floor_force_N']) / (rings * m * g):.2f} | "
              f"{res.min():.3f}–{res.max():.3f} |")


if __name__ == "__main__":
    main()
