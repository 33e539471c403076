"""Actuation curves of several scenes on one time axis: the relative change of the radius of
gyration and of the centre-of-mass height since the charges came on, each scene's actuation
time (90 % of its final change, actuation_times.csv) marked, and the paper's actuation time as
a grey line. Reads metrics.csv and actuation_times.csv of each scene's actuation stage under a
results root in the standard layout. The time axis is logarithmic, so that times that differ
by a factor (a drag time, a sample size) are as far apart as the factor. Nothing is asserted;
n = 1 per curve.

    python benchmarks/actuation_curves.py --config config/config.yaml \\
        --config config/t_shape_damping.yaml t_shape t_shape_tdamp100us t_shape_tdamp1ms \\
        --out docs/figures/t_shape_damping.png
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from pamflow.analysis.tables import paper_actuation_time  # noqa: E402
from pamflow.config import load_config_file  # noqa: E402
from pamflow.layout import stage_dir  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402

METRICS = {"rg_m": "radius of gyration", "com_z_m": "centre-of-mass height"}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", action="append", help="config file; repeat to add more "
                    "(later ones merge onto earlier ones, as snakemake --configfile merges them)")
    ap.add_argument("--results", default="results")
    ap.add_argument("--title", default="Actuation of the T-shape")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    scenes = load_config_file(*(args.config or ["config/config.yaml"]))
    fig, axes = plt.subplots(1, len(METRICS), figsize=(5.2 * len(METRICS), 4.2), sharex=True)
    paper_t = {}
    for i, name in enumerate(args.scenes):
        scene = scenes[name]
        out = stage_dir(args.results, name, "actuation")
        metrics = pd.read_csv(out / "metrics.csv")
        times = pd.read_csv(out / "actuation_times.csv").set_index("metric")
        t_ms = 1e3 * metrics["time_s"]
        label = (f"{name} ({scene.lattice.points} points, "
                 f"TDAMP {1e6 * scene.damping('actuation'):g} µs)")
        colour = f"C{i}"
        for ax, (m, title) in zip(axes, METRICS.items(), strict=True):
            change = metrics[m] / metrics[m].iloc[0] - 1
            ax.plot(t_ms[1:], change[1:], color=colour,
                    label=f"{label}: {1e3 * times.loc[m, 't_actuation_s']:.3g} ms")
            ax.axvline(1e3 * times.loc[m, "t_actuation_s"], color=colour, ls="--", lw=0.8)
            ax.set_title(title)
        paper_t[scene.paper] = paper_actuation_time(scene)
    for ax in axes:
        for paper, t in paper_t.items():
            if math.isnan(t):  # the paper gives no time for this scene
                continue
            ms = 1e3 * t
            ax.axvline(ms, color="0.5", lw=2, alpha=0.5)
            ax.annotate(f"paper {paper} {ms:g} ms", (ms, 0.98), xycoords=("data", "axes fraction"),
                        rotation=90, va="top", ha="right", fontsize=8, color="0.4")
        ax.set_xscale("log")
        ax.set_xlabel("time since the charges came on (ms)")
        ax.set_ylabel("relative change (-)")
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle(f"{args.title}\n(dashed: 90 % of each curve's final change; n = 1 each)",
                 fontsize=10)
    save_figure(fig, args.out, dpi=130)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
