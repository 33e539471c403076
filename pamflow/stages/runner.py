"""Run one stage of a scene: write its deck and tables into results/<scene>/<stage>/.

The stage folder is the LAMMPS working directory; the deck refers to the previous stage's
restart by a relative path, so the folder tree can be moved and rerun by hand.
"""

from __future__ import annotations

import json
import logging
import os
import platform
import re
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from pamflow import __version__
from pamflow.errors import FailureKind, StageError
from pamflow.geometry.torus import centreline_radius
from pamflow.lammps.data_file import read_data_atoms, surface_point_positions
from pamflow.lammps.deck import Deck
from pamflow.lammps.effects import SOFT_WALL_TABLE, WALL_TABLE, eq1_hint
from pamflow.lammps.run import SCREEN_FILE, RunResult, lammps_version, run_deck, tripped
from pamflow.lammps.sites import SITES_DATA, site_mass, site_type, write_sites_data
from pamflow.lammps.tables import write_wall_table
from pamflow.layout import STAGE_FILES, StagePaths, stage_dir, stage_input_files
from pamflow.scene import PREPARATION_STAGES, Scene, ShearSpec
from pamflow.stages import charge_model_check, health, progress, resume, wall_parts
from pamflow.stages.decks import DECK_BUILDERS, StageInputs
from pamflow.stages.series import read_series

log = logging.getLogger(__name__)


def ring_extent(scene: Scene) -> float:
    """Largest distance between two points of one ring (outer diameter of the torus)."""
    return 2.0 * centreline_radius(scene.lattice.R, scene.lattice.d) + scene.lattice.d


def shear_layers(
    data_file: Path, points_per_ring: int, layer: float, n_points: int | None = None
) -> tuple[list[int], list[int]]:
    """Ring (molecule) ids held rigid in a shear: those whose centres lie in the top and the
    bottom `layer` fraction of the span of ring-centre heights (of the first `n_points`
    atoms: the surface points)."""
    _, mol, _, xyz = read_data_atoms(data_file, max_id=n_points)
    rings = np.unique(mol)
    cz = np.array([xyz[mol == m, 2].mean() for m in rings])
    lo, hi = cz.min(), cz.max()
    span = hi - lo
    top = [int(m) for m, z in zip(rings, cz, strict=True) if z >= hi - layer * span]
    bottom = [int(m) for m, z in zip(rings, cz, strict=True) if z <= lo + layer * span]
    return top, bottom


def build_inputs(scene: Scene, stage: str, files: StagePaths) -> StageInputs:
    n_rings = len(pd.read_csv(files.rings))
    start = files.restart if files.restart is not None else files.data
    source = os.path.relpath(start, files.out)  # relative: the tree can move
    top: list[int] = []
    bottom: list[int] = []
    if stage == "shear":
        spec = scene.protocols["shear"]
        assert isinstance(spec, ShearSpec) and files.state is not None
        top, bottom = shear_layers(files.state, scene.lattice.points, spec.layer,
                                   n_rings * scene.lattice.points)
        if not top or not bottom or len(top) + len(bottom) >= n_rings:
            raise StageError(
                scene.name,
                stage,
                f"shear layer {spec.layer:g} leaves top={len(top)}, "
                f"bottom={len(bottom)} of {n_rings} rings: choose another layer",
                FailureKind.SETUP,
            )
    q = scene.charge
    sites = q is not None and q.model == "sites"
    return StageInputs(
        source=source,
        n_rings=n_rings,
        ring_extent=ring_extent(scene),
        top_rings=tuple(top),
        bottom_rings=tuple(bottom),
        points_per_ring=scene.lattice.points,
        site_type=site_type(files.data),
        site_mass=site_mass(files.data),
        sites_file=SITES_DATA if sites and stage in ("charge", "actuation") else None,
    )


def write_stage_files(scene: Scene, stage: str, files: StagePaths, inputs: StageInputs) -> None:
    """The files a stage deck reads besides its restart: the wall table (and the soft
    floor's, settle.soft_floor), and in the charge stage of a `sites` scene the sites posed
    from the previous stage's final state."""
    c = scene.contact
    write_wall_table(files.out / WALL_TABLE, c.law, c.wall_epsilon, c.wall_sigma)
    soft = scene.settle.soft_floor if scene.settle is not None else None
    if stage == "equilibrate" and soft is not None:
        write_wall_table(files.out / SOFT_WALL_TABLE, c.law, soft.wall_epsilon, c.wall_sigma)
    if inputs.sites_file:
        assert files.state is not None
        write_sites_data(files.out / inputs.sites_file, scene, files.data, files.state,
                         inputs.n_rings)
        charge_model_check.write_check(files.out, scene, files.state,
                                       files.out / inputs.sites_file, stage)


def _log_text(out: Path) -> str:
    """What LAMMPS wrote in a stage folder (log and screen), for the diagnosis."""
    return "".join((out / n).read_text(errors="replace")
                   for n in (STAGE_FILES["lammps_log"], SCREEN_FILE) if (out / n).exists())


def _fail(scene: Scene, stage: str, out: Path, record: dict, cause: str,
          kind: FailureKind) -> StageError:
    """Write health.json of a failed stage (the cause, the monitor that tripped, where the
    stage got to, the last good state) and return the error naming all of it.

    health.json is not a Snakemake output, so it survives the removal of the failed job's
    files; the alternating checkpoints stay beside it."""
    try:
        record |= health.series_extremes(read_series(out / "series.txt"))
    except Exception:  # no series yet: the failure came before the first output
        pass
    record |= {"status": "failed", "kind": kind.value, "cause": cause,
               "tripped": tripped(_log_text(out)),
               "last_good_restart": health.last_checkpoint(out)}
    health.write_health(out, record)
    where = ""
    if "last_step" in record:
        where = f"; last recorded step {record['last_step']}"
        if "last_strain" in record:
            where += f", strain {record['last_strain']:.4g}"
    return StageError(scene.name, stage, cause + where, kind)


def _progress(scene: Scene, stage: str, out: Path, series: str,
              probe: bool = False) -> dict:
    """run_deck's arguments for the progress reports of one run writing `series`."""
    w = progress.Watcher(f"scene {scene.name}, stage {stage}", out, series,
                         progress.target_for(scene, stage, probe))
    return {"watch": w, "watch_every": w.every}


def _part_progress(scene: Scene, stage: str, out: Path, series: str) -> dict:
    """As _progress, for a run that is a part of the stage: each report also marks the part
    alive, so a kill is timed to within one report (pamflow.stages.wall_parts)."""
    args = _progress(scene, stage, out, series)
    report = args["watch"]

    def watch(elapsed: float) -> None:
        wall_parts.alive(out)
        report(elapsed)

    return args | {"watch": watch}


def _probe_failure(scene: Scene, inputs: StageInputs, out: Path, threads: int,
                   ranks: int = 1) -> dict:
    """Shear to failure, step 1: load (no unloading) up to the configured strain until the
    monitors trip; the max sustainable strain is the strain of the last output before."""
    spec = scene.protocols["shear"]
    text = DECK_BUILDERS["shear"](scene, replace(inputs, probe=True)).render()
    fp = resume.fingerprint(text, out / inputs.source)
    try:  # probed before (the stage was killed during its cycle): the probe is deterministic
        done = json.loads((out / "failure.json").read_text())
        if done.get("fingerprint") == fp:
            return {k: v for k, v in done.items() if k != "fingerprint"}
    except (OSError, ValueError):
        pass
    (out / "deck.probe.lmp").write_text(text)
    log.info("scene %s: shear to failure, probing up to strain %g", scene.name, spec.strain)
    cause, trip, kind = None, None, FailureKind.NO_STRAIN
    try:
        run_deck(out, "deck.probe.lmp", threads=threads, ranks=ranks, scene=scene.name,
                 stage="shear", **_progress(scene, "shear", out, "series.probe.txt", True))
    except StageError as err:
        cause, kind = err.cause, err.kind
        trip = tripped(_log_text(out))
    try:
        series = read_series(out / "series.probe.txt")
    except (OSError, StopIteration, ValueError):
        series = None
    if series is None or series.empty:
        raise StageError(scene.name, "shear", f"shear to failure: failed before the first "
                         f"output ({cause})", kind)
    last_step = int(series["step"].iloc[-1])
    good = series[series["step"] < trip["step"]] if trip else series
    if cause is not None and not trip:  # a LAMMPS error: distrust the last output too
        good = series[series["step"] < last_step]
    smax = float(good["strain"].max()) if len(good) else 0.0
    if smax <= 0:
        raise StageError(scene.name, "shear", f"shear to failure: no strain sustained ({cause})",
                         FailureKind.NO_STRAIN)
    probe = {"probe_strain": spec.strain, "failed": cause is not None, "cause": cause,
             "tripped": trip, "max_sustainable_strain": smax,
             "cycle_strain": spec.failure_margin * smax, "probe_steps": last_step}
    (out / "failure.json").write_text(json.dumps(probe | {"fingerprint": fp}, indent=2) + "\n")
    log.info("scene %s: max sustainable shear strain %.4g (%s)", scene.name, smax,
             "monitors tripped" if cause else "target reached without failure")
    return probe


def _run_resumed(scene: Scene, stage: str, inputs: StageInputs, out: Path,
                 point: resume.ResumeFrom, threads: int,
                 ranks: int = 1) -> tuple[RunResult, resume.Resumed | None]:
    """Continue an interrupted protocol from its newer checkpoint (the older one if the
    newer cannot be read); return LAMMPS' result and where it resumed."""
    log.info("scene %s, stage %s: resuming from %s", scene.name, stage, point.checkpoint)
    # a resumed run killed in turn left its rows unspliced: keep them before this one starts
    resume.splice(out)
    interrupted_at = resume.last_series_step(out)
    for attempt in (point.checkpoint, resume.older_checkpoint(out, point.checkpoint)):
        if attempt is None:
            break
        here = replace(point, checkpoint=attempt)
        text = DECK_BUILDERS[stage](scene, replace(inputs, resume=here)).render()
        (out / "deck.resume.lmp").write_text(text)
        (out / resume.RESUME_SERIES).unlink(missing_ok=True)  # an attempt on a torn checkpoint
        (out / resume.RESUME_TRAJ).unlink(missing_ok=True)
        try:
            result = run_deck(out, "deck.resume.lmp", threads=threads, ranks=ranks,
                              scene=scene.name, stage=stage,
                              **_part_progress(scene, stage, out, resume.RESUME_SERIES))
        except StageError as err:
            if err.kind is FailureKind.TORN_CHECKPOINT:
                continue  # a torn checkpoint: try the other one
            raise
        start = resume.splice(out)  # None: the resumed run wrote no row to splice
        return result, None if start is None else resume.Resumed(start, interrupted_at)
    raise StageError(scene.name, stage, "no readable checkpoint to resume from",
                     FailureKind.NO_CHECKPOINT)


def stage_paths(scene: Scene, stage: str, results: Path) -> StagePaths:
    """A stage's folder and its inputs in the standard layout under `results`."""
    return StagePaths.of(stage_dir(results, scene.name, stage),
                         stage_input_files(results, scene.name, scene.previous_stage(stage)))


def prepare_stage(scene: Scene, stage: str, results: Path) -> tuple[Deck, StagePaths]:
    """The stage's real deck (from its view, as a run builds it) with its folder and the
    files the deck reads written, not run: for benchmarks and tests that cut or edit it."""
    view = scene.stage_view(stage).for_stage(stage)
    files = stage_paths(scene, stage, results)
    files.out.mkdir(parents=True, exist_ok=True)
    inputs = build_inputs(view, stage, files)
    write_stage_files(view, stage, files, inputs)
    return DECK_BUILDERS[stage](view, inputs), files


def run_stage(scene: Scene, stage: str, results: Path, threads: int = 1,
              ranks: int = 1) -> dict:
    """Run one stage of a scene in the standard layout under `results` (pamflow.layout);
    see run_stage_at."""
    if stage not in scene.stages:
        raise StageError(scene.name, stage, f"not a stage of this scene ({scene.stages})",
                         FailureKind.SETUP)
    return run_stage_at(scene.stage_view(stage), stage, stage_paths(scene, stage, results),
                        threads, ranks)


def run_stage_at(scene: Scene, stage: str, files: StagePaths, threads: int = 1,
                 ranks: int = 1) -> dict:
    """Write the deck of `scene` (the stage's view of its scene: Scene.stage_view), run
    LAMMPS (`ranks` MPI ranks x `threads` OpenMP threads) in `files.out`, convert the series,
    write run.json; return run.json."""
    scene = scene.for_stage(stage)
    out = files.out
    out.mkdir(parents=True, exist_ok=True)
    inputs = build_inputs(scene, stage, files)
    write_stage_files(scene, stage, files, inputs)  # shared by a shear probe and its cycle
    spec = scene.protocols.get(stage)
    if not (isinstance(spec, ShearSpec) and spec.to_failure):
        return _run(scene, stage, files, inputs, threads, None, ranks)
    probe = _probe_failure(scene, inputs, out, threads, ranks)
    # the cycle replays the probe's loading below its limit; should it still trip (threads > 1
    # are not bit-reproducible), retry at a smaller amplitude
    margins = [spec.failure_margin * f for f in (1.0, 0.8, 0.6)]
    for k, margin in enumerate(margins):
        amplitude = margin * probe["max_sustainable_strain"]
        trial = replace(scene, protocols={**scene.protocols,
                                          "shear": replace(spec, strain=amplitude)})
        try:
            return _run(trial, stage, files, inputs, threads,
                        probe | {"cycle_strain": amplitude, "cycle_margin": margin}, ranks)
        except StageError as err:
            if err.kind is not FailureKind.HEALTH_TRIP or k == len(margins) - 1:
                raise
            log.warning("scene %s: shear cycle to %.4g tripped, retrying at %.4g",
                        scene.name, amplitude, margins[k + 1] * probe["max_sustainable_strain"])
    raise AssertionError("unreachable")


def _run(scene: Scene, stage: str, files: StagePaths, inputs: StageInputs,
         threads: int, probe: dict | None, ranks: int = 1) -> dict:
    """One LAMMPS run of a stage (fresh or resumed), its checks and its run.json."""
    out = files.out
    deck = DECK_BUILDERS[stage](scene, inputs).render()
    (out / STAGE_FILES["deck"]).write_text(deck)
    started = time.time()
    record: dict = {"scene": scene.name, "stage": stage,
                    "limits": health.limits(scene, scene.timestep(stage))}
    fp = resume.fingerprint(DECK_BUILDERS[stage](uncapped(scene), inputs).render(),
                            out / inputs.source)
    result, resumed = _launch(scene, stage, inputs, out, fp, threads, ranks, record)
    parts = wall_parts.close(out)
    series = read_series(out / "series.txt")
    series.to_csv(out / STAGE_FILES["thermo"], index=False)
    resume.finish(out)
    wall_parts.forget(out)
    record |= health.series_extremes(series)
    record["catenation"] = health.final_catenation(
        scene, files.lattice_dir, out / STAGE_FILES["state"])
    _check_catenation(scene, stage, out, record)
    record["status"] = "ok"
    health.write_health(out, record)
    info = _run_info(scene, stage, inputs, out, series, result, started, threads, ranks)
    if stage in PREPARATION_STAGES:
        # the height the stage started from: of the surface points in its starting state (the
        # built lattice, or the stage before's final state), not the series' first row, which
        # is the mean over the first output interval (a charged sample swells within it)
        start = surface_point_positions(files.state or files.data, files.lattice_dir,
                                        scene.lattice.points)
        info["initial_height_m"] = float(np.ptp(start[:, 2]))
    if len(parts) > 1:  # run in parts: the stage's wall is their sum (pamflow.stages.wall_parts)
        info["wall_time_s"] = round(sum(end - start for start, end in parts), 3)
        info["wall_time_parts_s"] = [round(end - start, 3) for start, end in parts]
        info["started"] = _clock(parts[0][0])
    info["catenation_intact"] = record["catenation"]["intact"]
    if probe is not None:
        info["shear_to_failure"] = probe
    info["resumed_from_step"] = resumed.from_step if resumed is not None else None
    if resumed is not None:  # the last interruption's cost, and what the resumed run computed
        info["steps_recomputed"] = resumed.steps_recomputed
        info["steps_after_resume"] = info["steps"] - resumed.from_step
    if stage == "shear":
        info["top_rings"] = list(inputs.top_rings)
        info["bottom_rings"] = list(inputs.bottom_rings)
    (out / STAGE_FILES["run"]).write_text(json.dumps(info, indent=2) + "\n")
    return info


UNCAPPED = 0  # the relax caps a stage's fingerprint is taken at


def uncapped(scene: Scene) -> Scene:
    """The scene with every relax cap (settle, charge relax, quasi-static increment
    `max_steps`) set to UNCAPPED: a cap only says where a run gives up, not what it computes,
    so a stage fingerprinted on this scene continues from its checkpoints when a cap is raised
    after it failed (as its failure message advises), instead of starting again."""
    settle = scene.settle and replace(scene.settle, max_steps=UNCAPPED)
    charging = scene.charging and replace(scene.charging, max_steps=UNCAPPED)
    protocols = {name: replace(p, quasistatic=replace(p.quasistatic, max_steps=UNCAPPED))
                 if getattr(p, "quasistatic", None) is not None else p
                 for name, p in scene.protocols.items()}
    return replace(scene, settle=settle, charging=charging, protocols=protocols)


def _resume_point(scene: Scene, stage: str, out: Path, fp: str) -> resume.ResumeFrom | None:
    """The checkpoint to continue from, or None; a quasi-static compression continues after
    its last relaxed increment (none kept yet: from scratch)."""
    quasistatic = getattr(scene.protocols.get(stage), "quasistatic", None) is not None
    return resume.resume_point(out, stage, fp, quasistatic=quasistatic)


def _launch(scene: Scene, stage: str, inputs: StageInputs, out: Path, fp: str, threads: int,
            ranks: int, record: dict) -> tuple[RunResult, resume.Resumed | None]:
    """Run LAMMPS fresh or from a checkpoint; return its result and where it resumed (None
    if fresh). A failed run keeps what it computed and is recorded via _fail."""
    point = _resume_point(scene, stage, out, fp)
    wall_parts.begin(out, fresh=point is None)
    try:
        if point is None:
            resume.start_fresh(out, fp)
            result = run_deck(out, threads=threads, ranks=ranks, scene=scene.name, stage=stage,
                              **_part_progress(scene, stage, out, resume.SERIES))
            return result, None
        return _run_resumed(scene, stage, inputs, out, point, threads, ranks)
    except StageError as err:
        resume.splice(out)  # keep what the resumed run computed before it failed
        cause = err.cause
        hint = eq1_hint(scene, scene.timestep(stage))
        if hint:
            cause += " " + hint
        raise _fail(scene, stage, out, record, cause, err.kind) from None


def _check_catenation(scene: Scene, stage: str, out: Path, record: dict) -> None:
    """Fail the stage if a ring passed through another (the record holds the catenation)."""
    c = record["catenation"]
    if c["intact"]:
        return
    cause = (f"catenation broke: {c['edges_total'] - c['edges_linked']} of "
             f"{c['edges_total']} lattice edges unlinked (rings {c['broken_edges'][:5]}), "
             f"{len(c['unexpected_links'])} new links; a ring passed through another "
             "(too few points per ring for sigma, or contacts overrun)")
    raise _fail(scene, stage, out, record, cause, FailureKind.CATENATION_BROKEN)


def _clock(epoch: float) -> str:
    """A local wall-clock time for run.json."""
    return time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(epoch))


def _run_info(scene: Scene, stage: str, inputs: StageInputs, out: Path, series: pd.DataFrame,
              result: RunResult, started: float, threads: int, ranks: int) -> dict:
    """The run's provenance and outcome for run.json (the caller adds the checks' verdicts)."""
    info = {
        "scene": scene.name,
        "stage": stage,
        "pamflow": __version__,
        "lammps": lammps_version(),
        "python": platform.python_version(),
        "seed": scene.dynamics.seed,
        "ensemble": scene.ensemble_name,
        "replica": scene.replica,
        "replica_seed": scene.lattice.replica_seed,  # None: the lattice as built
        "replica_jitter": scene.lattice.replica_jitter,
        "threads": threads,
        "mpi_ranks": ranks,
        "timestep_s": scene.timestep(stage),
        "steps": int(series["step"].iloc[-1]),
        "simulated_time_s": float(series["time_s"].iloc[-1]),
        "wall_time_s": round(result.wall_time, 3),
        "started": _clock(started),
        "exit_state": "completed",
        "n_rings": inputs.n_rings,
        "source": inputs.source,
        "final_ke_per_ring_J": float(series["ke_per_ring_J"].iloc[-1]),
    }
    if stage in ("equilibrate", "charge"):
        info["ke_threshold_J"] = scene.rest_threshold(stage)[1]
        # the settle loop's own verdict (its KE check is instantaneous; the series row is
        # the mean over the last output interval and may sit above the threshold)
        text = _log_text(out)
        info["settled"] = "PAMFLOW_SETTLED" in text
        soft = re.search(r"PAMFLOW_SOFT_SETTLED step (\d+)", text)
        if soft:  # settle.soft_floor: the step its soft-floor part ended
            info["soft_floor_steps"] = int(soft.group(1))
        info["height_m"] = float(series["zmax_m"].iloc[-1] - series["zmin_m"].iloc[-1])
    if (out / "protocol.json").exists():
        info["protocol"] = json.loads((out / "protocol.json").read_text())
    if inputs.sites_file:  # measured by write_stage_files on this run's starting state
        info["charge_model_error"] = json.loads(
            (out / charge_model_check.CHECK_FILE).read_text())
    return info
