"""Verdict rules of the findings table, and ratio_ci against the stiffening table's ratio."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.ensemble import mean_ci, ratio_ci, stiffening_table
from pamflow.analysis.findings import direction, factor, presence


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
