"""The convergence table: modulus and stiffening ratio with CI against sample size, and what
each point cost (measured wall time of its LAMMPS stages)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from pamflow.analysis.ensemble import stiffening_table, summary_table


def stage_costs(runs: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """Wall time (s) and steps per run and stage, from the stages' run.json records."""
    return pd.DataFrame([{"run": r["scene"], "ensemble": r.get("ensemble", r["scene"]),
                          "stage": r["stage"], "wall_time_s": r["wall_time_s"],
                          "steps": r["steps"]} for r in runs])


def sites_errors(runs: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """Per ensemble, the sites per ring and the largest RMS per-ring force and torque errors
    against every point charged over its replicas (the charge stage's own check, measured on
    the state the charges came on in): the charge model's numerics error beside its result."""
    rows = [{"ensemble": r.get("ensemble", r["scene"]), "n_sites": e["n_sites"],
             "force_rms_rel": e["force_rms_rel"], "torque_rms_rel": e["torque_rms_rel"]}
            for r in runs if (e := r.get("charge_model_error"))]
    if not rows:
        return pd.DataFrame(columns=["n_sites", "force_rms_rel", "torque_rms_rel"])
    return pd.DataFrame(rows).groupby("ensemble").max()


def _shared_cost(costs: pd.DataFrame, points: Sequence[dict[str, Any]], topology: str,
                 cells: tuple[int, ...], role: str, name: str) -> float:
    """Mean wall time per replica of the preparation stages `name` takes from another
    ensemble of its size (pamflow.scene.shared_stages): the settle from whichever ran it,
    the charge relax from the same role's run of it."""
    size = [p for p in points if p["topology"] == topology and tuple(p["cells"]) == cells]
    mine = set(costs.loc[costs["ensemble"] == name, "stage"])
    total = 0.0
    for stage, donors in (("equilibrate", {p["scene"] for p in size}),
                          ("charge", {p["scene"] for p in size if p["role"] == role})):
        if stage in mine or (stage == "charge" and role != "charged"):
            continue
        ran = costs[(costs["stage"] == stage) & costs["ensemble"].isin(donors)]
        if len(ran):
            total += float(ran.groupby("ensemble")["wall_time_s"].mean().iloc[0])
    return total


def convergence_table(moduli: pd.DataFrame, points: Sequence[dict[str, Any]],
                      costs: pd.DataFrame, r2_min: float = 0.5,
                      sites: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per topology, size and protocol (rate, quasistatic): rings, the uncharged
    and charged modulus (n, mean, relative spread std/mean, 95 % CI, resolved), <Z>, the
    stiffening ratio with its CI and verdict, the mean wall time per replica of each role
    (its own stages; a replica that starts from another's settle is charged for that settle
    too) and, with `sites` (sites_errors), the charged runs' sites per ring and largest
    charge-model error."""
    stats = summary_table(moduli, r2_min=r2_min).set_index(["scene", "protocol"])
    per_run = costs.groupby(["ensemble", "run"])["wall_time_s"].sum()
    rows = []
    order = {"rate": 0, "quasistatic": 1}
    sizes = sorted({(p["topology"], tuple(p["cells"]), p.get("protocol", "rate"))
                    for p in points},
                   key=lambda k: (k[0], order.get(k[2], 2), int(np.prod(k[1]))))
    for topology, cells, protocol in sizes:
        names = {p["role"]: p["scene"] for p in points
                 if p["topology"] == topology and tuple(p["cells"]) == cells
                 and p.get("protocol", "rate") == protocol}
        row: dict[str, Any] = {"topology": topology, "cells": "x".join(map(str, cells)),
                               "protocol": protocol}
        for role, name in names.items():
            s = stats.loc[(name, "compression")]
            sub = moduli[(moduli["scene"] == name) & (moduli["protocol"] == "compression")]
            row["rings"] = int(sub["rings"].iloc[0])
            mean, std = s["modulus_MPa_mean"], s["modulus_MPa_std"]
            row |= {f"{role}_n": int(s["modulus_MPa_n"]),
                    f"{role}_modulus_MPa": mean,
                    f"{role}_modulus_ci_low": s["modulus_MPa_ci_low"],
                    f"{role}_modulus_ci_high": s["modulus_MPa_ci_high"],
                    f"{role}_modulus_rel_spread": std / abs(mean) if mean else np.nan,
                    f"{role}_resolved": bool(s["modulus_MPa_resolved"]),
                    f"{role}_n_poor_fit": int(s["n_poor_fit"]),
                    f"{role}_contacts_per_ring": float(sub["contacts_per_ring"].mean()),
                    f"{role}_wall_s_per_replica": float(per_run.loc[name].mean())
                    + _shared_cost(costs, points, topology, cells, role, name)}
        # the charge relax's check, of this point's charged runs or of the run it shares
        checked = [p["scene"] for p in points if p["role"] == "charged"
                   and p["topology"] == topology and tuple(p["cells"]) == cells
                   and sites is not None and p["scene"] in sites.index]
        if "charged" in names and checked:
            assert sites is not None
            e = sites.loc[names["charged"] if names["charged"] in checked else checked[0]]
            row |= {"charged_n_sites": int(e["n_sites"]),
                    "charged_sites_force_err_max": float(e["force_rms_rel"]),
                    "charged_sites_torque_err_max": float(e["torque_rms_rel"])}
        if "uncharged" in names and "charged" in names:
            ratio = stiffening_table(moduli, {topology: {"uncharged": names["uncharged"],
                                                         "charged": names["charged"]}},
                                     r2_min=r2_min).iloc[0]
            row |= {"stiffening_ratio": ratio["stiffening_ratio"],
                    "ratio_ci_low": ratio["ratio_ci_low"],
                    "ratio_ci_high": ratio["ratio_ci_high"],
                    "ratio_resolved": bool(ratio["resolved"]), "paper_ratio": ratio["paper_ratio"],
                    "note": ratio["note"]}
        rows.append(row)
    return pd.DataFrame(rows)
