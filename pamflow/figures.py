"""Figure jobs: each PNG is drawn from the tables the analysis wrote (and the trajectory
for snapshots), so a figure can always be redrawn without rerunning LAMMPS."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow.plots.curves import plot_grid, plot_protocol
from pamflow.plots.snapshots import plot_snapshots
from pamflow.scene import Scene


def _curve(results: Path, scene: str, protocol: str) -> tuple[pd.DataFrame, dict]:
    stage = Path(results) / scene / protocol
    summary = json.loads((stage / "summary.json").read_text())
    return pd.read_csv(stage / "stress_strain.csv"), summary


def protocol_figure(scene: Scene, protocol: str, results: Path, out: Path) -> None:
    curve, summary = _curve(results, scene.name, protocol)
    row = summary["row"]
    flag = "" if row["catenation_intact"] else "  [CATENATION BROKEN]"
    title = (f"{scene.name}: {scene.lattice.topology}, {row['rings']} rings, "
             f"{'charged' if scene.charged else 'uncharged'}{flag}")
    plot_protocol(curve, protocol, title, out, fit=summary["fit"] if protocol ==
                  "compression" else None)


def snapshots_figure(scene: Scene, protocol: str, results: Path, out: Path) -> None:
    """Side views at zero strain (first frame) and at the frame nearest the maximum strain."""
    from pamflow.analysis.structure import load_universe

    stage = Path(results) / scene.name / protocol
    thermo = pd.read_csv(stage / "thermo.csv")
    spec = scene.protocols[protocol]
    u = load_universe(Path(results) / scene.name / "lattice" / "lattice.data",
                      stage / "traj.dcd")
    steps = np.arange(len(u.trajectory)) * spec.dump_every
    peak_step = int(thermo.loc[thermo["strain"].idxmax(), "step"])
    k = int(np.argmin(np.abs(steps - peak_step)))
    frames, titles, walls = [], [], []
    for i in (0, k):
        u.trajectory[i]
        frames.append(u.atoms.positions.astype(float).copy())
        row = thermo.iloc[int(np.argmin(np.abs(thermo["step"] - steps[i])))]
        titles.append(f"step {steps[i]}, strain {row['strain']:.3f}")
        walls.append(float(row["top_wall_z_m"]) if "top_wall_z_m" in row else None)
    plot_snapshots(frames, titles, scene.lattice.points, out,
                   f"{scene.name} {protocol}: zero and maximum strain (side view)", walls)


def figure2(selection: Mapping[str, str], results: Path, out: Path) -> None:
    """Compression (top row) and shear (bottom row) per topology, like the paper's Fig. 2."""
    panels = []
    for protocol in ("compression", "shear"):
        for topology, scene in selection.items():
            curve, _ = _curve(results, scene, protocol)
            panels.append({"title": f"{topology} {protocol} ({scene})", "protocol": protocol,
                           "curves": [(topology, curve, None)]})
    plot_grid(panels, out, "Uncharged loading-unloading cycles (cf. paper Fig. 2)",
              ncols=len(selection))


def figure3(selection: Mapping[str, Mapping[str, str]], results: Path, out: Path) -> None:
    """Uncharged vs charged compression with the elastic-regime fits, like the paper's Fig. 3."""
    panels = []
    for topology, pair in selection.items():
        curves = []
        for role in ("uncharged", "charged"):
            curve, summary = _curve(results, pair[role], "compression")
            e = summary["fit"]["modulus_Pa"] / 1e6
            curves.append((f"{role} (E = {e:.3g} MPa)", curve, summary["fit"]))
        panels.append({"title": f"{topology}: {pair['uncharged']} vs {pair['charged']}",
                       "protocol": "compression", "curves": curves})
    plot_grid(panels, out, "Compression, uncharged vs charged (cf. paper Fig. 3)",
              ncols=len(selection))


def actuation_figures(scene: Scene, results: Path, plot: Path, movie: Path,
                      max_frames: int = 60) -> None:
    """The shape metrics against time (PNG) and the motion (GIF, at most `max_frames`
    evenly spaced trajectory frames)."""
    from pamflow.analysis.structure import load_universe
    from pamflow.plots.actuation import plot_metrics, write_movie

    stage = Path(results) / scene.name / "actuation"
    metrics = pd.read_csv(stage / "metrics.csv")
    times = pd.read_csv(stage / "actuation_times.csv")
    summary = json.loads((stage / "summary.json").read_text())
    bound = "" if summary["all_settled"] else " (shape still changing: a lower bound)"
    title = (f"{scene.name}: actuation time {summary['actuation_time_s'] * 1e3:.3g} ms{bound}\n"
             f"({summary['headline_metric']}, {summary['fraction']:.0%} of its final change)")
    plot_metrics(metrics, times, plot, title)
    spec = scene.protocols["actuation"]
    u = load_universe(Path(results) / scene.name / "lattice" / "lattice.data",
                      stage / "traj.dcd")
    n = len(u.trajectory)
    picks = np.unique(np.linspace(0, n - 1, min(n, max_frames)).round().astype(int))
    frames, stamps = [], []
    dt = scene.timestep("actuation")
    for i in picks:
        u.trajectory[int(i)]
        frames.append(u.atoms.positions.astype(float).copy())
        stamps.append(int(i) * spec.dump_every * dt)
    write_movie(frames, stamps, scene.lattice.points, movie, f"{scene.name}: actuation")
