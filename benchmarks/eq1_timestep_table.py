"""Table of an Eq. 1 timestep sweep from a finished run: config/eq1_timestep.yaml's scenes,
or the scenes given as SCENE=DT_US (e.g. config/paper.yaml's fig3_J4 dt twins).

    snakemake --cores 1 --configfile config/eq1_timestep.yaml --directory DIR
    python benchmarks/eq1_timestep_table.py DIR > docs/tables/eq1_timestep.csv
    python benchmarks/eq1_timestep_table.py . fig3_J4_dt05_r2=0.5 fig3_J4_r2=1 fig3_J4_dt2_r2=2

Per dt: the analysis' modulus (fit to strain 0.02, stderr, R^2), peak stress and hysteresis,
and two things the peak mixes up: the mean loading stress over strain 0.09-0.10 and the rms
scatter of the loading stress about its linear fit in the fit window (the Eq. 1 chatter).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

SCENES = {"eq1_dt0_1us": 0.1, "eq1_dt0_25us": 0.25, "eq1_dt0_5us": 0.5, "eq1_dt1us": 1.0,
          "eq1_dt2us": 2.0}


def row(results: Path, scene: str, dt_us: float) -> dict[str, float]:
    """One dt's numbers from its compression's summary.json, stress_strain.csv, run.json."""
    out = results / scene / "compression"
    s = json.loads((out / "summary.json").read_text())["row"]
    d = pd.read_csv(out / "stress_strain.csv")
    load = d[d["branch"] == "loading"]
    fit = load[load["strain"] <= 0.02]
    line = np.polyfit(fit["strain"], fit["stress_Pa"], 1)
    scatter = (fit["stress_Pa"] - np.polyval(line, fit["strain"])).std()
    return {"dt_us": dt_us, "modulus_MPa": s["modulus_MPa"],
            "modulus_stderr_MPa": s["modulus_stderr_MPa"], "modulus_r2": s["modulus_r2"],
            "peak_stress_MPa": s["peak_stress_MPa"], "hysteresis_kJ_m3": s["hysteresis_kJ_m3"],
            "loading_stress_9_10pct_MPa": load[load["strain"] >= 0.09]["stress_Pa"].mean() / 1e6,
            "fit_window_scatter_MPa": scatter / 1e6, "steps": s["steps"],
            "wall_time_s": s["wall_time_s"]}


def main() -> None:
    results = Path(sys.argv[1]) / "results"
    scenes = dict((a.split("=")[0], float(a.split("=")[1])) for a in sys.argv[2:]) or SCENES
    done = {sc: dt for sc, dt in scenes.items()
            if (results / sc / "compression" / "summary.json").exists()}
    for sc in scenes.keys() - done.keys():
        print(f"# {sc}: no finished compression under {results}, left out", file=sys.stderr)
    table = pd.DataFrame([row(results, sc, dt) for sc, dt in done.items()])
    print(table.to_csv(index=False, float_format="%.5g"), end="")


if __name__ == "__main__":
    main()
