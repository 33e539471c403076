"""Figure jobs: each PNG is drawn from the tables the analysis wrote (and the trajectory
for snapshots), so a figure can always be redrawn without rerunning LAMMPS."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pamflow.analysis.ensemble import ensemble_curve, stiffening_table, summary_table
from pamflow.geometry.torus import centreline_radius
from pamflow.plots.curves import plot_ensemble, plot_grid
from pamflow.plots.snapshots import plot_snapshots
from pamflow.scene import Scene


def load_runs(curves: Sequence[str | Path], summaries: Sequence[str | Path]
              ) -> tuple[dict[str, pd.DataFrame], pd.DataFrame, dict[str, dict]]:
    """The replicas' curves (by run), their moduli rows and fits, from the paths a figure job
    is handed (curves[i] and summaries[i] of the same run)."""
    runs, rows, fits = {}, [], {}
    for curve, summary in zip(curves, summaries, strict=True):
        s = json.loads(Path(summary).read_text())
        runs[s["row"]["run"]] = pd.read_csv(curve)
        rows.append(s["row"])
        fits[s["row"]["run"]] = s["fit"]
    return runs, pd.DataFrame(rows), fits


def modulus_label(stats: Mapping[str, Any]) -> str:
    """'E = mean [CI] MPa, n = k' with the verdict, from a summary_table row."""
    n = int(stats["modulus_MPa_n"])
    mean = stats["modulus_MPa_mean"]
    if n < 2 or not np.isfinite(stats["modulus_MPa_ci_low"]):
        return f"E = {mean:.3g} MPa, n = {n} (no CI)"
    verdict = "" if stats["modulus_MPa_resolved"] else ", not resolved"
    return (f"E = {mean:.3g} MPa [{stats['modulus_MPa_ci_low']:.3g}, "
            f"{stats['modulus_MPa_ci_high']:.3g}], n = {n}{verdict}")


def _ensemble(runs: dict[str, pd.DataFrame], rows: pd.DataFrame, fits: dict[str, dict],
              protocol: str) -> tuple[list[pd.DataFrame], pd.DataFrame, dict | None, dict]:
    """Curves, 16-84 % band, mean fit line (compression) and statistics of one ensemble."""
    stats = summary_table(rows[rows["protocol"] == protocol]).iloc[0].to_dict()
    band = ensemble_curve(list(runs.values()))
    fit = None
    if protocol == "compression":
        ok = [f for f in fits.values() if np.isfinite(f.get("modulus_Pa", np.nan))]
        if ok:
            fit = {"modulus_Pa": float(np.mean([f["modulus_Pa"] for f in ok])),
                   "intercept_Pa": float(np.mean([f.get("intercept_Pa", 0.0) for f in ok])),
                   "strain_max": float(ok[0]["strain_max"]), "label": modulus_label(stats)}
    return list(runs.values()), band, fit, stats


def protocol_figure(curves: Sequence[str | Path], summaries: Sequence[str | Path],
                    protocol: str, out: Path) -> None:
    """One scene's cycle over its replicas: each replica faint, mean and 16-84 % band, the
    modulus with its 95 % CI."""
    runs, rows, fits = load_runs(curves, summaries)
    curves_, band, fit, stats = _ensemble(runs, rows, fits, protocol)
    first = rows.iloc[0]
    broken = int(stats["n_broken"])
    flag = f"  [CATENATION BROKEN in {broken}]" if broken else ""
    title = (f"{first['scene']}: {first['topology']}, {first['rings']} rings, "
             f"{'charged' if first['charged'] else 'uncharged'}, {len(runs)} "
             f"replica{'s' if len(runs) > 1 else ''}{flag}")
    if protocol != "compression":
        title += "\n" + modulus_label(stats)
    plot_ensemble(curves_, band, protocol, title, out, fit)


def snapshots_figure(scene: Scene, protocol: str, traj: Path, thermo_csv: Path,
                     lattice_data: Path, out: Path) -> None:
    """The rings in 3D at zero strain (first frame) and at the frame nearest the maximum
    strain, coloured there by how far each ring moved."""
    from pamflow.analysis.structure import load_universe

    thermo = pd.read_csv(thermo_csv)
    spec = scene.protocols[protocol]
    u = load_universe(lattice_data, traj)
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
                   f"{scene.name} {protocol}: zero and maximum strain", walls,
                   Rm=centreline_radius(scene.lattice.R, scene.lattice.d), d=scene.lattice.d)


def _by_scene(curves: Sequence[str | Path], summaries: Sequence[str | Path]
              ) -> dict[str, tuple[dict[str, pd.DataFrame], pd.DataFrame, dict[str, dict]]]:
    """The runs of a composite's inputs grouped by (config) scene and protocol."""
    groups: dict[tuple[str, str], tuple[list, list]] = {}
    for curve, summary in zip(curves, summaries, strict=True):
        row = json.loads(Path(summary).read_text())["row"]
        c, s = groups.setdefault((row["scene"], row["protocol"]), ([], []))
        c.append(curve)
        s.append(summary)
    return {f"{scene}/{protocol}": load_runs(c, s) for (scene, protocol), (c, s) in
            groups.items()}


Insets = Mapping[str, tuple[Scene, Path, Path]]  # first replica -> (scene, traj, lattice data)


def inset_pose(insets: Insets | None, rows: pd.DataFrame, label: str) -> dict | None:
    """The rings of an ensemble's first replica at the first frame of its trajectory (the
    sample before loading), for a composite panel's inset; None without insets."""
    if not insets:
        return None
    from pamflow.analysis.structure import load_universe
    from pamflow.geometry.poses import ring_poses

    scene, traj, data = insets[str(rows["run"].iloc[0])]
    u = load_universe(data, traj)
    centres, normals = ring_poses(u.atoms.positions.astype(float), scene.lattice.points)
    return {"label": label, "centres": centres, "normals": normals,
            "Rm": centreline_radius(scene.lattice.R, scene.lattice.d), "d": scene.lattice.d}


def figure2(selection: Mapping[str, str], curves: Sequence[str | Path],
            summaries: Sequence[str | Path], out: Path, insets: Insets | None = None) -> None:
    """Compression (top row) and shear (bottom row) per topology, like the paper's Fig. 2,
    each the mean over its replicas with the 16-84 % band, and an inset of the sample."""
    groups = _by_scene(curves, summaries)
    panels = []
    for protocol in ("compression", "shear"):
        for topology, scene in selection.items():
            runs, band, fit, stats = _ensemble(*groups[f"{scene}/{protocol}"], protocol)
            rows = groups[f"{scene}/{protocol}"][1]
            panels.append({"title": f"{topology} {protocol} ({scene}, n = {len(runs)})",
                           "protocol": protocol, "ensembles": [(topology, runs, band, fit)],
                           "insets": [p for p in [inset_pose(insets, rows, topology)] if p]})
    plot_grid(panels, out, "Uncharged loading-unloading cycles (cf. paper Fig. 2)",
              ncols=len(selection))


def figure3(selection: Mapping[str, Mapping[str, str]], curves: Sequence[str | Path],
            summaries: Sequence[str | Path], out: Path, insets: Insets | None = None) -> None:
    """Uncharged vs charged compression with the mean elastic-regime fits and the moduli
    with 95 % CI, like the paper's Fig. 3; the stiffening ratio with its CI in the title;
    insets of both samples before loading."""
    groups = _by_scene(curves, summaries)
    panels = []
    for topology, pair in selection.items():
        ensembles, rows, poses = [], [], []
        for role in ("uncharged", "charged"):
            runs, band, fit, _ = _ensemble(*groups[f"{pair[role]}/compression"], "compression")
            ensembles.append((role, runs, band, fit))
            rows.append(groups[f"{pair[role]}/compression"][1])
            poses.append(inset_pose(insets, rows[-1], role))
        ratio = stiffening_table(pd.concat(rows), {topology: pair}).iloc[0]
        verdict = ("resolved" if ratio["resolved"] else "NOT resolved")
        panels.append({"title": f"{topology}: {pair['uncharged']} vs {pair['charged']}\n"
                                f"stiffening {ratio['stiffening_ratio']:.3g} "
                                f"[{ratio['ratio_ci_low']:.3g}, {ratio['ratio_ci_high']:.3g}] "
                                f"({verdict}; paper {ratio['paper_ratio']:.2g})",
                       "protocol": "compression", "ensembles": ensembles,
                       "insets": [p for p in poses if p]})
    plot_grid(panels, out, "Compression, uncharged vs charged (cf. paper Fig. 3)",
              ncols=len(selection))


def actuation_figures(scene: Scene, *, metrics: Path, times: Path, summary: Path, traj: Path,
                      data: Path, plot: Path, movie: Path, max_frames: int = 60) -> None:
    """The shape metrics against time (PNG) and the motion (GIF, at most `max_frames`
    evenly spaced trajectory frames), from the actuation analysis' tables and the stage's
    trajectory (`traj`, topology `data`)."""
    from pamflow.analysis.structure import load_universe
    from pamflow.plots.actuation import plot_metrics, write_movie

    shape = pd.read_csv(metrics)
    onsets = pd.read_csv(times)
    info = json.loads(Path(summary).read_text())
    bound = "" if info["all_settled"] else " (shape still changing: a lower bound)"
    title = (f"{scene.name}: actuation time {info['actuation_time_s'] * 1e3:.3g} ms{bound}\n"
             f"({info['headline_metric']}, {info['fraction']:.0%} of its final change)")
    plot_metrics(shape, onsets, plot, title)
    spec = scene.protocols["actuation"]
    u = load_universe(Path(data), Path(traj))
    n = len(u.trajectory)
    picks = np.unique(np.linspace(0, n - 1, min(n, max_frames)).round().astype(int))
    frames, stamps = [], []
    dt = scene.timestep("actuation")
    for i in picks:
        u.trajectory[int(i)]
        frames.append(u.atoms.positions.astype(float).copy())
        stamps.append(int(i) * spec.dump_every * dt)
    write_movie(frames, stamps, scene.lattice.points, movie, f"{scene.name}: actuation",
                Rm=centreline_radius(scene.lattice.R, scene.lattice.d), d=scene.lattice.d)
