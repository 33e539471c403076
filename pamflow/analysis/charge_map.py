"""The d/R x charge map table: per topology, d/R and charge group, the compression modulus
over replicas, the stiffening ratio against the same d/R's uncharged twin (both with 95 %
bootstrap CIs, pamflow.analysis.ensemble), <Z> and the settled height.

One row per map point. The ratio and its `resolved` verdict are stiffening_table's (the
CI excludes 1, the uncharged CI lies above 0, the charged CI not below 0), so a map cell
means what a figure-3 pair means; the uncharged row's `resolved` is its modulus CI against 0.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from pamflow.analysis.convergence import replica_walls, stage_costs
from pamflow.analysis.ensemble import mean_ci, stiffening_table, summary_table

PROTOCOL = "compression"
PREPARATION = ("charge", "equilibrate")  # the last one a run has is its start state

CHARGE_MAP_COLUMNS = [
    "topology", "d_over_R", "group", "charge_C", "charge_nC", "role", "scene",
    "points_per_ring", "sigma_mm", "rings", "n", "n_poor_fit",
    "modulus_MPa", "modulus_ci_low", "modulus_ci_high",
    "stiffening_ratio", "ratio_ci_low", "ratio_ci_high",
    "contacts_per_ring", "settled_height_mm", "settled_height_ci_low",
    "settled_height_ci_high", "resolved", "note", "wall_s_per_replica",
]  # fmt: skip


def start_heights(runs: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """Per run: the sample height (m) its protocol starts from, i.e. the height at the end of
    its last preparation stage (the charged relax if any, else the settle), from the
    stages' run.json records."""
    rows: dict[str, dict[str, Any]] = {}
    for r in runs:
        row = rows.setdefault(r["scene"], {"run": r["scene"],
                                           "ensemble": r.get("ensemble") or r["scene"],
                                           "height_m": np.nan, "rank": len(PREPARATION)})
        if r["stage"] in PREPARATION and "height_m" in r:
            rank = PREPARATION.index(r["stage"])
            if rank < row["rank"]:
                row["height_m"], row["rank"] = float(r["height_m"]), rank
    return pd.DataFrame(list(rows.values()), columns=["run", "ensemble", "height_m", "rank"])


def charge_map_table(moduli: pd.DataFrame, points: Sequence[dict[str, Any]],
                     runs: Sequence[dict[str, Any]], shared: Mapping[str, Mapping[str, str]],
                     r2_min: float = 0.5) -> pd.DataFrame:
    """One row per map point (columns CHARGE_MAP_COLUMNS), ordered by topology, d/R, group.

    `moduli` is the moduli table of the points' replicas, `points` the plan's point dicts
    (pamflow.charge_map.charge_map_points), `runs` the run.json records of their stages and
    `shared` the stages each run takes from another (pamflow.scene.shared_stages): a charged
    replica's wall time includes the uncharged twin's settle it starts from (replica_walls),
    as in the convergence table."""
    sub = moduli[moduli["protocol"] == PROTOCOL]
    stats = summary_table(sub, r2_min=r2_min).set_index("scene")
    heights = start_heights(runs)
    costs = stage_costs(runs)
    ensemble_of = costs.groupby("run")["ensemble"].first()
    walls = replica_walls(costs, shared)
    wall = walls.groupby(ensemble_of.reindex(walls.index)).mean()
    rows = []
    for p in sorted(points, key=lambda p: (p["topology"], p["d_over_R"], p["group"])):
        name = p["scene"]
        if name not in stats.index:
            raise ValueError(f"charge map point {name} has no {PROTOCOL} rows in the moduli "
                             "table")
        s = stats.loc[name]
        mine = sub[sub["scene"] == name]
        h = heights[heights["ensemble"] == name]
        height = mean_ci(h["height_m"].to_numpy(float) * 1e3, key=("height", name))
        row: dict[str, Any] = {
            "topology": p["topology"], "d_over_R": p["d_over_R"], "group": p["group"],
            "charge_C": p["charge_C"], "charge_nC": p["charge_C"] * 1e9, "role": p["role"],
            "scene": name, "points_per_ring": p["points"], "sigma_mm": p["sigma_m"] * 1e3,
            "rings": int(mine["rings"].iloc[0]), "n": int(s["modulus_MPa_n"]),
            "n_poor_fit": int(s["n_poor_fit"]), "modulus_MPa": s["modulus_MPa_mean"],
            "modulus_ci_low": s["modulus_MPa_ci_low"],
            "modulus_ci_high": s["modulus_MPa_ci_high"],
            "stiffening_ratio": np.nan, "ratio_ci_low": np.nan, "ratio_ci_high": np.nan,
            "contacts_per_ring": float(pd.to_numeric(mine["contacts_per_ring"]).mean()),
            "settled_height_mm": height["mean"], "settled_height_ci_low": height["ci_low"],
            "settled_height_ci_high": height["ci_high"],
            "resolved": bool(s["modulus_MPa_resolved"]),
            "note": ("uncharged reference: its modulus CI excludes 0 (resolved)"
                     if s["modulus_MPa_resolved"] else
                     "uncharged reference: its modulus CI includes 0 (not resolved)")
            + ("" if np.isfinite(s["modulus_MPa_ci_low"]) else
               f"; too few replicas for a CI (n={int(s['modulus_MPa_n'])}; need 3)"),
            "wall_s_per_replica": float(wall.get(name, np.nan)),
        }
        if p["role"] == "charged":
            pair = {"uncharged": p["uncharged_scene"], "charged": name}
            ratio = stiffening_table(sub, {p["topology"]: pair}, r2_min=r2_min).iloc[0]
            row |= {"stiffening_ratio": ratio["stiffening_ratio"],
                    "ratio_ci_low": ratio["ratio_ci_low"],
                    "ratio_ci_high": ratio["ratio_ci_high"],
                    "resolved": bool(ratio["resolved"]), "note": ratio["note"]}
        rows.append(row)
    return pd.DataFrame(rows, columns=CHARGE_MAP_COLUMNS)
