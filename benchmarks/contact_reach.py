"""How <Z>, the contacts per ring, depends on the distance at which two rings count as touching.

Eq. 1's force jumps at sigma, so its contacts bounce in impulses and a trajectory frame finds
their points hovering just outside sigma; wca's force is continuous and its resting contacts
sit just inside. A count strictly within sigma therefore reports an Eq. 1 packing under load
as nearly contact-free. This writes, per run and frame, <Z> at several reaches (multiples of
the contact sigma, from the scene's config), so the choice of
pamflow.analysis.contacts.CONTACT_REACH can be read off: where the hover ends and the
near-contacts (pairs not touching, within a percent of it) begin. Nothing is asserted; n = 1
per run.

    python benchmarks/contact_reach.py --config config/paper.yaml --out docs/tables/X.csv \
        fig3_J4_r5 fig3_J4_qs_fit_r5 fig3_T6_r4 fig3_T6_wca_r4 [--stage compression] \
        [--gaps-at -1]
"""

from __future__ import annotations

import argparse
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from pamflow.analysis.contacts import CONTACT_REACH, ring_pair_gaps
from pamflow.analysis.structure import load_universe
from pamflow.config import load_config_file
from pamflow.layout import ProtocolFiles

REACHES = (1.0, 1.001, 1.002, 1.005, CONTACT_REACH, 1.02, 1.05)
GAP_BINS = np.array([-0.05, -0.01, -0.005, 0, 0.0005, 0.001, 0.002, 0.003, 0.005, 0.0075, 0.01,
                     0.015, 0.02, 0.05])  # (gap - sigma) / sigma


def gap_histogram(data: Path, traj: Path, sigma: float, frame: int) -> np.ndarray:
    """Counts of ring pairs by the relative gap of their closest points, in GAP_BINS, at one
    frame (negative: inside sigma)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        u = load_universe(data, traj)
        u.trajectory[frame]
        ppr = len(u.atoms) // len(u.residues)
        _, dist = ring_pair_gaps(u.atoms.positions, ppr, (1 + GAP_BINS[-1]) * sigma)
    return np.histogram(dist / sigma - 1.0, GAP_BINS)[0]


def reach_frames(data: Path, traj: Path, sigma: float, reaches: tuple[float, ...]
                 ) -> pd.DataFrame:
    """<Z> in every frame of one trajectory at each reach (columns z_<reach>)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # MDAnalysis' DCD timestep copies
        u = load_universe(data, traj)
        n_rings, ppr = len(u.residues), len(u.atoms) // len(u.residues)
        rows = []
        for ts in tqdm(u.trajectory, desc=traj.parent.parent.name, leave=False):
            _, dist = ring_pair_gaps(u.atoms.positions, ppr, max(reaches) * sigma)
            rows.append({"frame": ts.frame} | {
                f"z_{r:g}": 2.0 * float((dist < r * sigma).sum()) / n_rings for r in reaches})
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", nargs="+", required=True)
    ap.add_argument("--results", default="results")
    ap.add_argument("--stage", default="compression")
    ap.add_argument("--out", required=True, help="one row per run: <Z> at the first frame and "
                    "its median and range over the later frames, at each reach")
    ap.add_argument("--gaps-at", type=int, metavar="FRAME",
                    help="also print each run's pairs binned by gap at this frame (-1: last)")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    scenes = load_config_file(*map(Path, args.config))
    rows = []
    for run in args.runs:
        files = ProtocolFiles.in_layout(args.results, run, args.stage)
        sigma = scenes[run].contact.sigma
        frames = reach_frames(files.data, files.traj, sigma, REACHES)
        later = frames.iloc[1:]
        row = {"run": run, "law": scenes[run].contact.law, "sigma_mm": sigma * 1e3,
               "frames": len(frames)}
        for r in REACHES:
            col = f"z_{r:g}"
            row |= {f"{col}_start": frames[col].iloc[0], f"{col}_median": later[col].median(),
                    f"{col}_min": later[col].min(), f"{col}_max": later[col].max()}
        rows.append(row)
        if args.gaps_at is not None:
            at = args.gaps_at % len(frames)
            counts = gap_histogram(files.data, files.traj, sigma, at)
            print(f"{run}, frame {at}: ring pairs by (gap - sigma) / sigma: " + ", ".join(
                f"[{lo:+.2%}, {hi:+.2%}): {c}"
                for lo, hi, c in zip(GAP_BINS[:-1], GAP_BINS[1:], counts, strict=True)))
        print(f"{run} ({row['law']}, sigma {sigma * 1e3:g} mm, {len(frames)} frames): <Z> "
              "at start / median over the run at reach "
              + ", ".join(f"{r:g}: {row[f'z_{r:g}_start']:.2f} / {row[f'z_{r:g}_median']:.2f}"
                          for r in REACHES))
    pd.DataFrame(rows).round(4).to_csv(args.out, index=False)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
