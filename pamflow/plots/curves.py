"""Stress-strain figures, drawn from the stress_strain.csv tables (never from raw logs)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

PROTOCOL_LABEL = {"compression": ("compressive strain", "compressive stress"),
                  "shear": ("shear strain", "shear stress")}


def _stress_scale(values: np.ndarray) -> tuple[float, str]:
    peak = float(np.nanmax(np.abs(values))) if len(values) else 0.0
    for scale, unit in ((1e6, "MPa"), (1e3, "kPa")):
        if peak >= scale:
            return scale, unit
    return 1.0, "Pa"


def draw_cycle(ax: plt.Axes, curve: pd.DataFrame, label: str, colour: str,
               scale: float, fit: Mapping[str, float] | None = None) -> None:
    """Loading solid, unloading dashed; the elastic-regime fit as a thin black line."""
    for branch, style in (("loading", "-"), ("unloading", "--")):
        part = curve[curve["branch"] == branch]
        ax.plot(part["strain"], part["stress_Pa"] / scale, style, color=colour, lw=1.6,
                label=f"{label} ({branch})")
    if fit and np.isfinite(fit.get("modulus_Pa", np.nan)):
        e = np.linspace(0.0, fit["strain_max"], 20)
        ax.plot(e, (fit["modulus_Pa"] * e + fit.get("intercept_Pa", 0.0)) / scale, color="k",
                lw=0.9, label=f"fit: {fit['modulus_Pa'] / 1e6:.3g} MPa")


def plot_protocol(curve: pd.DataFrame, protocol: str, title: str, path: Path,
                  fit: Mapping[str, float] | None = None) -> None:
    """One loading-unloading cycle of one scene."""
    scale, unit = _stress_scale(curve["stress_Pa"].to_numpy())
    fig, ax = plt.subplots(figsize=(5.2, 4.0), dpi=120)
    draw_cycle(ax, curve, protocol, "tab:blue", scale, fit)
    xl, yl = PROTOCOL_LABEL[protocol]
    ax.set_xlabel(f"{xl} (–)")
    ax.set_ylabel(f"{yl} ({unit})")
    ax.set_title(title, fontsize=10)
    ax.axhline(0, color="0.8", lw=0.8)
    ax.legend(fontsize=7, frameon=False)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_grid(panels: Sequence[Mapping], path: Path, suptitle: str, ncols: int = 2) -> None:
    """Composite like the paper's figures: each panel = {title, protocol, curves: [(label,
    curve, fit or None)]}; every curve of a panel shares the panel's stress unit."""
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.0 * ncols, 3.8 * nrows), dpi=110,
                             squeeze=False)
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    for ax, panel in zip(axes.flat, panels, strict=False):
        allstress = np.concatenate([c["stress_Pa"].to_numpy() for _, c, _ in panel["curves"]])
        scale, unit = _stress_scale(allstress)
        for (label, curve, fit), colour in zip(panel["curves"], colours, strict=False):
            draw_cycle(ax, curve, label, colour, scale, fit)
        xl, yl = PROTOCOL_LABEL[panel["protocol"]]
        ax.set_xlabel(f"{xl} (–)")
        ax.set_ylabel(f"{yl} ({unit})")
        ax.set_title(panel["title"], fontsize=10)
        ax.axhline(0, color="0.8", lw=0.8)
        ax.legend(fontsize=6.5, frameon=False)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(suptitle, fontsize=11)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
