"""Tables of the accuracy-cost study: each setting's results, cost and error.

The error of a setting is measured against the first (most accurate) setting of its sweep,
for the modulus, the peak stress and the hysteresis; the time is what Snakemake's
`benchmark:` file recorded for the stage the setting acts on (the settle for settle.*
settings, the loading cycle otherwise) and for the whole chain of the run.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from pamflow.lammps.data_file import surface_point_positions
from pamflow.lammps.run import loop_times
from pamflow.layout import BENCHMARK_FILE, LATTICE_FILES, PROTOCOL_ANALYSIS_FILES, STAGE_FILES
from pamflow.study import PRESET_KNOB
from pamflow.units import to_si

# Results compared between settings: summary-row column -> error column.
COMPARED = {"modulus_MPa": "err_modulus", "peak_stress_MPa": "err_peak_stress",
            "hysteresis_kJ_m3": "err_hysteresis"}
# The states the preparation stages end in: the settled one, and the charged equilibrium
# (a well-conditioned comparison of charge models, whose loading response may not be).
# Heights: of the sample (point z-span) and of its centre of mass (the gravitational
# potential energy per ring is m g times it); pe_J is the pair energy (contacts, Coulomb).
SETTLE_COMPARED = {"settle_height_m": "err_settle_height", "settle_com_z_m": "err_settle_com_z",
                   "settle_pe_J": "err_settle_pe", "charged_height_m": "err_charged_height",
                   "charged_com_z_m": "err_charged_com_z", "charged_pe_J": "err_charged_pe"}


def read_benchmark(path: Path) -> dict[str, float]:
    """Wall seconds, CPU seconds and peak memory of one Snakemake benchmark file."""
    row = pd.read_csv(path, sep="\t").iloc[-1]
    return {"wall_s": float(row["s"]), "cpu_s": float(row["cpu_time"]),
            "max_rss_mb": float(row["max_rss"]) if row["max_rss"] != "-" else float("nan")}


def _stages(run_dir: Path, protocol: str) -> list[str]:
    return [s for s in ("equilibrate", "charge", protocol)
            if (run_dir / s / STAGE_FILES["run"]).exists()]


def points_mean_z(run_dir: Path, stage: str) -> float:
    """Mean height of the surface points in a stage's final state (equal point masses: the
    centre of mass), or NaN without a final.data."""
    data = run_dir / stage / STAGE_FILES["state"]
    if not data.exists():
        return float("nan")
    return float(surface_point_positions(data, run_dir / "lattice",
                                         _points_per_ring(run_dir))[:, 2].mean())


def _points_per_ring(run_dir: Path) -> int:
    """Surface points per ring, from the lattice's topology.json."""
    topology = json.loads((run_dir / "lattice" / LATTICE_FILES["topology"]).read_text())
    return int(topology["points_per_ring"])


def run_row(results: Path, run: str, protocol: str) -> dict[str, Any]:
    """What one study run measured: the protocol's summary row, the settle's final state,
    steps and benchmark times per stage."""
    run_dir = Path(results) / run
    summary_file = run_dir / protocol / PROTOCOL_ANALYSIS_FILES["summary"]
    summary = json.loads(summary_file.read_text())["row"]
    row: dict[str, Any] = {k: summary[k] for k in (*COMPARED, "modulus_r2", "loss_ratio",
                                                   "catenation_intact")}
    for stage, prefix in (("equilibrate", "settle"), ("charge", "charged")):
        thermo = run_dir / stage / STAGE_FILES["thermo"]
        if thermo.exists():
            last = pd.read_csv(thermo).iloc[-1]
            row[f"{prefix}_height_m"] = float(last["zmax_m"] - last["zmin_m"])
            row[f"{prefix}_pe_J"] = float(last["pe_J"])
            row[f"{prefix}_com_z_m"] = points_mean_z(run_dir, stage)
        else:
            row[f"{prefix}_height_m"] = row[f"{prefix}_pe_J"] = float("nan")
            row[f"{prefix}_com_z_m"] = float("nan")
    total_wall = total_cpu = 0.0
    for stage in _stages(run_dir, protocol):
        info = json.loads((run_dir / stage / STAGE_FILES["run"]).read_text())
        bench = read_benchmark(run_dir / stage / BENCHMARK_FILE)
        key = "protocol" if stage == protocol else stage
        row[f"{key}_steps"] = int(info["steps"])
        row[f"{key}_timestep_s"] = float(info["timestep_s"])
        row[f"{key}_wall_s"] = bench["wall_s"]
        row[f"{key}_cpu_s"] = bench["cpu_s"]
        log = (run_dir / stage / STAGE_FILES["lammps_log"]).read_text()
        row[f"{key}_loop_s"] = sum(t for t, _ in loop_times(log))
        total_wall += bench["wall_s"]
        total_cpu += bench["cpu_s"]
    row["total_wall_s"] = total_wall
    row["total_cpu_s"] = total_cpu
    return row


def _relative(values: pd.Series, ref: float) -> pd.Series:
    if not np.isfinite(ref) or ref == 0:
        return pd.Series(np.nan, index=values.index)
    return (values - ref).abs() / abs(ref)


def study_table(points: list[dict[str, Any]], results: Path, protocol: str) -> pd.DataFrame:
    """One row per study point (reference scene, knob, setting) with results, times and
    relative errors against the sweep's first setting."""
    cache: dict[str, dict[str, Any]] = {}
    rows = []
    for p in points:
        if p["run"] not in cache:
            cache[p["run"]] = run_row(results, p["run"], protocol)
        settings = p.get("settings", {})
        acts_on = "equilibrate" if settings and all(k.startswith("settle.")
                                                    for k in settings) else "protocol"
        row = {"reference": p["reference"], "knob": p["knob"], "label": p["label"],
               "order": p["order"], "run": p["run"], "acts_on": acts_on,
               "settings": json.dumps(settings, default=str)} | cache[p["run"]]
        row["knob_wall_s"] = row[f"{acts_on}_wall_s"]
        rows.append(row)
    table = pd.DataFrame(rows)
    for column in [*COMPARED.values(), *SETTLE_COMPARED.values()]:
        table[column] = np.nan
    for _, group in table.groupby(["reference", "knob"], sort=False):
        ref = group.loc[group["order"].idxmin()]
        for value, err in (COMPARED | SETTLE_COMPARED).items():
            table.loc[group.index, err] = _relative(group[value], float(ref[value]))
        table.loc[group.index, "speedup_knob"] = float(ref["knob_wall_s"]) / group["knob_wall_s"]
        table.loc[group.index, "speedup_protocol"] = (float(ref["protocol_wall_s"])
                                                      / group["protocol_wall_s"])
        table.loc[group.index, "speedup_protocol_loop"] = (float(ref["protocol_loop_s"])
                                                           / group["protocol_loop_s"])
    table["err_max"] = table[list(COMPARED.values())].max(axis=1)
    return table


def preset_table(table: pd.DataFrame) -> pd.DataFrame:
    """The presets' rows: results, errors against the first preset and speed-ups per
    strain cycle (the protocol stage) and per whole chain."""
    rows = table[table["knob"] == PRESET_KNOB].copy()
    if rows.empty:
        return rows
    for _, group in rows.groupby("reference", sort=False):
        ref = group.loc[group["order"].idxmin()]
        rows.loc[group.index, "speedup_total"] = float(ref["total_wall_s"]) / group["total_wall_s"]
        rows.loc[group.index, "compared_with"] = ref["label"]
    keep = ["reference", "label", "compared_with", "modulus_MPa", "peak_stress_MPa",
            "hysteresis_kJ_m3", "err_modulus", "err_peak_stress", "err_hysteresis",
            "protocol_timestep_s", "protocol_steps", "protocol_wall_s", "speedup_protocol",
            "protocol_loop_s", "speedup_protocol_loop",
            "total_wall_s", "speedup_total", "catenation_intact", "run"]
    return rows[keep].rename(columns={"label": "preset"})


def pareto_front(time: np.ndarray, error: np.ndarray) -> np.ndarray:
    """Indices of the settings no other setting beats in both time and error (ascending
    time): the cheapest way to each accuracy."""
    order = np.argsort(time, kind="stable")
    front, best = [], np.inf
    for i in order:
        if np.isfinite(error[i]) and error[i] < best:
            front.append(int(i))
            best = error[i]
    return np.array(front, dtype=int)


RATE_KEY = "protocols.compression.rate"
QUASISTATIC_KEY = "protocols.compression.quasistatic"


def setting_rate(settings: dict[str, Any]) -> float:
    """Wall speed of a setting (m/s), NaN if the setting is not a rate; 0 for quasi-static."""
    if QUASISTATIC_KEY in settings:
        return 0.0
    if RATE_KEY in settings:
        return to_si(settings[RATE_KEY], "speed", RATE_KEY)
    return float("nan")


def drag_table(table: pd.DataFrame, paper_rate: float = 0.01) -> pd.DataFrame:
    """Drag vs geometry, per reference scene with a rate sweep: a straight line through
    hysteresis, peak stress and modulus vs wall speed (Langevin drag is linear in speed, the
    contact response is not rate-dependent once slow), its value at zero speed, and that
    value over the one at `paper_rate` (m/s): the fraction that survives the quasi-static
    limit. A quasi-static run in the sweep (rate 0) is reported beside the extrapolation,
    not used in the fit."""
    rows = []
    for (ref, knob), g in table.groupby(["reference", "knob"], sort=False):
        rates = np.array([setting_rate(json.loads(s)) for s in g["settings"]])
        moving = np.isfinite(rates) & (rates > 0)
        if moving.sum() < 2:
            continue
        for value in COMPARED:
            y = g[value].to_numpy(dtype=float)
            x = rates[moving]
            slope, intercept = np.polyfit(x, y[moving], 1)
            fit = intercept + slope * x
            at_paper = y[moving][np.isclose(x, paper_rate)]
            paper = float(at_paper[0]) if at_paper.size else intercept + slope * paper_rate
            qs = y[rates == 0.0]
            rows.append({
                "reference": ref, "knob": knob, "quantity": value,
                "rates_m_s": " ".join(f"{r:g}" for r in x),
                "zero_rate_extrapolation": intercept, "slope_per_m_s": slope,
                "fit_rms": float(np.sqrt(np.mean((y[moving] - fit) ** 2))),
                "at_paper_rate": paper,
                "fraction_surviving": intercept / paper if paper else np.nan,
                "quasistatic_run": float(qs[0]) if qs.size else np.nan,
                "quasistatic_fraction": float(qs[0]) / paper if qs.size and paper else np.nan,
            })
    return pd.DataFrame(rows)
