"""Convergence figure: modulus and stiffening ratio with 95 % CI against ring count, and the
measured cost of each point."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

COLOURS = {"J4": "tab:blue", "T6": "tab:red"}


def _errorbar(ax: plt.Axes, x: np.ndarray, y: np.ndarray, lo: np.ndarray, hi: np.ndarray,
              **kw) -> None:  # type: ignore[no-untyped-def]
    err = np.vstack([y - lo, hi - y])
    err = np.where(np.isfinite(err), err, 0.0)
    ax.errorbar(x, y, yerr=err, capsize=3, marker="o", ms=4, **kw)


def plot_convergence(table: pd.DataFrame, path: Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 3.9), dpi=110)
    for topology, part in table.groupby("topology"):
        c = COLOURS.get(str(topology), "k")
        x = part["rings"].to_numpy(float)
        for role, style in (("uncharged", "-"), ("charged", "--")):
            if f"{role}_modulus_MPa" not in part:
                continue
            _errorbar(axes[0], x, part[f"{role}_modulus_MPa"].to_numpy(float),
                      part[f"{role}_modulus_ci_low"].to_numpy(float),
                      part[f"{role}_modulus_ci_high"].to_numpy(float), color=c, ls=style,
                      label=f"{topology} {role}")
            axes[2].plot(x, part[f"{role}_wall_s_per_replica"], style, marker="o", color=c,
                         label=f"{topology} {role}")
        if "stiffening_ratio" in part:
            _errorbar(axes[1], x, part["stiffening_ratio"].to_numpy(float),
                      part["ratio_ci_low"].to_numpy(float), part["ratio_ci_high"].to_numpy(float),
                      color=c, label=f"{topology}")
            paper = part["paper_ratio"].dropna()
            if len(paper):
                axes[1].axhline(float(paper.iloc[0]), color=c, lw=0.8, ls=":",
                                label=f"{topology} paper")
    axes[0].set(xlabel="rings", ylabel="modulus (MPa), mean and 95 % CI",
                title="compression modulus")
    axes[0].axhline(0, color="0.8", lw=0.8)
    axes[1].axhline(1, color="0.6", lw=0.8)
    axes[1].set(xlabel="rings", ylabel="charged / uncharged modulus",
                title="stiffening ratio (95 % CI; resolved if it excludes 1)")
    axes[2].set(xlabel="rings", ylabel="wall time per replica (s)", xscale="log",
                yscale="log", title="cost (LAMMPS stages, measured)")
    for ax in axes:
        ax.legend(fontsize=7, frameon=False)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
