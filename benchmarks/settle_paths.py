"""Settle paths at several Langevin dampings, side by side in rescaled time.

Overdamped, a ring moves at v = TDAMP F / m: the same path at every TDAMP, traversed at a
speed proportional to TDAMP. So the runs of config/settle_paths.yaml are plotted against
t TDAMP / 100 us (the time a TDAMP 100 us run takes to the same point), with the height of
the sample and the force left on a ring as a fraction of its weight, estimated from the KE
per ring as sqrt(2 KE / m) / (g TDAMP) (the drift-speed reading of settle.residual_force).
Prints each run's steps, end state and its differences from the reference run (the lightest
damping that settled, or --reference) and writes the figure. Nothing is asserted.

    snakemake --cores 2 --keep-going --configfile config/settle_paths.yaml
    python benchmarks/settle_paths.py [--config config/settle_paths.yaml]
                                      [--out docs/figures/settle_paths.png] [--reference NAME]
                                      [--title TEXT]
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
import yaml  # noqa: E402

from pamflow.analysis.study import points_mean_z  # noqa: E402
from pamflow.config import load_scenes, validate  # noqa: E402
from pamflow.plots.figure import save_figure  # noqa: E402
from pamflow.stages.series import read_series  # noqa: E402

TAU_REF = 100e-6  # s: rescaled times are those of a TDAMP 100 us run


def run_state(stage_dir: Path, scene) -> dict:
    """Steps, end state and the series of one settle (settled or stopped at its cap)."""
    series = read_series(stage_dir / "series.txt")
    info = json.loads((stage_dir / "run.json").read_text()) if (stage_dir / "run.json").exists() \
        else {}
    last = series.iloc[-1]
    com = points_mean_z(stage_dir.parent, stage_dir.name)  # NaN without a final state
    return {"scene": scene.name, "tdamp_s": scene.settle.damping,
            "timestep_s": scene.settle.timestep or scene.dynamics.timestep,
            "steps": int(last["step"]), "settled": bool(info.get("settled", False)),
            "simulated_s": float(last["time_s"]),
            "rescaled_s": float(last["time_s"]) * scene.settle.damping / TAU_REF,
            "height_m": float(last["zmax_m"] - last["zmin_m"]), "com_z_m": com,
            "pe_J": float(last["pe_J"]), "wall_s": info.get("wall_time_s", float("nan")),
            "series": series}


def residual_fraction(ke: np.ndarray, mass: float, g: float, tdamp: float) -> np.ndarray:
    """Force left on a ring over its weight, read from the KE per ring as a drift speed."""
    return np.sqrt(2 * np.clip(ke, 0, None) / mass) / (g * tdamp)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config/settle_paths.yaml")
    ap.add_argument("--out", default="docs/figures/settle_paths.png")
    ap.add_argument("--title", default="Overdamped settles follow one path",
                    help="title of the height panel")
    ap.add_argument("--reference", help="scene compared against (default: the lightest "
                                        "damping that settled)")
    args = ap.parse_args()
    config = validate(yaml.safe_load(Path(args.config).read_text()))
    results = Path(config["results"])
    scenes = load_scenes(config)
    runs = [run_state(results / name / "equilibrate", s) for name, s in scenes.items()
            if (results / name / "equilibrate" / "series.txt").exists()]
    if not runs:
        raise SystemExit(f"no settle series under {results}: run the workflow on {args.config}")
    runs.sort(key=lambda r: r["tdamp_s"])
    settled = [r for r in runs if r["settled"]]
    ref = next((r for r in runs if r["scene"] == args.reference), None) if args.reference \
        else (settled[0] if settled else runs[0])
    table = pd.DataFrame([{k: v for k, v in r.items() if k != "series"} for r in runs])
    for col in ("height_m", "com_z_m", "pe_J"):
        table[f"d_{col}"] = (table[col] - ref[col]) / abs(ref[col])
    table["steps_vs_ref"] = table["steps"] / ref["steps"]
    pd.set_option("display.width", 200)
    print(f"reference: {ref['scene']}")
    print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))

    g = next(iter(scenes.values())).gravity.g
    fig, (ax_h, ax_f) = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    styles = ["-", "--", "-.", ":"]
    for i, r in enumerate(runs):  # lightest damping widest, so the overlapping paths show
        style = {"ls": styles[i % len(styles)], "lw": max(0.8, 2.8 - 0.4 * i)}
        s = r["series"]
        scene = scenes[r["scene"]]
        t = s["time_s"].to_numpy() * r["tdamp_s"] / TAU_REF
        label = f"{r['scene']}: TDAMP {r['tdamp_s'] * 1e6:g} us ({r['steps']:.3g} steps"
        label += ")" if r["settled"] else ", not settled)"
        ax_h.plot(t[1:], 1e3 * (s["zmax_m"] - s["zmin_m"]).to_numpy()[1:], label=label, **style)
        ax_f.plot(t[1:], residual_fraction(s["ke_per_ring_J"].to_numpy()[1:],
                                           scene.lattice.mass, g, r["tdamp_s"]), **style)
    ax_h.set(xscale="log", xlabel="t x TDAMP / 100 us (s)", ylabel="sample height (mm)",
             title=args.title)
    ax_f.set(xscale="log", yscale="log", xlabel="t x TDAMP / 100 us (s)",
             ylabel="residual force / weight  (sqrt(2 KE/m) / g TDAMP)",
             title="Rest criterion of settle.residual_force")
    threshold = next(iter(scenes.values())).settle.residual_force
    if threshold:
        ax_f.axhline(threshold, color="k", ls=":", lw=1, label=f"residual_force {threshold:g}")
        ax_f.legend(loc="lower left", fontsize=8)
    ax_h.legend(fontsize=7)
    save_figure(fig, args.out, dpi=130)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
