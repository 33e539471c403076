"""How a loading stage starts: the walls' first contact and the sample's lowest point.

For a compression stage (running or finished) under a results root: the lowest and highest
surface point in the first trajectory frames (DCD, read with MDAnalysis' DCDFile; the stage's
`traj.part.dcd` while it runs), how many rings start with a point inside the wall sigma of
the floor, and the first series row at which the floor and the top wall carry any force.
An Eq. 1 floor (force 12 eps/sigma just inside sigma) kicks whatever rests inside it on the
first step. Nothing is asserted; n = 1 (one run).

    python benchmarks/protocol_start.py --config config/paper.yaml fig3_J4_charged_r2 [--frames 4]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from MDAnalysis.lib.formats.libdcd import DCDFile

from pamflow.config import load_config_file
from pamflow.layout import stage_dir
from pamflow.stages.resume import spliced_series, trajectory_parts
from pamflow.stages.series import parse_series


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/paper.yaml")
    ap.add_argument("--results", default="results")
    ap.add_argument("--frames", type=int, default=4)
    ap.add_argument("run")
    args = ap.parse_args()
    scene = load_config_file(Path(args.config))[args.run]
    out = stage_dir(args.results, args.run, "compression")
    sigma, points = scene.contact.wall_sigma, scene.lattice.points
    rings = None
    parts = trajectory_parts(out)
    if parts:  # the first part holds the first frames
        with DCDFile(str(parts[0])) as dcd:
            every = dcd.header["nsavc"]
            for i, frame in enumerate(dcd):
                if i > args.frames:
                    break
                z = frame.xyz[:, 2].astype(float).reshape(-1, points)
                rings = z.shape[0]
                print(f"step {i * every:8d}: lowest point {z.min() * 1e3:.5f} mm, highest "
                      f"{z.max() * 1e3:.4f} mm, rings with a point inside the floor's sigma "
                      f"({sigma * 1e3:g} mm): {int((z.min(axis=1) < sigma).sum())}")
    series = parse_series(spliced_series(out)[0])
    for label, column in (("top wall", "force_N"), ("floor", "floor_force_N")):
        loaded = series[series[column].abs() > 0]
        first = loaded.iloc[0] if len(loaded) else None
        print(f"{label}: first force at " + ("never" if first is None else
              f"step {int(first['step'])} (strain {first['strain']:.4g}, "
              f"{abs(first[column]):.4g} N averaged over its interval)"))
    if rings is None:
        print(f"no trajectory in {out} (a finished run's traj.dcd may have been removed)")
        return
    weight = rings * scene.lattice.mass * scene.gravity.g
    print(f"sample weight {weight:.4g} N; first row: floor "
          f"{abs(series['floor_force_N'].iloc[0]):.4g} N, "
          f"top wall {series['force_N'].iloc[0]:.4g} N")


if __name__ == "__main__":
    main()
