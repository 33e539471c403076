"""The paper's findings, judged on a finished run: each with this workflow's numbers, CI,
sample and verdict, as a markdown table (python -m pamflow.analysis.findings <config>).

Verdicts, stated once for every row:
* a claim of direction (A > B): *reproduced* if the 95 % CI of the ratio A/B excludes 1 on
  the paper's side, *contradicted* if it excludes 1 on the other side, else *not resolved*;
* a claimed factor (about x): *reproduced* if the CI lies within a factor 2 of x (x/2 .. 2x),
  *contradicted* if it lies wholly outside that band, else *not resolved*;
* a claimed presence (hysteresis > 0): *reproduced* if the CI of the mean excludes 0 on the
  positive side.
With fewer than 3 replicas there is no CI: *not resolved (n < 3)*.
"""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from pamflow.analysis.ensemble import R2_MIN, mean_ci, ratio_ci
from pamflow.layout import STAGE_FILES, stage_file


def _fmt(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{x:.3g}"


def direction(ci: Mapping[str, Any]) -> str:
    lo, hi = ci["ci_low"], ci["ci_high"]
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "not resolved (n < 3)"
    return "reproduced" if lo > 1 else "contradicted" if hi < 1 else "not resolved"


def factor(ci: Mapping[str, Any], x: float) -> str:
    lo, hi = ci["ci_low"], ci["ci_high"]
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "not resolved (n < 3)"
    if x / 2 <= lo and hi <= 2 * x:
        return "reproduced"
    return "contradicted" if hi < x / 2 or lo > 2 * x else "not resolved"


def presence(ci: Mapping[str, Any]) -> str:
    lo = ci["ci_low"]
    if not math.isfinite(lo):
        return "not resolved (n < 3)"
    return "reproduced" if lo > 0 else "not resolved"


def _values(moduli: pd.DataFrame, scene: str, protocol: str, column: str) -> pd.Series:
    rows = moduli[(moduli["scene"] == scene) & (moduli["protocol"] == protocol)
                  & moduli["catenation_intact"].astype(bool)]
    return pd.to_numeric(rows[column], errors="coerce").dropna()


def _sample(moduli: pd.DataFrame, scenes: list[str], protocol: str) -> str:
    parts = []
    for scene in scenes:
        rows = moduli[(moduli["scene"] == scene) & (moduli["protocol"] == protocol)]
        if len(rows):
            parts.append(f"`{scene}` {int(rows['rings'].iloc[0])} rings, n = {len(rows)}")
    return "; ".join(parts)


def _ratio_row(finding: str, paper: str, moduli: pd.DataFrame, num: str, den: str,
               protocol: str, column: str, verdict) -> dict[str, str]:  # type: ignore[no-untyped-def]
    ci = ratio_ci(_values(moduli, num, protocol, column), _values(moduli, den, protocol, column),
                  key=(finding, num, den))
    return {"finding": finding, "paper": paper,
            "this workflow": f"{column} {num}/{den} = {_fmt(ci['ratio'])} "
                             f"[{_fmt(ci['ci_low'])}, {_fmt(ci['ci_high'])}]",
            "verdict": verdict(ci), "sample, protocol": f"{_sample(moduli, [num, den], protocol)}; "
                                                         f"{protocol}"}


def figure3_peak_ratio(moduli: pd.DataFrame, t6: str, j4: str) -> dict[str, str]:
    """Fig. 3's uncharged T6 peak stress against J4's (the paper: about 5x), judged as a
    claimed factor: any table with the columns of results/tables/moduli.csv will do, such as
    the rows of the paper runs (benchmarks/paper_runs_table.py --findings)."""
    return _ratio_row("Fig. 3: uncharged T6 peak stress ≈ 5× J4", "≈ 5", moduli, t6, j4,
                      "compression", "peak_stress_MPa", lambda c: factor(c, 5.0))


def paper_value_row(moduli: pd.DataFrame, scene: str, column: str, paper: float,
                    protocol: str = "compression") -> dict[str, str]:
    """A scene's mean `column` against the paper's value of it, judged as a claimed factor (its
    bootstrap CI within x/2 .. 2x of the paper's x): for scenes run at the paper's size. A
    modulus whose every fit has R² below ensemble.R2_MIN is no linear modulus: not judged."""
    ci = mean_ci(_values(moduli, scene, protocol, column), key=("paper", scene, column))
    verdict = factor(ci, paper)
    if column == "modulus_MPa":
        r2 = _values(moduli, scene, protocol, "modulus_r2")
        poor = int((r2 < R2_MIN).sum())
        if poor and poor == len(r2):
            verdict = f"no linear modulus (R² {_fmt(r2.min())}–{_fmt(r2.max())} < {R2_MIN:g})"
        elif poor:
            verdict += f" ({poor} of {len(r2)} fits R² < {R2_MIN:g})"
    return {"finding": f"{scene}: {column} as the paper's", "paper": _fmt(paper),
            "this workflow": f"{_fmt(ci['mean'])} [{_fmt(ci['ci_low'])}, {_fmt(ci['ci_high'])}]"
                             f" = ×{_fmt(ci['mean'] / paper)} the paper's",
            "verdict": verdict,
            "sample, protocol": f"{_sample(moduli, [scene], protocol)}; {protocol}"}


def _settle_collapse(results: Path, moduli: pd.DataFrame, scene: str) -> list[float]:
    """1 - settled / built height of every replica's own settle (from run.json)."""
    out = []
    for run in moduli.loc[moduli["scene"] == scene, "run"].unique():
        path = Path(stage_file(results, run, "equilibrate", STAGE_FILES["run"]))
        if path.exists():
            r = json.loads(path.read_text())
            out.append(1.0 - r["height_m"] / r["initial_height_m"])
    return out


def findings(config: Mapping[str, Any], results: Path) -> pd.DataFrame:
    moduli = pd.read_csv(Path(results) / "tables" / "moduli.csv")
    stiff = pd.read_csv(Path(results) / "tables" / "stiffening.csv").set_index("topology")
    figs = config.get("figures", {})
    rows: list[dict[str, str]] = []
    f2 = figs.get("figure2", {})
    if {"J4", "T6"} <= set(f2):
        j4, t6 = f2["J4"], f2["T6"]
        for topo, scene in (("J4", j4), ("T6", t6)):
            ci = mean_ci(_values(moduli, scene, "compression", "hysteresis_kJ_m3"),
                         key=("hyst", scene))
            rows.append({"finding": f"Fig. 2: compression hysteresis ({topo})",
                         "paper": "a loop in one cycle",
                         "this workflow": f"{_fmt(ci['mean'])} kJ/m³ "
                                          f"[{_fmt(ci['ci_low'])}, {_fmt(ci['ci_high'])}]",
                         "verdict": presence(ci),
                         "sample, protocol": f"{_sample(moduli, [scene], 'compression')}; "
                                             "compression"})
        rows.append(_ratio_row("Fig. 2: T6 peak stress ≈ 100× below J4 (10 % compression)",
                               "≈ 100", moduli, j4, t6, "compression", "peak_stress_MPa",
                               lambda c: factor(c, 100.0)))
        rows.append(_ratio_row("Fig. 2: shear hysteresis small for T6, none for J4",
                               "T6 > J4 ≈ 0", moduli, t6, j4, "shear", "loss_ratio", direction))
        rows.append(_ratio_row("Fig. 2: fluid-like onset later for J4 (≈ 20 %) than T6 (≈ 10 %)",
                               "≈ 2", moduli, j4, t6, "shear", "onset_strain",
                               lambda c: factor(c, 2.0)))
        rows.append(_ratio_row("Fig. 2: max sustainable shear strain J4 > T6", "> 1", moduli,
                               j4, t6, "shear", "max_strain", direction))
    f3 = figs.get("figure3", {})
    if {"J4", "T6"} <= set(f3):
        j4u, t6u = f3["J4"]["uncharged"], f3["T6"]["uncharged"]
        ci = ratio_ci(_settle_collapse(results, moduli, t6u),
                      _settle_collapse(results, moduli, j4u), key="collapse")
        rows.append({"finding": "Fig. 3: uncharged T6 collapses under gravity (more than J4)",
                     "paper": "T6 collapses", "this workflow":
                     f"height loss {t6u}/{j4u} = {_fmt(ci['ratio'])} "
                     f"[{_fmt(ci['ci_low'])}, {_fmt(ci['ci_high'])}]",
                     "verdict": direction(ci),
                     "sample, protocol": f"{_sample(moduli, [t6u, j4u], 'compression')}; settle"})
        rows.append(figure3_peak_ratio(moduli, t6u, j4u))
        for topo, paper in (("J4", 44 / 6.5), ("T6", 0.95 / 0.34)):
            if topo not in stiff.index:
                continue
            s = stiff.loc[topo]
            ci = {"ci_low": s["ratio_ci_low"], "ci_high": s["ratio_ci_high"]}
            verdict = factor(ci, paper)
            if s["note"] == s["note"] and s["note"]:  # a note (not NaN): say why
                verdict += f" ({s['note']})"
            rows.append({"finding": f"Fig. 3: charging stiffens {topo} ×{paper:.2g}",
                         "paper": f"×{paper:.2g}",
                         "this workflow": f"×{_fmt(s['stiffening_ratio'])} "
                                          f"[{_fmt(s['ratio_ci_low'])}, "
                                          f"{_fmt(s['ratio_ci_high'])}]",
                         "verdict": verdict, "sample, protocol":
                         _sample(moduli, [s["uncharged_scene"], s["charged_scene"]],
                                 "compression") + "; compression"})
    return pd.DataFrame(rows)


def to_markdown(table: pd.DataFrame) -> str:
    cols = list(table.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(str(v) for v in row) + " |"
              for row in table.itertuples(index=False)]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", type=Path, help="the config the run used (its `figures`)")
    p.add_argument("--results", type=Path, default=None, help="results folder (default: the "
                   "config's `results`, else results)")
    args = p.parse_args(argv)
    config = yaml.safe_load(args.config.read_text())
    results = args.results or Path(config.get("results", "results"))
    print(to_markdown(findings(config, results)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
