"""Resume a killed stage from its last checkpoint instead of from scratch.

While a protocol stage runs, LAMMPS writes two alternating checkpoints
(`checkpoint.a/b.restart`), the series (`series.txt`) and the trajectory (`traj.part.dcd`,
renamed to `traj.dcd` only when the stage completes). None of these is a Snakemake output, so
they survive Snakemake removing a killed job's outputs. On the next run of the same stage
with the same deck and the same starting restart (`checkpoint.json` holds their hashes) the
runner continues from the newer checkpoint (the later step stored in the file,
`pamflow.lammps.restart_file`, so a restored folder with equal file times still resumes from
the last one): the resumed deck reads it, keeps the protocol's
frozen start values (`protocol.json`), writes `series.resume.txt` / `traj.resume.dcd`, and
these are spliced onto the first part at the resume step. A resumed run that is killed in
turn leaves them unspliced; the next resume splices them on before it starts its own, so a
stage killed any number of times keeps every row it computed.

Resumable: the settles (equilibrate, charge: the settle loop continues at the checkpoint's
step, see `pamflow.stages.decks._settle_loop`), the continuous loading cycles (compression,
shear) and the actuation (its run continues up to its last step). A quasi-static
compression resumes where its increment loops can pick up: after each relaxed increment the
deck writes that state to `qs.<leg>.<k>.restart`, and while an increment relaxes it keeps the
state at the end of a relaxation chunk every checkpoint interval in
`qs.<leg>.<k>.relax.<chunk>.restart` (only between chunks whose check found the rings moving,
so the resumed loop starts with no calm checks counted, as the straight run did); each is
written under a temporary name, then renamed, so a kill never leaves a torn one. The resumed
deck continues after the relaxed increment, or in the relaxation loop after that chunk; a kill
costs at most one checkpoint interval plus a wall move. A settle on a soft floor first
(`settle.soft_floor`) keeps its soft-floor rest state in `soft_floor.restart` (also written,
then renamed); once that exists, only checkpoints written after it belong to the second part,
and a resumed run continues that part from the newest of them (or from the soft-floor state).
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pamflow.layout import STAGE_FILES
from pamflow.stages.health import CHECKPOINTS, last_checkpoint, newest_restart

FINGERPRINT = "checkpoint.json"
PART_TRAJ = "traj.part.dcd"
RESUME_TRAJ = "traj.resume.dcd"
SERIES = "series.txt"
RESUME_SERIES = "series.resume.txt"
RESUMABLE = ("equilibrate", "charge", "compression", "shear", "actuation")
# no protocol.json: nothing measured at the start that a resumed deck must keep
UNMEASURED = ("equilibrate", "charge", "actuation")
QS_LEGS = ("load", "unload")  # the legs of a quasi-static compression, in order
QS_RESTART = re.compile(r"qs\.(load|unload)\.(\d+)\.restart")  # a relaxed increment's end
QS_RELAX = re.compile(r"qs\.(load|unload)\.(\d+)\.relax\.(\d+)\.restart")  # ... mid-relaxation
QS_PARTIAL = "qs.partial.restart"  # a quasi-static state while it is being written
SOFT_FLOOR_RESTART = "soft_floor.restart"  # a settle's state at the end of its soft floor
SOFT_FLOOR_PARTIAL = "soft_floor.partial.restart"  # ... while being written


@dataclass(frozen=True)
class ResumeFrom:
    """Where a resumed deck starts: a checkpoint file and the protocol's start values; for
    a quasi-static compression also the increment (leg, k) the checkpoint is in: relaxed
    (chunk None), or relaxing after `chunk` relaxation chunks, and then `kept`, the last
    relaxed increment's state file (None before the first)."""

    checkpoint: str
    measured: dict
    increment: tuple[str, int] | None = None
    soft_floor_done: bool = False  # a settle past its soft floor (settle.soft_floor)
    chunk: int | None = None
    kept: str | None = None


def qs_restart_name(leg: str, k: int | str) -> str:
    """The file a quasi-static compression keeps its k-th relaxed increment of a leg in."""
    return f"qs.{leg}.{k}.restart"


def qs_relax_name(leg: str, k: int | str, chunk: int | str) -> str:
    """The file a quasi-static compression keeps its k-th increment's relaxing state in."""
    return f"qs.{leg}.{k}.relax.{chunk}.restart"


def _qs_order(leg: str, k: int) -> tuple[int, int]:
    return QS_LEGS.index(leg), k


def last_relaxed_increment(out: Path) -> tuple[str, int] | None:
    """The latest relaxed increment (leg, k) whose state a quasi-static run kept, or None."""
    found = [(m.group(1), int(m.group(2))) for p in out.glob("qs.*.restart")
             if (m := QS_RESTART.fullmatch(p.name))]
    return max(found, key=lambda lk: _qs_order(*lk)) if found else None


def last_relaxing_state(out: Path) -> tuple[str, int, int] | None:
    """The latest mid-relaxation state (leg, k, chunk) a quasi-static run kept, or None."""
    found = [(m.group(1), int(m.group(2)), int(m.group(3))) for p in out.glob("qs.*.restart")
             if (m := QS_RELAX.fullmatch(p.name))]
    return max(found, key=lambda s: (*_qs_order(s[0], s[1]), s[2])) if found else None


def _qs_point(out: Path) -> tuple[str | None, dict]:
    """A quasi-static compression's resume file and the ResumeFrom fields it implies: the
    relaxing state if it is in a later increment than the last relaxed one (one in the same
    increment is a leftover of a kill between keeping the relaxed state and removing it)."""
    done = last_relaxed_increment(out)
    kept = qs_restart_name(*done) if done else None
    relaxing = last_relaxing_state(out)
    if relaxing and (done is None or _qs_order(*relaxing[:2]) > _qs_order(*done)):
        return qs_relax_name(*relaxing), {"increment": relaxing[:2], "chunk": relaxing[2],
                                          "kept": kept}
    return kept, {"increment": done}


def fingerprint(deck_text: str, source: Path) -> str:
    """Hash of what a stage's result depends on: its deck and its starting restart."""
    h = hashlib.sha256(deck_text.encode())
    with open(source, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def resume_point(out: Path, stage: str, fp: str,
                 quasistatic: bool = False) -> ResumeFrom | None:
    """The checkpoint to continue from, or None (start fresh). A quasi-static compression
    continues from the states its increment loops kept, never from a periodic checkpoint
    (written at any step of a wall move or a relaxation chunk, where its loops cannot pick
    up)."""
    if stage not in RESUMABLE:
        return None
    try:
        saved = json.loads((out / FINGERPRINT).read_text())["fingerprint"]
        measured = ({} if stage in UNMEASURED else
                    json.loads((out / "protocol.json").read_text()))
    except (OSError, ValueError, KeyError):
        return None
    qs: dict = {}
    soft_done = (out / SOFT_FLOOR_RESTART).exists()
    if quasistatic:
        ckpt, qs = _qs_point(out)
    elif soft_done:
        ckpt = _after_soft_floor(out, [n for n in CHECKPOINTS if (out / n).exists()])
    else:
        ckpt = last_checkpoint(out)
    if saved != fp or ckpt is None or not (out / SERIES).exists():
        return None
    return ResumeFrom(checkpoint=ckpt, measured=measured, soft_floor_done=soft_done, **qs)


def _after_soft_floor(out: Path, names: list[str]) -> str:
    """The newest of `names` written after the soft-floor state, else that state itself."""
    return newest_restart(out, names, newer_than=out / SOFT_FLOOR_RESTART) or SOFT_FLOOR_RESTART


def older_checkpoint(out: Path, tried: str) -> str | None:
    """The other checkpoint, if the newer one cannot be read (killed while writing it); a
    relaxed-increment or soft-floor restart has no other (each is renamed into place only
    once written). Past a soft floor, the other is the soft-floor state if the other
    checkpoint is from before it."""
    if tried not in CHECKPOINTS:
        return None
    other = [n for n in CHECKPOINTS if n != tried and (out / n).exists()]
    if (out / SOFT_FLOOR_RESTART).exists():
        return _after_soft_floor(out, other)
    return other[0] if other else None


def trajectory_parts(out: Path) -> list[Path]:
    """A stage's trajectory: the finished `traj.dcd`, else the parts written so far (the
    first attempt's and a resumed attempt's not yet spliced on), so that a running or killed
    stage can be analysed."""
    whole = out / STAGE_FILES["traj"]
    if whole.exists():
        return [whole]
    return [t for t in (out / PART_TRAJ, out / RESUME_TRAJ) if t.exists() and t.stat().st_size]


def _leftover_restarts(out: Path) -> list[Path]:
    """Restart files of an attempt that are no result: checkpoints, relaxed increments, a
    soft-floor state."""
    return [out / n for n in (*CHECKPOINTS, SOFT_FLOOR_RESTART, SOFT_FLOOR_PARTIAL)] + \
        sorted(out.glob("qs.*.restart"))


def start_fresh(out: Path, fp: str) -> None:
    """Remove a previous attempt's leftovers and record what this attempt will compute."""
    for path in _leftover_restarts(out):
        path.unlink(missing_ok=True)
    for name in (PART_TRAJ, RESUME_TRAJ, SERIES, RESUME_SERIES, "protocol.json"):
        (out / name).unlink(missing_ok=True)
    (out / FINGERPRINT).write_text(json.dumps({"fingerprint": fp}) + "\n")


@dataclass(frozen=True)
class Resumed:
    """Where a resumed run started (its checkpoint's step) and how far the run it continues
    had got (its series' last row, None if it wrote none) when it was interrupted."""

    from_step: int
    interrupted_at: int | None

    @property
    def steps_recomputed(self) -> int:
        """Steps the interruption cost: computed before it, after the checkpoint, and again
        by the resumed run (to within one series interval: rows are written at its end)."""
        return max(0, (self.interrupted_at or 0) - self.from_step)


def last_series_step(out: Path) -> int | None:
    """The step of the last row of a stage's series (None if it has none yet)."""
    try:
        rows = [ln for ln in (out / SERIES).read_text().splitlines()
                if ln.strip() and not ln.startswith("#")]
    except OSError:
        return None
    return int(rows[-1].split()[0]) if rows else None


def spliced_series(out: Path) -> tuple[str, int | None]:
    """The series text a stage has so far with a resumed run's rows spliced on, and the
    resumed run's first row step (None if there is none); reads, writes nothing: for
    looking at a stage that is still running."""
    text = (out / SERIES).read_text()
    resumed = out / RESUME_SERIES
    new = ([ln for ln in resumed.read_text().splitlines() if ln and not ln.startswith("#")]
           if resumed.exists() else [])
    if not new:
        return text, None
    first = int(new[0].split()[0])
    kept = [ln for ln in text.splitlines()
            if not ln or ln.startswith("#") or int(ln.split()[0]) < first]
    return "\n".join(kept + new) + "\n", first


def splice(out: Path) -> int | None:
    """Append the resumed run's series and frames to the first part; return the resume step.

    Rows and frames of the first part at or after the resumed run's first row are dropped
    (they were computed after the checkpoint and are recomputed). Each series row is the mean
    over its output interval, so the resumed run's first row ends the first whole interval
    after the checkpoint: the resume step itself is the first step of the resumed run's
    log (its first thermo line), the first row's step if the log does not say."""
    resumed = out / RESUME_SERIES
    if not resumed.exists():
        return None
    text, first = spliced_series(out)
    if first is None:
        resumed.unlink()
        return None
    (out / SERIES).write_text(text)
    resumed.unlink()
    if (out / RESUME_TRAJ).exists():
        _splice_dcd(out / PART_TRAJ, out / RESUME_TRAJ, first)
        (out / RESUME_TRAJ).unlink()
    start = _first_logged_step(out / STAGE_FILES["lammps_log"])
    return start if start is not None and start <= first else first


def _first_logged_step(log: Path) -> int | None:
    """The step of the first thermo line of a LAMMPS log (the run's first step)."""
    try:
        lines = log.read_text(errors="replace").splitlines()
    except OSError:
        return None
    for ln, nxt in zip(lines, lines[1:], strict=False):
        if ln.split()[:1] == ["Step"] and nxt.split()[:1] and nxt.split()[0].isdigit():
            return int(nxt.split()[0])
    return None


def _frames(path: Path) -> tuple[dict, list[tuple[int, np.ndarray, np.ndarray]]]:
    """Header and complete frames (step, xyz, box) of a DCD; a torn last frame is dropped.
    An empty file (LAMMPS writes the header with the first frame, so a resumed run that ended
    before its first dump step left 0 bytes) has no header and no frames."""
    from MDAnalysis.lib.formats.libdcd import DCDFile  # only when splicing: MDAnalysis is heavy

    if path.stat().st_size == 0:
        return {}, []
    frames = []
    with DCDFile(str(path)) as f:
        header = dict(f.header)
        for k in range(f.n_frames):
            try:
                frame = f.read()
            except OSError:
                break
            frames.append((header["istart"] + k * header["nsavc"], frame.xyz.copy(),
                           np.array(frame.unitcell, dtype=float)))
    return header, frames


def _splice_dcd(part: Path, resumed: Path, first_step: int) -> None:
    header, old = _frames(part) if part.exists() else ({}, [])
    rheader, new = _frames(resumed)
    header = header or rheader
    frames = [f for f in old if f[0] < first_step] + [f for f in new if f[0] >= first_step]
    if not frames:  # neither run reached a dump step: no trajectory, as in a straight run
        part.unlink(missing_ok=True)
        return
    from MDAnalysis.lib.formats.libdcd import DCDFile

    tmp = part.with_suffix(".tmp")
    with DCDFile(str(tmp), "w") as f:
        f.write_header(remarks="pamflow: spliced after a resume",
                       natoms=frames[0][1].shape[0], istart=frames[0][0],
                       nsavc=header["nsavc"], delta=header["delta"],
                       is_periodic=bool(header.get("is_periodic", True)))
        for _, xyz, box in frames:
            f.write(xyz=xyz, box=box)
    shutil.move(tmp, part)


def finish(out: Path) -> None:
    """A completed stage: the trajectory takes its final name, the checkpoints go."""
    if (out / PART_TRAJ).exists():
        shutil.move(out / PART_TRAJ, out / STAGE_FILES["traj"])
    for path in _leftover_restarts(out):
        path.unlink(missing_ok=True)
    (out / FINGERPRINT).unlink(missing_ok=True)
