"""What the Snakemake scripts call: set up the rule's log, find the scene, do the job.

Rules stay thin; everything here is plain Python that tests can call without Snakemake.
"""

from __future__ import annotations

import logging
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from pamflow.errors import PamflowError
from pamflow.layout import ActuationFiles, ProtocolFiles
from pamflow.scene import scene_from_params
from pamflow.study import scene_named

log = logging.getLogger("pamflow")


def _setup_logging(logfile: str | None) -> None:
    handlers: list[logging.Handler] = [logging.StreamHandler(sys.stderr)]
    if logfile:
        Path(logfile).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(logfile, mode="w"))
    logging.basicConfig(
        level=logging.INFO,
        handlers=handlers,
        force=True,
        format="%(asctime)s %(levelname)s %(message)s",
    )


@contextmanager
def _job(smk: Any, log_unexpected: bool = True) -> Iterator[None]:
    """A job's body, logged to the rule's log: a PamflowError is the user's to fix, so it is
    logged and the job exits 1 without a traceback; anything else propagates (logged with
    its traceback if `log_unexpected`)."""
    _setup_logging(smk.log[0] if smk.log else None)
    try:
        yield
    except PamflowError as exc:
        log.error("%s", exc)
        raise SystemExit(1) from None
    except Exception:
        if log_unexpected:
            log.error("unexpected failure:\n%s", traceback.format_exc())
        raise


def _run(smk: Any, job) -> None:  # type: ignore[no-untyped-def]
    with _job(smk):
        scene = scene_named(smk.config, smk.wildcards.scene)
        job(scene, smk)


def _run_view(smk: Any, job) -> None:  # type: ignore[no-untyped-def]
    """A stage job: its scene is the stage view the rule hands it as params (the same value
    Snakemake's rerun trigger compares), not a new read of the config."""
    with _job(smk):
        job(scene_from_params(smk.params.scene), smk)


def lattice_job(smk: Any) -> None:
    from pamflow.lattice_files import build_lattice_files

    def job(scene, smk):  # type: ignore[no-untyped-def]
        out = Path(smk.output.data).parent
        report = build_lattice_files(scene, out)
        log.info(
            "lattice of %s: %d rings, %d links, written to %s",
            scene.name,
            report["rings"],
            report["edges"],
            out,
        )

    _run_view(smk, job)


def stage_job(smk: Any) -> None:
    from pamflow.layout import StagePaths
    from pamflow.resources import lammps_layout
    from pamflow.stages.runner import run_stage_at

    def job(scene, smk):  # type: ignore[no-untyped-def]
        stage = smk.params.stage
        files = StagePaths.of(Path(smk.output.run).parent, dict(smk.input.items()))
        ranks, threads = lammps_layout(smk.threads, scene, stage)
        log.info("scene %s: running stage %s on %d core(s): %d MPI rank(s) x %d OpenMP "
                 "thread(s)", scene.name, stage, smk.threads, ranks, threads)
        info = run_stage_at(scene, stage, files, threads=threads, ranks=ranks)
        log.info(
            "scene %s, stage %s: %d steps, %.4g s simulated, %.1f s wall",
            scene.name,
            stage,
            info["steps"],
            info["simulated_time_s"],
            info["wall_time_s"],
        )

    _run_view(smk, job)


def analysis_job(smk: Any) -> None:
    from pamflow.analysis.protocol import analyse_protocol

    def job(scene, smk):  # type: ignore[no-untyped-def]
        protocol = smk.wildcards.protocol
        files = ProtocolFiles.of(dict(smk.input.items()) | dict(smk.output.items()))
        a = smk.params.analysis
        out = analyse_protocol(scene, protocol, files, strain_max=a["fit_strain_max"],
                               onset_fraction=a["onset_fraction"],
                               catenation_every=a["catenation_every"])
        row = out["row"]
        log.info("scene %s, %s: modulus %.4g MPa (R2 %.3f), peak %.4g MPa, hysteresis %.4g "
                 "kJ/m3, catenation %s", scene.name, protocol, row["modulus_MPa"],
                 row["modulus_r2"], row["peak_stress_MPa"], row["hysteresis_kJ_m3"],
                 "intact" if row["catenation_intact"] else "BROKEN")

    _run_view(smk, job)


def actuation_analysis_job(smk: Any) -> None:
    from pamflow.analysis.actuation import analyse_actuation

    def job(scene, smk):  # type: ignore[no-untyped-def]
        files = ActuationFiles.of(dict(smk.input.items()) | dict(smk.output.items()))
        out = analyse_actuation(scene, files,
                                catenation_every=smk.params.analysis["catenation_every"])
        log.info("scene %s: actuation time %.4g s (%s, %+.3g relative change%s%s), paper %.4g s, "
                 "catenation %s", scene.name, out["actuation_time_s"], out["headline_metric"],
                 out["headline_relative_change"],
                 "" if out["all_settled"] else "; the shape was STILL CHANGING at the end, so "
                 "the times are lower bounds: lengthen protocols.actuation.duration",
                 f"; {out['headline_note']}" if out["headline_note"] else "",
                 out["paper_actuation_time_s"], "intact" if out["catenation_intact"] else "BROKEN")

    _run(smk, job)


def actuation_figures_job(smk: Any) -> None:
    from pamflow.figures import actuation_figures

    def job(scene, smk):  # type: ignore[no-untyped-def]
        Path(smk.output.plot).parent.mkdir(parents=True, exist_ok=True)
        actuation_figures(scene, **{k: Path(v) for k, v in smk.input.items()},
                          plot=Path(smk.output.plot), movie=Path(smk.output.movie))
        log.info("wrote %s and %s", smk.output.plot, smk.output.movie)

    _run(smk, job)


def figure_job(smk: Any) -> None:
    """Per-scene figures (protocol curve, snapshots) and the composites (figure2, figure3)."""
    from pamflow import figures

    with _job(smk, log_unexpected=False):
        kind = smk.params.kind
        out = Path(smk.output[0])
        out.parent.mkdir(parents=True, exist_ok=True)
        if kind in ("figure2", "figure3"):
            insets = {Path(traj).parent.parent.name: (
                scene_named(smk.config, Path(traj).parent.parent.name), Path(traj), Path(data))
                for traj, data in zip(smk.input.trajs, smk.input.datas, strict=True)}
            getattr(figures, kind)(smk.params.selection, smk.input.curves,
                                   smk.input.summaries, out, insets)
        elif kind == "protocol":
            figures.protocol_figure(smk.input.curves, smk.input.summaries,
                                    smk.wildcards.protocol, out)
        else:
            scene = scene_named(smk.config, smk.params.scene)
            figures.snapshots_figure(scene, smk.wildcards.protocol, Path(smk.input.traj),
                                     Path(smk.input.thermo), Path(smk.input.data), out)
        log.info("wrote %s", out)


def tables_job(smk: Any) -> None:
    """moduli.csv (every replica), summary.csv (per scene: n, mean, CI) and stiffening.csv."""
    from pamflow.analysis.ensemble import stiffening_table, summary_table
    from pamflow.analysis.tables import moduli_table

    _setup_logging(smk.log[0] if smk.log else None)
    moduli = moduli_table([Path(f) for f in smk.input.summaries])
    moduli.to_csv(smk.output.moduli, index=False)
    r2_min = smk.params.r2_min
    summary = summary_table(moduli, r2_min=r2_min)
    summary.to_csv(smk.output.summary, index=False)
    stiff = stiffening_table(moduli, smk.params.figure3, r2_min=r2_min)
    stiff.to_csv(smk.output.stiffening, index=False)
    log.info("moduli.csv: %d runs; summary.csv: %d scene x protocol rows; stiffening.csv: "
             "%d pairs", len(moduli), len(summary), len(stiff))
    for _, row in stiff.iterrows():
        log.info("%s stiffening %.3g [%.3g, %.3g] (n %d / %d): %s", row["topology"],
                 row["stiffening_ratio"], row["ratio_ci_low"], row["ratio_ci_high"],
                 row["n_uncharged"], row["n_charged"],
                 "resolved" if row["resolved"] else f"NOT resolved ({row['note']})")


def study_job(smk: Any) -> None:
    """Tables and figures of the accuracy-cost study from its runs' outputs."""
    from pamflow.analysis.study import drag_table, preset_table, study_table
    from pamflow.plots.study import plot_drag, plot_error_vs_time, plot_pareto

    with _job(smk, log_unexpected=False):
        results = Path(smk.output.settings).parent.parent
        table = study_table(smk.params.plan["points"], results, smk.params.plan["protocol"])
        table.to_csv(smk.output.settings, index=False)
        preset_table(table).to_csv(smk.output.presets, index=False)
        plot_error_vs_time(table, Path(smk.output.error_vs_time))
        plot_pareto(table, Path(smk.output.pareto))
        drag = drag_table(table)
        drag.to_csv(smk.output.drag, index=False)
        plot_drag(table, drag, Path(smk.output.drag_plot))
        log.info("study: %d settings in %d runs -> %s", len(table), table["run"].nunique(),
                 Path(smk.output.settings).parent)


def convergence_job(smk: Any) -> None:
    """The convergence table and figure from the runs' summaries and stage records."""
    import json

    from pamflow.analysis.convergence import convergence_table, sites_errors, stage_costs
    from pamflow.analysis.tables import moduli_table
    from pamflow.plots.convergence import plot_convergence

    _setup_logging(smk.log[0] if smk.log else None)
    moduli = moduli_table([Path(f) for f in smk.input.summaries])
    runs = [json.loads(Path(f).read_text()) for f in smk.input.runs]
    table = convergence_table(moduli, smk.params.points, stage_costs(runs), smk.params.shared,
                              r2_min=smk.params.r2_min, sites=sites_errors(runs))
    table.to_csv(smk.output.table, index=False)
    plot_convergence(table, Path(smk.output.plot))
    for _, row in table.iterrows():
        log.info("%s %s (%d rings): stiffening %.3g [%.3g, %.3g] %s", row["topology"],
                 row["cells"], row["rings"], row.get("stiffening_ratio", float("nan")),
                 row.get("ratio_ci_low", float("nan")), row.get("ratio_ci_high", float("nan")),
                 "resolved" if row.get("ratio_resolved") else "not resolved")


def charge_map_job(smk: Any) -> None:
    """The d/R x charge map table and figure from the runs' summaries and stage records."""
    import json

    from pamflow.analysis.charge_map import charge_map_table
    from pamflow.analysis.tables import moduli_table
    from pamflow.plots.charge_map import plot_charge_map

    _setup_logging(smk.log[0] if smk.log else None)
    moduli = moduli_table([Path(f) for f in smk.input.summaries])
    runs = [json.loads(Path(f).read_text()) for f in smk.input.runs]
    table = charge_map_table(moduli, smk.params.points, runs, smk.params.shared,
                             r2_min=smk.params.r2_min)
    table.to_csv(smk.output.table, index=False)
    plot_charge_map(table, Path(smk.output.plot))
    for _, row in table.iterrows():
        log.info("%s d/R %g G %g (%.3g nC, n %d): %s", row["topology"], row["d_over_R"],
                 row["group"], row["charge_nC"], row["n"],
                 f"modulus {row['modulus_MPa']:.3g} MPa" if row["role"] == "uncharged" else
                 f"stiffening {row['stiffening_ratio']:.3g} [{row['ratio_ci_low']:.3g}, "
                 f"{row['ratio_ci_high']:.3g}] "
                 + ("resolved" if row["resolved"] else f"not resolved ({row['note']})"))
