"""Actuation analysis on synthetic thermo tables with known answers."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pamflow.analysis.actuation import (
    METRIC_COLUMNS,
    THERMO_COLUMNS,
    actuation_times,
    all_settled,
    headline,
    shape_metrics,
)

TAU = 2e-3  # relaxation time of the synthetic shape change, s
T_END = 20e-3  # run length, 10 tau: the exponential has settled
N = 4001  # samples; fine enough that interpolation error is far below 1 %


def make_thermo(n: int = N, t_end: float = T_END) -> pd.DataFrame:
    """A structure whose x extent grows as a + b(1 - exp(-t/tau)), y extent shrinks with the
    same law, everything else constant; gyration tensor diagonal."""
    t = np.linspace(0.0, t_end, n)
    grow = 1.0 - np.exp(-t / TAU)
    table = pd.DataFrame(
        {
            "step": np.arange(n) * 100,
            "time_s": t,
            "ke_per_ring_J": 1e-9,
            "xmin_m": -0.01 - 0.001 * grow,
            "xmax_m": 0.01 + 0.001 * grow,  # x extent 20 mm -> 22 mm (+10 %)
            "ymin_m": -0.01,
            "ymax_m": 0.01 - 0.001 * grow,  # y extent 20 mm -> 19 mm (-5 %)
            "zmin_m": 0.0,
            "zmax_m": 0.005,
            "com_z_m": 0.0025,
            "rg_m": math.sqrt(6e-5),
            "gyr_xx_m2": 3e-5,
            "gyr_yy_m2": 2e-5,
            "gyr_zz_m2": 1e-5,
            "gyr_xy_m2": 0.0,
            "gyr_xz_m2": 0.0,
            "gyr_yz_m2": 0.0,
        }
    )
    return table


def by_metric(times: pd.DataFrame) -> pd.DataFrame:
    return times.set_index("metric")


def test_shape_metrics_columns_and_values() -> None:
    m = shape_metrics(make_thermo())
    assert tuple(m.columns) == METRIC_COLUMNS
    assert m["x_extent_m"].iloc[0] == pytest.approx(0.02)
    assert m["y_extent_m"].iloc[-1] == pytest.approx(0.019, rel=1e-4)
    assert m["height_m"].iloc[0] == pytest.approx(0.005)
    # diagonal tensor: eigenvalues are the diagonal, ascending
    np.testing.assert_allclose(m[["gyration_l1_m2", "gyration_l2_m2", "gyration_l3_m2"]]
                               .iloc[0].to_numpy(), [1e-5, 2e-5, 3e-5])


def test_gyration_eigenvalues_of_rotated_tensor() -> None:
    """R diag(1, 4, 9) R^T for a rotation about an oblique axis has eigenvalues 1, 4, 9."""
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    angle = 0.7
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    rot = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
    g = rot @ np.diag([9.0, 1.0, 4.0]) @ rot.T * 1e-6
    thermo = make_thermo(n=3)
    for name, (i, j) in {"gyr_xx_m2": (0, 0), "gyr_yy_m2": (1, 1), "gyr_zz_m2": (2, 2),
                         "gyr_xy_m2": (0, 1), "gyr_xz_m2": (0, 2), "gyr_yz_m2": (1, 2)}.items():
        thermo[name] = g[i, j]
    m = shape_metrics(thermo)
    eig = m[["gyration_l1_m2", "gyration_l2_m2", "gyration_l3_m2"]].to_numpy()
    np.testing.assert_allclose(eig, np.tile([1e-6, 4e-6, 9e-6], (3, 1)), rtol=1e-10)


def test_missing_column_is_named() -> None:
    thermo = make_thermo(n=5).drop(columns=["gyr_xz_m2", "zmax_m"])
    with pytest.raises(ValueError, match="gyr_xz_m2") as info:
        shape_metrics(thermo)
    assert "zmax_m" in str(info.value)


def test_non_finite_value_refused() -> None:
    thermo = make_thermo(n=5)
    thermo.loc[3, "rg_m"] = np.nan
    with pytest.raises(ValueError, match="non-finite rg_m at step 300"):
        shape_metrics(thermo)


def test_time_must_increase() -> None:
    thermo = make_thermo(n=5)
    thermo.loc[2, "time_s"] = thermo.loc[1, "time_s"]
    with pytest.raises(ValueError, match="increase"):
        shape_metrics(thermo)


def test_exponential_actuation_time_is_tau_ln10() -> None:
    times = by_metric(actuation_times(shape_metrics(make_thermo())))
    expected = TAU * math.log(10.0)  # 90 % of 1 - exp(-t/tau); exp(-10) tail is negligible
    for name in ("x_extent_m", "y_extent_m"):
        row = times.loc[name]
        assert row["t_actuation_s"] == pytest.approx(expected, rel=0.01)
        assert row["settled"]
        assert row["note"] == ""
    assert times.loc["x_extent_m", "relative_change"] == pytest.approx(0.1, rel=1e-3)
    assert times.loc["y_extent_m", "relative_change"] == pytest.approx(-0.05, rel=1e-3)


def test_fraction_changes_the_time() -> None:
    times = by_metric(actuation_times(shape_metrics(make_thermo()), fraction=0.5))
    assert times.loc["x_extent_m", "t_actuation_s"] == pytest.approx(TAU * math.log(2.0),
                                                                     rel=0.01)


def test_linear_interpolation_between_coarse_samples() -> None:
    metrics = pd.DataFrame({"time_s": [0.0, 1.0, 2.0, 3.0], "m": [1.0, 1.0, 2.0, 2.0]})
    row = by_metric(actuation_times(metrics)).loc["m"]
    assert row["t_actuation_s"] == pytest.approx(1.9)
    assert row["settled"]


def test_ramp_to_the_end_is_not_settled() -> None:
    t = np.linspace(0.0, 1e-2, 101)
    metrics = pd.DataFrame({"time_s": t, "height_m": 0.005 + 0.1 * t})
    row = by_metric(actuation_times(metrics)).loc["height_m"]
    assert not row["settled"]
    assert "still changing at the end of the run" in row["note"]
    assert row["t_actuation_s"] == pytest.approx(0.9e-2)


def test_a_metric_that_overshoots_its_final_change_says_so() -> None:
    # up by 2 at t = 2, back to +1.5 from t = 3 on: the 90 % time (of +1.5) falls on the rise
    metrics = pd.DataFrame({"time_s": [0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
                            "m": [1.0, 2.0, 3.0, 2.5, 2.5, 2.5]})
    row = by_metric(actuation_times(metrics)).loc["m"]
    assert row["t_actuation_s"] == pytest.approx(0.9 * 1.5)  # 1 + 1.35 crossed at t = 1.35
    assert row["settled"]
    assert "overshoot: 1.33x its final change at t = 2 s" in row["note"]
    # the same curve falling instead of rising: the overshoot is measured along the change
    metrics["m"] = 2.0 - metrics["m"]
    assert "overshoot: 1.33x" in by_metric(actuation_times(metrics)).loc["m", "note"]


def test_a_peak_within_the_settling_share_is_no_overshoot() -> None:
    metrics = pd.DataFrame({"time_s": [0.0, 1.0, 2.0, 3.0], "m": [1.0, 2.04, 2.0, 2.0]})
    assert by_metric(actuation_times(metrics)).loc["m", "note"] == ""


def test_constant_metric_has_no_actuation_time() -> None:
    times = by_metric(actuation_times(shape_metrics(make_thermo())))
    for name in ("height_m", "com_z_m", "rg_m", "gyration_l1_m2"):
        row = times.loc[name]
        assert math.isnan(row["t_actuation_s"])
        assert row["change"] == 0.0
        assert row["relative_change"] == 0.0
        assert row["settled"]
        assert row["note"] == "change below 1e-3 relative: no actuation time"


def test_tiny_change_below_threshold() -> None:
    t = np.linspace(0.0, 1.0, 11)
    metrics = pd.DataFrame({"time_s": t, "m": 1.0 + 1e-5 * (t > 0.25)})
    row = by_metric(actuation_times(metrics)).loc["m"]
    assert math.isnan(row["t_actuation_s"])
    assert "no actuation time" in row["note"]
    row = by_metric(actuation_times(metrics, min_relative_change=1e-6)).loc["m"]
    assert row["t_actuation_s"] == pytest.approx(0.29)


def test_zero_initial_value_is_nan_safe() -> None:
    metrics = pd.DataFrame({"time_s": [0.0, 1.0, 2.0], "m": [0.0, 1.0, 1.0]})
    row = by_metric(actuation_times(metrics)).loc["m"]
    assert math.isnan(row["relative_change"])
    assert row["t_actuation_s"] == pytest.approx(0.9)
    assert "relative change undefined" in row["note"]


def test_times_table_layout() -> None:
    times = actuation_times(shape_metrics(make_thermo()))
    assert list(times.columns) == ["metric", "initial", "final", "change", "relative_change",
                                   "t_actuation_s", "settled", "note"]
    assert list(times["metric"]) == list(METRIC_COLUMNS[1:])
    assert times["settled"].dtype == bool


@pytest.mark.parametrize("fraction", [0.0, 1.0, -0.5, 1.5, float("nan")])
def test_fraction_out_of_range_refused(fraction: float) -> None:
    with pytest.raises(ValueError, match="fraction"):
        actuation_times(shape_metrics(make_thermo(n=10)), fraction=fraction)


def test_too_few_rows_refused() -> None:
    with pytest.raises(ValueError, match="at least 2 rows"):
        actuation_times(pd.DataFrame({"time_s": [0.0], "m": [1.0]}))


def test_headline_picks_largest_relative_change() -> None:
    times = actuation_times(shape_metrics(make_thermo()))
    row = headline(times)
    assert isinstance(row, pd.Series)
    assert row["metric"] == "x_extent_m"  # +10 % beats -5 %; constants have no time


def test_headline_ignores_metrics_without_time() -> None:
    times = pd.DataFrame({"metric": ["a", "b"], "relative_change": [0.5, -0.2],
                          "t_actuation_s": [float("nan"), 1e-3]})
    assert headline(times)["metric"] == "b"


def test_all_settled_only_when_every_timed_metric_stopped() -> None:
    times = pd.DataFrame({"metric": ["a", "b", "c"], "relative_change": [0.5, -0.2, 0.0],
                          "t_actuation_s": [2e-3, 1e-3, float("nan")],
                          "settled": [False, True, False]})
    assert headline(times)["metric"] == "a"
    assert all_settled(times) is False
    times.loc[0, "settled"] = True  # c has no actuation time: it does not count
    assert all_settled(times) is True


def test_headline_without_any_actuation_refused() -> None:
    t = np.linspace(0.0, 1.0, 5)
    times = actuation_times(pd.DataFrame({"time_s": t, "m": np.ones(5)}))
    with pytest.raises(ValueError, match="no metric has a finite actuation time"):
        headline(times)


def test_thermo_columns_match_stage_contract() -> None:
    """The columns shape_metrics reads are those the actuation stage writes."""
    stage = ["step", "time_s", "ke_per_ring_J", "xmin_m", "xmax_m", "ymin_m", "ymax_m",
             "zmin_m", "zmax_m", "com_z_m", "rg_m", "gyr_xx_m2", "gyr_yy_m2", "gyr_zz_m2",
             "gyr_xy_m2", "gyr_xz_m2", "gyr_yz_m2"]
    assert set(THERMO_COLUMNS) <= set(stage)
    assert list(make_thermo(n=2).columns) == stage
