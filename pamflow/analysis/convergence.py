"""The convergence table: modulus and stiffening ratio with CI against sample size, and what
each point cost (measured wall time of its LAMMPS stages)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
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
    """Per run that ran a charge relax, its sites per ring and the RMS per-ring force and
    torque errors against every point charged (the charge stage's own check, measured on the
    state the charges came on in): the charge model's numerics error beside its result."""
    rows = [{"run": r["scene"], "n_sites": e["n_sites"], "force_rms_rel": e["force_rms_rel"],
             "torque_rms_rel": e["torque_rms_rel"]}
            for r in runs if (e := r.get("charge_model_error"))]
    if not rows:
        return pd.DataFrame(columns=["n_sites", "force_rms_rel", "torque_rms_rel"])
    return pd.DataFrame(rows).set_index("run")


def replica_walls(costs: pd.DataFrame, shared: Mapping[str, Mapping[str, str]]) -> pd.Series:
    """Wall time (s) per run: its own stages plus, for each stage it takes from another run
    (`shared`: run -> stage -> donor run as pamflow.scene.shared_stages gives it, a run being
    its own donor for the stages it runs), that run's wall time of it, so that a replica's
    cost is what it would take alone."""
    own = costs.groupby(["run", "stage"])["wall_time_s"].sum()
    walls = {}
    for run in costs["run"].unique():
        donors = {st: d for st, d in shared.get(run, {}).items() if d != run}
        missing = [f"{st} of {d}" for st, d in donors.items() if (d, st) not in own.index]
        if missing:
            raise ValueError(f"run {run} shares {', '.join(missing)}, which has no run.json "
                             "record among the sweep's runs")
        walls[run] = own.loc[run].sum() + sum(own.loc[(d, st)] for st, d in donors.items())
    return pd.Series(walls, name="wall_time_s", dtype=float)


def convergence_table(moduli: pd.DataFrame, points: Sequence[dict[str, Any]],
                      costs: pd.DataFrame, shared: Mapping[str, Mapping[str, str]],
                      r2_min: float = 0.5,
                      sites: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per topology, size and protocol (rate, quasistatic): rings, the uncharged
    and charged modulus (n, mean, relative spread std/mean, 95 % CI, resolved), <Z>, the
    stiffening ratio with its CI and verdict, the mean wall time per replica of each role
    (replica_walls: a replica that starts from another run's settle or charge relax is
    charged for it) and, with `sites` (sites_errors), the charged runs' sites per ring and
    largest charge-model error over the charge relaxes they start from."""
    stats = summary_table(moduli, r2_min=r2_min).set_index(["scene", "protocol"])
    walls = replica_walls(costs, shared)
    runs_of = moduli[moduli["protocol"] == "compression"].groupby("scene")["run"].unique()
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
                    f"{role}_wall_s_per_replica": float(walls[runs_of[name]].mean())}
        # the checks of the charge relaxes this point's charged replicas start from
        charged = runs_of.get(names.get("charged"), [])
        relaxes = [shared.get(r, {}).get("charge", r) for r in charged]
        checked = sites.loc[sites.index.intersection(relaxes)] if sites is not None else None
        if checked is not None and len(checked):
            e = checked.max()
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
