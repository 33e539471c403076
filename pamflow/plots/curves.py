"""Stress-strain figures, drawn from the stress_strain.csv tables (never from raw logs)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from pamflow.plots.figure import save_figure  # noqa: E402

PROTOCOL_LABEL = {"compression": ("compressive strain", "compressive stress"),
                  "shear": ("shear strain", "shear stress")}


def _stress_scale(values: np.ndarray) -> tuple[float, str]:
    peak = float(np.nanmax(np.abs(values))) if len(values) else 0.0
    for scale, unit in ((1e6, "MPa"), (1e3, "kPa")):
        if peak >= scale:
            return scale, unit
    return 1.0, "Pa"


def draw_ensemble(ax: plt.Axes, runs: Sequence[pd.DataFrame], band: pd.DataFrame, label: str,
                  colour: str, scale: float, fit: Mapping[str, float] | None = None) -> None:
    """Every replica as a faint line, the ensemble mean (loading solid, unloading dashed) and
    its 16-84 % band across replicas (shaded, where at least two replicas reach); `fit`
    (modulus_Pa, intercept_Pa, strain_max, label) the mean elastic-regime fit, thin black."""
    for run in runs:
        ax.plot(run["strain"], run["stress_Pa"] / scale, color=colour, lw=0.5, alpha=0.3)
    for branch, style in (("loading", "-"), ("unloading", "--")):
        part = band[band["branch"] == branch]
        ax.plot(part["strain"], part["stress_mean_Pa"] / scale, style, color=colour, lw=1.6,
                label=f"{label} ({branch}{', mean' if len(runs) > 1 else ''})")
        ax.fill_between(part["strain"], part["stress_p16_Pa"] / scale,
                        part["stress_p84_Pa"] / scale, color=colour, alpha=0.2, lw=0)
    if fit and np.isfinite(fit.get("modulus_Pa", np.nan)):
        e = np.linspace(0.0, fit["strain_max"], 20)
        ax.plot(e, (fit["modulus_Pa"] * e + fit.get("intercept_Pa", 0.0)) / scale, color="k",
                lw=0.9, label=fit.get("label", f"fit: {fit['modulus_Pa'] / 1e6:.3g} MPa"))


def plot_ensemble(runs: Sequence[pd.DataFrame], band: pd.DataFrame, protocol: str,
                  title: str, path: Path, fit: Mapping[str, float] | None = None) -> None:
    """One scene's loading-unloading cycle over its replicas: mean curve with its band."""
    scale, unit = _stress_scale(np.concatenate([r["stress_Pa"].to_numpy() for r in runs]))
    fig, ax = plt.subplots(figsize=(5.2, 4.0), dpi=120)
    draw_ensemble(ax, runs, band, protocol, "tab:blue", scale, fit)
    _finish(ax, protocol, unit, title)
    save_figure(fig, path)


def _finish(ax: plt.Axes, protocol: str, unit: str, title: str, loc: str = "best") -> None:
    xl, yl = PROTOCOL_LABEL[protocol]
    ax.set_xlabel(f"{xl} (–)")
    ax.set_ylabel(f"{yl} ({unit})")
    ax.set_title(title, fontsize=9)
    ax.axhline(0, color="0.8", lw=0.8)
    ax.legend(fontsize=6.5, frameon=False, loc=loc)


def draw_inset(ax: plt.Axes, inset: Mapping, k: int) -> None:
    """The k-th inset of a panel (top, right of the legend, side by side, where a loading
    cycle leaves the axes empty): the sample's rings as 3D tubes, one colour per ring,
    labelled like its curves."""
    from pamflow.plots.rings3d import draw_rings, ring_colours

    box = ax.inset_axes((0.33 + 0.27 * k, 0.5, 0.27, 0.5), projection="3d",
                        computed_zorder=False)
    c = inset["centres"]
    draw_rings(box, c, inset["normals"], inset["Rm"], inset["d"], ring_colours(len(c)))
    box.set_axis_off()
    box.patch.set_alpha(0.0)  # the curves stay visible behind the sample
    box.text2D(0.5, 0.12, inset["label"], transform=box.transAxes, ha="center", fontsize=7)


def plot_grid(panels: Sequence[Mapping], path: Path, suptitle: str, ncols: int = 2) -> None:
    """Composite like the paper's figures: each panel = {title, protocol, ensembles: [(label,
    replica curves, band)], insets: [draw_inset's dicts]}; every ensemble of a panel shares
    the panel's stress unit."""
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.0 * ncols, 3.8 * nrows), dpi=110,
                             squeeze=False)
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    for ax, panel in zip(axes.flat, panels, strict=False):
        allstress = np.concatenate([r["stress_Pa"].to_numpy() for _, runs, _, _ in
                                    panel["ensembles"] for r in runs])
        scale, unit = _stress_scale(allstress)
        for (label, runs, band, fit), colour in zip(panel["ensembles"], colours, strict=False):
            draw_ensemble(ax, runs, band, label, colour, scale, fit)
        _finish(ax, panel["protocol"], unit, panel["title"],
                "upper left" if panel.get("insets") else "best")
        for k, inset in enumerate(panel.get("insets", [])):
            draw_inset(ax, inset, k)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(suptitle, fontsize=11)
    save_figure(fig, path)
