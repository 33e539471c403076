"""Progress of a running stage, with an ETA, read from what LAMMPS already writes.

While LAMMPS runs, a watcher (run in a thread by `pamflow.lammps.run.run_deck`) reads the tail
of the stage's series file (`fix ave/time ... file`, flushed every row) every
`report_every()` seconds of wall time and logs one line to the logger "pamflow.progress"
(the rule log and the terminal under Snakemake; stderr when nothing set up logging):

- a loading stage (compression, shear): step, simulated time, strain and leg, and the
  fraction of the cycle's steps (2 x steps per leg, from protocol.json) with an ETA; a shear
  to failure probe (one leg, where it stops is not known) and a quasi-static compression
  (relaxation loops of unknown length) use the strain along the legs instead, the latter
  with its KE per ring against the increment's relax threshold and, while KE falls steadily,
  an estimate of the time until the increment is relaxed. A shear to
  failure is two runs, the probe's one leg, then the cycle's two legs at the amplitude the
  probe found: each reports its own fraction and ETA;
- an actuation: simulated time against the duration, ETA from the step rate;
- a settle (equilibrate, charge): KE per ring against its threshold, steps against
  max_steps and the wall time per step. A settle has no reliable ETA: it ends when KE stays
  below the threshold, so the line gives an *estimate* from the recent log-rate of KE
  decrease or, when KE is not falling steadily, only the bound: the time to max_steps.

ETAs count the steps left at the wall time per step of the last `RATE_WINDOW` seconds, not
of the whole run: on a shared machine the step rate of one run changed tenfold within an hour
(a paper settle, 19 Dec), and a whole-run mean then keeps the slow part in every later ETA.

Nothing here touches the deck or the dynamics. `progress_line` is the pure part.
"""

from __future__ import annotations

import json
import logging
import math
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from pamflow.scene import Scene

log = logging.getLogger("pamflow.progress")

EVERY_ENV = "PAMFLOW_PROGRESS_EVERY"  # seconds between reports; 0 turns them off
DEFAULT_EVERY = 30.0
TAIL_BYTES = 1 << 16  # what the watcher reads of the series file: its recent rows
RATE_WINDOW = 600.0  # wall seconds over which the step rate of an ETA is measured


def report_every() -> float:
    """Seconds of wall time between progress reports ($PAMFLOW_PROGRESS_EVERY, default 30)."""
    try:
        return max(0.0, float(os.environ.get(EVERY_ENV, DEFAULT_EVERY)))
    except ValueError:
        return DEFAULT_EVERY


@dataclass(frozen=True)
class Target:
    """Where a stage's run ends, as far as it is known before it ends."""

    kind: str  # "protocol" (loading legs), "duration" (actuation) or "settle"
    total_steps: int | None = None  # protocol and actuation: the run's last step, if known
    strain: float | None = None  # protocol: strain amplitude
    legs: int = 2  # protocol: loading + unloading (1: a shear to failure probe)
    duration: float | None = None  # actuation: simulated seconds
    ke_threshold: float | None = None  # settle: J per ring
    max_steps: int | None = None  # settle: fails past this step
    min_steps: int = 0  # settle: runs at least this many steps
    calm_steps: int = 0  # settle: steps of calm checks after KE is below the threshold
    relax_ke: float | None = None  # quasi-static protocol: an increment's KE-per-ring threshold


@dataclass(frozen=True)
class Sample:
    """The last row of the series: step, simulated time and the quantities of the target."""

    step: int
    time_s: float | None = None
    strain: float | None = None
    leg: float | None = None
    ke: float | None = None


def duration_text(seconds: float) -> str:
    """A wall time a person reads at a glance: 45 s, 12.5 min, 3.2 h."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"


def fraction_done(sample: Sample, target: Target) -> float | None:
    """Fraction of the target reached (0..1), or None where it cannot be said (a settle)."""
    if target.kind == "settle":
        return None
    if target.total_steps:
        return min(1.0, max(0.0, sample.step / target.total_steps))
    if target.kind == "duration" and target.duration and sample.time_s is not None:
        return min(1.0, max(0.0, sample.time_s / target.duration))
    if target.kind == "protocol" and target.strain and sample.strain is not None:
        s = min(1.0, max(0.0, sample.strain / target.strain))
        if target.legs == 1:
            return s
        unloading = sample.leg is not None and sample.leg < 0
        return (2.0 - s) / 2.0 if unloading else s / 2.0
    return None


def settle_estimate(history: Sequence[tuple[int, float]], threshold: float) -> float | None:
    """Steps until the KE per ring reaches `threshold`, extrapolated from the log-rate of
    KE decrease over `history` (step, KE) rows; None if KE is not decreasing."""
    pts = [(s, math.log(k)) for s, k in history if k > 0 and math.isfinite(k)]
    if len(pts) < 3:
        return None
    n = len(pts)
    ms = sum(s for s, _ in pts) / n
    ml = sum(v for _, v in pts) / n
    var = sum((s - ms) ** 2 for s, _ in pts)
    if var <= 0:
        return None
    slope = sum((s - ms) * (v - ml) for s, v in pts) / var  # d ln KE / d step
    if slope >= 0:
        return None
    last = pts[-1][1]
    return max(0.0, (math.log(threshold) - last) / slope)


def steps_below(history: Sequence[tuple[int, float]], threshold: float, step: int) -> int:
    """Steps since the KE last rose above `threshold` (the calm checks already behind),
    counted from the oldest row of `history` if it never did there."""
    since = step
    for s, ke in reversed(history):
        if not ke < threshold:
            break
        since = s
    return step - since


def progress_line(label: str, sample: Sample | None, target: Target, elapsed: float,
                  start_step: int = 0,
                  history: Sequence[tuple[int, float]] = (),
                  recent: tuple[float, int] | None = None,
                  gained: tuple[float, float] | None = None) -> str:
    """One progress report: `label` (scene and stage), the last series row `sample`, the
    `target`, the wall seconds `elapsed` since LAMMPS started at step `start_step`, for a
    settle the recent (step, KE per ring) rows `history` for the estimate, and `recent`
    (wall seconds, steps) of the last reports: the step rate of the ETAs, if it has steps.
    Where the step count is not known (strain along the legs), `gained` (wall seconds,
    fraction gained) since this run's first report gives the rate: a resumed run starts at
    its checkpoint's strain, not at 0, and a quasi-static cycle alternates ramps with holds
    of unknown length, so only its mean over the run says anything."""
    head = f"{label}: {duration_text(elapsed)} wall"
    if sample is None:
        return head + ", LAMMPS starting (no output yet)"
    parts = [f"step {sample.step}"]
    if sample.time_s is not None:
        parts.append(f"t = {sample.time_s:.4g} s")
    done = sample.step - start_step
    per_step = elapsed / done if done > 0 else None  # wall seconds per step of this run
    if recent is not None and recent[1] > 0 and recent[0] > 0:
        per_step = recent[0] / recent[1]  # of the last reports: follows a change of load
    if target.kind == "settle":
        thr = target.ke_threshold or 0.0
        if sample.ke is not None and thr > 0:
            parts.append(f"KE/ring {sample.ke:.3g} J = {sample.ke / thr:.3g} x threshold")
        if target.max_steps:
            parts.append(f"{sample.step / target.max_steps:.1%} of max_steps "
                         f"{target.max_steps}")
        left = None
        calm_left = target.calm_steps
        basis = "estimate from the KE decrease rate"
        if sample.ke is not None and thr > 0:
            if sample.ke < thr:
                left = 0.0
                calm_left = max(0, target.calm_steps - steps_below(history, thr, sample.step))
                basis = "KE below the threshold: the calm checks and minimum steps left"
            else:
                left = settle_estimate(history, thr)
        if per_step is not None:
            parts.append(f"{per_step * 1e3:.3g} ms/step")
        if left is None or per_step is None:
            parts.append("no ETA (KE not decreasing steadily)")
            if per_step is not None and target.max_steps and sample.step < target.max_steps:
                # what a user can plan with: the longest it may take before it stops
                parts.append(f"at most {duration_text((target.max_steps - sample.step) * per_step)}"
                             " to max_steps")
        else:
            left = max(left + calm_left, target.min_steps - sample.step)
            if target.max_steps:
                left = min(left, max(0.0, target.max_steps - sample.step))
            parts.append(f"ETA ~{duration_text(left * per_step)} ({basis})")
        return head + ", " + ", ".join(parts)
    if target.kind == "protocol" and sample.strain is not None:
        leg = ("" if sample.leg is None else
               " loading" if sample.leg > 0 else " unloading" if sample.leg < 0 else "")
        parts.append(f"strain {sample.strain:.4g}{leg}"
                     + (f" (amplitude {target.strain:g})" if target.strain else ""))
    if target.kind == "duration" and target.duration and sample.time_s is not None:
        parts.append(f"of {target.duration:.4g} s")
    if target.relax_ke and sample.ke is not None:
        parts.append(_relax_text(sample.ke, target.relax_ke, history, per_step))
    f = fraction_done(sample, target)
    if f is None:
        return head + ", " + ", ".join(parts) + ", no ETA"
    parts.append(f"{f:.1%} done")
    if target.total_steps:  # a resumed run counts from its checkpoint's step
        f0 = min(1.0, start_step / target.total_steps)
        rate = (f - f0) / elapsed if elapsed > 0 else 0.0
    else:  # the fraction at this run's start is not known from its steps
        rate = gained[1] / gained[0] if gained is not None and gained[0] > 0 else 0.0
    if f >= 1.0:
        parts.append("ETA 0 s")
    elif target.total_steps and per_step is not None:
        parts.append(f"ETA {duration_text((target.total_steps - sample.step) * per_step)}")
    elif rate > 0:
        parts.append(f"ETA {duration_text((1.0 - f) / rate)}")
    else:
        parts.append("no ETA yet")
    return head + ", " + ", ".join(parts)


def _relax_text(ke: float, threshold: float, history: Sequence[tuple[int, float]],
                per_step: float | None) -> str:
    """A quasi-static increment's relaxation: KE per ring against its threshold and, while it
    falls steadily, an estimate of the wall time until it is below."""
    text = f"KE/ring {ke:.3g} J = {ke / threshold:.3g} x the relax threshold"
    if ke < threshold:
        return text
    left = settle_estimate(history, threshold)
    if left is None or per_step is None:
        return text
    return text + f" (below it in ~{duration_text(left * per_step)}, from the KE decrease rate)"


def _columns(series: Path) -> list[str] | None:
    with open(series, errors="replace") as f:
        for _ in range(5):
            line = f.readline()
            if line.startswith("# TimeStep"):
                return line[2:].split()
    return None


def read_tail(series: Path, nbytes: int = TAIL_BYTES) -> tuple[list[str], list[list[float]]]:
    """Column names and the complete rows in the last `nbytes` of a series file."""
    names = _columns(series)
    if names is None:
        return [], []
    with open(series, "rb") as f:
        f.seek(0, os.SEEK_END)
        size = f.tell()
        f.seek(max(0, size - nbytes))
        data = f.read()
    return names, tail_rows(names, data, cut=size > nbytes)


def tail_rows(names: list[str], data: bytes, cut: bool) -> list[list[float]]:
    """The complete rows of `names` in `data`, the end of a series file; `cut`: `data` starts
    inside the file, so its first line may be a fragment."""
    lines = data.decode(errors="replace").split("\n")
    if cut:
        lines = lines[1:]
    lines = lines[:-1]  # the last may be unfinished (no newline yet)
    rows = []
    for ln in lines:
        parts = ln.split()
        if len(parts) != len(names) or ln.startswith("#"):
            continue
        try:
            rows.append([float(p) for p in parts])
        except ValueError:
            continue
    return rows


def settle_history(names: list[str], rows: Sequence[Sequence[float]]) -> list[tuple[int, float]]:
    """The (step, KE per ring) rows a settle's estimate fits: the second half of the tail
    `rows`, the recent decay rather than the transient of the tail's start."""
    if "v_ke_ring" not in names:
        return []
    k = names.index("v_ke_ring")
    history = [(int(r[0]), r[k]) for r in rows]
    return history[len(history) // 2:]


def _sample(names: list[str], row: list[float]) -> Sample:
    col = dict(zip(names, row, strict=True))
    return Sample(step=int(col["TimeStep"]), time_s=col.get("v_t"), strain=col.get("v_strain"),
                  leg=col.get("v_leg"), ke=col.get("v_ke_ring"))


class Watcher:
    """Called by run_deck every report_every() s with the wall seconds since LAMMPS started:
    reads the series file `series` in `out` and logs a progress line."""

    def __init__(self, label: str, out: Path, series: str, target: Target,
                 every: float | None = None) -> None:
        self.label = label
        self.out = out
        self.series = series
        self.target = target
        self.every = report_every() if every is None else every
        self.lines: list[str] = []
        self.marks: list[tuple[float, int]] = []  # (elapsed, step) of the reports
        self.first: tuple[float, float] | None = None  # (elapsed, fraction) of the first

    def _target(self) -> Target:
        t = self.target
        if t.kind != "protocol" or t.total_steps or t.legs != 2:
            return t
        try:  # a continuous cycle's length, measured by the deck at its start
            nleg = json.loads((self.out / "protocol.json").read_text())["steps_per_leg"]
        except (OSError, ValueError, KeyError, TypeError):
            return t
        return Target(**{**t.__dict__, "total_steps": 2 * int(nleg)})

    def line(self, elapsed: float) -> str:
        try:
            names, rows = read_tail(self.out / self.series)
        except OSError:
            names, rows = [], []
        sample = _sample(names, rows[-1]) if rows else None
        start = 0
        if len(rows) >= 2:  # the run's first step: one interval before its first row
            first = self._first_rows()
            if first is not None:
                start = max(0, 2 * first[0] - first[1])
        target = self._target()
        gained = None
        if sample is not None:
            f = fraction_done(sample, target)
            if f is not None:
                if self.first is None:
                    self.first = (elapsed, f)
                gained = (elapsed - self.first[0], f - self.first[1])
        return progress_line(self.label, sample, target, elapsed, start,
                             settle_history(names, rows), self._recent(elapsed, sample),
                             gained)

    def _recent(self, elapsed: float, sample: Sample | None) -> tuple[float, int] | None:
        """(wall seconds, steps) since the newest report at least RATE_WINDOW old (or the
        first report, in the run's first RATE_WINDOW); None if no step was made since."""
        if sample is None:
            return None
        self.marks.append((elapsed, sample.step))
        while len(self.marks) > 2 and elapsed - self.marks[1][0] >= RATE_WINDOW:
            self.marks.pop(0)
        t0, s0 = self.marks[0]
        return (elapsed - t0, sample.step - s0) if sample.step > s0 else None

    def _first_rows(self) -> tuple[int, int] | None:
        steps = []
        with open(self.out / self.series, errors="replace") as f:
            for ln in f:
                if ln.strip() and not ln.startswith("#"):
                    steps.append(int(ln.split()[0]))
                    if len(steps) == 2:
                        return steps[0], steps[1]
        return None

    def __call__(self, elapsed: float) -> None:
        text = self.line(elapsed)
        self.lines.append(text)
        if log.hasHandlers() and log.isEnabledFor(logging.INFO):
            log.info("%s", text)
        else:  # nothing set up logging (a script, the REPL): the terminal still hears
            print(text, file=sys.stderr, flush=True)


def target_for(scene: Scene, stage: str, probe: bool = False) -> Target:
    """The target of a stage's run (`probe`: the loading-only shear to failure probe)."""
    from pamflow.stages.decks import actuation_steps  # decks import resume, not this

    if stage in ("equilibrate", "charge"):
        s = scene.settle
        lo, hi = ((s.min_steps, s.max_steps) if stage == "equilibrate" else
                  (scene.charging.steps, scene.charging.max_steps))
        return Target("settle", ke_threshold=scene.rest_threshold(stage)[1], max_steps=hi,
                      min_steps=lo,
                      calm_steps=s.calm_checks * scene.check_every(stage))
    if stage == "actuation":
        steps = actuation_steps(scene)
        return Target("duration", total_steps=steps,
                      duration=steps * scene.timestep("actuation"))
    spec = scene.protocols[stage]
    qs = getattr(spec, "quasistatic", None)
    # a continuous cycle's total_steps come from protocol.json once the deck wrote it
    return Target("protocol", strain=getattr(spec, "strain", None), legs=1 if probe else 2,
                  relax_ke=qs.ke_per_ring if qs is not None else None)
