"""Verdict rules of the findings table, and ratio_ci against the stiffening table's ratio."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.ensemble import mean_ci, ratio_ci, stiffening_table
from pamflow.analysis.findings import (
    direction,
    factor,
    figure3_peak_ratio,
    paper_value_row,
    presence,
)


def ci(lo: float, hi: float) -> dict[str, float]:
    return {"ci_low": lo, "ci_high": hi}


@pytest.mark.parametrize("lo, hi, verdict", [(1.2, 3.0, "reproduced"),
                                             (0.2, 0.9, "contradicted"),
                                             (0.8, 1.3, "not resolved"),
                                             (math.nan, math.nan, "not resolved (n < 3)")])
def test_direction(lo, hi, verdict):
    assert direction(ci(lo, hi)) == verdict


@pytest.mark.parametrize("lo, hi, verdict", [(4.0, 9.0, "reproduced"),  # within 3.4 .. 13.6
                                             (0.5, 2.0, "contradicted"),  # below 3.4
                                             (20.0, 40.0, "contradicted"),  # above 13.6
                                             (2.0, 8.0, "not resolved")])  # straddles 3.4
def test_factor_two_band(lo, hi, verdict):
    assert factor(ci(lo, hi), 6.8) == verdict


def test_presence():
    assert presence(ci(0.1, 2.0)) == "reproduced"
    assert presence(ci(-0.1, 2.0)) == "not resolved"


def test_ratio_ci_matches_the_stiffening_ratio_and_covers_a_known_ratio():
    rng = np.random.default_rng(3)
    un, ch = rng.normal(2.0, 0.2, 8), rng.normal(10.0, 1.0, 8)
    rows = [{"scene": s, "protocol": "compression", "catenation_intact": True,
             "modulus_r2": 0.9, "modulus_MPa": m} for s, xs in (("u", un), ("c", ch)) for m in xs]
    table = stiffening_table(pd.DataFrame(rows), {"J4": {"uncharged": "u", "charged": "c"}})
    r = ratio_ci(ch, un)
    assert r["ratio"] == pytest.approx(table.loc[0, "stiffening_ratio"])
    assert r["ci_low"] < 5.0 < r["ci_high"]
    assert r["ci_high"] - r["ci_low"] == pytest.approx(
        table.loc[0, "ratio_ci_high"] - table.loc[0, "ratio_ci_low"], rel=0.3)


def test_mean_ci_small_samples_have_no_interval():
    assert math.isnan(mean_ci([1.0, 2.0])["ci_low"])
    assert mean_ci([1.0, 2.0, 3.0, 4.0])["ci_low"] < 2.5 < mean_ci([1.0, 2.0, 3.0, 4.0])["ci_high"]


def test_a_negative_charged_modulus_is_no_resolved_stiffening():
    rows = [{"scene": sc, "protocol": "compression", "catenation_intact": True,
             "modulus_r2": 0.9, "modulus_MPa": m}
            for sc, ms in (("u", [6.0, 6.5, 7.0, 6.2, 6.8]), ("c", [-30, -35, -40, -28, -33]))
            for m in ms]
    row = stiffening_table(pd.DataFrame(rows), {"J4": {"uncharged": "u", "charged": "c"}}).iloc[0]
    assert row["ratio_ci_high"] < 1 and not row["resolved"]
    assert "charged modulus CI below 0" in row["note"]


def _rows(scene: str, column: str, values, r2=0.9) -> list[dict]:
    return [{"scene": scene, "protocol": "compression", "catenation_intact": True, "rings": 162,
             "modulus_r2": r2, column: v} for v in values]


def test_a_mean_far_above_the_papers_value_is_contradicted():
    table = pd.DataFrame(_rows("j4", "modulus_MPa", [110.0, 125.0, 140.0, 118.0]))
    row = paper_value_row(table, "j4", "modulus_MPa", 6.5)
    assert row["verdict"] == "contradicted"
    assert f"×{np.mean([110, 125, 140, 118]) / 6.5:.3g}" in row["this workflow"]
    near = pd.DataFrame(_rows("j4", "modulus_MPa", [6.0, 6.6, 7.1, 6.4]))
    assert paper_value_row(near, "j4", "modulus_MPa", 6.5)["verdict"] == "reproduced"


def test_a_modulus_fitted_to_noise_is_not_judged():
    table = pd.DataFrame(_rows("t6", "modulus_MPa", [3.1, 8.7, 2.1], r2=0.05))
    assert paper_value_row(table, "t6", "modulus_MPa", 0.34)["verdict"].startswith(
        "no linear modulus")
    mixed = pd.DataFrame(_rows("t6", "modulus_MPa", [3.1, 8.7], r2=0.05)
                         + _rows("t6", "modulus_MPa", [2.1]))
    assert "(2 of 3 fits" in paper_value_row(mixed, "t6", "modulus_MPa", 0.34)["verdict"]


def test_the_figure3_peak_ratio_is_the_ratio_of_the_means():
    t6, j4 = [4.0, 3.6, 4.8], [12.0, 14.0, 16.0, 13.0]
    table = pd.DataFrame(_rows("t6", "peak_stress_MPa", t6) + _rows("j4", "peak_stress_MPa", j4))
    row = figure3_peak_ratio(table, "t6", "j4")
    assert f"= {np.mean(t6) / np.mean(j4):.3g} [" in row["this workflow"]
    assert row["verdict"] == "contradicted"  # 0.3, far below 5 / 2
