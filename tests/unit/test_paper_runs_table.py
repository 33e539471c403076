"""The statistics benchmarks/paper_runs_table.py adds to the paper runs' tables."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from paper_runs_table import (  # noqa: E402
    finished_rows,
    geometric_interval,
    judge,
    loading_relaxed,
    paired_ratios,
)


def test_the_geometric_interval_is_the_t_interval_of_the_logs():
    values = np.array([1.10, 2.09, 3.20, 6.49])
    mean, low, high = geometric_interval(values)
    assert mean == pytest.approx(stats.gmean(values))
    logs = np.log(values)
    half = stats.t.ppf(0.975, len(values) - 1) * logs.std(ddof=1) / math.sqrt(len(values))
    assert (low, high) == pytest.approx((np.exp(logs.mean() - half), np.exp(logs.mean() + half)))
    assert low > 0  # where the plain t interval of these values reaches below 0
    assert math.isnan(geometric_interval(np.array([1.0, -2.0, 3.0]))[0])


def test_judge_reads_the_figure_pairs_and_the_papers_value():
    rows = [{"scene": s, "protocol": "compression", "catenation_intact": True, "rings": n,
             "modulus_r2": 0.9, "modulus_MPa": m, "peak_stress_MPa": p, "paper_modulus_MPa": e}
            for s, n, e, ms, ps in (("j4", 162, 6.5, [110, 125, 140], [12, 14, 16]),
                                    ("t6", 195, 0.34, [3.0, 2.1, 6.5], [3.6, 3.9, 7.8]))
            for m, p in zip(ms, ps, strict=True)]
    config = {"figures": {"figure3": {"J4": {"uncharged": "j4", "charged": "j4c"},
                                      "T6": {"uncharged": "t6", "charged": "t6c"}}}}
    table = judge(pd.DataFrame(rows), config)
    assert list(table["finding"]) == ["j4: modulus_MPa as the paper's",
                                      "t6: modulus_MPa as the paper's",
                                      "Fig. 3: uncharged T6 peak stress ≈ 5× J4"]
    assert set(table["verdict"]) == {"contradicted"}


def test_a_quasistatic_run_joins_the_ensemble_once_its_loading_leg_is_relaxed():
    def curve(states):
        return pd.DataFrame({"strain": [e for e, _ in states],
                             "branch": [b for _, b in states]})

    half = [(0.0, "loading"), (0.01, "loading")]
    assert not loading_relaxed(curve(half), 0.02)
    assert loading_relaxed(curve(half + [(0.02, "loading")]), 0.02)
    assert loading_relaxed(curve(half + [(0.0199999999, "loading")]), 0.02)  # float drift
    # an unloading state at the amplitude's strain does not finish the loading leg
    assert not loading_relaxed(curve(half + [(0.02, "unloading")]), 0.02)
    assert not loading_relaxed(curve([]), 0.02)
    rows = pd.DataFrame({"scene": ["a", None, "a"], "modulus_MPa": [1.0, 2.0, 3.0]})
    assert finished_rows(rows)["modulus_MPa"].tolist() == [1.0, 3.0]


def test_paired_ratios_match_replica_by_replica():
    rows = pd.DataFrame({
        "scene": ["fast", "fast", "fast", "rest", "rest", "rest", None],
        "replica": [5, 6, 7, 7, 5, 2, 6],  # rest's replica 6 is partial (no scene): left out
        "modulus_MPa": [140.0, 124.0, 142.0, 0.86, 1.1, 1.2, 0.47]})
    got = paired_ratios(rows, "fast", "rest", "modulus_MPa")
    assert got["replica"].tolist() == [5, 7]
    assert got["ratio"].tolist() == pytest.approx([140.0 / 1.1, 142.0 / 0.86])
    logs = np.log(got["ratio"].to_numpy())
    low, high = stats.t.interval(0.95, len(logs) - 1, loc=logs.mean(), scale=stats.sem(logs))
    assert geometric_interval(got["ratio"].to_numpy())[1:] == pytest.approx(
        (np.exp(low), np.exp(high)))
    twice = pd.concat([rows, rows.iloc[[0]]])
    with pytest.raises(ValueError, match="'fast' has two rows for one replica: \\[5\\]"):
        paired_ratios(twice, "fast", "rest", "modulus_MPa")
