"""How many rings the top wall and the floor push on, through each compression's loading.

A settled sample's top is rough: the highest ring of a Fig. 3 J4 cube stands ~0.2 mm above the
next, so at 1-2 % strain (0.3-0.6 mm of wall travel) the wall meets a handful of the top layer's
rings and the stress in the modulus' fit window is theirs. This counts them per trajectory frame
(pamflow.analysis.contacts.WallContacts: a point within CONTACT_REACH = 1.01 wall sigma, the
sigma from the run's walls.table header) for finished or running compressions, continuous or
quasi-static, and writes per run and strain the range over the loading frames within +-0.15 %
of it. Nothing is
asserted; n = 1 per row.

    python benchmarks/wall_rings_table.py --out docs/tables/fig3_J4_wall_rings.csv \
        fig3_J4_r5 fig3_J4_qs_fit_r5 [--strains 0.01 0.02 0.05 0.1]
"""

from __future__ import annotations

import argparse
import warnings

import pandas as pd

from pamflow.analysis.contacts import WallContacts
from pamflow.analysis.protocol import series_rows, spliced_frames, top_wall_height
from pamflow.analysis.structure import load_universe
from pamflow.lammps.tables import wall_table_sigma
from pamflow.layout import ProtocolFiles, stage_dir
from pamflow.stages.resume import spliced_series, trajectory_parts
from pamflow.stages.series import parse_series

HALF_WIDTH = 0.0015  # frames within this strain of a target count for it


def wall_frames(results: str, run: str) -> pd.DataFrame:
    """Every frame's floor and top-wall ring counts with its series strain and leg (a
    resumed run's frames replace the first part's from its first step on)."""
    files = ProtocolFiles.in_layout(results, run, "compression")
    out = files.traj.parent
    series = parse_series(spliced_series(stage_dir(results, run, "compression"))[0])
    height = top_wall_height(series)
    sigma = wall_table_sigma(out / "walls.table")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis' DCD timestep copies
        parts = [WallContacts(load_universe(files.data, t), sigma, height).run().to_frame()
                 for t in trajectory_parts(out)]
    frames = spliced_frames(parts)
    row = series_rows(series, frames["step"].to_numpy())
    return frames.assign(strain=series["strain"].to_numpy()[row],
                         leg=series["leg"].to_numpy()[row])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", required=True)
    ap.add_argument("--strains", type=float, nargs="+", default=[0.01, 0.02, 0.05, 0.1])
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    rows = []
    for run in args.runs:
        frames = wall_frames(args.results, run)
        loading = frames[frames["leg"] > 0]
        for e in args.strains:
            near = loading[(loading["strain"] - e).abs() <= HALF_WIDTH]
            if near.empty:
                continue
            rows.append({"run": run, "strain": e, "frames": len(near),
                         "top_wall_rings_min": int(near["top_wall_rings"].min()),
                         "top_wall_rings_max": int(near["top_wall_rings"].max()),
                         "floor_rings_median": float(near["floor_rings"].median())})
            print(f"{run}: strain {e:g}: the top wall touches "
                  f"{rows[-1]['top_wall_rings_min']}-{rows[-1]['top_wall_rings_max']} rings "
                  f"({len(near)} frames), the floor {rows[-1]['floor_rings_median']:g}")
    pd.DataFrame(rows).to_csv(args.out, index=False)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
