"""Stress-strain analysis of one compression or shear stage (DESIGN.md §6).

Input is a stage's ``thermo.csv`` read with pandas; every function here is pure and works on
the tidy curve made by :func:`stress_strain`. A blown-up run must never become a number, so
non-finite values are refused up front, and quantities that are undefined for a given curve
(e.g. hysteresis of a run that never unloaded) are NaN only where the docstring says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from pamflow.errors import PamflowError

__all__ = [
    "AnalysisError",
    "ModulusFit",
    "fit_modulus",
    "hysteresis",
    "max_strain",
    "onset_strain",
    "peak_stress",
    "stress_strain",
    "summarize",
]

LOADING = "loading"
UNLOADING = "unloading"

# Columns a thermo table must have for a stress-strain curve (both compression and shear).
_THERMO_COLUMNS = ("step", "time_s", "leg", "strain", "stress_Pa")
_CURVE_COLUMNS = ("strain", "stress_Pa", "branch", "time_s")
RELAXED = "relaxed"  # quasi-static compression: 1 in the rows sampled in a relaxed state

# Strains are computed as displacement / height, so a sample meant to sit exactly at the fit
# limit can land a few ulps above it; this relative slack keeps "inclusive" meaning inclusive.
_INCLUSIVE_RTOL = 1e-9


class AnalysisError(PamflowError, ValueError):
    """A table cannot be analysed (missing column, non-finite value, too few points).

    Subclasses ValueError so callers can catch either.
    """


FIT_STRAIN_MAX = 0.02  # the modulus fit range (the paper's linear fit to 2 %)


def _require_columns(table: pd.DataFrame, columns: tuple[str, ...], what: str) -> None:
    for column in columns:
        if column not in table.columns:
            have = ", ".join(map(str, table.columns))
            raise AnalysisError(f"{what} is missing column '{column}' (has: {have})")


def stress_strain(thermo: pd.DataFrame) -> pd.DataFrame:
    """Turn a thermo table into a curve: ``strain, stress_Pa, branch, time_s``.

    Rows keep their time order (the physical path, needed for loop integrals). ``branch`` is
    "loading" for ``leg == 1`` and "unloading" for ``leg == -1``. Refuses non-finite values,
    unknown leg codes and a leg sequence other than one loading leg then at most one unloading
    leg, because any of those means the run is not a single clean cycle.

    A quasi-static compression's table has a ``relaxed`` column: the curve is then its first
    row (the start state, strain 0) and the rows with ``relaxed == 1`` only; the others were
    taken while the wall or the rings moved (drag and inertia in the stress).
    """
    _require_columns(thermo, _THERMO_COLUMNS, "thermo table")
    if len(thermo) == 0:
        raise AnalysisError("thermo table has no rows")
    check_output_grid(pd.to_numeric(thermo["step"], errors="coerce").to_numpy())
    if RELAXED in thermo.columns:
        thermo = _relaxed_rows(thermo)
    steps = thermo["step"].to_numpy()
    numeric = _finite_columns(thermo, steps)
    leg = numeric["leg"]
    _check_one_cycle(leg, steps)
    return pd.DataFrame(
        {
            "strain": numeric["strain"],
            "stress_Pa": numeric["stress_Pa"],
            "branch": np.where(leg > 0, LOADING, UNLOADING),
            "time_s": numeric["time_s"],
        }
    )


def check_output_grid(steps: np.ndarray) -> None:
    """Refuse rows out of step order, and a gap wider than the output interval (the most
    common step difference): lost rows would join the curve across them (a loop integral
    over a missing branch) without a word."""
    if len(steps) < 3:
        return
    diff = np.diff(steps)
    back = np.flatnonzero(~(diff > 0))
    if back.size:
        i = int(back[0])
        raise AnalysisError(f"thermo rows out of step order: step {steps[i + 1]:.0f} after "
                            f"{steps[i]:.0f}")
    values, counts = np.unique(diff, return_counts=True)
    every = values[np.argmax(counts)]
    gaps = np.flatnonzero(diff > every)
    if gaps.size:
        i = int(gaps[0])
        raise AnalysisError(
            f"thermo rows missing between steps {steps[i]:.0f} and {steps[i + 1]:.0f} (output "
            f"every {every:.0f} steps; {gaps.size} gap(s)): the series of a stage killed and "
            "resumed lost rows, and a curve joined across them would be wrong")


def _relaxed_rows(thermo: pd.DataFrame) -> pd.DataFrame:
    """A quasi-static table's start row and relaxed rows: the others hold drag and inertia."""
    flag = pd.to_numeric(thermo[RELAXED], errors="coerce").to_numpy(dtype=float)
    keep = flag == 1.0
    keep[0] = True
    if keep.sum() < 2:
        raise AnalysisError("quasi-static thermo table has no relaxed rows (column "
                            f"'{RELAXED}' is never 1)")
    return thermo[keep].reset_index(drop=True)


def _finite_columns(thermo: pd.DataFrame, steps: np.ndarray) -> dict[str, np.ndarray]:
    """The curve's columns as floats; a non-finite value is refused, named by its step."""
    numeric: dict[str, np.ndarray] = {}
    for column, label in (
        ("stress_Pa", "stress"),
        ("strain", "strain"),
        ("time_s", "time"),
        ("leg", "leg"),
    ):
        values = pd.to_numeric(thermo[column], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(values)
        if bad.any():
            i = int(np.argmax(bad))
            raise AnalysisError(f"non-finite {label} at step {steps[i]} (row {i})")
        numeric[column] = values
    return numeric


def _check_one_cycle(leg: np.ndarray, steps: np.ndarray) -> None:
    """Refuse leg codes other than one loading leg then at most one unloading leg."""
    unknown = ~np.isin(leg, (1.0, -1.0))
    if unknown.any():
        i = int(np.argmax(unknown))
        raise AnalysisError(
            f"leg must be 1 (loading) or -1 (unloading); got {leg[i]:g} at step {steps[i]}"
        )
    if leg[0] != 1.0:
        raise AnalysisError(f"curve must start on the loading leg; step {steps[0]} has leg -1")
    back_to_loading = np.flatnonzero(np.diff(leg) > 0)
    if back_to_loading.size:
        i = int(back_to_loading[0]) + 1
        raise AnalysisError(
            f"leg returns to loading at step {steps[i]}; only one load-unload cycle is supported"
        )


def _branch(curve: pd.DataFrame, name: str) -> tuple[np.ndarray, np.ndarray]:
    _require_columns(curve, _CURVE_COLUMNS, "curve")
    rows = curve["branch"].to_numpy() == name
    strain = curve["strain"].to_numpy(dtype=float)[rows]
    stress = curve["stress_Pa"].to_numpy(dtype=float)[rows]
    return strain, stress


def _loading(curve: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    strain, stress = _branch(curve, LOADING)
    if strain.size == 0:
        raise AnalysisError("curve has no loading rows")
    return strain, stress


@dataclass(frozen=True)
class ModulusFit:
    """Least-squares line through the low-strain loading branch.

    ``strain_max`` is the requested fit limit (not the largest strain actually used);
    ``r2`` is NaN only when every stress in range is identical (R² is then undefined).
    """

    modulus_Pa: float
    stderr_Pa: float
    r2: float
    n_points: int
    intercept_Pa: float
    strain_max: float


def fit_modulus(curve: pd.DataFrame, strain_max: float = FIT_STRAIN_MAX) -> ModulusFit:
    """OLS slope of the loading branch over ``strain <= strain_max`` (inclusive).

    The standard error is the classical one, sqrt(SSR / (n - 2) / Sxx), so it is only
    meaningful with at least 3 points; fewer raise rather than report a fake certainty.
    """
    if not (math.isfinite(strain_max) and strain_max > 0):
        raise AnalysisError(f"strain_max must be a positive finite number, got {strain_max!r}")
    strain, stress = _loading(curve)
    limit = strain_max * (1.0 + _INCLUSIVE_RTOL)
    keep = strain <= limit
    x, y = strain[keep], stress[keep]
    n = int(x.size)
    if n < 3:
        raise AnalysisError(
            f"modulus fit needs at least 3 loading points with strain <= {strain_max:g}, "
            f"found {n}; use a smaller thermo output interval (quasi-static: more "
            "increments) or a larger strain_max"
        )
    dx = x - x.mean()
    sxx = float(dx @ dx)
    if sxx <= 0.0:
        raise AnalysisError(
            f"modulus fit: all {n} loading points with strain <= {strain_max:g} share one "
            f"strain ({x[0]:g}); the slope is undefined"
        )
    dy = y - y.mean()
    slope = float(dx @ dy) / sxx
    intercept = float(y.mean() - slope * x.mean())
    residual = y - (intercept + slope * x)
    ssr = float(residual @ residual)
    sst = float(dy @ dy)
    stderr = math.sqrt(ssr / (n - 2) / sxx)
    r2 = 1.0 - ssr / sst if sst > 0.0 else float("nan")
    return ModulusFit(
        modulus_Pa=slope,
        stderr_Pa=stderr,
        r2=r2,
        n_points=n,
        intercept_Pa=intercept,
        strain_max=float(strain_max),
    )


def peak_stress(curve: pd.DataFrame) -> float:
    """Largest stress over the whole cycle (signed: positive = resisting the drive)."""
    _require_columns(curve, _CURVE_COLUMNS, "curve")
    if len(curve) == 0:
        raise AnalysisError("curve has no rows")
    return float(curve["stress_Pa"].max())


def max_strain(curve: pd.DataFrame) -> float:
    """Largest strain reached, i.e. how far the cycle actually went (may stop short)."""
    _require_columns(curve, _CURVE_COLUMNS, "curve")
    if len(curve) == 0:
        raise AnalysisError("curve has no rows")
    return float(curve["strain"].max())


def _trapezoid(y: np.ndarray, x: np.ndarray) -> float:
    if x.size < 2:
        return 0.0
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def hysteresis(curve: pd.DataFrame) -> dict[str, float]:
    """Loop area ∮σ dε, loading work and loss ratio, in J/m³ (Pa × strain).

    Integrates along the time-ordered path: loading work W = ∫σ dε over the loading branch,
    then the unloading branch, joined to the last loading point so the loop closes at the
    turnaround, integrated from the peak back down (dε < 0), giving -W_returned. The area
    W - W_returned is positive for a clockwise loop (unloading below loading) and is
    energy dissipated per unit volume.

    NaN cases: ``area_J_m3`` and ``loss_ratio`` are NaN if the curve has no unloading rows
    (a run that stopped during loading has no loop); ``loss_ratio`` is NaN if the loading
    work is exactly 0.
    """
    load_strain, load_stress = _loading(curve)
    unload_strain, unload_stress = _branch(curve, UNLOADING)
    loading_work = _trapezoid(load_stress, load_strain)
    if unload_strain.size == 0:
        area = float("nan")
    else:
        path_strain = np.concatenate(([load_strain[-1]], unload_strain))
        path_stress = np.concatenate(([load_stress[-1]], unload_stress))
        returned = -_trapezoid(path_stress, path_strain)
        area = loading_work - returned
    loss_ratio = area / loading_work if loading_work != 0.0 else float("nan")
    return {
        "area_J_m3": float(area),
        "loading_work_J_m3": float(loading_work),
        "loss_ratio": float(loss_ratio),
    }


def onset_strain(curve: pd.DataFrame, fraction: float = 0.1) -> float:
    """First loading strain where |σ| exceeds ``fraction`` × max|σ| of the loading branch.

    Marks the fluid-to-solid onset in shear. The crossing is linearly interpolated between
    the two bracketing samples; if the very first sample already exceeds the threshold its
    strain is returned. NaN if the loading stress is 0 throughout (no onset to find).
    """
    if not (0.0 < fraction < 1.0):
        raise AnalysisError(f"onset fraction must be in (0, 1), got {fraction!r}")
    strain, stress = _loading(curve)
    magnitude = np.abs(stress)
    peak = float(magnitude.max())
    if peak == 0.0:
        return float("nan")
    threshold = fraction * peak
    i = int(np.argmax(magnitude > threshold))
    if i == 0:
        return float(strain[0])
    s0, s1 = magnitude[i - 1], magnitude[i]
    e0, e1 = strain[i - 1], strain[i]
    return float(e0 + (threshold - s0) / (s1 - s0) * (e1 - e0))


def summarize(
    thermo: pd.DataFrame,
    protocol: str,
    strain_max: float = 0.02,
    onset_fraction: float = 0.1,
) -> dict[str, Any]:
    """One flat row of results for a stage, ready for a CSV with units in column names.

    NaN only where the underlying function documents it: ``modulus_r2`` (constant stress in
    the fit range), ``hysteresis_J_m3``/``loss_ratio`` (no unloading, or zero loading work)
    and ``onset_strain`` (zero loading stress throughout).
    """
    if not isinstance(protocol, str) or not protocol:
        raise AnalysisError(f"protocol must be a non-empty string, got {protocol!r}")
    curve = stress_strain(thermo)
    fit = fit_modulus(curve, strain_max=strain_max)
    loop = hysteresis(curve)
    return {
        "protocol": protocol,
        "modulus_Pa": fit.modulus_Pa,
        "modulus_stderr_Pa": fit.stderr_Pa,
        "modulus_r2": fit.r2,
        "fit_points": fit.n_points,
        "peak_stress_Pa": peak_stress(curve),
        "max_strain": max_strain(curve),
        "hysteresis_J_m3": loop["area_J_m3"],
        "loading_work_J_m3": loop["loading_work_J_m3"],
        "loss_ratio": loop["loss_ratio"],
        "onset_strain": onset_strain(curve, fraction=onset_fraction),
    }
