"""Run a deck with the PyPI LAMMPS (`lmp` launcher) and judge the outcome.

A stage succeeds only if LAMMPS exits 0, printed PAMFLOW_DONE, and its series holds no NaN
or inf. Anything else (ERROR lines, lost atoms, a failed settle, NaN) becomes a StageError
that names the scene, the stage and the cause; nothing is reported as a result.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from pamflow.errors import FailureKind, StageError

log = logging.getLogger(__name__)

FAIL_MARK = "PAMFLOW_FAIL"
DONE_MARK = "PAMFLOW_DONE"
SCREEN_FILE = "lammps.out"  # LAMMPS' screen output of a run, captured in its folder
# The halt monitors of `pamflow.lammps.effects.health_block`, by fix ID, and how LAMMPS
# reports that one stopped the run
_HALT = re.compile(r"fix-id (\S+) met on step (\d+) with value (\S+)", re.IGNORECASE)
MONITORS = {
    "health_distance": ("min_distance", "closest points of two distinct rings came closer "
                        "than health.min_distance x sigma: the contact was overrun and rings "
                        "may pass through each other"),
    "health_speed": ("max_speed", "a point moved faster than health.max_step x sigma per "
                     "timestep: the timestep is past the stability limit or the sample "
                     "exploded"),
}


def tripped(text: str) -> dict | None:
    """Which halt monitor stopped the run (from the LAMMPS log), or None."""
    m = _HALT.search(text)
    if m is None:
        return None
    fix_id, step, value = m.group(1), int(m.group(2)), float(m.group(3))
    monitor, why = MONITORS.get(fix_id, (fix_id, "health check tripped"))
    return {"monitor": monitor, "step": step, "value": value, "reason": why}


def _beside_or_on_path(name: str, beside: Path, what: str) -> str:
    local = beside.with_name(name)
    if local.exists():
        return str(local)
    found = shutil.which(name)
    if found is None:
        raise FileNotFoundError(f"{what} '{name}' not found: pip install 'lammps[mpi]'")
    return found


def lmp_executable() -> str:
    """The `lmp` launcher of the environment running pamflow (it sets the MPICH loader path)."""
    return _beside_or_on_path("lmp", Path(sys.executable), "LAMMPS")


def mpirun_executable() -> str:
    """The MPICH `mpirun` that came with the `lammps[mpi]` wheel (beside `lmp`)."""
    return _beside_or_on_path("mpirun", Path(lmp_executable()), "MPICH")


def lammps_command(deck: str, threads: int = 1, ranks: int = 1) -> list[str]:
    """The command line of one LAMMPS run: `ranks` MPI ranks (the wheel's MPICH, processes
    forked on this node: a SLURM job step keeps them inside its allocation) each with
    `threads` OpenMP threads (the OPENMP styles via `-sf omp` when threads > 1)."""
    if threads < 1 or ranks < 1:
        raise ValueError(f"threads and ranks must be >= 1 (got {threads}, {ranks})")
    cmd = [lmp_executable(), "-in", deck, "-log", "log.lammps", "-nocite"]
    if threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
    if ranks > 1:
        cmd = [mpirun_executable(), "-launcher", "fork", "-np", str(ranks)] + cmd
    return cmd


def lammps_version() -> str:
    out = subprocess.run([lmp_executable(), "-h"], capture_output=True, text=True, timeout=60)
    m = re.search(r"Simulator - (.+?)\n", out.stdout)
    return m.group(1).strip() if m else "unknown"


@dataclass
class RunResult:
    returncode: int
    wall_time: float
    log: str


def run_deck(
    workdir: Path,
    deck: str = "deck.lmp",
    threads: int = 1,
    ranks: int = 1,
    scene: str = "?",
    stage: str = "?",
    timeout: float | None = None,
    watch: Callable[[float], None] | None = None,
    watch_every: float = 30.0,
) -> RunResult:
    """Run `lmp -in deck` inside `workdir` (on `ranks` MPI ranks x `threads` OpenMP threads);
    raise StageError with the cause on any failure. While it runs, `watch` (if given) is
    called every `watch_every` s of wall time with the seconds since the start (progress
    reports: pamflow.stages.progress.Watcher)."""
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(threads)
    cmd = lammps_command(deck, threads, ranks)
    start = time.perf_counter()
    with open(workdir / SCREEN_FILE, "w") as out, _watching(watch, watch_every, start):
        try:
            proc = subprocess.run(
                cmd, cwd=workdir, stdout=out, stderr=subprocess.STDOUT, env=env, timeout=timeout
            )
        except subprocess.TimeoutExpired:
            raise StageError(
                scene, stage, f"LAMMPS exceeded the time limit of {timeout} s",
                FailureKind.WALL_TIME,
            ) from None
    wall = time.perf_counter() - start
    log_path = workdir / "log.lammps"
    log = log_path.read_text(errors="replace") if log_path.exists() else ""
    screen = (workdir / SCREEN_FILE).read_text(errors="replace")
    failed = failure(proc.returncode, log + "\n" + screen)
    if failed:
        kind, cause = failed
        raise StageError(scene, stage, f"{cause} (see {workdir / 'log.lammps'})", kind)
    return RunResult(proc.returncode, wall, log)


@contextlib.contextmanager
def _watching(watch: Callable[[float], None] | None, every: float,
              start: float) -> Iterator[None]:
    """Call `watch(seconds since start)` every `every` s in a thread while the body runs.
    A watcher that fails is logged and dropped: progress never fails a stage."""
    if watch is None or every <= 0:
        yield
        return
    stop = threading.Event()

    def loop() -> None:
        while not stop.wait(every):
            try:
                watch(time.perf_counter() - start)
            except Exception as exc:  # noqa: BLE001  (a report, never a failure)
                log.warning("progress report failed (%s); no more reports for this run", exc)
                return

    thread = threading.Thread(target=loop, name="pamflow-progress", daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join(timeout=5)


def failure(returncode: int, text: str) -> tuple[FailureKind, str] | None:
    """The kind and the words of the first reason a LAMMPS run must not count, or None if
    it completed cleanly. The kind is read here, from LAMMPS' own output, once; callers
    branch on it, not on the words."""
    for line in text.splitlines():
        if line.startswith(FAIL_MARK):
            return FailureKind.NOT_SETTLED, line[len(FAIL_MARK) :].strip()
    for line in text.splitlines():
        if line.startswith("ERROR") and "halt condition" in line:
            what = tripped(line)
            reason = what["reason"] if what else "a health check tripped"
            return (FailureKind.HEALTH_TRIP,
                    f"health check tripped: {reason} — LAMMPS: {line.strip()}")
        if line.startswith("ERROR") and "fix_wall" in line:
            return (FailureKind.WALL_REACHED,
                    "a point reached a wall (the wall contact was overrun: timestep past the "
                    "stability limit, or loading too fast for the wall stiffness) — LAMMPS: "
                    + line.strip())
        if line.startswith("ERROR") and "Rigid body atoms" in line and "missing" in line:
            return (FailureKind.LEFT_BOX,
                    "a ring left the simulation box, which leaves one sample size of room on "
                    "each side: the sample exploded or was launched off the floor — LAMMPS: "
                    + line.strip())
        if line.startswith("ERROR"):
            return _error_kind(line), "LAMMPS " + line.strip()
    if re.search(r"Lost atoms", text):
        return (FailureKind.LOST_ATOMS,
                "LAMMPS lost atoms: a ring left the simulation box (one sample size of room "
                "on each side): the sample exploded or was launched off the floor")
    if returncode != 0:
        return FailureKind.EXIT_CODE, f"LAMMPS exited with code {returncode}"
    if DONE_MARK not in text:
        return FailureKind.INCOMPLETE, "LAMMPS stopped before the end of the deck"
    if re.search(r"(?<![A-Za-z])(nan|-?inf)(?![A-Za-z])", _thermo_lines(text), re.IGNORECASE):
        return FailureKind.NON_FINITE, "NaN or inf in the thermo output (the run blew up)"
    return None


def _error_kind(line: str) -> FailureKind:
    """The kind of any other LAMMPS ERROR line: a restart it could not read (its read_restart
    source file, or its words), lost atoms, or a plain LAMMPS error."""
    low = line.lower()
    if "restart" in low and "read" in low:
        return FailureKind.TORN_CHECKPOINT
    if "lost atoms" in low:
        return FailureKind.LOST_ATOMS
    return FailureKind.LAMMPS_ERROR


def _thermo_lines(text: str) -> str:
    """Numeric thermo rows of a log (lines made only of numbers, nan or inf)."""
    keep = []
    for line in text.splitlines():
        parts = line.split()
        if (
            parts
            and parts[0].isdigit()
            and all(re.fullmatch(r"[-+0-9.eE]+|[-+]?(nan|inf)", p, re.IGNORECASE) for p in parts)
        ):
            keep.append(line)
    return "\n".join(keep)


def loop_times(log: str) -> list[tuple[float, int]]:
    """(seconds, steps) of every `run` in a LAMMPS log, from its "Loop time of ..." lines:
    the time LAMMPS spent integrating, without start-up, file output after the run or
    pamflow's checks."""
    found = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log)
    return [(float(t), int(n)) for t, n in found]
