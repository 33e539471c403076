"""The wall time of a stage that ran in parts (killed, then resumed from its checkpoints).

A killed LAMMPS run cannot report its own wall time, so each run of a stage (one call of the
runner: fresh, or resumed) opens a row in `parts.json` in the stage folder when it starts, and
its progress reports mark it as still alive. The next run closes a row left open at the run's
last sign of life: the later of its last progress report and its last write to the files
LAMMPS writes in the folder, so a killed part is measured to within one report interval (or
one series interval with reports off). Time a process spent stopped (`kill -STOP`) counts: it
is wall time, not CPU time.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

from pamflow.lammps.run import SCREEN_FILE
from pamflow.layout import STAGE_FILES
from pamflow.stages.health import CHECKPOINTS
from pamflow.stages.resume import PART_TRAJ, RESUME_SERIES, RESUME_TRAJ, SERIES

LEDGER = "parts.json"
# what a LAMMPS run of a stage writes while it runs (its signs of life when it was killed)
LAMMPS_WRITES = (SERIES, RESUME_SERIES, STAGE_FILES["lammps_log"], SCREEN_FILE, PART_TRAJ,
                 RESUME_TRAJ, *CHECKPOINTS)


def _read(out: Path) -> list[dict]:
    try:
        parts = json.loads((out / LEDGER).read_text())
    except (OSError, ValueError):
        return []
    return parts if isinstance(parts, list) else []


def _write(out: Path, parts: list[dict]) -> None:
    tmp = out / (LEDGER + ".tmp")
    tmp.write_text(json.dumps(parts, indent=1) + "\n")
    tmp.replace(out / LEDGER)


def _last_sign_of_life(out: Path, part: dict) -> float:
    """When an open part was last seen running: its last report, or a later LAMMPS write."""
    writes = [p.stat().st_mtime for p in (out / n for n in LAMMPS_WRITES) if p.exists()]
    later = [t for t in writes if t >= part["started"]]
    return max([part["seen"], *later])


def begin(out: Path, fresh: bool) -> None:
    """Record that a run of the stage starts now. A fresh attempt forgets earlier parts (they
    computed something else); a resumed one first closes a part left open by a kill. Call it
    before anything of this run touches the folder's LAMMPS files."""
    parts = [] if fresh else _read(out)
    if parts and parts[-1].get("ended") is None:
        parts[-1]["ended"] = _last_sign_of_life(out, parts[-1])
        parts[-1]["killed"] = True
    now = time.time()
    parts.append({"started": now, "seen": now, "ended": None})
    _write(out, parts)


def alive(out: Path) -> None:
    """Mark the running part as alive now (called with each progress report)."""
    parts = _read(out)
    if parts and parts[-1].get("ended") is None:
        parts[-1]["seen"] = time.time()
        _write(out, parts)


def close(out: Path) -> list[tuple[float, float]]:
    """End the running part now; return (start, end) of every part, in order (epoch s)."""
    parts = _read(out)
    if parts and parts[-1].get("ended") is None:
        parts[-1]["ended"] = time.time()
        _write(out, parts)
    return [(p["started"], p["ended"]) for p in parts if p.get("ended") is not None]


def forget(out: Path) -> None:
    """A completed stage: its parts are in run.json, the ledger goes."""
    (out / LEDGER).unlink(missing_ok=True)
