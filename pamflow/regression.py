"""The CI regression: run config/ci.yaml and compare its moduli with a committed reference.

Regenerate the reference on purpose (after a deliberate physics change) with
    make regression-reference
which runs `python -m pamflow.regression --write tests/regression/reference_moduli.csv`.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parent.parent
CI_CONFIG = REPO / "config" / "ci.yaml"
REFERENCE = REPO / "tests" / "regression" / "reference_moduli.csv"
KEYS = ["scene", "protocol"]
# Compared columns and their relative tolerance. The runs are bit-reproducible on one build
# (one LAMMPS thread, fixed seeds); the tolerance only absorbs libm/CPU differences between
# machines, and is far below the effect of a 1 % change in any physical parameter.
TOLERANCES = {"modulus_MPa": 1e-3, "peak_stress_MPa": 1e-3, "hysteresis_kJ_m3": 1e-3,
              "max_strain": 1e-6}


def run_ci_config(workdir: Path, cores: int = 2, config: Path = CI_CONFIG) -> pd.DataFrame:
    """Run the workflow on `config` (config/ci.yaml) inside `workdir`; return its moduli."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
           str(workdir), "--configfile", str(config), "--cores", str(cores),
           "results/tables/moduli.csv"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake on {config} failed:\n{proc.stderr[-4000:]}")
    return pd.read_csv(workdir / "results" / "tables" / "moduli.csv")


def compare(result: pd.DataFrame, reference: pd.DataFrame) -> list[str]:
    """Every difference beyond tolerance, as readable lines (empty = pass)."""
    problems = []
    got = result.set_index(KEYS)
    ref = reference.set_index(KEYS)
    missing = sorted(set(ref.index) - set(got.index))
    extra = sorted(set(got.index) - set(ref.index))
    problems += [f"missing row {m}" for m in missing] + [f"unexpected row {e}" for e in extra]
    for key in sorted(set(ref.index) & set(got.index)):
        if not bool(got.loc[key, "catenation_intact"]):
            problems.append(f"{key}: catenation broke")
        for col, rtol in TOLERANCES.items():
            a, b = float(got.loc[key, col]), float(ref.loc[key, col])
            if not np.isclose(a, b, rtol=rtol, atol=1e-12):
                problems.append(f"{key} {col}: {a:.6g} vs reference {b:.6g} "
                                f"(rel diff {abs(a - b) / max(abs(b), 1e-300):.2e} > {rtol:g})")
    return problems


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--write", type=Path, help="write the moduli table here (the reference)")
    p.add_argument("--config", type=Path, default=CI_CONFIG,
                   help="run this config instead of config/ci.yaml (e.g. to see that a "
                        "deliberate 1 %% change in a parameter is caught)")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        table = run_ci_config(Path(tmp), config=args.config)
    if args.write:
        cols = KEYS + ["topology", "charged", *TOLERANCES, "modulus_stderr_MPa",
                       "modulus_r2", "loss_ratio", "onset_strain", "catenation_intact"]
        table[cols].to_csv(args.write, index=False)
        print(f"wrote {args.write} ({len(table)} rows)")
        return 0
    problems = compare(table, pd.read_csv(REFERENCE))
    print("\n".join(problems) or "regression: all moduli match the reference")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
