"""The status rules on hand-written stage folders and Snakemake summary rows (what
`snakemake --summary` prints; tests/workflow/test_status.py gets them from a real run)."""

from __future__ import annotations

import json
from pathlib import Path

from pamflow.status import StageStatus, Summary, format_table, stage_status

PROGRESS = ("2026-12-16 07:00:02,881 INFO scene a, stage compression: 30 s wall, step 3030, "
            "strain 0.01 loading (amplitude 0.05), 10.0% done, ETA 4.5 min")
START = "2026-12-16 06:59:32,659 INFO scene a: running stage compression on 1 core(s)"
RUN = "results/a/compression/run.json"


def write_stage(tmp_path, log_lines, health=None, run=None):
    (tmp_path / "logs" / "a").mkdir(parents=True)
    (tmp_path / "logs" / "a" / "compression.log").write_text("\n".join(log_lines) + "\n")
    folder = tmp_path / "results" / "a" / "compression"
    folder.mkdir(parents=True)
    if health is not None:
        (folder / "health.json").write_text(json.dumps(health))
    if run is not None:
        (folder / "run.json").write_text(json.dumps(run))
    return folder


def state(tmp_path, summary, upstream="done", stale=60.0, now=None):
    import time

    return stage_status("a", "compression", "results", tmp_path, summary, upstream, stale,
                        time.time() if now is None else now)


def test_snakemakes_reason_becomes_the_out_of_date_cause(tmp_path):
    write_stage(tmp_path, [START], run={"wall_time_s": 12.0})
    for status, why in [("params changed", "params changed"),
                        ("rule implementation changed", "code changed"),
                        ("set of input files changed", "inputs changed")]:
        row = state(tmp_path, {RUN: Summary(status, True)})
        assert (row.state, row.detail, row.wall_s) == ("out of date", why, 12.0)
    row = state(tmp_path, {RUN: Summary("ok", True)}, upstream="out of date")
    assert row.detail == "an earlier stage reruns"
    assert state(tmp_path, {RUN: Summary("ok", False)}).state == "done"


def test_running_with_progress_then_stale_is_stopped(tmp_path):
    write_stage(tmp_path, [START, PROGRESS])
    missing = {RUN: Summary("missing", True)}
    row = state(tmp_path, missing)
    assert row.state == "running" and "10.0% done, ETA 4.5 min" in row.detail
    import time

    later = state(tmp_path, missing, now=time.time() + 600)
    assert later.state == "failed" and "killed" in later.detail and "ETA 4.5 min" in later.detail


def test_failure_cause_from_health_json_else_the_log(tmp_path):
    error = "2026-12-16 07:00:09,000 ERROR scene 'a', stage 'compression' failed: boom"
    folder = write_stage(tmp_path, [START, PROGRESS, error],
                         health={"status": "failed", "kind": "lost_atoms",
                                 "cause": "LAMMPS lost atoms at step 4000"})
    missing = {RUN: Summary("missing", True)}
    row = state(tmp_path, missing)
    assert row.state == "failed" and row.detail == "LAMMPS lost atoms at step 4000 [lost_atoms]"
    assert row.wall_s is not None and abs(row.wall_s - 36.341) < 1e-6  # log's first to last
    (folder / "health.json").unlink()
    assert state(tmp_path, missing).detail == "scene 'a', stage 'compression' failed: boom"


def test_not_started_and_the_table(tmp_path):
    row = state(tmp_path, {RUN: Summary("missing", True)}, upstream="failed")
    assert (row.state, row.detail) == ("not started", "waits for an earlier stage")
    text = format_table([row, StageStatus("a", "lattice", "done", 3.0)])
    assert text.splitlines()[0].split() == ["scene", "stage", "state", "wall", "detail"]
    assert text.splitlines()[-1] == "1 done, 1 not started"
    # a stage shared with another scene is one run: counted once, in its donor's row
    running = StageStatus("a", "equilibrate", "running", 3.0)
    twin = StageStatus("b", "equilibrate", "running", 3.0, "shared: the settle of a", "a")
    assert format_table([running, twin]).splitlines()[-1] == \
        "1 running; 1 more row is a stage shared with another scene"


def test_a_sweep_target_shows_its_runs_and_asks_snakemake_about_that_target(monkeypatch):
    import subprocess

    import pytest
    import yaml

    from pamflow.convergence import convergence_scenes
    from pamflow.errors import PamflowError
    from pamflow.status import snakemake_summary, target_scenes

    config = yaml.safe_load(open("config/config.yaml"))
    runs = target_scenes(config, "convergence")
    assert set(runs) == set(convergence_scenes(config, planned=False))
    assert all(n.startswith("conv_") for n in runs)
    assert set(target_scenes(config, "convergence_planned")) > set(runs)
    default = target_scenes(config)  # the config's scenes, replicas expanded
    assert "j4_cell_r5" in default and not set(default) & set(runs)
    with pytest.raises(PamflowError, match="accuracy"):
        target_scenes(config, "accuracy")
    with pytest.raises(PamflowError, match="no 'charge_map' section"):
        target_scenes({"scenes": config["scenes"]}, "charge_map")

    seen = []

    def fake_run(cmd, **kw):
        seen.append(cmd)
        return subprocess.CompletedProcess(cmd, 0, "output_file\tdate\trule\tlog\tstatus\tplan\n"
                                           "results/x/lattice/lattice.data\t-\tlattice\t-\t"
                                           "missing\tupdate pending\n", "")

    monkeypatch.setattr(subprocess, "run", fake_run)
    rows = snakemake_summary(Path("."), None, target="convergence")
    assert seen[0][-1] == "convergence" and "--summary" in seen[0]
    assert rows["results/x/lattice/lattice.data"].pending
    snakemake_summary(Path("."), None)
    assert "convergence" not in seen[1]


def test_a_stage_that_has_only_made_its_folder_is_running_not_killed(tmp_path):
    (tmp_path / "results" / "a" / "compression").mkdir(parents=True)  # no log, no file yet
    row = state(tmp_path, {RUN: Summary("missing", True)})
    assert row.state == "running", row
