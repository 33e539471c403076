"""Coulomb energy density of charged samples after their charge relax: the last `pe_J` of the
charge stage's thermo.csv (nearly all Coulomb) over the sample volume at the compression's
start (the top wall's area0 from protocol.json x the relaxed height from run.json). Per run,
then mean and relative spread (max - min over mean) per ensemble; nothing is asserted.

    python benchmarks/charge_energy_density.py --results results conv_J4_2x2x1_charged \
        conv_J4_2x2x2_charged [--out docs/tables/charge_energy_density.csv]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("ensembles", nargs="+", help="ensemble names (runs are <name>_r<k>)")
    ap.add_argument("--results", default="results")
    ap.add_argument("--out")
    args = ap.parse_args()
    root = Path(args.results)
    rows = []
    for name in args.ensembles:
        for run in sorted(root.glob(f"{name}_r*")):
            charge, comp = run / "charge", run / "compression"
            if not (charge / "run.json").exists() or not (comp / "protocol.json").exists():
                continue
            pe = float(pd.read_csv(charge / "thermo.csv")["pe_J"].iloc[-1])
            height = json.loads((charge / "run.json").read_text())["height_m"]
            area = json.loads((comp / "protocol.json").read_text())["area0"]
            rows.append({"ensemble": name, "run": run.name, "pe_J": pe, "height_m": height,
                         "area_m2": area, "energy_density_MPa": pe / (area * height) / 1e6})
    table = pd.DataFrame(rows)
    if args.out:
        table.to_csv(args.out, index=False)
    g = table.groupby("ensemble", sort=False)["energy_density_MPa"]
    stats = pd.DataFrame({"n": g.size(), "mean_MPa": g.mean(),
                          "rel_spread": (g.max() - g.min()) / g.mean()})
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    print(stats.to_string(float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
