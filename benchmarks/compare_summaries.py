"""Compare two summary tables of the demo (e.g. two fresh-clone `make run`s): for each
ensemble with n >= 3 in both and each quantity, do the 95 % CIs overlap, and does each mean lie
inside the other run's CI?

    python benchmarks/compare_summaries.py docs/demo_run1/summary.csv docs/demo/summary.csv
"""

from __future__ import annotations

import sys

import pandas as pd

QUANTITIES = ("modulus_MPa", "peak_stress_MPa", "hysteresis_kJ_m3", "max_strain")


def compare(a: pd.DataFrame, b: pd.DataFrame) -> pd.DataFrame:
    m = a.merge(b, on=["scene", "protocol"], suffixes=("_a", "_b"))
    rows = []
    for _, r in m.iterrows():
        for q in QUANTITIES:
            if r[f"{q}_n_a"] < 3 or r[f"{q}_n_b"] < 3:
                continue
            la, ha = r[f"{q}_ci_low_a"], r[f"{q}_ci_high_a"]
            lb, hb = r[f"{q}_ci_low_b"], r[f"{q}_ci_high_b"]
            ma, mb = r[f"{q}_mean_a"], r[f"{q}_mean_b"]
            rows.append({"scene": r["scene"], "protocol": r["protocol"], "quantity": q,
                         "mean_a": ma, "ci_a": f"[{la:.3g}, {ha:.3g}]",
                         "mean_b": mb, "ci_b": f"[{lb:.3g}, {hb:.3g}]",
                         "overlap": bool(la <= hb and lb <= ha),
                         "each_in_other": bool(lb <= ma <= hb and la <= mb <= ha)})
    return pd.DataFrame(rows)


if __name__ == "__main__":
    out = compare(*(pd.read_csv(p) for p in sys.argv[1:3]))
    print(out.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    print(f"CIs overlap {out['overlap'].sum()} / {len(out)}; each mean in the other's CI "
          f"{out['each_in_other'].sum()} / {len(out)}")
