"""Table of an Eq. 1 timestep sweep from a finished run: config/eq1_timestep.yaml's scenes,
or the scenes given as SCENE=DT_US (e.g. config/paper.yaml's fig3_J4 dt twins).

    snakemake --cores 1 --configfile config/eq1_timestep.yaml --directory DIR
    python benchmarks/eq1_timestep_table.py DIR > docs/tables/eq1_timestep.csv
    python benchmarks/eq1_timestep_table.py . fig3_J4_dt05_r2=0.5 fig3_J4_r2=1 fig3_J4_dt2_r2=2

Per dt: the analysis' modulus (fit to strain 0.02, stderr, R^2), peak stress and hysteresis,
and two things the peak mixes up: the mean loading stress over strain 0.09-0.10 and the rms
scatter of the loading stress about its linear fit in the fit window (the Eq. 1 chatter). A
compression still running gives its loading so far (column `partial` says how far).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from paper_runs_table import cycle_curve  # benchmarks/paper_runs_table.py

from pamflow.analysis.curves import FIT_STRAIN_MAX, fit_modulus, peak_stress
from pamflow.layout import ProtocolFiles, stage_dir
from pamflow.stages.resume import SERIES

SCENES = {"eq1_dt0_1us": 0.1, "eq1_dt0_25us": 0.25, "eq1_dt0_5us": 0.5, "eq1_dt1us": 1.0,
          "eq1_dt1us_ppm1": 1.000001, "eq1_dt1us_ppm2": 1.000002, "eq1_dt1us_ppm3": 1.000003,
          "eq1_dt2us": 2.0}


COLUMNS = ("scene", "dt_us", "modulus_MPa", "modulus_stderr_MPa", "modulus_r2", "peak_stress_MPa",
           "hysteresis_kJ_m3", "loading_stress_9_10pct_MPa", "fit_window_scatter_MPa", "steps",
           "wall_time_s", "partial")

NEAR_TOP = (0.09, 0.10)  # the strain window of the mean loading stress near the top


def loading_numbers(curve: pd.DataFrame) -> dict[str, float]:
    """What the loading branch gives: the analysis' modulus fit (to FIT_STRAIN_MAX, as rule
    analyse fits it), the mean stress over
    strain 0.09-0.10, and the rms scatter of the stress about its linear fit in the fit window
    (the Eq. 1 chatter); NaN where the loading has not reached the strain yet."""
    load = curve[curve["branch"] == "loading"]
    fit = load[load["strain"] <= FIT_STRAIN_MAX]
    top = float(load["strain"].max())
    out = dict.fromkeys(("modulus_MPa", "modulus_stderr_MPa", "modulus_r2",
                         "loading_stress_9_10pct_MPa", "fit_window_scatter_MPa"), float("nan"))
    if top >= FIT_STRAIN_MAX:
        m = fit_modulus(curve)
        line = np.polyfit(fit["strain"], fit["stress_Pa"], 1)
        scatter = (fit["stress_Pa"] - np.polyval(line, fit["strain"])).std()
        out |= {"modulus_MPa": m.modulus_Pa / 1e6, "modulus_stderr_MPa": m.stderr_Pa / 1e6,
                "modulus_r2": m.r2, "fit_window_scatter_MPa": scatter / 1e6}
    if top >= NEAR_TOP[1] * (1 - 1e-3):  # the strain stops a hair short of its amplitude
        near = load[load["strain"] >= NEAR_TOP[0]]
        out["loading_stress_9_10pct_MPa"] = near["stress_Pa"].mean() / 1e6
    return out


def row(results: Path, scene: str, dt_us: float) -> dict[str, float | str]:
    """One dt's numbers: from its compression's summary.json and stress_strain.csv once
    analysed, else from its loading so far (a running stage's series; marked partial)."""
    files = ProtocolFiles.in_layout(results, scene, "compression")
    if files.summary.exists():
        s = json.loads(files.summary.read_text())["row"]
        return {"dt_us": dt_us, **loading_numbers(pd.read_csv(files.curve)),
                "peak_stress_MPa": s["peak_stress_MPa"],
                "hysteresis_kJ_m3": s["hysteresis_kJ_m3"], "steps": s["steps"],
                "wall_time_s": s["wall_time_s"], "partial": ""}
    series, curve = cycle_curve(str(results), scene)
    top = float(curve[curve["branch"] == "loading"]["strain"].max())
    unloading = curve["branch"].iloc[-1] == "unloading"  # the loading is whole, so is its peak
    peak = peak_stress(curve) / 1e6 if unloading else float("nan")
    return {"dt_us": dt_us, **loading_numbers(curve), "peak_stress_MPa": peak,
            "hysteresis_kJ_m3": float("nan"), "steps": int(series["step"].iloc[-1]),
            "wall_time_s": float("nan"),
            "partial": f"running: loading to strain {top:.3g} so far, {curve['branch'].iloc[-1]}"}


def main() -> None:
    results = Path(sys.argv[1]) / "results"
    scenes = dict((a.split("=")[0], float(a.split("=")[1])) for a in sys.argv[2:]) or SCENES
    done = {sc: dt for sc, dt in scenes.items()  # analysed, or a stage running (its series)
            if ProtocolFiles.in_layout(results, sc, "compression").summary.exists()
            or (stage_dir(results, sc, "compression") / SERIES).exists()}
    for sc in (sc for sc in scenes if sc not in done):
        print(f"# {sc}: no compression under {results}, left out", file=sys.stderr)
    table = pd.DataFrame([{"scene": sc} | row(results, sc, dt) for sc, dt in done.items()])
    print(table[list(COLUMNS)].to_csv(index=False, float_format="%.7g"), end="")


if __name__ == "__main__":
    main()
