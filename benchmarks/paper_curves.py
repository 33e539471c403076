"""Stress-strain curves of single runs of the paper's scenes, beside the paper's modulus.

Plots each named run's compression curve (stress_strain.csv of rule analyse; a quasi-static
run's relaxed states as markers) and, dashed, the line of slope E_paper from the origin, with
the fitted modulus in the legend; a quasi-static run still going, its relaxed states so far
(benchmarks/paper_runs_table.py fits those); a continuous cycle still going, its loading so
far. With --contacts, a third panel gives each continuous cycle's contacts per ring <Z> along
it (benchmarks/paper_runs_table.py's cycle_contacts): at a rate where the stress is
collisional, how many rings touch is what carries it. Nothing is asserted; n = 1 per curve.

    python benchmarks/paper_curves.py --config config/paper.yaml fig3_J4_r1 fig3_J4_qs_r1 \
        --title "Fig. 3 J4, 162 rings" --out docs/figures/paper_fig3_J4.png [--contacts]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from paper_runs_table import (  # noqa: E402
    cycle_contacts,
    cycle_curve,
    partial_cycle,
    partial_quasistatic,
    relaxed_curve,
)

from pamflow.analysis.contacts import CONTACT_REACH  # noqa: E402
from pamflow.analysis.tables import paper_modulus  # noqa: E402
from pamflow.config import load_config_file  # noqa: E402
from pamflow.layout import ProtocolFiles  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402

ZOOM_STRAIN = 0.025  # the middle panel: the modulus' fit range (2 %) and a little more


def fit_quality(row: dict) -> str:
    """The fit's R^2 for the legend: a modulus fitted to spikes (R^2 ~ 0) is no modulus."""
    r2 = row.get("modulus_r2")
    return f" (R$^2$ {r2:.2f})" if r2 is not None and np.isfinite(r2) else ""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", nargs="+", default=["config/paper.yaml"],
                    help="config files in --configfile order (a main config, then overlays)")
    ap.add_argument("--results", default="results")
    ap.add_argument("--title", default="")
    ap.add_argument("--out", required=True)
    ap.add_argument("--contacts", action="store_true",
                    help="add a panel of each continuous cycle's contacts per ring")
    ap.add_argument("--log-stress", action="store_true",
                    help="stress on a log axis (charged and uncharged states at rest differ "
                         "by x10-1000; states with no wall force drop out)")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    scenes = load_config_file(*map(Path, args.config))
    fig, axes = plt.subplots(1, 3 if args.contacts else 2,
                             figsize=(16.5 if args.contacts else 11, 4.4))
    ax, zoom = axes[:2]
    papers: dict[float, str] = {}  # the paper's modulus (MPa) of each kind of run drawn
    zoom_top = 0.0  # the largest stress (MPa) any curve reaches in the zoomed strain range
    for i, run in enumerate(args.runs):
        files = ProtocolFiles.in_layout(args.results, run, "compression")
        qs = scenes[run].protocols["compression"].quasistatic is not None
        paper = paper_modulus(scenes[run], "compression") / 1e6
        if np.isfinite(paper):
            papers[paper] = "charged" if scenes[run].charged else "uncharged"
        if files.summary.exists():
            curve = pd.read_csv(files.curve)
            row = json.loads(files.summary.read_text())["row"]
            label = (f"{run}: {'quasi-static' if qs else 'paper protocol'}, "
                     f"E = {row['modulus_MPa']:.3g} MPa{fit_quality(row)}")
        elif qs:  # a quasi-static stage still running: its relaxed states so far
            row = partial_quasistatic(args.results, run)
            _, curve = relaxed_curve(args.results, run)
            label = (f"{run}: quasi-static so far, "
                     f"E = {row['modulus_MPa']:.2g} MPa{fit_quality(row)}")
        else:  # a continuous cycle still running: its loading so far
            row = partial_cycle(args.results, run, scenes[run].contact.sigma)
            _, curve = cycle_curve(args.results, run)
            label = (f"{run}: paper protocol so far, "
                     f"E = {row['modulus_MPa']:.3g} MPa{fit_quality(row)}")
        in_zoom = curve[curve["strain"] <= ZOOM_STRAIN]["stress_Pa"]
        zoom_top = max(zoom_top, float(in_zoom.max()) / 1e6 if len(in_zoom) else 0.0)
        for branch, style in (("loading", "-"), ("unloading", ":")):
            part = curve[curve["branch"] == branch]
            if args.log_stress:  # a log axis has no 0: the unloaded start and any slack state
                part = part[(part["strain"] > 0) & (part["stress_Pa"] > 0)]
            for a in (ax, zoom):
                a.plot(part["strain"], part["stress_Pa"] / 1e6, ("o" if qs else "") + style,
                       color=f"C{i}", ms=4, lw=1,
                       label=label if branch == "loading" else None)
        if args.contacts and not qs:
            frames = cycle_contacts(args.results, run, scenes[run].contact.sigma)
            for branch, style in (("loading", "-"), ("unloading", ":")):
                part = frames[frames["branch"] == branch]
                axes[2].plot(part["strain"], part["contacts_per_ring"], "." + style,
                             color=f"C{i}", lw=1, label=run if branch == "loading" else None)
    e = np.linspace(0.001 if args.log_stress else 0, 0.1, 100)
    for k, (paper, kind) in enumerate(sorted(papers.items())):
        label = f"slope of the paper's E = {paper:g} MPa" + (f" ({kind})" if len(papers) > 1
                                                             else "")
        for a in (ax, zoom):
            a.plot(e, paper * e, "k", ls=("--", "-.")[k % 2], lw=1, label=label)
    for a in (ax, zoom):
        a.set_xlabel("strain (solid: loading, dotted: unloading)")
        a.set_ylabel("stress on the top wall (MPa)")
        a.grid(alpha=0.3)
    title = args.title or ", ".join(args.runs)
    if args.contacts:  # three panels: the title spans them
        fig.suptitle(title)
    else:
        ax.set_title(title)
    ax.legend(fontsize=8)
    zoom.set_xlim(0, ZOOM_STRAIN)
    if args.log_stress:
        for a in (ax, zoom):
            a.set_yscale("log")
    else:
        zoom.set_ylim(-0.05 * zoom_top, 1.05 * zoom_top if zoom_top > 0 else 1.0)
    zoom.set_title("the modulus fit range (strain <= 0.02)")
    if args.contacts:
        axes[2].set_xlabel("strain (solid: loading, dotted: unloading)")
        axes[2].set_ylabel(f"contacts per ring <Z> (points within {CONTACT_REACH:g} sigma)")
        axes[2].set_title("ring contacts in the trajectory frames")
        axes[2].grid(alpha=0.3)
        axes[2].legend(fontsize=8)
    save_figure(fig, args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
