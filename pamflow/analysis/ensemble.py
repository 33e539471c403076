"""Statistics over replicas: per-scene means with bootstrap CIs, stiffening ratios, mean curves.

A scene with ``replicas: N`` runs as N ordinary scenes; their moduli.csv rows share ``scene``
(the base name) and ``protocol`` and differ in ``replica`` and ``run`` (the folder name). The
functions here are pure: they take the moduli table (or per-replica ``stress_strain.csv``
tables) and return DataFrames; reading and writing files is left to the caller.

Rules shared by every function:

* A row whose stage broke its catenation (``catenation_intact`` False) is counted
  (``n_broken``) and left out of every statistic, as in :mod:`pamflow.analysis.tables`:
  broken rings never pass as a result.
* Confidence intervals are bootstrap intervals of the mean (or of a ratio of means) from
  :func:`scipy.stats.bootstrap`. The method is chosen by the sample size: ``"percentile"``
  for ``n < BCA_MIN_N`` (5) and ``"BCa"`` from there on (per-quantity ``*_ci_method``
  column). Measured on normal samples (200 seeded trials each, 2000 resamples), the coverage
  of a nominal 95 % interval of the mean was, percentile / BCa: n=2 0.53 / 0.47, n=3
  0.78 / 0.69, n=5 0.84 / 0.85, n=10 0.90 / 0.87, n=20 0.94 / 0.93, n=30 0.95 / 0.95; on
  lognormal samples (sigma 1, 300 trials) BCa did better at n=5-10 (0.74 / 0.70 at n=5,
  0.85 / 0.82 at n=10). So BCa, whose jackknife acceleration is noise from 2-3 points, is
  worse below 5 and no worse, with skew better, from 5 on. Either way **bootstrap intervals
  are too narrow at small n** (they use the plug-in spread and normal-like quantiles): at
  3-5 replicas a "95 %" interval covers the mean only ~70-85 % of the time, so ``resolved``
  is optimistic there. With fewer than ``min_n_ci`` (default 3) finite values the interval
  is NaN: at n=2 the percentile interval is just [min, max] of the two values (~50 %
  coverage), which would be a false "95 %". A sample whose values are all equal has a
  degenerate bootstrap distribution; its interval is [value, value] (what every resample
  gives) without calling scipy, whose BCa is undefined there.
* Each interval's random stream is seeded from ``seed`` and the group's own key (scene,
  protocol, quantity), and the sample is sorted before resampling, so a group's interval
  does not change when other scenes are added or rows are reordered.
"""

from __future__ import annotations

import inspect
import warnings
import zlib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from pamflow.analysis.curves import LOADING, UNLOADING, AnalysisError

__all__ = [
    "BCA_MIN_N",
    "mean_ci",
    "ratio_ci",
    "CURVE_COLUMNS",
    "QUANTITIES",
    "R2_MIN",
    "ensemble_curve",
    "stiffening_table",
    "summary_table",
    "summary_columns",
    "STIFFENING_COLUMNS",
]

# moduli.csv columns summarised per (scene, protocol), in output order.
QUANTITIES = ("modulus_MPa", "peak_stress_MPa", "hysteresis_kJ_m3", "max_strain")
STATS = ("n", "mean", "std", "sem", "ci_low", "ci_high", "ci_method", "resolved")

# Below this many values the interval is "percentile", from it on "BCa" (see module doc).
BCA_MIN_N = 5
# Fewest finite values for which an interval is reported at all (see module doc).
MIN_N_CI = 3
# A replica's modulus fit is "poor" below this R² (see summary_table).
R2_MIN = 0.5
N_RESAMPLES = 9999

STIFFENING_COLUMNS = [
    "topology", "uncharged_scene", "charged_scene", "protocol",
    "n_uncharged", "n_charged", "n_broken_uncharged", "n_broken_charged",
    "n_poor_fit_uncharged", "n_poor_fit_charged", "poor_fit_excluded",
    "modulus_uncharged_MPa", "modulus_uncharged_ci_low", "modulus_uncharged_ci_high",
    "modulus_charged_MPa", "modulus_charged_ci_low", "modulus_charged_ci_high",
    "stiffening_ratio", "ratio_ci_low", "ratio_ci_high", "ci_method", "confidence",
    "resolved", "paper_ratio", "note",
]  # fmt: skip

CURVE_COLUMNS = ["branch", "strain", "n", "stress_mean_Pa", "stress_p16_Pa", "stress_p84_Pa"]

_INCLUSIVE_RTOL = 1e-9  # a grid point at a replica's end strain counts as inside it


def summary_columns(extra: Sequence[str] = ()) -> list[str]:
    """Column names of :func:`summary_table`'s output (``extra``: carried columns present)."""
    head = ["scene", "protocol", *extra, "n_runs", "n_broken", "n", "n_poor_fit",
            "poor_fit_excluded", "r2_min", "confidence"]
    return head + [f"{q}_{s}" for q in QUANTITIES for s in STATS]


# Per-group columns carried into the summary when the moduli table has them (constant per
# scene: a replica differs only in its seed/build, never in topology or charge).
_CARRIED = ("topology", "charged")


# --- bootstrap helpers ------------------------------------------------------------------

_RNG_KEYWORD = "rng" if "rng" in inspect.signature(stats.bootstrap).parameters \
    else "random_state"  # scipy < 1.15


def _generator(seed: int, *key: Any) -> np.random.Generator:
    words = [zlib.crc32(repr(k).encode()) for k in key]
    return np.random.default_rng(np.random.SeedSequence([int(seed), *words]))


def _method(n: int) -> str:
    return "BCa" if n >= BCA_MIN_N else "percentile"


def _bootstrap(data: tuple[np.ndarray, ...], statistic: Callable[..., Any], method: str,
               confidence: float, n_resamples: int, rng: np.random.Generator
               ) -> tuple[float, float, str]:
    """(low, high, method used); BCa that comes out non-finite is redone as percentile."""
    def run(m: str) -> tuple[float, float]:
        with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
            warnings.simplefilter("ignore", stats.DegenerateDataWarning)
            res = stats.bootstrap(data, statistic, n_resamples=n_resamples, vectorized=True,
                                  paired=False, confidence_level=confidence, method=m,
                                  **{_RNG_KEYWORD: rng})
        ci = res.confidence_interval
        return float(ci.low), float(ci.high)

    low, high = run(method)
    if method == "BCa" and not (np.isfinite(low) and np.isfinite(high)):
        low, high = run("percentile")
        method = "percentile (BCa undefined)"
    return low, high, method


# The statistics sum each resample in sorted order, so a resample that holds the sample's own
# values (in any order) gives the observed statistic bit for bit. BCa's bias correction counts
# the resamples below the observed statistic (ties count half); summed in drawn order, those
# theoretically equal resamples (5!/5^5 = 3.8 % of them at n = 5) land 1 ulp either side, and
# a 1-ulp change in the input moved a 95 % bound by 1.3 % (the demo's j4_cell, 20 Dec).
def _mean(x: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(np.sort(x, axis=axis), axis=axis)


def _ratio_of_means(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    return _mean(a, axis) / _mean(b, axis)


def _mean_stats(values: np.ndarray, confidence: float, n_resamples: int, min_n_ci: int,
                rng: np.random.Generator) -> dict[str, Any]:
    x = np.sort(values[np.isfinite(values)])  # resamples then do not depend on row order
    n = int(x.size)
    mean = float(np.mean(x)) if n else float("nan")
    std = float(np.std(x, ddof=1)) if n >= 2 else float("nan")
    sem = std / np.sqrt(n) if n >= 2 else float("nan")
    low = high = float("nan")
    method = ""
    if n >= max(min_n_ci, 2):
        method = _method(n)
        if np.all(x == x[0]):
            low = high = float(x[0])
            method = "constant"
        else:
            low, high, method = _bootstrap((x,), _mean, method, confidence, n_resamples, rng)
    resolved = bool(np.isfinite(low) and np.isfinite(high) and (low > 0 or high < 0))
    return {"n": n, "mean": mean, "std": std, "sem": sem, "ci_low": low, "ci_high": high,
            "ci_method": method, "resolved": resolved}


def mean_ci(values: Sequence[float] | np.ndarray, confidence: float = 0.95,
            n_resamples: int = 9999, seed: int = 0, key: Any = "",
            min_n_ci: int = 3) -> dict[str, Any]:
    """n, mean, std, sem and the bootstrap CI of the mean of any sample (the rules of
    summary_table), for quantities the moduli table does not hold."""
    return _mean_stats(np.asarray(values, dtype=float), confidence, n_resamples, min_n_ci,
                       _generator(seed, "mean", key))


def ratio_ci(numerator: Sequence[float] | np.ndarray, denominator: Sequence[float] | np.ndarray,
             confidence: float = 0.95, n_resamples: int = 9999, seed: int = 0, key: Any = "",
             min_n_ci: int = 3) -> dict[str, Any]:
    """mean(numerator) / mean(denominator) with the bootstrap CI of that ratio of means (the
    two samples resampled independently, as in stiffening_table); NaN CI below min_n_ci."""
    a = np.sort(np.asarray(numerator, dtype=float)[np.isfinite(numerator)])
    b = np.sort(np.asarray(denominator, dtype=float)[np.isfinite(denominator)])
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = float(np.mean(a) / np.mean(b)) if a.size and b.size else float("nan")
    low = high = float("nan")
    method = ""
    n = min(a.size, b.size)
    if n >= max(min_n_ci, 2):
        if np.all(a == a[0]) and np.all(b == b[0]):
            low = high = ratio
            method = "constant"
        else:
            low, high, method = _bootstrap((a, b), _ratio_of_means, _method(n), confidence,
                                           n_resamples, _generator(seed, "ratio", key))
    return {"ratio": ratio, "ci_low": low, "ci_high": high, "ci_method": method,
            "n_numerator": int(a.size), "n_denominator": int(b.size)}


# --- input checks -----------------------------------------------------------------------

def _require(table: pd.DataFrame, columns: Iterable[str], what: str) -> None:
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise AnalysisError(f"{what} is missing column(s) {', '.join(missing)} "
                            f"(has: {', '.join(map(str, table.columns))})")


def _intact(column: pd.Series) -> np.ndarray:
    """catenation_intact as bools; True/False, 1/0 or their strings (a CSV read back)."""
    truth = {True: True, False: False, "true": True, "false": False, "1": True, "0": False}
    out = []
    for v in column:
        key = v.strip().lower() if isinstance(v, str) else v
        try:
            out.append(truth[key])
        except (KeyError, TypeError):
            raise AnalysisError(f"catenation_intact must be True or False, got {v!r}") from None
    return np.array(out, dtype=bool)


def _check_common(confidence: float, n_resamples: int, min_n_ci: int) -> None:
    if not 0.0 < confidence < 1.0:
        raise AnalysisError(f"confidence must be in (0, 1), got {confidence!r}")
    if int(n_resamples) < 100:
        raise AnalysisError(f"n_resamples must be at least 100, got {n_resamples!r}")
    if int(min_n_ci) < 2:
        raise AnalysisError(f"min_n_ci must be at least 2 (one value has no spread), "
                            f"got {min_n_ci!r}")


def _poor_fit(r2: pd.Series, r2_min: float) -> np.ndarray:
    r2 = pd.to_numeric(r2, errors="coerce").to_numpy(dtype=float)
    return ~(r2 >= r2_min)  # NaN R² (constant stress in the fit window) counts as poor


# --- 1. per-scene summary ---------------------------------------------------------------

def summary_table(moduli: pd.DataFrame, r2_min: float = R2_MIN, confidence: float = 0.95,
                  n_resamples: int = N_RESAMPLES, seed: int = 0,
                  exclude_poor_fit: bool = False, min_n_ci: int = MIN_N_CI) -> pd.DataFrame:
    """One row per (scene, protocol) of the moduli table: n, mean, std, sem and CI per quantity.

    Quantities: ``modulus_MPa``, ``peak_stress_MPa``, ``hysteresis_kJ_m3``, ``max_strain``.
    Per quantity ``q`` the columns are ``q_n`` (finite values used), ``q_mean``, ``q_std``
    (ddof=1), ``q_sem`` (std / sqrt(n)), ``q_ci_low``, ``q_ci_high`` (bootstrap CI of the
    mean at ``confidence``), ``q_ci_method`` ("percentile" below 5 values, "BCa" from 5,
    "constant" when all values are equal, "" when no CI; see the module docstring for why
    and for the measured coverage) and
    ``q_resolved`` (the CI excludes 0; a NaN CI is not resolved). With one value std, sem and
    the CI are NaN, never 0; below ``min_n_ci`` (3) values the CI is NaN. NaN values (e.g.
    the hysteresis of a run that never unloaded) are left out of that quantity only.

    Group columns: ``scene``, ``protocol``, ``topology`` and ``charged`` (first value, when
    the table has them), ``n_runs`` (rows), ``n_broken`` (rows with broken catenation, left
    out of everything), ``n`` (intact rows), ``n_poor_fit`` (intact rows whose
    ``modulus_r2`` is below ``r2_min`` or NaN), ``poor_fit_excluded`` (whether they were
    left out of the modulus statistics), ``r2_min`` and ``confidence``.

    Poor fits. ``r2_min`` = 0.5 by default: below it the straight line explains less than
    half of the stress variance in the fit window, so the slope is not a linear modulus in
    any useful sense (this repo's small cells give compression R² of 0.1-0.6, the stress
    rising in steps as the wall meets each ring; shear fits give ~0.95). By default poor-fit
    replicas are **kept** in the modulus statistics (``exclude_poor_fit=False``) and only
    counted: R² is low exactly when the slope is small next to the stress noise, so dropping
    them would select on the outcome and push the mean modulus up, erasing the fluid-like
    replicas that are a real result; their scatter belongs in the replica spread. With
    ``exclude_poor_fit=True`` they are left out of ``modulus_MPa_*`` only (the other
    quantities do not depend on the fit).
    """
    _check_common(confidence, n_resamples, min_n_ci)
    _require(moduli, ("scene", "protocol", "catenation_intact", "modulus_r2", *QUANTITIES),
             "moduli table")
    carried = [c for c in _CARRIED if c in moduli.columns]
    intact_all = _intact(moduli["catenation_intact"])
    poor_all = _poor_fit(moduli["modulus_r2"], r2_min)
    rows = []
    for (scene, protocol), index in moduli.groupby(["scene", "protocol"], sort=False).indices \
            .items():
        group = moduli.iloc[index]
        intact, poor = intact_all[index], poor_all[index]
        row: dict[str, Any] = {"scene": scene, "protocol": protocol}
        row.update({c: group[c].iloc[0] for c in carried})
        row.update(n_runs=len(group), n_broken=int((~intact).sum()), n=int(intact.sum()),
                   n_poor_fit=int((poor & intact).sum()),
                   poor_fit_excluded=bool(exclude_poor_fit), r2_min=float(r2_min),
                   confidence=float(confidence))
        for q in QUANTITIES:
            use = intact & ~poor if (q == "modulus_MPa" and exclude_poor_fit) else intact
            values = pd.to_numeric(group[q], errors="coerce").to_numpy(dtype=float)[use]
            rng = _generator(seed, scene, protocol, q)
            for s, v in _mean_stats(values, confidence, n_resamples, min_n_ci, rng).items():
                row[f"{q}_{s}"] = v
        rows.append(row)
    return pd.DataFrame(rows, columns=summary_columns(carried))


# --- 2. stiffening ratios ---------------------------------------------------------------

def stiffening_table(moduli: pd.DataFrame, pairs: Mapping[str, Mapping[str, str]],
                     confidence: float = 0.95, n_resamples: int = N_RESAMPLES, seed: int = 0,
                     protocol: str = "compression", r2_min: float = R2_MIN,
                     exclude_poor_fit: bool = False, min_n_ci: int = MIN_N_CI
                     ) -> pd.DataFrame:
    """Charged / uncharged mean modulus per figure-3 pair, with a bootstrap CI of the ratio.

    ``pairs`` has the shape of ``config["figures"]["figure3"]``: ``{topology: {"uncharged":
    scene, "charged": scene}}``, the scenes being base names (the moduli table's ``scene``).
    Each pair uses the ``protocol`` rows (compression, as the paper's figure 3) with intact
    catenation; broken replicas are counted (``n_broken_*``) and left out, and
    poor fits are counted and kept unless ``exclude_poor_fit`` (as in :func:`summary_table`).

    ``stiffening_ratio`` = mean(charged) / mean(uncharged). ``ratio_ci_low/high``: bootstrap
    CI of that ratio of means, the two samples resampled independently (``paired=False``;
    the replicas of two scenes are not matched). The method is chosen by the smaller sample
    as in :func:`summary_table`. ``modulus_*_MPa`` are the two means, ``modulus_*_ci_*``
    their own CIs (same rules as summary_table, so they match its columns).

    ``resolved`` is True only if the ratio CI is finite and excludes 1 **and** the uncharged
    mean's CI lies above 0. A ratio of means divides by the uncharged mean: if that mean may
    be 0 or negative, the ratio is unbounded or of the wrong sign, and a CI that happens to
    exclude 1 (e.g. a ratio of -5 when the uncharged modulus is negative) says nothing about
    stiffening. ``note`` says, in words, every reason a ratio is not a plain result
    ("" when there is none). ``paper_ratio`` comes from ``paper_modulus_MPa`` when present.

    Raises :class:`AnalysisError` if a pair names a scene that has no ``protocol`` rows.
    """
    _check_common(confidence, n_resamples, min_n_ci)
    _require(moduli, ("scene", "protocol", "catenation_intact", "modulus_r2", "modulus_MPa"),
             "moduli table")
    table = _PairTable.of(moduli[moduli["protocol"] == protocol], r2_min)
    out = [_stiffening_row(table, topology, pair, protocol, confidence, n_resamples, seed,
                           exclude_poor_fit, min_n_ci) for topology, pair in pairs.items()]
    return pd.DataFrame(out, columns=STIFFENING_COLUMNS)


def _stiffening_row(table: _PairTable, topology: str, pair: Mapping[str, str], protocol: str,
                    confidence: float, n_resamples: int, seed: int, exclude_poor_fit: bool,
                    min_n_ci: int) -> dict[str, Any]:
    """One figure-3 pair's row of stiffening_table."""
    un_scene, ch_scene = pair["uncharged"], pair["charged"]
    un, un_broken, un_poor, un_paper = table.sample(un_scene, protocol, exclude_poor_fit)
    ch, ch_broken, ch_poor, ch_paper = table.sample(ch_scene, protocol, exclude_poor_fit)
    un_stats = _mean_stats(un, confidence, n_resamples, min_n_ci,
                           _generator(seed, un_scene, protocol, "modulus_MPa"))
    ch_stats = _mean_stats(ch, confidence, n_resamples, min_n_ci,
                           _generator(seed, ch_scene, protocol, "modulus_MPa"))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = float(np.float64(ch_stats["mean"]) / np.float64(un_stats["mean"])) \
            if un.size and ch.size else float("nan")  # an uncharged mean of 0 gives inf
    low, high, method, notes = _ratio_ci(
        un, ch, ratio, (un_scene, ch_scene), confidence, n_resamples, min_n_ci,
        _generator(seed, "ratio", topology, ch_scene, un_scene, protocol))
    notes += _modulus_notes(un, un_stats, ch_stats, un_broken, ch_broken)
    ratio_ok = bool(np.isfinite(low) and np.isfinite(high) and (low > 1 or high < 1))
    uncharged_positive = bool(np.isfinite(un_stats["ci_low"]) and un_stats["ci_low"] > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        paper = ch_paper / un_paper
    return {
        "topology": topology, "uncharged_scene": un_scene, "charged_scene": ch_scene,
        "protocol": protocol, "n_uncharged": int(un.size), "n_charged": int(ch.size),
        "n_broken_uncharged": un_broken, "n_broken_charged": ch_broken,
        "n_poor_fit_uncharged": un_poor, "n_poor_fit_charged": ch_poor,
        "poor_fit_excluded": bool(exclude_poor_fit),
        "modulus_uncharged_MPa": un_stats["mean"],
        "modulus_uncharged_ci_low": un_stats["ci_low"],
        "modulus_uncharged_ci_high": un_stats["ci_high"],
        "modulus_charged_MPa": ch_stats["mean"],
        "modulus_charged_ci_low": ch_stats["ci_low"],
        "modulus_charged_ci_high": ch_stats["ci_high"],
        "stiffening_ratio": ratio, "ratio_ci_low": low, "ratio_ci_high": high,
        "ci_method": method, "confidence": float(confidence),
        # a charged modulus whose CI lies below 0 (stress falling on loading) gives a ratio
        # below 1 that is no softening factor either
        "resolved": ratio_ok and uncharged_positive
        and not (np.isfinite(ch_stats["ci_high"]) and ch_stats["ci_high"] < 0),
        "paper_ratio": float(paper) if np.isfinite(paper) else float("nan"),
        "note": "; ".join(notes),
    }


@dataclass(frozen=True)
class _PairTable:
    """The protocol's rows of the moduli table, as arrays a pair's samples are cut from."""

    table: pd.DataFrame
    scenes: np.ndarray
    intact: np.ndarray
    poor: np.ndarray
    modulus: np.ndarray

    @classmethod
    def of(cls, table: pd.DataFrame, r2_min: float) -> _PairTable:
        return cls(table, table["scene"].to_numpy(), _intact(table["catenation_intact"]),
                   _poor_fit(table["modulus_r2"], r2_min),
                   pd.to_numeric(table["modulus_MPa"], errors="coerce").to_numpy(dtype=float))

    def sample(self, scene: str, protocol: str, exclude_poor_fit: bool
               ) -> tuple[np.ndarray, int, int, float]:
        """A scene's finite moduli of intact replicas (sorted), its broken and poor-fit
        counts and its paper modulus (NaN if none)."""
        rows = self.scenes == scene
        if not rows.any():
            raise AnalysisError(f"figure-3 pair names scene '{scene}', which has no "
                                f"{protocol} rows in the moduli table")
        use = rows & self.intact & (~self.poor if exclude_poor_fit else True)
        x = self.modulus[use]
        paper = float("nan")
        if "paper_modulus_MPa" in self.table.columns:
            paper = float(pd.to_numeric(self.table["paper_modulus_MPa"][rows], errors="coerce")
                          .iloc[0])
        return (np.sort(x[np.isfinite(x)]), int((rows & ~self.intact).sum()),
                int((rows & self.intact & self.poor).sum()), paper)


def _ratio_ci(un: np.ndarray, ch: np.ndarray, ratio: float, names: tuple[str, str],
              confidence: float, n_resamples: int, min_n_ci: int, rng: np.random.Generator
              ) -> tuple[float, float, str, list[str]]:
    """The bootstrap CI of the ratio of means (low, high, method), or NaNs and a note on
    why there is none (too few replicas)."""
    low = high = float("nan")
    method = ""
    notes = []
    n_min = min(un.size, ch.size)
    if n_min == 0:
        notes.append("no intact replicas of "
                     + " and ".join(s for s, x in zip(names, (un, ch), strict=True)
                                    if not x.size))
    elif n_min < min_n_ci:
        notes.append(f"too few replicas for a CI (uncharged n={un.size}, charged "
                     f"n={ch.size}; need {min_n_ci} each)")
    else:
        method = _method(n_min)
        if np.all(un == un[0]) and np.all(ch == ch[0]):
            low = high = ratio
            method = "constant"
        else:
            low, high, method = _bootstrap(
                (ch, un), _ratio_of_means, method, confidence, n_resamples, rng)
    return low, high, method, notes


def _modulus_notes(un: np.ndarray, un_stats: Mapping[str, float],
                   ch_stats: Mapping[str, float], un_broken: int, ch_broken: int) -> list[str]:
    """Why the two means make the ratio no plain stiffening factor, and what was left out."""
    notes = []
    if un.size and un_stats["mean"] <= 0:
        notes.append("uncharged mean modulus <= 0: the ratio is not a stiffening factor")
    elif np.isfinite(un_stats["ci_low"]) and un_stats["ci_low"] <= 0:
        notes.append("uncharged modulus CI spans 0: the ratio is unbounded")
    if np.isfinite(ch_stats["ci_low"]) and ch_stats["ci_low"] <= 0 <= ch_stats["ci_high"]:
        notes.append("charged modulus CI spans 0")
    elif np.isfinite(ch_stats["ci_high"]) and ch_stats["ci_high"] < 0:
        notes.append("charged modulus CI below 0 (stress falls on loading): the ratio is not "
                     "a stiffening factor")
    for what, broken in (("uncharged", un_broken), ("charged", ch_broken)):
        if broken:
            notes.append(f"{broken} broken-catenation {what} replica(s) left out")
    return notes


# --- 3. ensemble mean curve -------------------------------------------------------------

def _branch_path(curve: pd.DataFrame, name: str) -> tuple[np.ndarray, np.ndarray]:
    """One branch as (strain ascending, stress), duplicates of a strain averaged.

    The unloading branch starts from the last loading point (the turnaround), as in
    :func:`pamflow.analysis.curves.hysteresis`, so it spans the replica's max strain.
    """
    branch = curve["branch"].to_numpy()
    strain = curve["strain"].to_numpy(dtype=float)
    stress = curve["stress_Pa"].to_numpy(dtype=float)
    rows = branch == name
    x, y = strain[rows], stress[rows]
    if name == UNLOADING and x.size:
        last = np.flatnonzero(branch == LOADING)
        if last.size:
            x = np.concatenate(([strain[last[-1]]], x))
            y = np.concatenate(([stress[last[-1]]], y))
    if x.size == 0:
        return x, y
    xs, inverse = np.unique(x, return_inverse=True)
    ys = np.bincount(inverse, weights=y) / np.bincount(inverse)
    return xs, ys


def ensemble_curve(curves: Mapping[str, pd.DataFrame] | Iterable[pd.DataFrame],
                   n_points: int = 201, grid: Sequence[float] | np.ndarray | None = None
                   ) -> pd.DataFrame:
    """Mean stress-strain curve of replicas with a 16-84 percentile band, per branch.

    ``curves``: the replicas' ``stress_strain.csv`` tables (columns ``strain``,
    ``stress_Pa``, ``branch``; a mapping run -> table or any iterable of tables). Each
    replica's loading and unloading branch is linearly interpolated onto one common strain
    grid, ``grid`` if given, else ``n_points`` evenly from the smallest loading strain to
    the largest strain any replica reached. A replica contributes to a branch only at grid
    points inside its own strain range on that branch (no extrapolation), so replicas that
    stop at slightly different max strains simply drop out near the top: ``n`` counts the
    replicas contributing at each point, and the mean there is over those only.

    Within a branch the samples are ordered by strain and samples at one strain averaged
    (a driven branch is monotonic in strain, so this is only a guard). The unloading branch
    starts at the last loading point (the turnaround), so it spans up to the max strain.

    Returns columns ``branch`` ("loading"/"unloading"), ``strain``, ``n``,
    ``stress_mean_Pa``, ``stress_p16_Pa``, ``stress_p84_Pa`` (numpy's linear percentiles
    over the contributing replicas). Rows are in path order: loading by rising strain,
    then unloading by falling strain; points with ``n == 0`` are dropped. The band is NaN
    where ``n < 2`` (one curve has no spread; a zero-width band would claim certainty).
    """
    tables = list(curves.values()) if isinstance(curves, Mapping) else list(curves)
    if not tables:
        raise AnalysisError("ensemble_curve needs at least one replica curve")
    paths = _replica_paths(tables)
    grid = _common_grid(paths, n_points, grid)
    parts = []
    for name, branch in paths.items():
        part = _branch_band(name, branch, grid)
        parts.append(part if name == LOADING else part.iloc[::-1])
    return pd.concat(parts, ignore_index=True)


def _replica_paths(tables: list[pd.DataFrame]
                   ) -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """Each replica's loading and unloading path (see _branch_path), its table checked."""
    paths: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {LOADING: [], UNLOADING: []}
    for i, curve in enumerate(tables):
        _require(curve, ("strain", "stress_Pa", "branch"), f"replica curve {i}")
        for column in ("strain", "stress_Pa"):
            if not np.isfinite(pd.to_numeric(curve[column], errors="coerce")
                               .to_numpy(dtype=float)).all():
                raise AnalysisError(f"replica curve {i}: non-finite {column}")
        if not (curve["branch"] == LOADING).any():
            raise AnalysisError(f"replica curve {i} has no loading rows")
        for name in paths:
            paths[name].append(_branch_path(curve, name))
    return paths


def _common_grid(paths: Mapping[str, list[tuple[np.ndarray, np.ndarray]]], n_points: int,
                 grid: Sequence[float] | np.ndarray | None) -> np.ndarray:
    """The strain grid given, checked, or else `n_points` over every replica's range."""
    if grid is None:
        if int(n_points) < 2:
            raise AnalysisError(f"n_points must be at least 2, got {n_points!r}")
        lo = min(float(x[0]) for x, _ in paths[LOADING])
        hi = max(float(x[-1]) for branch in paths.values() for x, _ in branch if x.size)
        grid = np.linspace(lo, hi, int(n_points))
    grid = np.asarray(grid, dtype=float)
    if grid.ndim != 1 or grid.size == 0 or not np.isfinite(grid).all() \
            or np.any(np.diff(grid) <= 0):
        raise AnalysisError("grid must be a non-empty, finite, strictly increasing 1-D array")
    return grid


def _branch_band(name: str, branch: list[tuple[np.ndarray, np.ndarray]], grid: np.ndarray
                 ) -> pd.DataFrame:
    """One branch's mean and 16-84 band on the grid, by rising strain; each replica counts
    only inside its own strain range, and points no replica reaches are dropped."""
    values = np.full((len(branch), grid.size), np.nan)
    for i, (x, y) in enumerate(branch):
        if x.size == 0:
            continue
        slack = _INCLUSIVE_RTOL * max(abs(x[0]), abs(x[-1]), 1e-300)
        inside = (grid >= x[0] - slack) & (grid <= x[-1] + slack)
        values[i, inside] = np.interp(grid[inside], x, y)
    n = np.isfinite(values).sum(axis=0)
    keep = n > 0
    v, g, n = values[:, keep], grid[keep], n[keep]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns are dropped
        mean = np.nanmean(v, axis=0) if v.size else np.empty(0)
        p16, p84 = (np.nanpercentile(v, [16, 84], axis=0) if v.size
                    else (np.empty(0), np.empty(0)))
    p16 = np.where(n >= 2, p16, np.nan)
    p84 = np.where(n >= 2, p84, np.nan)
    return pd.DataFrame({"branch": name, "strain": g, "n": n.astype(int),
                         "stress_mean_Pa": mean, "stress_p16_Pa": p16,
                         "stress_p84_Pa": p84}, columns=CURVE_COLUMNS)
