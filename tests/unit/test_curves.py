"""Stress-strain analysis on synthetic thermo tables with known answers."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from pamflow.analysis.curves import (
    AnalysisError,
    ModulusFit,
    fit_modulus,
    hysteresis,
    max_strain,
    onset_strain,
    peak_stress,
    stress_strain,
    summarize,
)

H0 = 0.01  # sample height at protocol start, m
AREA = 1e-4  # footprint at protocol start, m^2
EVERY = 100  # thermo output interval, steps
DT = 1e-6  # timestep, s

COMPRESSION_COLUMNS = [
    "step", "time_s", "leg", "top_wall_z_m", "strain",
    "force_N", "stress_Pa", "floor_force_N", "ke_per_ring_J",
]  # fmt: skip
SHEAR_COLUMNS = [
    "step", "time_s", "leg", "displacement_m", "strain",
    "force_N", "normal_force_N", "stress_Pa", "ke_per_ring_J",
]  # fmt: skip


def make_thermo(
    load_strain: np.ndarray,
    load_stress: np.ndarray,
    unload_strain: np.ndarray | None = None,
    unload_stress: np.ndarray | None = None,
    protocol: str = "compression",
) -> pd.DataFrame:
    """A thermo table as a stage writes it: loading rows, then unloading rows, in time order."""
    if unload_strain is None:
        unload_strain = np.empty(0)
        unload_stress = np.empty(0)
    strain = np.concatenate([load_strain, unload_strain]).astype(float)
    stress = np.concatenate([load_stress, unload_stress]).astype(float)
    n = strain.size
    step = np.arange(n) * EVERY
    columns = {
        "step": step,
        "time_s": step * DT,
        "leg": np.concatenate([np.ones(len(load_strain)), -np.ones(len(unload_strain))]).astype(
            int
        ),
        "strain": strain,
        "force_N": stress * AREA,
        "stress_Pa": stress,
        "ke_per_ring_J": np.full(n, 1e-12),
    }
    if protocol == "compression":
        columns["top_wall_z_m"] = H0 * (1.0 - strain)
        columns["floor_force_N"] = -stress * AREA
        order = COMPRESSION_COLUMNS
    else:
        columns["displacement_m"] = H0 * strain
        columns["normal_force_N"] = np.full(n, 1e-3)
        order = SHEAR_COLUMNS
    return pd.DataFrame(columns)[order]


def cycle_strains(eps_max: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Loading 0..eps_max inclusive; unloading starts one sample below the peak, ends at 0."""
    n = round(eps_max / h)
    load = np.arange(n + 1) * h
    unload = eps_max - np.arange(1, n + 1) * h
    return load, unload


E = 2.5e5  # Pa


@pytest.mark.parametrize("protocol", ["compression", "shear"])
def test_stress_strain_columns_and_branches(protocol: str) -> None:
    load, unload = cycle_strains(0.1, 0.01)
    thermo = make_thermo(load, E * load, unload, E * unload, protocol)
    curve = stress_strain(thermo)
    assert list(curve.columns) == ["strain", "stress_Pa", "branch", "time_s"]
    assert (curve["branch"][: load.size] == "loading").all()
    assert (curve["branch"][load.size :] == "unloading").all()
    np.testing.assert_array_equal(curve["strain"], thermo["strain"])
    np.testing.assert_array_equal(curve["time_s"], thermo["time_s"])


def test_linear_elastic_same_path_exact_modulus_no_hysteresis() -> None:
    load, unload = cycle_strains(0.1, 0.001)
    curve = stress_strain(make_thermo(load, E * load, unload, E * unload))
    fit = fit_modulus(curve)
    assert fit.modulus_Pa == pytest.approx(E, rel=1e-12)
    assert fit.stderr_Pa < 1e-9 * E
    assert fit.r2 == pytest.approx(1.0, abs=1e-12)
    assert fit.intercept_Pa == pytest.approx(0.0, abs=1e-9 * E)
    assert fit.strain_max == 0.02
    loop = hysteresis(curve)
    # trapezoid is exact for a linear curve; the loop closes only if unloading joins the peak
    assert loop["loading_work_J_m3"] == pytest.approx(E * 0.1**2 / 2, rel=1e-12)
    assert abs(loop["area_J_m3"]) < 1e-9 * loop["loading_work_J_m3"]
    assert abs(loop["loss_ratio"]) < 1e-9
    assert peak_stress(curve) == pytest.approx(E * 0.1)
    assert max_strain(curve) == pytest.approx(0.1)


def test_hysteresis_same_with_or_without_repeated_peak_sample() -> None:
    load, unload = cycle_strains(0.1, 0.001)
    c = 3.0e6
    down = E * unload - c * unload * (0.1 - unload)
    without = hysteresis(stress_strain(make_thermo(load, E * load, unload, down)))
    unload_peak = np.concatenate([[0.1], unload])
    down_peak = np.concatenate([[E * 0.1], down])
    with_peak = hysteresis(stress_strain(make_thermo(load, E * load, unload_peak, down_peak)))
    assert without["area_J_m3"] == pytest.approx(with_peak["area_J_m3"], rel=1e-12)


@pytest.mark.parametrize("protocol", ["compression", "shear"])
@pytest.mark.parametrize("h", [0.005, 0.001])
def test_known_loop_area(protocol: str, h: float) -> None:
    eps_max, c = 0.1, 3.0e6
    load, unload = cycle_strains(eps_max, h)
    down = E * unload - c * unload * (eps_max - unload)  # below loading: clockwise loop
    loop = hysteresis(stress_strain(make_thermo(load, E * load, unload, down, protocol)))
    area = c * eps_max**3 / 6
    work = E * eps_max**2 / 2
    assert loop["area_J_m3"] == pytest.approx(area, rel=5e-3)
    assert loop["loading_work_J_m3"] == pytest.approx(work, rel=1e-12)
    assert loop["loss_ratio"] == pytest.approx(area / work, rel=5e-3)


def test_counterclockwise_loop_is_negative() -> None:
    eps_max, c = 0.1, 3.0e6
    load, unload = cycle_strains(eps_max, 0.001)
    up = E * unload + c * unload * (eps_max - unload)  # unloading above loading
    loop = hysteresis(stress_strain(make_thermo(load, E * load, unload, up)))
    assert loop["area_J_m3"] == pytest.approx(-c * eps_max**3 / 6, rel=5e-3)


def test_hysteresis_without_unloading_is_nan() -> None:
    load, _ = cycle_strains(0.1, 0.001)
    loop = hysteresis(stress_strain(make_thermo(load, E * load)))
    assert math.isnan(loop["area_J_m3"]) and math.isnan(loop["loss_ratio"])
    assert loop["loading_work_J_m3"] == pytest.approx(E * 0.1**2 / 2)


def test_zero_loading_work_gives_nan_loss_ratio() -> None:
    load, unload = cycle_strains(0.1, 0.01)
    loop = hysteresis(stress_strain(make_thermo(load, 0 * load, unload, 0 * unload)))
    assert loop["area_J_m3"] == 0.0 and loop["loading_work_J_m3"] == 0.0
    assert math.isnan(loop["loss_ratio"])


def test_noisy_fit_matches_ols_and_truth() -> None:
    rng = np.random.default_rng(20240611)
    load, unload = cycle_strains(0.05, 1e-4)
    noise = 200.0  # Pa, vs 5000 Pa signal at strain 0.02
    up = E * load + rng.normal(0.0, noise, load.size)
    down = E * unload + rng.normal(0.0, noise, unload.size)
    fit = fit_modulus(stress_strain(make_thermo(load, up, unload, down)))
    assert fit.n_points == 201
    assert fit.stderr_Pa > 0
    assert abs(fit.modulus_Pa - E) < 4 * fit.stderr_Pa
    ref = stats.linregress(load[:201], up[:201])
    assert fit.modulus_Pa == pytest.approx(ref.slope, rel=1e-10)
    assert fit.stderr_Pa == pytest.approx(ref.stderr, rel=1e-8)
    assert fit.intercept_Pa == pytest.approx(ref.intercept, rel=1e-8, abs=1e-6)
    assert fit.r2 == pytest.approx(ref.rvalue**2, rel=1e-10)
    assert 0.9 < fit.r2 < 1.0


def test_fit_uses_only_strain_up_to_limit_inclusive() -> None:
    e1, e2, knee = 1.0e5, 8.0e5, 0.02
    load, unload = cycle_strains(0.1, 0.001)
    shape = lambda e: np.where(e <= knee, e1 * e, e1 * knee + e2 * (e - knee))  # noqa: E731
    curve = stress_strain(make_thermo(load, shape(load), unload, shape(unload)))
    fit = fit_modulus(curve, strain_max=knee)
    assert fit.n_points == 21  # 0, 0.001, ..., 0.02 (the sample at the limit counts)
    assert fit.modulus_Pa == pytest.approx(e1, rel=1e-9)
    assert fit.r2 == pytest.approx(1.0)
    wider = fit_modulus(curve, strain_max=0.05)
    assert wider.modulus_Pa > 1.5 * e1 and wider.r2 < 1.0


def test_fit_ignores_unloading_branch() -> None:
    load, unload = cycle_strains(0.1, 0.001)
    fit = fit_modulus(stress_strain(make_thermo(load, E * load, unload, 0.3 * E * unload)))
    assert fit.modulus_Pa == pytest.approx(E, rel=1e-12)
    assert fit.n_points == 21


def test_too_few_points_raises() -> None:
    load, unload = cycle_strains(0.1, 0.01)
    curve = stress_strain(make_thermo(load, E * load, unload, E * unload))
    with pytest.raises(ValueError, match=r"found 2.*output interval.*strain_max"):
        fit_modulus(curve, strain_max=0.015)
    assert fit_modulus(curve, strain_max=0.02).n_points == 3


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_onset_strain_of_flat_then_linear(sign: float) -> None:
    eps0, eps_max, h = 0.0134, 0.1, 0.001
    load, unload = cycle_strains(eps_max, h)
    shape = lambda e: sign * 4.0e4 * np.maximum(e - eps0, 0.0)  # noqa: E731
    curve = stress_strain(make_thermo(load, shape(load), unload, shape(unload), "shear"))
    assert abs(onset_strain(curve, fraction=1e-3) - eps0) <= h
    # in the linear part the interpolated crossing is exact
    expected = eps0 + 0.1 * (eps_max - eps0)
    assert onset_strain(curve) == pytest.approx(expected, rel=1e-9)


def test_onset_strain_edge_cases() -> None:
    load, unload = cycle_strains(0.1, 0.01)
    loaded = stress_strain(make_thermo(load, 1.0e3 + E * load, unload, E * unload))
    assert onset_strain(loaded, fraction=0.01) == 0.0  # above threshold from the start
    flat = stress_strain(make_thermo(load, 0 * load, unload, 0 * unload))
    assert math.isnan(onset_strain(flat))
    with pytest.raises(ValueError, match="fraction"):
        onset_strain(loaded, fraction=1.5)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_stress_raises(bad: float) -> None:
    load, unload = cycle_strains(0.1, 0.01)
    thermo = make_thermo(load, E * load, unload, E * unload)
    thermo.loc[7, "stress_Pa"] = bad
    with pytest.raises(ValueError, match=f"non-finite stress at step {7 * EVERY}"):
        stress_strain(thermo)
    with pytest.raises(ValueError, match="non-finite stress"):
        summarize(thermo, "compression")


def test_non_finite_strain_raises() -> None:
    load, unload = cycle_strains(0.1, 0.01)
    thermo = make_thermo(load, E * load, unload, E * unload)
    thermo.loc[3, "strain"] = np.nan
    with pytest.raises(ValueError, match=f"non-finite strain at step {3 * EVERY}"):
        stress_strain(thermo)


@pytest.mark.parametrize("column", ["step", "time_s", "leg", "strain", "stress_Pa"])
def test_missing_column_raises(column: str) -> None:
    load, unload = cycle_strains(0.1, 0.01)
    thermo = make_thermo(load, E * load, unload, E * unload).drop(columns=column)
    with pytest.raises(ValueError, match=re.escape(f"'{column}'")):
        stress_strain(thermo)


def test_bad_leg_sequences_raise() -> None:
    load, unload = cycle_strains(0.1, 0.01)
    thermo = make_thermo(load, E * load, unload, E * unload)
    odd = thermo.copy()
    odd.loc[4, "leg"] = 0
    with pytest.raises(ValueError, match="leg must be 1"):
        stress_strain(odd)
    twice = thermo.copy()
    twice.loc[len(twice) - 1, "leg"] = 1
    with pytest.raises(ValueError, match="one load-unload cycle"):
        stress_strain(twice)
    with pytest.raises(ValueError, match="no rows"):
        stress_strain(thermo.iloc[:0])


def test_modulus_fit_is_frozen() -> None:
    fit = ModulusFit(1.0, 0.1, 1.0, 3, 0.0, 0.02)
    with pytest.raises(dataclasses.FrozenInstanceError):
        fit.modulus_Pa = 2.0  # type: ignore[misc]


@pytest.mark.parametrize("protocol", ["compression", "shear"])
def test_summarize_flat_row(protocol: str) -> None:
    eps_max, c = 0.1, 3.0e6
    load, unload = cycle_strains(eps_max, 0.001)
    down = E * unload - c * unload * (eps_max - unload)
    row = summarize(make_thermo(load, E * load, unload, down, protocol), protocol)
    assert list(row) == [
        "protocol", "modulus_Pa", "modulus_stderr_Pa", "modulus_r2", "fit_points",
        "peak_stress_Pa", "max_strain", "hysteresis_J_m3", "loading_work_J_m3",
        "loss_ratio", "onset_strain",
    ]  # fmt: skip
    assert row["protocol"] == protocol
    assert row["modulus_Pa"] == pytest.approx(E)
    assert row["fit_points"] == 21
    assert row["peak_stress_Pa"] == pytest.approx(E * eps_max)
    assert row["max_strain"] == pytest.approx(eps_max)
    assert row["hysteresis_J_m3"] == pytest.approx(c * eps_max**3 / 6, rel=5e-3)
    assert row["onset_strain"] == pytest.approx(0.1 * eps_max)
    assert all(not (isinstance(v, float) and math.isnan(v)) for v in row.values())
    pd.DataFrame([row])  # one CSV row


def test_quasistatic_table_keeps_the_first_row_and_the_relaxed_rows() -> None:
    # loading in 4 increments of 0.01, each: moving rows (drag in the stress), then one
    # relaxed row on the line E*strain; unloading back the same way
    strains, stresses, legs, flags = [0.0], [0.0], [1], [0]
    for leg, targets in ((1, [0.01, 0.02, 0.03, 0.04]), (-1, [0.03, 0.02, 0.01, 0.0])):
        for target in targets:
            strains += [target - leg * 0.005, target, target]
            stresses += [E * target + 5e4 * leg, E * target + 1e3, E * target]
            legs += [leg] * 3
            flags += [0, 0, 1]
    n = len(strains)
    thermo = pd.DataFrame({"step": np.arange(n) * EVERY, "time_s": np.arange(n) * EVERY * DT,
                           "leg": legs, "strain": strains, "stress_Pa": stresses,
                           "ke_per_ring_J": np.full(n, 1e-12), "relaxed": flags})
    curve = stress_strain(thermo)
    assert len(curve) == 1 + 8
    assert curve["strain"].tolist() == pytest.approx([0, 0.01, 0.02, 0.03, 0.04,
                                                      0.03, 0.02, 0.01, 0.0])
    assert curve["stress_Pa"].to_numpy() == pytest.approx(E * curve["strain"].to_numpy())
    assert list(curve["branch"]) == ["loading"] * 5 + ["unloading"] * 4
    fit = fit_modulus(curve, strain_max=0.02)
    assert fit.n_points == 3 and fit.modulus_Pa == pytest.approx(E)
    assert hysteresis(curve)["area_J_m3"] == pytest.approx(0.0, abs=1e-6)
    with pytest.raises(AnalysisError, match="at least 3"):
        fit_modulus(curve, strain_max=0.01)  # only strain 0 and 0.01 in range
    thermo["relaxed"] = 0
    with pytest.raises(AnalysisError, match="no relaxed rows"):
        stress_strain(thermo)


def test_a_series_with_lost_rows_or_rows_out_of_order_is_refused():
    load, unload = cycle_strains(0.05, 0.005)
    thermo = make_thermo(load, 1e6 * load, unload, 1e6 * unload)
    stress_strain(thermo)  # a whole cycle on the output grid passes
    with pytest.raises(AnalysisError, match=f"missing between steps {4 * EVERY} and {9 * EVERY}"):
        stress_strain(thermo.drop(index=range(5, 9)))  # rows 5-8 lost, as by a bad resume
    with pytest.raises(AnalysisError, match="out of step order"):
        stress_strain(pd.concat([thermo.iloc[:6], thermo.iloc[4:]]))  # rows 4-5 twice
