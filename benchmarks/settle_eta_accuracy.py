"""How good the settle ETA is: replays finished settles (equilibrate and charge stages that
settled) and compares the steps left that the progress line would have estimated
(pamflow.stages.progress.settle_estimate on what the watcher reads: settle_history of the
series' last TAIL_BYTES) with the steps that were actually left, at 10, 25, 50, 75 and 90 % of
each run. The step rate is left out: it is measured, not estimated. Also replays three
alternatives (the whole history, the running minimum of KE over the whole history and over its
second half) so that a change of estimator can be judged on the same runs. Nothing is asserted.

    python benchmarks/settle_eta_accuracy.py --results results [more results folders]
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from pamflow.stages.progress import TAIL_BYTES, settle_estimate, settle_history, tail_rows

FRACTIONS = (0.1, 0.25, 0.5, 0.75, 0.9)


def _rows(series: Path) -> tuple[list[str], bytes, list[tuple[int, list[float]]]]:
    """Column names, the file's bytes and (byte offset of the line's end, values) per row."""
    data = series.read_bytes()
    names: list[str] = []
    rows = []
    end = 0
    for line in data.splitlines(keepends=True):
        end += len(line)
        text = line.decode(errors="replace")
        if text.startswith("# TimeStep"):
            names = text[2:].split()
        elif text.strip() and not text.startswith("#"):
            rows.append((end, [float(v) for v in text.split()]))
    return names, data, rows


def _watcher_history(names: list[str], data: bytes, end: int) -> list[tuple[int, float]]:
    """What the watcher's estimate sees when the file ends at byte `end`: its last TAIL_BYTES,
    read and cut as pamflow.stages.progress.read_tail does."""
    chunk = data[max(0, end - TAIL_BYTES):end]
    return settle_history(names, tail_rows(names, chunk, cut=end > TAIL_BYTES))


def _envelope(history: list[tuple[int, float]]) -> list[tuple[int, float]]:
    mins = np.minimum.accumulate([k for _, k in history])
    return [(s, float(k)) for (s, _), k in zip(history, mins, strict=True)]


ESTIMATORS: dict[str, Callable[[list, list, float], float | None]] = {
    "progress line (today)": lambda rows, full, thr: settle_estimate(rows, thr),
    "whole history": lambda rows, full, thr: settle_estimate(full, thr),
    "running minimum, whole history": lambda rows, full, thr: settle_estimate(
        _envelope(full), thr),
    "running minimum, second half": lambda rows, full, thr: settle_estimate(
        _envelope(full)[len(full) // 2:], thr),
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", nargs="+", default=["results"])
    args = ap.parse_args()
    errors: dict[str, list[float]] = {k: [] for k in ESTIMATORS}
    settles = 0
    for root in args.results:
        for rj in sorted(Path(root).glob("*/*/run.json")):
            rec = json.loads(rj.read_text())
            series = rj.with_name("series.txt")
            if rec.get("stage") not in ("equilibrate", "charge") or not rec.get("settled") \
                    or not series.exists():
                continue
            names, data, rows = _rows(series)
            if "v_ke_ring" not in names or len(rows) < 40:
                continue
            ke = names.index("v_ke_ring")
            thr, first, end = rec["ke_threshold_J"], rows[0][1][0], rec["steps"]
            settles += 1
            for frac in FRACTIONS:
                at = first + frac * (end - first)
                upto = [r for r in rows if r[1][0] <= at]
                full = [(int(v[0]), v[ke]) for _, v in upto]
                watcher = _watcher_history(names, data, upto[-1][0])
                left = end - full[-1][0]
                for name, est in ESTIMATORS.items():
                    e = est(watcher, full, thr)
                    errors[name].append(np.log(e / left) if e and e > 0 else np.nan)
    print(f"{settles} settles, {len(FRACTIONS)} points each; ratio = estimated / actual "
          "steps left; factor = exp|ln ratio|")
    print(f"{'estimator':32s} {'no estimate':>11s} {'median ratio':>12s} "
          f"{'median factor':>13s} {'90th pct factor':>15s} {'within 2x':>9s}")
    for name, v in errors.items():
        a = np.array(v)
        ok = a[np.isfinite(a)]
        f = np.abs(ok)
        print(f"{name:32s} {np.mean(~np.isfinite(a)):11.0%} {np.exp(np.median(ok)):12.2f} "
              f"{np.exp(np.median(f)):13.2f} {np.exp(np.percentile(f, 90)):15.1f} "
              f"{np.mean(f < np.log(2)):9.0%}")


if __name__ == "__main__":
    main()
