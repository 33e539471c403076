"""`pamflow status`: which scene's stages are done, running, failed, out of date or not started.

Whether a stage would rerun is Snakemake's decision, not re-derived here: `snakemake --summary`
(run on the same Snakefile, config and working directory, with --nolock so that it can look at
a folder a run is working in) lists every output file of the workflow's default target with
Snakemake's own status (ok, missing, params changed, rule implementation changed, set of input
files changed, updated input files) and plan (update pending / no update). --summary was
chosen over --list-changes because one call answers every trigger (params, code, inputs,
mtime) and also says which files are missing; over the Python API because the API's DAG
summary goes to its logger, and a subprocess sees exactly what a `snakemake` run would.

What Snakemake does not know, the stage folders and rule logs say: a stage whose run.json is
missing is running (its rule log or stage files written within `stale_after` seconds, with the
last progress line and its ETA, pamflow.stages.progress), failed (an ERROR in the rule log,
the cause from health.json where the runner wrote one; or stopped without a word, e.g. killed)
or not started (no rule log, no folder).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from pamflow.errors import PamflowError
from pamflow.layout import LATTICE_FILES, STAGE_FILES, rule_log, stage_dir, stage_file
from pamflow.scene import Scene, shared_stages, stage_runs
from pamflow.stages.progress import duration_text, report_every

WORKFLOW = Path(__file__).resolve().parent.parent / "workflow" / "Snakefile"
STATES = ("done", "running", "failed", "out of date", "not started")
# Snakemake --summary status of an existing output -> why it is out of date
CHANGES = {
    "params changed": "params changed",
    "rule implementation changed": "code changed",
    "set of input files changed": "inputs changed",
    "updated input files": "inputs newer than outputs",
}
LOG_TIME = re.compile(r"^(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d),(\d{3}) ")


@dataclass(frozen=True)
class Summary:
    """Snakemake's view of one output file: its status and whether it would be rebuilt."""

    status: str
    pending: bool


@dataclass(frozen=True)
class StageStatus:
    """One row of the table: a scene's stage, its state, wall seconds and detail; `donor` the
    scene whose run of the stage this scene uses (a shared stage: its state is the donor's)."""

    scene: str
    stage: str
    state: str
    wall_s: float | None = None
    detail: str = ""
    donor: str | None = None


# The sweep targets whose runs are not config scenes: target -> (config section, planned).
SWEEP_TARGETS = {"convergence": ("convergence", False),
                 "convergence_planned": ("convergence", True),
                 "charge_map": ("charge_map", False),
                 "charge_map_planned": ("charge_map", True)}


def target_scenes(config: Mapping[str, Any], target: str | None = None) -> dict[str, Scene]:
    """The runs a target makes: the config's scenes (default target), or a sweep's runs."""
    from pamflow.charge_map import charge_map_scenes
    from pamflow.config import load_scenes
    from pamflow.convergence import convergence_scenes

    if target is None:
        return load_scenes(config)
    if target not in SWEEP_TARGETS:
        raise PamflowError(f"status knows the default target and {sorted(SWEEP_TARGETS)}, "
                           f"not '{target}'")
    section, planned = SWEEP_TARGETS[target]
    runs = (convergence_scenes if section == "convergence" else charge_map_scenes)(config,
                                                                                   planned)
    if not runs:
        raise PamflowError(f"target {target}: the config has no '{section}' section")
    return runs


def snakemake_summary(directory: Path, configfiles: Sequence[Path] | None,
                      snakefile: Path = WORKFLOW, target: str | None = None
                      ) -> dict[str, Summary]:
    """`snakemake --summary` of `target` (default: the default target) with the config
    files in order (none: the workflow's default): output path -> Snakemake's status."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(snakefile), "--directory",
           str(directory), "--summary", "--nolock", "--cores", "1", *([target] if target else [])]
    if configfiles:
        cmd += ["--configfile", *map(str, configfiles)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise PamflowError("snakemake --summary failed (nothing is known about the run):\n"
                           + (proc.stderr.strip()[-2000:] or proc.stdout.strip()[-2000:]))
    rows: dict[str, Summary] = {}
    for line in proc.stdout.splitlines():
        parts = line.split("\t")
        if len(parts) != 6 or parts[0] == "output_file":
            continue
        rows[parts[0]] = Summary(status=parts[4], pending=parts[5] == "update pending")
    return rows


def _log_lines(path: Path) -> list[str]:
    try:
        return path.read_text(errors="replace").splitlines()
    except OSError:
        return []


def _stamp(line: str) -> float | None:
    """The epoch seconds of a rule log line (its `2026-12-16 07:00:02,881` prefix)."""
    m = LOG_TIME.match(line)
    if not m:
        return None
    return datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S").timestamp() + int(m.group(2)) / 1e3


def _log_span(lines: list[str]) -> float | None:
    """Wall seconds from the first to the last time-stamped line of a rule log."""
    stamps = [t for t in map(_stamp, lines) if t is not None]
    return stamps[-1] - stamps[0] if len(stamps) >= 2 else None


def last_progress(lines: list[str], stage: str) -> str | None:
    """The last progress report of `stage` in its rule log (after 'stage <stage>: '), with
    its step, fraction and ETA where the stage has them."""
    mark = f"stage {stage}: "
    for line in reversed(lines):
        if mark in line and " wall, " in line:
            return line.split(mark, 1)[1]
    return None


def failure_cause(lines: list[str], folder: Path) -> str | None:
    """Why the last run of a stage failed: health.json's cause where the runner wrote one for
    this run, else the rule log's last ERROR line; None if the log names no failure."""
    errors = [ln for ln in lines if " ERROR " in ln or ln.startswith(("Traceback", "Error"))]
    if not errors:
        return None
    try:
        health = json.loads((folder / "health.json").read_text())
    except (OSError, ValueError):
        health = {}
    if health.get("status") == "failed" and health.get("cause"):
        return f"{health['cause']} [{health.get('kind', '?')}]"
    text = errors[-1]
    return text.split(" ERROR ", 1)[1] if " ERROR " in text else text


def _newest_write(paths: list[Path]) -> float | None:
    """The newest modification time of the paths, and of the files in those that are
    folders (a folder's own time counts: a stage that has just made its folder is running)."""
    times = []
    for p in paths:
        try:
            if p.is_dir():
                times += [p.stat().st_mtime, *(c.stat().st_mtime for c in p.iterdir()
                                              if c.is_file())]
            elif p.exists():
                times.append(p.stat().st_mtime)
        except OSError:
            continue
    return max(times) if times else None


def _wall_of_run(folder: Path) -> float | None:
    try:
        return float(json.loads((folder / STAGE_FILES["run"]).read_text())["wall_time_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def stage_status(scene: str, stage: str, results: str, workdir: Path,
                 summary: Mapping[str, Summary], upstream_state: str | None,
                 stale_after: float, now: float) -> StageStatus:
    """The state of one stage from Snakemake's summary of its marker output (run.json, or the
    lattice data) and, where that is missing, from its folder and rule log."""
    marker = stage_file(results, scene, stage,
                        LATTICE_FILES["data"] if stage == "lattice" else STAGE_FILES["run"])
    folder = workdir / stage_dir(results, scene, stage)
    log_path = workdir / rule_log(scene, stage)
    lines = _log_lines(log_path)
    info = summary.get(marker)
    if info is None:
        return StageStatus(scene, stage, "not started",
                           detail="not in the target's plan")
    if info.status != "missing":
        wall = _wall_of_run(folder) if stage != "lattice" else _log_span(lines)
        if not info.pending:
            return StageStatus(scene, stage, "done", wall)
        if info.status in CHANGES:
            why = CHANGES[info.status]
        elif upstream_state not in (None, "done"):
            why = "an earlier stage reruns"
        else:
            why = "Snakemake plans a rerun (e.g. the last run did not finish)"
        return StageStatus(scene, stage, "out of date", wall, why)
    cause = failure_cause(lines, folder)
    if cause is not None:
        return StageStatus(scene, stage, "failed", _log_span(lines), cause)
    if not lines and not folder.exists():
        detail = "" if upstream_state in (None, "done") else "waits for an earlier stage"
        return StageStatus(scene, stage, "not started", detail=detail)
    stamps = [t for t in map(_stamp, lines) if t is not None]
    started = stamps[0] if stamps else None
    progress = last_progress(lines, stage)
    last_write = _newest_write([log_path, folder])
    if last_write is not None and now - last_write <= stale_after:
        wall = now - started if started is not None else None
        return StageStatus(scene, stage, "running", wall,
                           progress or "started (no progress report yet)")
    quiet = duration_text(now - last_write) if last_write is not None else "long"
    last = f"; last report: {progress}" if progress else ""
    return StageStatus(scene, stage, "failed", _log_span(lines),
                       f"stopped without finishing or an error (killed?), nothing written "
                       f"for {quiet}{last}")


def run_status(scenes: Mapping[str, Scene], workdir: Path, results: str,
               summary: Mapping[str, Summary], stale_after: float | None = None,
               now: float | None = None) -> list[StageStatus]:
    """Every (scene, stage) row: the lattice and each stage of each scene; a settle shared
    with another scene (pamflow.scene.shared_stages) shows that scene's state."""
    stale = stale_after if stale_after is not None else max(120.0, 4 * report_every())
    now = time.time() if now is None else now
    own = stage_runs(dict(scenes))
    donors = shared_stages(dict(scenes))
    rows: list[StageStatus] = []
    for name, scene in scenes.items():
        previous: str | None = None
        for stage in ["lattice", *scene.stages]:
            if stage == "lattice" or stage in own[name]:
                row = stage_status(name, stage, results, workdir, summary, previous, stale, now)
            else:  # a stage another scene runs (config order: the donor's row came first)
                donor = next(r for r in rows
                             if (r.scene, r.stage) == (donors[name][stage], stage))
                what = "settle" if stage == "equilibrate" else f"{stage} stage"
                row = StageStatus(name, stage, donor.state, donor.wall_s,
                                  f"shared: the {what} of {donor.scene}", donor.scene)
            rows.append(row)
            previous = row.state if previous in (None, "done") else previous
    return rows


def format_table(rows: list[StageStatus]) -> str:
    """A plain-text table, one line per scene and stage, and a count per state of the stage
    runs (a shared stage is counted once, in its donor's row)."""
    head = ("scene", "stage", "state", "wall", "detail")
    body = [(r.scene, r.stage, r.state,
             duration_text(r.wall_s) if r.wall_s is not None else "-", r.detail) for r in rows]
    widths = [max(len(str(x[i])) for x in [head, *body]) for i in range(4)]
    out = []
    for row in [head, *body]:
        out.append("  ".join(str(v).ljust(w) for v, w in zip(row[:4], widths, strict=True))
                   + "  " + row[4])
    counts = {s: sum(r.state == s and r.donor is None for r in rows) for s in STATES}
    shared = sum(r.donor is not None for r in rows)
    out.append(", ".join(f"{n} {s}" for s, n in counts.items() if n)
               + (f"; {shared} more {'row is a stage' if shared == 1 else 'rows are stages'}"
                  " shared with another scene" if shared else ""))
    return "\n".join(line.rstrip() for line in out)


def status(directory: Path, configfile: Path | Sequence[Path] | None = None,
           snakefile: Path = WORKFLOW, stale_after: float | None = None,
           target: str | None = None) -> list[StageStatus]:
    """The status rows of the run in `directory` with `configfile` (one file or several,
    merged in order as `snakemake --configfile a b` merges them; default: the workflow's own
    default, config/config.yaml in `directory`), for the default target or a sweep's."""
    from pamflow.config import load_config_files

    directory = Path(directory).resolve()
    given = [configfile] if isinstance(configfile, (str, Path)) else list(configfile or [])
    paths = [Path(p) if Path(p).is_absolute() else Path.cwd() / p for p in given] or \
        [directory / "config" / "config.yaml"]
    for path in paths:
        if not path.exists():
            raise PamflowError(f"no config file {path} (give --configfile)")
    data = load_config_files(*paths)
    scenes = target_scenes(data, target)
    summary = snakemake_summary(directory, paths, snakefile, target)
    return run_status(scenes, directory, data.get("results", "results"), summary, stale_after)
