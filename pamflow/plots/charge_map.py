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

from pamflow.plots.figure import save_figure  # noqa: E402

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
    cmap = plt.get_cmap("RdBu_r").with_extremes(bad="0.92")
    mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(gs) + 1) - 0.5,
                         np.ma.masked_invalid(grid), cmap=cmap, norm=norm)
    for _, row in part.iterrows():
        i, j = gs.index(row["group"]), xs.index(row["d_over_R"])
        if not row["resolved"]:
            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="///",
                                   edgecolor="0.45", lw=0))
        ax.text(j, i, _cell_text(row), ha="center", va="center", fontsize=6.5,
                color="k" if row["resolved"] else "0.3",
                fontweight="bold" if row["resolved"] else "normal",
                bbox={"facecolor": "white", "alpha": 0.75, "edgecolor": "none", "pad": 1.5})
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(gs)), [f"{g:g}" for g in gs])
    ax.set(xlabel="d/R (σ/d, ε/σ and point spacing/σ held)",
           ylabel="G = Q² / (4πε₀ L²) / (m g)")
    return mesh


def _profiles(ax: plt.Axes, table: pd.DataFrame) -> None:
    """Ratio against d/R at each G, both topologies on one axis: the conjecture's question
    (does stiffening grow as d/R shrinks at equal G?) read directly, CIs as bars."""
    charged = table[table["role"] == "charged"]
    groups = sorted(charged["group"].unique())
    colours = plt.get_cmap("viridis")(np.linspace(0.1, 0.85, max(len(groups), 1)))
    for (top, part), ls, marker in zip(charged.groupby("topology"), ("-", "--"), ("o", "s"),
                                       strict=False):
        for g, c in zip(groups, colours, strict=True):
            sub = part[part["group"] == g].sort_values("d_over_R")
            x, y = sub["d_over_R"].to_numpy(float), sub["stiffening_ratio"].to_numpy(float)
            lo, hi = sub["ratio_ci_low"].to_numpy(float), sub["ratio_ci_high"].to_numpy(float)
            ok = y > 0
            err = np.vstack([y - lo, hi - y])[:, ok]
            ax.errorbar(x[ok], y[ok], yerr=np.where(np.isfinite(err) & (err >= 0), err, 0),
                        ls=ls, marker=marker, ms=4, capsize=2, color=c,
                        label=f"{top}, G = {g:g}")
            res = sub["resolved"].to_numpy(bool) & ok
            ax.plot(x[res], y[res], marker, ms=8, mfc="none", color=c)
    hidden = int((~(charged["stiffening_ratio"] > 0)).sum())
    if hidden:  # a log axis cannot show them; the map panels do
        ax.text(0.02, 0.02, f"{hidden} ratio(s) <= 0 or undefined not drawn (see the map)",
                transform=ax.transAxes, fontsize=7, color="0.3")
    xs = table["d_over_R"].to_numpy(float)
    pad = 0.08 * max(float(np.ptp(xs)), 0.05)
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.axhline(1, color="0.6", lw=0.8)
    ax.set_yscale("log")
    ax.set(xlabel="d/R", ylabel="charged / uncharged modulus",
           title="ratio vs d/R at equal G (95 % CI; ringed: resolved)")
    ax.title.set_fontsize(9)
    ax.legend(fontsize=6.5, frameon=False, ncol=2)


def plot_charge_map(table: pd.DataFrame, path: Path) -> None:
    """One map panel per topology (colour = log2 of the stiffening ratio; grey: no positive
    ratio, or the uncharged row; hatched = not resolved, see the table's note), then the
    ratio against d/R at each G for every topology on one axis."""
    tops = sorted(table["topology"].unique())
    fig, axes = plt.subplots(1, len(tops) + 3, figsize=(5.0 * len(tops) + 7.4, 4.6), dpi=110,
                             gridspec_kw={"width_ratios": [1.0] * len(tops) + [0.05, 0.3, 1.15],
                                          "wspace": 0.3}, squeeze=False)
    axes[0][len(tops) + 1].axis("off")  # room for the colour bar's labels
    norm = TwoSlopeNorm(vcenter=0.0, vmin=-LOG2_SPAN, vmax=LOG2_SPAN)
    mesh = None
    for ax, top in zip(axes[0], tops, strict=False):
        part = table[table["topology"] == top]
        mesh = _panel(ax, part, norm)
        ax.set_title(f"{top}: {int(part['rings'].iloc[0])} rings, charged / uncharged "
                     "modulus", fontsize=9)
    if mesh is not None:
        bar = fig.colorbar(mesh, cax=axes[0][len(tops)])
        ticks = np.arange(-LOG2_SPAN, LOG2_SPAN + 1)
        bar.set_ticks(ticks, labels=[f"×{2.0**t:g}" for t in ticks])
        bar.set_label("stiffening ratio (mean; 95 % CI in the cell)", fontsize=8)
    _profiles(axes[0][-1], table)
    fig.text(0.01, -0.04, "hatched: not resolved (CI spans 1, fewer than 3 replicas, or a "
             "modulus CI at or below 0: the table's note says which); grey: uncharged row "
             "(E₀, the modulus the ratios divide by) or no positive ratio", fontsize=7,
             color="0.3")
    save_figure(fig, path, tight=False, bbox_inches="tight")
