"""The d/R x charge map figure: per topology, the stiffening ratio of every (d/R, G) cell
with its 95 % CI and charge per ring; unresolved cells hatched, the uncharged row giving the
reference modulus the ratios divide by."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

LOG2_SPAN = 3.0  # colour saturates at x8 and x1/8


def _fmt(x: float) -> str:
    return "—" if not np.isfinite(x) else f"{x:.3g}"


def _cell_text(row: pd.Series) -> str:
    if row["role"] == "uncharged":
        return (f"E₀ {_fmt(row['modulus_MPa'])} MPa\n[{_fmt(row['modulus_ci_low'])}, "
                f"{_fmt(row['modulus_ci_high'])}]\nn {row['n']}")
    return (f"×{_fmt(row['stiffening_ratio'])}\n[{_fmt(row['ratio_ci_low'])}, "
            f"{_fmt(row['ratio_ci_high'])}]\n{row['charge_nC']:.3g} nC, n {row['n']}")


def _panel(ax: plt.Axes, part: pd.DataFrame, norm: TwoSlopeNorm) -> matplotlib.cm.ScalarMappable:
    xs = sorted(part["d_over_R"].unique())
    gs = sorted(part["group"].unique())
    grid = np.full((len(gs), len(xs)), np.nan)
    for _, row in part.iterrows():
        i, j = gs.index(row["group"]), xs.index(row["d_over_R"])
        if row["role"] == "charged" and row["stiffening_ratio"] > 0:
            grid[i, j] = np.log2(row["stiffening_ratio"])
    cmap = plt.get_cmap("RdBu_r").copy()
    cmap.set_bad("0.92")
    mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(gs) + 1) - 0.5,
                         np.ma.masked_invalid(grid), cmap=cmap, norm=norm)
    for _, row in part.iterrows():
        i, j = gs.index(row["group"]), xs.index(row["d_over_R"])
        if not row["resolved"]:
            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="///",
                                   edgecolor="0.45", lw=0))
        ax.text(j, i, _cell_text(row), ha="center", va="center", fontsize=6.5,
                color="k" if row["resolved"] else "0.35",
                fontweight="bold" if row["resolved"] else "normal")
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(gs)), [f"{g:g}" for g in gs])
    ax.set(xlabel="d/R (σ/d and point spacing/σ held)",
           ylabel="G = Q² / (4πε₀ L²) / (m g)")
    return mesh


def plot_charge_map(table: pd.DataFrame, path: Path) -> None:
    """One panel per topology; colour = log2 of the stiffening ratio (grey: no positive
    ratio, or the uncharged row); hatched = not resolved (see the table's note)."""
    tops = sorted(table["topology"].unique())
    fig, axes = plt.subplots(1, len(tops), figsize=(5.2 * len(tops) + 0.8, 4.6), dpi=110,
                             squeeze=False)
    norm = TwoSlopeNorm(vcenter=0.0, vmin=-LOG2_SPAN, vmax=LOG2_SPAN)
    mesh = None
    for ax, top in zip(axes[0], tops, strict=True):
        part = table[table["topology"] == top]
        mesh = _panel(ax, part, norm)
        ax.set_title(f"{top}: {int(part['rings'].iloc[0])} rings, charged / uncharged "
                     "modulus", fontsize=9)
    if mesh is not None:
        bar = fig.colorbar(mesh, ax=list(axes[0]), shrink=0.85, pad=0.02)
        ticks = np.arange(-LOG2_SPAN, LOG2_SPAN + 1)
        bar.set_ticks(ticks, labels=[f"×{2.0**t:g}" for t in ticks])
        bar.set_label("stiffening ratio (mean; 95 % CI in the cell)")
    fig.text(0.01, 0.01, "hatched: not resolved (CI spans 1, too few replicas, or a modulus "
             "CI at or below 0; table note)", fontsize=7, color="0.35")
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
