"""Shape change of a settled structure after its charges are switched on (actuation stage).

Input is the actuation stage's ``thermo.csv`` read with pandas (SI units, ``time_s = 0`` when
the charges are switched on). :func:`shape_metrics` reduces it to a few shape measures
(extents, height, centre-of-mass height, radius of gyration, principal moments of the
gyration tensor), and :func:`actuation_times` gives each measure an actuation time: as in the
issue, the time to reach 90 % of the final change. The final change is taken from the last
sample, so the answer is only meaningful if the shape has stopped moving by the end of the
run; ``settled`` and ``note`` say when it has not, instead of silently reporting a number,
and ``note`` says when a metric went past its final change and came back (its 90 % time then
depends on where the run stops).
A blown-up run must never become a number, so non-finite values are refused up front.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd

from pamflow.analysis.curves import AnalysisError
from pamflow.layout import ActuationFiles
from pamflow.scene import Scene

__all__ = [
    "METRIC_COLUMNS",
    "THERMO_COLUMNS",
    "actuation_times",
    "all_settled",
    "headline",
    "shape_metrics",
]

# Columns of the actuation stage's thermo table that shape_metrics reads.
THERMO_COLUMNS = (
    "time_s", "xmin_m", "xmax_m", "ymin_m", "ymax_m", "zmin_m", "zmax_m", "com_z_m", "rg_m",
    "gyr_xx_m2", "gyr_yy_m2", "gyr_zz_m2", "gyr_xy_m2", "gyr_xz_m2", "gyr_yz_m2",
)  # fmt: skip
# Columns shape_metrics returns, time first.
METRIC_COLUMNS = (
    "time_s", "x_extent_m", "y_extent_m", "height_m", "com_z_m", "rg_m",
    "gyration_l1_m2", "gyration_l2_m2", "gyration_l3_m2",
)  # fmt: skip
_TIMES_COLUMNS = (
    "metric", "initial", "final", "change", "relative_change", "t_actuation_s", "settled", "note",
)  # fmt: skip

# A metric has settled if, over the tail of the run, it moves by less than this share of its
# total change.
_SETTLED_SHARE = 0.05


def _require_columns(table: pd.DataFrame, columns: tuple[str, ...], what: str) -> None:
    missing = [c for c in columns if c not in table.columns]
    if missing:
        have = ", ".join(map(str, table.columns))
        raise AnalysisError(
            f"{what} is missing column(s) {', '.join(repr(c) for c in missing)} (has: {have})"
        )


def _finite_column(table: pd.DataFrame, column: str, what: str) -> np.ndarray:
    values = pd.to_numeric(table[column], errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(values)
    if bad.any():
        i = int(np.argmax(bad))
        where = f"step {table['step'].iloc[i]} (row {i})" if "step" in table.columns else f"row {i}"
        raise AnalysisError(f"{what}: non-finite {column} at {where}")
    return values


def _check_time(time: np.ndarray, what: str) -> None:
    back = np.flatnonzero(np.diff(time) <= 0)
    if back.size:
        i = int(back[0]) + 1
        raise AnalysisError(
            f"{what}: time_s must increase strictly; row {i} has {time[i]:g} s "
            f"after {time[i - 1]:g} s"
        )


def shape_metrics(thermo: pd.DataFrame) -> pd.DataFrame:
    """Shape measures of every thermo row, in SI units (columns :data:`METRIC_COLUMNS`).

    ``height_m`` is zmax - zmin; ``gyration_l1..l3_m2`` are the eigenvalues of the symmetric
    gyration tensor, ascending (their sum is rg²). Refuses missing columns, non-finite values
    and a time column that does not increase strictly.
    """
    _require_columns(thermo, THERMO_COLUMNS, "actuation thermo table")
    if len(thermo) == 0:
        raise AnalysisError("actuation thermo table has no rows")
    col = {c: _finite_column(thermo, c, "actuation thermo table") for c in THERMO_COLUMNS}
    _check_time(col["time_s"], "actuation thermo table")

    xx, yy, zz = col["gyr_xx_m2"], col["gyr_yy_m2"], col["gyr_zz_m2"]
    xy, xz, yz = col["gyr_xy_m2"], col["gyr_xz_m2"], col["gyr_yz_m2"]
    # (n, 3, 3) symmetric tensors, one per row
    tensor = np.stack(
        [np.stack([xx, xy, xz], axis=-1),
         np.stack([xy, yy, yz], axis=-1),
         np.stack([xz, yz, zz], axis=-1)],
        axis=-2,
    )  # fmt: skip
    eig = np.linalg.eigvalsh(tensor)  # ascending along the last axis

    return pd.DataFrame(
        {
            "time_s": col["time_s"],
            "x_extent_m": col["xmax_m"] - col["xmin_m"],
            "y_extent_m": col["ymax_m"] - col["ymin_m"],
            "height_m": col["zmax_m"] - col["zmin_m"],
            "com_z_m": col["com_z_m"],
            "rg_m": col["rg_m"],
            "gyration_l1_m2": eig[:, 0],
            "gyration_l2_m2": eig[:, 1],
            "gyration_l3_m2": eig[:, 2],
        }
    )


def _short(x: float) -> str:
    """1e-3 rather than 0.001 in notes."""
    return np.format_float_scientific(x, trim="-", exp_digits=1) if x != 0 else "0"


def _crossing_time(time: np.ndarray, values: np.ndarray, target: float) -> float:
    """First time |values - values[0]| reaches target (> 0), linearly interpolated."""
    dev = np.abs(values - values[0])
    i = int(np.argmax(dev >= target))  # exists: dev[-1] = |final - initial| >= target
    if i == 0:
        return float(time[0])
    d0, d1 = dev[i - 1], dev[i]
    return float(time[i - 1] + (target - d0) / (d1 - d0) * (time[i] - time[i - 1]))


def _tail_movement(time: np.ndarray, values: np.ndarray, tail: float) -> float:
    """Peak-to-peak of values over the last `tail` share of the run (at least two samples)."""
    start = time[-1] - tail * (time[-1] - time[0])
    first = int(np.searchsorted(time, start, side="left"))
    first = min(first, len(time) - 2)
    window = values[first:]
    return float(window.max() - window.min())


def _check_time_options(fraction: float, min_relative_change: float, tail: float) -> None:
    """Refuse options that make no actuation time (see actuation_times)."""
    if not (math.isfinite(fraction) and 0.0 < fraction < 1.0):
        raise AnalysisError(f"fraction must be strictly between 0 and 1, got {fraction!r}")
    if not (math.isfinite(min_relative_change) and min_relative_change >= 0.0):
        raise AnalysisError(
            f"min_relative_change must be a finite number >= 0, got {min_relative_change!r}"
        )
    if not (math.isfinite(tail) and 0.0 < tail <= 1.0):
        raise AnalysisError(f"tail must be in (0, 1], got {tail!r}")


def _metric_time(name: str, time: np.ndarray, values: np.ndarray, fraction: float,
                 min_relative_change: float, tail: float) -> dict:
    """One metric's row of actuation_times: its change, actuation time and settling."""
    initial, final = float(values[0]), float(values[-1])
    change = final - initial
    if change == 0.0:
        relative = 0.0
    elif initial != 0.0:
        relative = change / abs(initial)
    else:
        relative = float("nan")
    movement = _tail_movement(time, values, tail)
    settled = bool(movement < _SETTLED_SHARE * abs(change) or movement == 0.0)
    # the furthest the metric went in the direction of its final change
    past = np.sign(change) * (values - initial)
    peak = int(np.argmax(past))

    notes = []
    if change == 0.0 or abs(relative) < min_relative_change:
        t_act = float("nan")
        notes.append(f"change below {_short(min_relative_change)} relative: no actuation time")
    else:
        t_act = _crossing_time(time, values, fraction * abs(change))
        if not math.isfinite(relative):
            notes.append("initial value is 0: relative change undefined")
    if not settled:
        notes.append("still changing at the end of the run")
    if math.isfinite(t_act) and past[peak] > (1.0 + _SETTLED_SHARE) * abs(change):
        notes.append(f"overshoot: {past[peak] / abs(change):.2f}x its final change at "
                     f"t = {time[peak]:.3g} s, so the time depends on where the "
                     "run stops")
    return {
        "metric": name,
        "initial": initial,
        "final": final,
        "change": change,
        "relative_change": relative,
        "t_actuation_s": t_act,
        "settled": settled,
        "note": "; ".join(notes),
    }


def actuation_times(
    metrics: pd.DataFrame,
    fraction: float = 0.9,
    min_relative_change: float = 1e-3,
    tail: float = 0.1,
) -> pd.DataFrame:
    """One row per metric (every column but ``time_s``) with its actuation time.

    Columns: ``metric, initial, final, change, relative_change, t_actuation_s, settled, note``.
    ``final`` is the last sample; ``relative_change`` is change / |initial| (0 for no change,
    NaN when the initial value is 0). ``t_actuation_s`` is the first time (on the ``time_s``
    axis) at which |m(t) - m(0)| reaches ``fraction`` * |change|, linearly interpolated; it is
    NaN when |relative_change| < ``min_relative_change`` (nothing actuated). ``settled`` is
    True when, over the last ``tail`` share of the run's duration, the metric moves by less
    than 5 % of |change|. ``note`` is empty, or says why the time is missing or doubtful.
    """
    _check_time_options(fraction, min_relative_change, tail)
    _require_columns(metrics, ("time_s",), "metrics table")
    names = [str(c) for c in metrics.columns if c != "time_s"]
    if not names:
        raise AnalysisError("metrics table has no metric column besides time_s")
    if len(metrics) < 2:
        raise AnalysisError(f"metrics table needs at least 2 rows, has {len(metrics)}")
    time = _finite_column(metrics, "time_s", "metrics table")
    _check_time(time, "metrics table")

    rows = [_metric_time(name, time, _finite_column(metrics, name, "metrics table"), fraction,
                         min_relative_change, tail) for name in names]
    out = pd.DataFrame(rows, columns=list(_TIMES_COLUMNS))
    out["settled"] = out["settled"].astype(bool)
    return out


def headline(times: pd.DataFrame) -> pd.Series:
    """The row of :func:`actuation_times` whose metric changed most (largest |relative_change|)
    among those with a finite actuation time. The time to 90 % of a change that is still going
    on is only a lower bound: see `all_settled`."""
    _require_columns(times, ("metric", "relative_change", "t_actuation_s"), "actuation times")
    t = pd.to_numeric(times["t_actuation_s"], errors="coerce")
    rel = pd.to_numeric(times["relative_change"], errors="coerce").abs()
    ok = np.isfinite(t.to_numpy(dtype=float)) & np.isfinite(rel.to_numpy(dtype=float))
    if not ok.any():
        raise AnalysisError(
            "no metric has a finite actuation time and relative change: the structure did not "
            "measurably change shape (see the 'note' column)"
        )
    return times.loc[rel[ok].idxmax()]


def all_settled(times: pd.DataFrame) -> bool:
    """Whether every metric with an actuation time had stopped changing by the end of the
    run; if not, the actuation times are lower bounds (the shape was still moving)."""
    t = pd.to_numeric(times["t_actuation_s"], errors="coerce").to_numpy(dtype=float)
    return bool(times["settled"].astype(bool).to_numpy()[np.isfinite(t)].all())


def analyse_actuation(scene: Scene, files: ActuationFiles, catenation_every: int = 1) -> dict:
    """The actuation stage's metrics.csv, actuation_times.csv and summary.json (with the
    headline actuation time, the catenation check of every frame and the paper's value),
    from and to the files it is handed."""
    from pamflow.analysis.structure import catenation_summary
    from pamflow.analysis.tables import paper_actuation_time

    spec = scene.protocols["actuation"]
    metrics = shape_metrics(pd.read_csv(files.thermo))
    metrics.to_csv(files.metrics, index=False)
    times = actuation_times(metrics, fraction=spec.fraction)
    times.to_csv(files.times, index=False)
    top = headline(times)
    catenation = catenation_summary(files.data, files.traj, files.rings, scene.lattice.R,
                                    scene.lattice.d, step=catenation_every)
    run = json.loads(files.run.read_text())
    summary = {
        "scene": scene.name,
        "actuation_time_s": float(top["t_actuation_s"]),
        "headline_metric": str(top["metric"]),
        "headline_relative_change": float(top["relative_change"]),
        "headline_settled": bool(top["settled"]),
        "headline_note": str(top["note"]),
        "all_settled": all_settled(times),  # False: the shape still moved at the end
        "fraction": spec.fraction,
        "duration_s": float(metrics["time_s"].iloc[-1]),
        "rings": run["n_rings"],
        "charge_model": scene.charge.model if scene.charge else None,
        "paper_actuation_time_s": paper_actuation_time(scene),
        "catenation_intact": bool(catenation["intact"]),
        "catenation": catenation,
    }
    files.summary.write_text(json.dumps(summary, indent=2, default=float) + "\n")
    return summary
