"""Figures of the accuracy-cost study, drawn from results/study/settings.csv."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from pamflow.analysis.study import pareto_front, setting_rate  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402
from pamflow.study import PRESET_KNOB  # noqa: E402

FLOOR = 1e-4  # errors below 0.01 % are drawn at 0.01 % (a log axis has no zero)


def _err_pct(values: pd.Series) -> np.ndarray:
    return np.maximum(100.0 * values.to_numpy(dtype=float), 100.0 * FLOOR)


def plot_error_vs_time(table: pd.DataFrame, path: Path) -> None:
    """One panel per (reference scene, knob): largest relative error of modulus, peak
    stress and hysteresis against the sweep's first setting, vs the wall time of the stage
    the knob acts on."""
    groups = list(table.groupby(["reference", "knob"], sort=False))
    ncols = min(4, len(groups))
    nrows = -(-len(groups) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.6 * ncols, 3.0 * nrows), squeeze=False)
    for ax, ((reference, knob), g) in zip(axes.flat, groups, strict=False):
        g = g.sort_values("order")
        for column, marker, name in (("err_modulus", "o", "modulus"),
                                     ("err_peak_stress", "s", "peak stress"),
                                     ("err_hysteresis", "^", "hysteresis")):
            ax.plot(g["knob_wall_s"], _err_pct(g[column]), marker, ls="none", ms=5,
                    label=name, alpha=0.8)
        for _, r in g.iterrows():
            ax.annotate(r["label"], (r["knob_wall_s"], max(100.0 * r["err_max"], 100 * FLOOR)
                                     if np.isfinite(r["err_max"]) else 100 * FLOOR),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.axhline(5.0, color="grey", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # a narrow decade: labels would overlap
        ax.set_yscale("log")
        stage = g["acts_on"].iloc[0]
        ax.set_xlabel(f"{'settle' if stage == 'equilibrate' else 'loading cycle'} wall time (s)")
        ax.set_ylabel("error vs first setting (%)")
        ax.set_title(f"{reference}: {knob}", fontsize=9)
    for ax in list(axes.flat)[len(groups):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7, loc="best")
    fig.suptitle("Accuracy vs cost per knob (dotted: 5 %; errors < 0.01 % drawn at 0.01 %)",
                 fontsize=10)
    save_figure(fig, path, dpi=120)


def plot_pareto(table: pd.DataFrame, path: Path) -> None:
    """Per reference scene: every setting's largest error vs the wall time of its whole
    run; the line joins the Pareto front, stars are the presets."""
    refs = list(dict.fromkeys(table["reference"]))
    fig, axes = plt.subplots(1, len(refs), figsize=(4.6 * len(refs), 3.8), squeeze=False)
    for ax, ref in zip(axes.flat, refs, strict=True):
        # a run shared by several sweeps (the scene's own settings) counts with its worst error
        rows = table[table["reference"] == ref]
        g = rows.groupby("run", sort=False).agg(
            err_max=("err_max", "max"), total_wall_s=("total_wall_s", "first"),
            label=("label", "first"), knob=("knob", "first")).reset_index()
        err, t = _err_pct(g["err_max"]), g["total_wall_s"].to_numpy(dtype=float)
        for knob, k in g.groupby("knob", sort=False):
            marker = "*" if knob == PRESET_KNOB else "o"
            ax.plot(k["total_wall_s"], _err_pct(k["err_max"]), marker, ls="none",
                    ms=10 if knob == PRESET_KNOB else 5, label=knob, alpha=0.85)
        # the front over every run, the error of each against its own sweep's reference
        front = pareto_front(t, err)
        ax.plot(t[front], err[front], "k-", lw=0.9, label="Pareto front")
        for i in front:
            ax.annotate(g["label"].iloc[i], (t[i], err[i]), fontsize=7, xytext=(3, -9),
                        textcoords="offset points")
        ax.axhline(5.0, color="grey", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # a narrow decade: labels would overlap
        ax.set_yscale("log")
        ax.set_xlabel("wall time of the run, all stages (s)")
        ax.set_ylabel("largest error (%)")
        ax.set_title(ref, fontsize=10)
        ax.legend(fontsize=7, loc="best")
    save_figure(fig, path, dpi=120)


def plot_drag(table: pd.DataFrame, drag: pd.DataFrame, path: Path) -> None:
    """Per reference scene with a rate sweep: modulus, peak stress and hysteresis vs wall
    speed, the straight-line fit and its zero-speed value (open circle), and the
    quasi-static run if there is one (star at speed 0)."""
    refs = list(dict.fromkeys(drag["reference"])) if len(drag) else []
    quantities = [("modulus_MPa", "modulus (MPa)"), ("peak_stress_MPa", "peak stress (MPa)"),
                  ("hysteresis_kJ_m3", "hysteresis (kJ/m³)")]
    fig, axes = plt.subplots(max(1, len(refs)), 3, figsize=(11, 3.0 * max(1, len(refs))),
                             squeeze=False)
    for row, ref in zip(axes, refs, strict=False):
        d = drag[drag["reference"] == ref]
        g = table[(table["reference"] == ref) & (table["knob"] == d["knob"].iloc[0])]
        rates = np.array([setting_rate(json.loads(s)) for s in g["settings"]])
        for ax, (q, name) in zip(row, quantities, strict=True):
            fit = d[d["quantity"] == q].iloc[0]
            y = g[q].to_numpy(dtype=float)
            moving = rates > 0
            ax.plot(rates[moving] * 100, y[moving], "o", label="runs")
            x = np.linspace(0, rates[moving].max(), 20)
            ax.plot(x * 100, fit["zero_rate_extrapolation"] + fit["slope_per_m_s"] * x, "k-",
                    lw=0.9, label="linear fit")
            ax.plot([0], [fit["zero_rate_extrapolation"]], "o", mfc="none", mec="k", ms=8,
                    label=f"speed 0: {fit['fraction_surviving']:.0%} of 1 cm/s")
            if np.any(rates == 0):
                ax.plot([0], y[rates == 0], "*", ms=12, color="C3", label="quasi-static run")
            ax.set_xlabel("wall speed (cm/s)")
            ax.set_ylabel(name)
            ax.set_title(ref, fontsize=9)
            ax.legend(fontsize=7)
    fig.suptitle("Drag vs geometry: compression results vs loading rate (TDAMP 10 µs)",
                 fontsize=10)
    save_figure(fig, path, dpi=120)
