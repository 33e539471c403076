"""The convergence table of a sweep still running: the same table as rule `convergence`
(pamflow.analysis.convergence.convergence_table) from the replicas whose compression has
been analysed so far, so a long point can be read (with its n) before its last replica ends.

A replica counts once its compression summary.json exists; its wall time is charged, as in
the rule, for the settle and charge relax it shares (pamflow.scene.shared_stages). A size
with no finished replica of a role has no row for that role; the n of each role is in the
table. Nothing is asserted: with n < 3 the CIs are wider than the rule's, and at n = 1 there
is none.

    python benchmarks/convergence_so_far.py --config config/config.yaml --results results \
        [--planned] [--sizes 2x2x2] [--out docs/convergence/convergence_so_far.csv]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from pamflow.analysis.convergence import convergence_table, sites_errors, stage_costs
from pamflow.analysis.tables import moduli_table
from pamflow.config import load_yaml, validate
from pamflow.convergence import convergence_points, convergence_scenes
from pamflow.scene import shared_stages, stage_runs

COLUMNS = ["topology", "cells", "protocol", "rings", "uncharged_n", "uncharged_modulus_MPa",
           "uncharged_modulus_ci_low", "uncharged_modulus_ci_high", "charged_n",
           "charged_modulus_MPa", "charged_modulus_ci_low", "charged_modulus_ci_high",
           "stiffening_ratio", "ratio_ci_low", "ratio_ci_high", "ratio_resolved",
           "uncharged_wall_s_per_replica", "charged_wall_s_per_replica"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="config/config.yaml")
    ap.add_argument("--results", default="results")
    ap.add_argument("--planned", action="store_true", help="the convergence_planned sweep")
    ap.add_argument("--sizes", nargs="*", help="only these sizes, as 2x2x2")
    ap.add_argument("--out", help="write the table as CSV here")
    args = ap.parse_args()

    config = validate(load_yaml(args.config))
    root = Path(args.results)
    scenes = convergence_scenes(config, planned=args.planned)
    donors, own = shared_stages(scenes), stage_runs(scenes)
    points = [p for p in convergence_points(config, planned=args.planned)
              if not args.sizes or "x".join(map(str, p["cells"])) in args.sizes]
    names = {p["scene"] for p in points}
    done = [n for n, sc in scenes.items() if sc.ensemble_name in names
            and (root / n / "compression" / "summary.json").exists()]
    if not done:
        raise SystemExit(f"no analysed compression under {root} for these points")
    needed = set(done) | {d for n in done for d in donors[n].values()}
    records = [json.loads(f.read_text()) for n in sorted(needed) for st in own[n]
               if (f := root / n / st / "run.json").exists()]
    moduli = moduli_table([root / n / "compression" / "summary.json" for n in done])
    costs = stage_costs(records)
    finished = {p["scene"] for p in points} & set(moduli["scene"])
    points = [p for p in points if p["scene"] in finished]
    shared = {n: {st: d for st, d in donors[n].items() if d != n} for n in done}
    table = convergence_table(moduli, points, costs, shared,
                              r2_min=config["analysis"]["poor_fit_r2"],
                              sites=sites_errors(records))
    if args.out:
        table.to_csv(args.out, index=False)
    cols = [c for c in COLUMNS if c in table.columns]
    with pd.option_context("display.width", 250, "display.max_columns", 30):
        print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.4g}"))


if __name__ == "__main__":
    main()
