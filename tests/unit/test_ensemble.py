"""Replica statistics against independent oracles: numpy moments, known means and ratios."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from pamflow.analysis.curves import AnalysisError
from pamflow.analysis.ensemble import (
    CURVE_COLUMNS,
    QUANTITIES,
    STIFFENING_COLUMNS,
    ensemble_curve,
    stiffening_table,
    summary_columns,
    summary_table,
)

FAST = 2000  # bootstrap resamples in tests (the default 9999 is for the real tables)
TRIALS = 200
CONFIDENCE = 0.95


def _coverage_bounds(trials: int = TRIALS, p: float = CONFIDENCE) -> tuple[float, float]:
    """Hits a correct p-interval gives in `trials` independent trials, outside of which the
    coverage is wrong at the 1e-3 level (two-sided binomial)."""
    return stats.binom.ppf(0.0005, trials, p), stats.binom.ppf(0.9995, trials, p)


def _rows(scene, modulus, protocol="compression", r2=0.9, intact=True, peak=None,
          hysteresis=None, strain=None, **extra):
    """moduli.csv rows of the replicas of one scene (other quantities default to modulus)."""
    modulus = np.atleast_1d(np.asarray(modulus, dtype=float))
    n = modulus.size

    def each(v, default):
        return np.broadcast_to(default if v is None else v, (n,))

    r2, intact = each(r2, 0.9), each(intact, True)
    peak, hysteresis, strain = each(peak, modulus), each(hysteresis, modulus), \
        each(strain, modulus)
    return [dict(scene=scene, protocol=protocol, replica=i, run=f"{scene}_r{i}",
                 topology="J4", charged=False, catenation_intact=bool(intact[i]),
                 modulus_r2=float(r2[i]), modulus_MPa=modulus[i], peak_stress_MPa=peak[i],
                 hysteresis_kJ_m3=hysteresis[i], max_strain=strain[i], **extra)
            for i in range(n)]


def _table(*groups):
    return pd.DataFrame([row for group in groups for row in group])


# --- summary_table ----------------------------------------------------------------------

def test_mean_std_sem_equal_numpy_for_every_quantity():
    rng = np.random.default_rng(1)
    data = {q: rng.normal(3.0, 1.5, 7) for q in QUANTITIES}
    moduli = _table(_rows("s", data["modulus_MPa"], peak=data["peak_stress_MPa"],
                          hysteresis=data["hysteresis_kJ_m3"], strain=data["max_strain"]))
    row = summary_table(moduli, n_resamples=FAST).iloc[0]
    assert row["n"] == 7 and row["n_runs"] == 7 and row["n_broken"] == 0
    for q, x in data.items():
        assert row[f"{q}_n"] == 7
        assert row[f"{q}_mean"] == pytest.approx(np.mean(x), rel=1e-12)
        assert row[f"{q}_std"] == pytest.approx(np.std(x, ddof=1), rel=1e-12)
        assert row[f"{q}_sem"] == pytest.approx(np.std(x, ddof=1) / np.sqrt(7), rel=1e-12)
        assert row[f"{q}_ci_low"] < np.mean(x) < row[f"{q}_ci_high"]


def test_ci_of_the_mean_covers_the_true_mean_95_percent_of_the_time():
    # 200 scenes of 40 normal replicas each (BCa); the true mean 3.0 must lie in the CI in
    # a binomial-consistent share of them: too narrow and too wide intervals both fail.
    rng = np.random.default_rng(2024)
    moduli = _table(*(_rows(f"s{k}", rng.normal(3.0, 2.0, 40), peak=1.0, hysteresis=1.0,
                            strain=1.0) for k in range(TRIALS)))
    t = summary_table(moduli, n_resamples=FAST, seed=7)
    assert len(t) == TRIALS and (t["modulus_MPa_ci_method"] == "BCa").all()
    hits = int(((t["modulus_MPa_ci_low"] <= 3.0) & (3.0 <= t["modulus_MPa_ci_high"])).sum())
    low, high = _coverage_bounds()
    assert low <= hits <= high, f"{hits}/{TRIALS} intervals cover the true mean"


def test_percentile_ci_of_a_small_sample_also_has_its_documented_coverage():
    # n = 4 uses the percentile method; its measured coverage is well under 95 % (the
    # module docstring says so). Pin it to the range documented there (0.78 at n=3, 0.84 at
    # n=5), so that a change of method or of the interval shows up here.
    rng = np.random.default_rng(5)
    moduli = _table(*(_rows(f"s{k}", rng.normal(3.0, 2.0, 4)) for k in range(TRIALS)))
    t = summary_table(moduli, n_resamples=FAST, seed=3)
    assert (t["modulus_MPa_ci_method"] == "percentile").all()
    share = ((t["modulus_MPa_ci_low"] <= 3.0) & (3.0 <= t["modulus_MPa_ci_high"])).mean()
    assert 0.70 <= share <= 0.90


def test_straddling_zero_is_not_resolved_and_clearly_signed_samples_are():
    moduli = _table(_rows("zero", [-1.0, 1.2, -0.8, 0.9, -1.1, 1.0]),
                    _rows("pos", [5.0, 5.3, 4.8, 5.1, 4.9, 5.2]),
                    _rows("neg", [-5.0, -5.3, -4.8, -5.1, -4.9, -5.2]))
    t = summary_table(moduli, n_resamples=FAST).set_index("scene")
    assert t.loc["zero", "modulus_MPa_ci_low"] < 0 < t.loc["zero", "modulus_MPa_ci_high"]
    assert not t.loc["zero", "modulus_MPa_resolved"]
    assert t.loc["pos", "modulus_MPa_resolved"] and t.loc["pos", "modulus_MPa_ci_low"] > 0
    assert t.loc["neg", "modulus_MPa_resolved"] and t.loc["neg", "modulus_MPa_ci_high"] < 0


def test_one_replica_gives_nan_spread_and_ci_and_is_not_resolved():
    row = summary_table(_table(_rows("one", [4.0])), n_resamples=FAST).iloc[0]
    assert row["n"] == 1 and row["modulus_MPa_mean"] == 4.0
    for s in ("std", "sem", "ci_low", "ci_high"):
        assert math.isnan(row[f"modulus_MPa_{s}"]), s
    assert not row["modulus_MPa_resolved"] and row["modulus_MPa_ci_method"] == ""


def test_two_replicas_have_a_std_but_no_ci_unless_asked():
    moduli = _table(_rows("two", [4.0, 5.0]))
    row = summary_table(moduli, n_resamples=FAST).iloc[0]
    assert row["modulus_MPa_std"] == pytest.approx(np.std([4.0, 5.0], ddof=1))
    assert math.isnan(row["modulus_MPa_ci_low"]) and not row["modulus_MPa_resolved"]
    row = summary_table(moduli, n_resamples=FAST, min_n_ci=2).iloc[0]
    assert 4.0 <= row["modulus_MPa_ci_low"] < row["modulus_MPa_ci_high"] <= 5.0


def test_ci_method_follows_the_sample_size_and_constant_samples():
    moduli = _table(_rows("four", [1.0, 2.0, 3.0, 4.5], strain=0.1),
                    _rows("five", [1.0, 2.0, 3.0, 4.5, 5.0], strain=0.1))
    t = summary_table(moduli, n_resamples=FAST).set_index("scene")
    assert t.loc["four", "modulus_MPa_ci_method"] == "percentile"
    assert t.loc["five", "modulus_MPa_ci_method"] == "BCa"
    # every replica reached the same strain: the interval is the value, and it is resolved
    assert t.loc["five", "max_strain_ci_method"] == "constant"
    assert t.loc["five", "max_strain_ci_low"] == t.loc["five", "max_strain_ci_high"] == 0.1
    assert t.loc["five", "max_strain_std"] == 0.0 and t.loc["five", "max_strain_resolved"]


def test_broken_catenation_is_counted_and_left_out():
    moduli = _table(_rows("s", [2.0, 2.2, 1.9, 500.0], intact=[True, True, True, False]))
    row = summary_table(moduli, n_resamples=FAST).iloc[0]
    assert (row["n_runs"], row["n_broken"], row["n"]) == (4, 1, 3)
    assert row["modulus_MPa_mean"] == pytest.approx(np.mean([2.0, 2.2, 1.9]))
    assert row["modulus_MPa_ci_high"] < 500.0


def test_catenation_flags_read_back_from_csv_strings():
    moduli = _table(_rows("s", [2.0, 2.2, 1.9, 500.0]))
    moduli["catenation_intact"] = ["True", "True", "true", "False"]
    assert summary_table(moduli, n_resamples=FAST).iloc[0]["n_broken"] == 1
    moduli["catenation_intact"] = ["True", "True", "True", "maybe"]
    with pytest.raises(AnalysisError, match="catenation_intact"):
        summary_table(moduli, n_resamples=FAST)


def test_poor_fits_are_counted_and_kept_unless_excluded():
    modulus = [0.05, 3.0, 3.2, 2.9, 3.1]
    moduli = _table(_rows("s", modulus, r2=[0.1, 0.9, float("nan"), 0.8, 0.95]))
    kept = summary_table(moduli, n_resamples=FAST).iloc[0]
    assert kept["n_poor_fit"] == 2 and not kept["poor_fit_excluded"]  # NaN R² counts as poor
    assert kept["modulus_MPa_mean"] == pytest.approx(np.mean(modulus))
    dropped = summary_table(moduli, n_resamples=FAST, exclude_poor_fit=True).iloc[0]
    assert dropped["poor_fit_excluded"] and dropped["modulus_MPa_n"] == 3
    assert dropped["modulus_MPa_mean"] == pytest.approx(np.mean([3.0, 2.9, 3.1]))
    # the fit does not enter the other quantities
    assert dropped["peak_stress_MPa_n"] == 5
    assert dropped["peak_stress_MPa_mean"] == pytest.approx(np.mean(modulus))
    strict = summary_table(moduli, n_resamples=FAST, r2_min=0.85).iloc[0]
    assert strict["n_poor_fit"] == 3 and strict["r2_min"] == 0.85


def test_nan_values_leave_only_their_quantity():
    moduli = _table(_rows("s", [1.0, 2.0, 3.0, 4.0], hysteresis=[1.0, np.nan, 3.0, 5.0]))
    row = summary_table(moduli, n_resamples=FAST).iloc[0]
    assert row["hysteresis_kJ_m3_n"] == 3 and row["modulus_MPa_n"] == 4
    assert row["hysteresis_kJ_m3_mean"] == pytest.approx(3.0)
    assert row["hysteresis_kJ_m3_std"] == pytest.approx(2.0)


def test_groups_by_scene_and_protocol_with_the_documented_columns():
    moduli = _table(_rows("a", [1.0, 2.0, 3.0]), _rows("a", [10.0, 20.0, 30.0], "shear"),
                    _rows("b", [5.0, 6.0, 7.0]))
    t = summary_table(moduli, n_resamples=FAST)
    assert list(t.columns) == summary_columns(["topology", "charged"])
    assert list(zip(t["scene"], t["protocol"], strict=True)) == [
        ("a", "compression"), ("a", "shear"), ("b", "compression")]
    assert t["modulus_MPa_mean"].tolist() == pytest.approx([2.0, 20.0, 6.0])


def test_seeded_and_independent_of_other_groups_and_row_order():
    rng = np.random.default_rng(3)
    a, b = _rows("a", rng.normal(2.0, 1.0, 8)), _rows("b", rng.normal(9.0, 1.0, 8))
    cols = ["modulus_MPa_ci_low", "modulus_MPa_ci_high"]
    first = summary_table(_table(a, b), n_resamples=FAST, seed=11).set_index("scene")
    again = summary_table(_table(b[::-1], a[::-1]), n_resamples=FAST, seed=11) \
        .set_index("scene")
    alone = summary_table(_table(a), n_resamples=FAST, seed=11).set_index("scene")
    other = summary_table(_table(a), n_resamples=FAST, seed=12).set_index("scene")
    assert first.loc["a", cols].tolist() == again.loc["a", cols].tolist()
    assert first.loc["a", cols].tolist() == alone.loc["a", cols].tolist()
    assert first.loc["a", cols].tolist() != other.loc["a", cols].tolist()


# Two fresh-clone runs of the demo (20 Dec) fitted the j4_cell moduli 0-2 ulp apart
MODULI_RUN_A = [0.9635908163424967, 5.509375217254479, 20.489024799889567, 1.9439447141952466,
                3.0570845153091435]
MODULI_RUN_B = [0.9635908163424969, 5.509375217254479, 20.489024799889567, 1.943944714195247,
                3.057084515309144]


@pytest.mark.parametrize("n_resamples", [FAST, 9999])
def test_a_bca_bound_does_not_move_with_the_last_bits_of_the_input(n_resamples):
    """Resamples that are the sample itself in another order tie with the observed mean;
    summed in drawn order they did not (the upper bound moved 16.78 -> 17.00 MPa)."""
    cols = ["modulus_MPa_ci_low", "modulus_MPa_ci_high", "modulus_MPa_ci_method"]
    a = summary_table(_table(_rows("j4_cell", MODULI_RUN_A)), n_resamples=n_resamples)
    b = summary_table(_table(_rows("j4_cell", MODULI_RUN_B)), n_resamples=n_resamples)
    assert a.loc[0, cols[2]] == b.loc[0, cols[2]] == "BCa"
    assert a.loc[0, cols[:2]].to_numpy(float) == pytest.approx(
        b.loc[0, cols[:2]].to_numpy(float), rel=1e-12)
    rng = np.random.default_rng(5)
    for _ in range(20):  # and for any sample whose values move by an ulp or two
        x = rng.lognormal(1.0, 1.0, 6)
        y = x * (1 + rng.integers(-2, 3, x.size) * np.finfo(float).eps)
        ca = summary_table(_table(_rows("s", x)), n_resamples=FAST).loc[0, cols[:2]]
        cb = summary_table(_table(_rows("s", y)), n_resamples=FAST).loc[0, cols[:2]]
        assert ca.to_numpy(float) == pytest.approx(cb.to_numpy(float), rel=1e-12)


def test_missing_columns_and_bad_arguments_raise():
    moduli = _table(_rows("s", [1.0, 2.0, 3.0]))
    with pytest.raises(AnalysisError, match="modulus_r2"):
        summary_table(moduli.drop(columns="modulus_r2"))
    with pytest.raises(AnalysisError, match="confidence"):
        summary_table(moduli, confidence=95)
    with pytest.raises(AnalysisError, match="min_n_ci"):
        summary_table(moduli, min_n_ci=1)


# --- stiffening_table -------------------------------------------------------------------

PAIR = {"J4": {"uncharged": "u", "charged": "c"}}


def test_ratio_of_means_equals_numpy_and_is_resolved_for_clear_stiffening():
    rng = np.random.default_rng(4)
    un, ch = rng.normal(2.0, 0.3, 8), rng.normal(14.0, 2.0, 6)
    t = stiffening_table(_table(_rows("u", un), _rows("c", ch)), PAIR, n_resamples=FAST)
    assert list(t.columns) == STIFFENING_COLUMNS
    row = t.iloc[0]
    assert row["stiffening_ratio"] == pytest.approx(ch.mean() / un.mean(), rel=1e-12)
    assert (row["n_uncharged"], row["n_charged"]) == (8, 6) and row["ci_method"] == "BCa"
    assert row["modulus_uncharged_MPa"] == pytest.approx(un.mean())
    assert 1.0 < row["ratio_ci_low"] < row["stiffening_ratio"] < row["ratio_ci_high"]
    assert row["resolved"] and row["note"] == ""


def test_ratio_ci_covers_a_known_ratio_95_percent_of_the_time():
    # true ratio 10/2 = 5; two independent samples of 30 and 25 replicas per trial
    rng = np.random.default_rng(99)
    groups, pairs = [], {}
    for k in range(TRIALS):
        groups += [_rows(f"u{k}", rng.normal(2.0, 0.6, 30)),
                   _rows(f"c{k}", rng.normal(10.0, 3.0, 25))]
        pairs[f"T{k}"] = {"uncharged": f"u{k}", "charged": f"c{k}"}
    t = stiffening_table(_table(*groups), pairs, n_resamples=FAST, seed=1)
    hits = int(((t["ratio_ci_low"] <= 5.0) & (5.0 <= t["ratio_ci_high"])).sum())
    low, high = _coverage_bounds()
    assert low <= hits <= high, f"{hits}/{TRIALS} ratio intervals cover 5"


def test_uncharged_modulus_straddling_zero_makes_the_ratio_unresolved():
    un = [-1.0, 1.2, -0.8, 0.9, -1.1, 1.3]  # mean 0.083, CI across 0
    ch = [10.0, 10.2, 9.9, 10.1, 9.8, 10.0]
    row = stiffening_table(_table(_rows("u", un), _rows("c", ch)), PAIR,
                           n_resamples=FAST).iloc[0]
    assert row["modulus_uncharged_ci_low"] < 0 < row["modulus_uncharged_ci_high"]
    assert not row["resolved"] and "uncharged modulus CI spans 0" in row["note"]


def test_negative_uncharged_modulus_is_not_a_stiffening_factor():
    # the ratio CI (around -5) excludes 1; only the sign rule keeps it from being resolved
    un = [-2.0, -2.1, -1.9, -2.05, -1.95]
    ch = [10.0, 10.2, 9.9, 10.1, 9.8]
    row = stiffening_table(_table(_rows("u", un), _rows("c", ch)), PAIR,
                           n_resamples=FAST).iloc[0]
    assert row["ratio_ci_high"] < 1.0  # excludes 1 ...
    assert not row["resolved"]  # ... and still not a result
    assert "uncharged mean modulus <= 0" in row["note"]


def test_an_uncharged_sample_that_carries_nothing_gives_no_ratio_and_no_crash():
    # quasi-statically a 6-ring J4 cell carried no wall force at any relaxed state: every
    # uncharged modulus is exactly 0, the charged ones are not
    un = [0.0, 0.0, 0.0]
    ch = [0.21, 0.08, 0.19]
    row = stiffening_table(_table(_rows("u", un), _rows("c", ch)), PAIR,
                           n_resamples=FAST).iloc[0]
    assert row["stiffening_ratio"] == float("inf")
    assert not row["resolved"] and "uncharged mean modulus <= 0" in row["note"]


def test_charged_straddling_zero_is_noted_but_a_softening_can_be_resolved():
    un = [5.0, 5.2, 4.9, 5.1, 4.8]
    ch = [-0.5, 0.6, -0.4, 0.5, -0.3]
    row = stiffening_table(_table(_rows("u", un), _rows("c", ch)), PAIR,
                           n_resamples=FAST).iloc[0]
    assert "charged modulus CI spans 0" in row["note"]
    assert row["ratio_ci_high"] < 1.0 and row["resolved"]


def test_single_replicas_give_a_ratio_without_ci():
    row = stiffening_table(_table(_rows("u", [2.0]), _rows("c", [14.0])), PAIR,
                           n_resamples=FAST).iloc[0]
    assert row["stiffening_ratio"] == pytest.approx(7.0)
    assert math.isnan(row["ratio_ci_low"]) and math.isnan(row["ratio_ci_high"])
    assert not row["resolved"] and "too few replicas" in row["note"]


def test_broken_replicas_left_out_of_the_ratio_and_paper_ratio_kept():
    un = _rows("u", [2.0, 2.1, 1.9, 50.0], intact=[True, True, True, False],
               paper_modulus_MPa=6.5)
    ch = _rows("c", [14.0, 14.5, 13.5], paper_modulus_MPa=44.0)
    row = stiffening_table(_table(un, ch), PAIR, n_resamples=FAST).iloc[0]
    assert row["stiffening_ratio"] == pytest.approx(14.0 / 2.0)
    assert row["n_broken_uncharged"] == 1 and row["n_uncharged"] == 3
    assert "1 broken-catenation uncharged replica(s) left out" in row["note"]
    assert row["paper_ratio"] == pytest.approx(44.0 / 6.5)


def test_all_broken_gives_no_ratio_and_an_unknown_scene_raises():
    moduli = _table(_rows("u", [2.0, 2.1, 1.9], intact=False), _rows("c", [14.0, 14.5, 13.5]))
    row = stiffening_table(moduli, PAIR, n_resamples=FAST).iloc[0]
    assert math.isnan(row["stiffening_ratio"]) and not row["resolved"]
    assert "no intact replicas of u" in row["note"]
    with pytest.raises(AnalysisError, match="'nope'"):
        stiffening_table(moduli, {"J4": {"uncharged": "nope", "charged": "c"}})


def test_only_the_requested_protocol_enters_the_ratio():
    moduli = _table(_rows("u", [2.0, 2.0, 2.0]), _rows("c", [8.0, 8.0, 8.0]),
                    _rows("u", [1.0, 1.0, 1.0], "shear"), _rows("c", [9.0, 9.0, 9.0], "shear"))
    comp = stiffening_table(moduli, PAIR, n_resamples=FAST).iloc[0]
    shear = stiffening_table(moduli, PAIR, n_resamples=FAST, protocol="shear").iloc[0]
    assert comp["stiffening_ratio"] == 4.0 and shear["stiffening_ratio"] == 9.0
    # constant samples: the interval is the ratio itself
    assert comp["ratio_ci_low"] == comp["ratio_ci_high"] == 4.0
    assert comp["ci_method"] == "constant" and comp["resolved"]


# --- ensemble_curve ---------------------------------------------------------------------

def _curve(max_strain, modulus=1e6, n=21, unload_to=0.0, unloading=True):
    """A loading-unloading cycle: stress = modulus * strain, unloading at half the slope."""
    load = np.linspace(0.0, max_strain, n)
    parts = [pd.DataFrame({"strain": load, "stress_Pa": modulus * load, "branch": "loading"})]
    if unloading:
        back = np.linspace(max_strain, unload_to, n)[1:]
        stress = modulus * max_strain - 0.5 * modulus * (max_strain - back)
        parts.append(pd.DataFrame({"strain": back, "stress_Pa": stress, "branch": "unloading"}))
    table = pd.concat(parts, ignore_index=True)
    table["time_s"] = np.arange(len(table)) * 1e-3
    return table


def test_identical_replicas_give_the_curve_with_a_zero_width_band():
    curve = _curve(0.1)
    grid = np.linspace(0.0, 0.1, 21)  # the curve's own strains on both branches
    out = ensemble_curve({"r0": curve, "r1": curve.copy(), "r2": curve.copy()}, grid=grid)
    assert list(out.columns) == CURVE_COLUMNS
    assert (out["n"] == 3).all()
    assert np.array_equal(out["stress_p16_Pa"], out["stress_p84_Pa"])
    assert np.allclose(out["stress_mean_Pa"], out["stress_p16_Pa"], rtol=1e-12, atol=0)
    for branch, rows in curve.groupby("branch"):
        got = out[out["branch"] == branch].sort_values("strain")
        want = rows.sort_values("strain")
        if branch == "unloading":  # the turnaround point joins the unloading branch
            want = pd.concat([curve[curve["branch"] == "loading"].tail(1), want]) \
                .sort_values("strain")
        assert np.allclose(got["strain"], want["strain"], rtol=0, atol=1e-15)
        assert np.allclose(got["stress_mean_Pa"], want["stress_Pa"], rtol=1e-12, atol=0)


def test_band_is_the_percentiles_of_the_replicas_at_each_strain():
    moduli = [1e6, 2e6, 3.5e6, 5e6]
    out = ensemble_curve([_curve(0.1, m) for m in moduli], n_points=11)
    load = out[out["branch"] == "loading"]
    for _, row in load.iterrows():
        values = np.array(moduli) * row["strain"]
        assert row["stress_mean_Pa"] == pytest.approx(values.mean(), rel=1e-9, abs=1e-6)
        assert row["stress_p16_Pa"] == pytest.approx(np.percentile(values, 16), abs=1e-6)
        assert row["stress_p84_Pa"] == pytest.approx(np.percentile(values, 84), abs=1e-6)


def test_replicas_of_different_max_strain_drop_out_near_the_top():
    curves = [_curve(0.10), _curve(0.09), _curve(0.08)]
    out = ensemble_curve(curves, n_points=101)  # grid step 0.001 from 0 to 0.10
    for branch in ("loading", "unloading"):
        part = out[out["branch"] == branch]
        strain, n = part["strain"].to_numpy(), part["n"].to_numpy()
        expected = (strain <= 0.08 + 1e-12).astype(int) + (strain <= 0.09 + 1e-12) + 1
        assert np.array_equal(n, expected), branch
        assert part["strain"].max() == pytest.approx(0.10)
        one = n == 1
        assert one.any() and part.loc[one, "stress_p16_Pa"].isna().all()
        assert part.loc[~one, "stress_p84_Pa"].notna().all()
    # at the top only the replica that got there: its own stress
    top = out[(out["branch"] == "loading") & (out["n"] == 1)]
    assert np.allclose(top["stress_mean_Pa"], 1e6 * top["strain"], rtol=1e-9)


def test_path_order_and_partial_unloading():
    curves = [_curve(0.1, unload_to=0.05), _curve(0.1, unload_to=0.0), _curve(0.1,
                                                                            unloading=False)]
    out = ensemble_curve(curves, n_points=11)
    load, unload = out[out["branch"] == "loading"], out[out["branch"] == "unloading"]
    assert out["branch"].tolist() == ["loading"] * len(load) + ["unloading"] * len(unload)
    assert np.all(np.diff(load["strain"]) > 0) and np.all(np.diff(unload["strain"]) < 0)
    assert (load["n"] == 3).all()
    n_unload = dict(zip(np.round(unload["strain"], 6), unload["n"], strict=True))
    assert n_unload[0.1] == 2 and n_unload[0.05] == 2 and n_unload[0.0] == 1


def test_bad_curves_raise():
    with pytest.raises(AnalysisError, match="at least one"):
        ensemble_curve([])
    with pytest.raises(AnalysisError, match="stress_Pa"):
        ensemble_curve([_curve(0.1).drop(columns="stress_Pa")])
    bad = _curve(0.1)
    bad.loc[3, "stress_Pa"] = np.nan
    with pytest.raises(AnalysisError, match="non-finite"):
        ensemble_curve([bad])
    with pytest.raises(AnalysisError, match="increasing"):
        ensemble_curve([_curve(0.1)], grid=[0.0, 0.05, 0.05])
