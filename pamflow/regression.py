"""The CI regression: run config/ci.yaml and compare its results with committed references.

Two checks, two references:
* the sentinel (reference_moduli.csv): every run's numbers, bit-reproducible on one build
  (one LAMMPS thread, fixed seeds), compared to 1e-3: it catches any change at all;
* the resolved values (reference_summary.csv): ensemble means over replicas (summary.csv)
  whose 95 % CI excludes zero, each compared with a tolerance from its measured replica
  spread: |mean - reference| <= K_SEM x sqrt(sem^2 + sem_ref^2), i.e. a shift the ensemble
  itself would resolve. A modulus counts only if no replica's fit has R^2 below the
  threshold (analysis.poor_fit_r2).

Regenerate both on purpose (after a deliberate physics change) with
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
SUMMARY_REFERENCE = REPO / "tests" / "regression" / "reference_summary.csv"
KEYS = ["run", "protocol"]
K_SEM = 3.0  # a resolved value may move by this many combined standard errors
# Compared columns and their relative tolerance. The runs are bit-reproducible on one build
# (one LAMMPS thread, fixed seeds); the tolerance only absorbs libm/CPU differences between
# machines, and is far below the effect of a 1 % change in any physical parameter.
TOLERANCES = {"modulus_MPa": 1e-3, "peak_stress_MPa": 1e-3, "hysteresis_kJ_m3": 1e-3,
              "max_strain": 1e-6}


def run_ci_config(workdir: Path, cores: int = 2, config: Path = CI_CONFIG) -> pd.DataFrame:
    """Run the workflow on `config` (config/ci.yaml) inside `workdir`; return its moduli
    (summary.csv beside it: `ci_summary`)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "workflow" / "Snakefile"),
           "--directory", str(workdir), "--configfile", str(config), "--cores", str(cores),
           "results/tables/moduli.csv", "results/tables/summary.csv"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake on {config} failed:\n{proc.stderr[-4000:]}")
    return pd.read_csv(workdir / "results" / "tables" / "moduli.csv")


def ci_summary(moduli_csv_dir: Path) -> pd.DataFrame:
    return pd.read_csv(Path(moduli_csv_dir) / "summary.csv")


def resolved_values(summary: pd.DataFrame) -> pd.DataFrame:
    """The ensemble values worth pinning: n >= 3, CI excludes zero, and for the modulus no
    poor fit; one row per (scene, protocol, quantity) with mean and standard error."""
    rows = []
    for _, row in summary.iterrows():
        for q in TOLERANCES:
            if row[f"{q}_n"] < 3 or not bool(row[f"{q}_resolved"]):
                continue
            if q == "modulus_MPa" and row["n_poor_fit"] > 0:
                continue
            rows.append({"scene": row["scene"], "protocol": row["protocol"], "quantity": q,
                         "n": int(row[f"{q}_n"]), "mean": row[f"{q}_mean"],
                         "sem": row[f"{q}_sem"]})
    return pd.DataFrame(rows, columns=["scene", "protocol", "quantity", "n", "mean", "sem"])


def compare_resolved(summary: pd.DataFrame, reference: pd.DataFrame,
                     k: float = K_SEM) -> list[str]:
    """Every pinned value that moved by more than k combined standard errors (or is gone)."""
    got = summary.set_index(["scene", "protocol"])
    problems = []
    for _, ref in reference.iterrows():
        key = (ref["scene"], ref["protocol"])
        if key not in got.index:
            problems.append(f"missing ensemble {key}")
            continue
        row, q = got.loc[key], ref["quantity"]
        mean, sem = float(row[f"{q}_mean"]), float(row[f"{q}_sem"])
        tol = k * float(np.hypot(sem, ref["sem"]))
        if not abs(mean - ref["mean"]) <= tol:
            problems.append(f"{key} {q}: mean {mean:.6g} vs reference {ref['mean']:.6g} "
                            f"(|diff| {abs(mean - ref['mean']):.3g} > {k:g} x combined sem "
                            f"= {tol:.3g})")
    return problems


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
        summary = ci_summary(Path(tmp) / "results" / "tables")
    if args.write:
        cols = KEYS + ["scene", "topology", "charged", *TOLERANCES, "modulus_stderr_MPa",
                       "modulus_r2", "loss_ratio", "onset_strain", "catenation_intact"]
        table[cols].to_csv(args.write, index=False)
        pinned = resolved_values(summary)
        pinned.to_csv(args.write.with_name(SUMMARY_REFERENCE.name), index=False)
        print(f"wrote {args.write} ({len(table)} rows) and {SUMMARY_REFERENCE.name} "
              f"({len(pinned)} resolved values)")
        return 0
    problems = compare(table, pd.read_csv(REFERENCE))
    problems += compare_resolved(summary, pd.read_csv(SUMMARY_REFERENCE))
    print("\n".join(problems) or "regression: all moduli match the reference")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
