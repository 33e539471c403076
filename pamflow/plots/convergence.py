"""Convergence figure: modulus and stiffening ratio with 95 % CI against ring count, and the
measured cost of each point."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from pamflow.plots.figure import save_figure  # noqa: E402

COLOURS = {"J4": "tab:blue", "T6": "tab:red"}


def _errorbar(ax: plt.Axes, x: np.ndarray, y: np.ndarray, lo: np.ndarray, hi: np.ndarray,
              **kw) -> None:  # type: ignore[no-untyped-def]
    err = np.vstack([y - lo, hi - y])
    err = np.where(np.isfinite(err), err, 0.0)
    ax.errorbar(x, y, yerr=err, capsize=3, ms=4, **{"marker": "o", **kw})


PROTOCOL_TEXT = {"rate": "at the scene's rate", "quasistatic": "quasi-static"}
MARKERS = {"rate": "o", "quasistatic": "s"}


def plot_convergence(table: pd.DataFrame, path: Path) -> None:
    """Modulus per protocol (one panel each), stiffening ratio and cost against ring count."""
    if "protocol" not in table:
        table = table.assign(protocol="rate")
    protocols = [p for p in PROTOCOL_TEXT if p in set(table["protocol"])]
    fig, axes = plt.subplots(1, len(protocols) + 2, figsize=(4.5 * (len(protocols) + 2), 3.9),
                             dpi=110)
    ratio_ax, cost_ax = axes[-2], axes[-1]
    for (topology, protocol), part in table.groupby(["topology", "protocol"]):
        c = COLOURS.get(str(topology), "k")
        m = MARKERS.get(str(protocol), "o")
        mod_ax = axes[protocols.index(str(protocol))]
        tag = "" if len(protocols) == 1 else f", {PROTOCOL_TEXT[str(protocol)]}"
        x = part["rings"].to_numpy(float)
        for role, style in (("uncharged", "-"), ("charged", "--")):
            if f"{role}_modulus_MPa" not in part:
                continue
            _errorbar(mod_ax, x, part[f"{role}_modulus_MPa"].to_numpy(float),
                      part[f"{role}_modulus_ci_low"].to_numpy(float),
                      part[f"{role}_modulus_ci_high"].to_numpy(float), color=c, ls=style,
                      marker=m, label=f"{topology} {role}")
            cost_ax.plot(x, part[f"{role}_wall_s_per_replica"], style, marker=m, color=c,
                         label=f"{topology} {role}{tag}")
        if "stiffening_ratio" in part:
            _errorbar(ratio_ax, x, part["stiffening_ratio"].to_numpy(float),
                      part["ratio_ci_low"].to_numpy(float), part["ratio_ci_high"].to_numpy(float),
                      color=c, marker=m, ls="-" if protocol == "rate" else ":",
                      label=f"{topology}{tag}")
            paper = part["paper_ratio"].dropna()
            if len(paper) and protocol == protocols[0]:
                ratio_ax.axhline(float(paper.iloc[0]), color=c, lw=0.8, ls=":",
                                 label=f"{topology} paper")
    for ax, protocol in zip(axes, protocols, strict=False):
        ax.set(xlabel="rings", ylabel="modulus (MPa), mean and 95 % CI",
               title=f"compression modulus, {PROTOCOL_TEXT[protocol]}")
        ax.axhline(0, color="0.8", lw=0.8)
    ratio_ax.axhline(1, color="0.6", lw=0.8)
    ratio_ax.set_yscale("symlog", linthresh=1.0)  # ratios span 0.1-100 and change sign
    ratio_ax.set(xlabel="rings", ylabel="charged / uncharged modulus",
                 title="stiffening ratio (95 % CI; resolved if it excludes 1)")
    cost_ax.set(xlabel="rings", ylabel="wall time per replica (s)", xscale="log",
                yscale="log", title="cost (LAMMPS stages, measured)")
    for ax in axes:
        ax.legend(fontsize=7, frameon=False)
    save_figure(fig, path)
