"""Snakemake end to end on a tiny config: every stage folder, then nothing left to do."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.workflow

TINY = """
scenes:
  tiny_j4:
    lattice: {topology: J4, cells: [1, 1, 2], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
      shear: {strain: 0.05, rate: 20 cm/s, layer: 0.3, output_every: 50}
  tiny_act:
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects:
      contact: {}
      gravity: {}
      charge: {model: sites, amount: 50 nC, per: ring}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
    protocols:
      actuation: {duration: 3 ms, output_every: 50, dump_every: 300}
  tiny_rep:
    replicas: 2
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
  tiny_rep_q: &tiny_rep_q
    replicas: 2
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects: {contact: {}, gravity: {}, charge: {amount: 0.1 nC}}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
  tiny_rep_q_fast:  # tiny_rep_q at another rate: takes its charge relax (and settle)
    <<: *tiny_rep_q
    protocols:
      compression: {strain: 0.05, rate: 40 cm/s, output_every: 50}
figures:
  figure3:
    J4: {uncharged: tiny_rep, charged: tiny_rep_q}
"""


def snakemake_cmd(workdir: Path, *args: str, snakefile: Path = REPO / "workflow" / "Snakefile",
                  cores: int = 2) -> list[str]:
    """The snakemake command line on `snakefile` (pamflow's own, or a project's that uses it
    as a module) in `workdir` (targets before --configfile, which takes all after it)."""
    return [sys.executable, "-m", "snakemake", "-s", str(snakefile), "--directory", str(workdir),
            "--cores", str(cores), *args]


# A hang guard, not a speed check: on 2 cores shared with four other LAMMPS jobs (24 Dec) the
# TINY run took longer than 900 s, and the CI regression beside it 3x its idle time
SNAKEMAKE_TIMEOUT_S = 2700


def snakemake(workdir: Path, *args: str,
              snakefile: Path = REPO / "workflow" / "Snakefile") -> subprocess.CompletedProcess:
    """Run snakemake (snakemake_cmd) on 2 cores and wait for it."""
    return subprocess.run(snakemake_cmd(workdir, *args, snakefile=snakefile),
                          capture_output=True, text=True, timeout=SNAKEMAKE_TIMEOUT_S)


# workflow_run (tests/workflow/conftest.py): one run of TINY, shared with the report and
# notebook tests


def test_every_stage_folder_and_log(workflow_run):
    wd = workflow_run
    for stage in ("equilibrate", "compression", "shear"):
        folder = wd / "results" / "tiny_j4" / stage
        for name in (
            "deck.lmp",
            "log.lammps",
            "thermo.csv",
            "traj.dcd",
            "final.restart",
            "run.json",
        ):
            assert (folder / name).exists(), (stage, name)
        assert (wd / "logs" / "tiny_j4" / f"{stage}.log").exists()
    assert not (wd / "results" / "tiny_j4" / "charge").exists()  # uncharged: no charge stage
    info = json.loads((wd / "results" / "tiny_j4" / "equilibrate" / "run.json").read_text())
    assert info["settled"] is True
    for name in ("lattice.data", "rings.csv", "topology.json", "lattice.png"):
        assert (wd / "results" / "tiny_j4" / "lattice" / name).exists()


def test_replicas_give_one_row_each_and_a_summary_with_ci(workflow_run):
    import pandas as pd

    tables = workflow_run / "results" / "tables"
    moduli = pd.read_csv(tables / "moduli.csv")
    rep = moduli[moduli["scene"] == "tiny_rep"]
    assert sorted(rep["run"]) == ["tiny_rep_r1", "tiny_rep_r2"]
    assert rep["modulus_MPa"].nunique() == 2  # different realisations, different numbers
    assert (moduli["contacts_per_ring"] > 0).all()
    summary = pd.read_csv(tables / "summary.csv").set_index(["scene", "protocol"])
    row = summary.loc[("tiny_rep", "compression")]
    assert row["n"] == 2 and row["modulus_MPa_mean"] == pytest.approx(rep["modulus_MPa"].mean())
    stiff = pd.read_csv(tables / "stiffening.csv")
    assert stiff.loc[0, "n_uncharged"] == 2 and stiff.loc[0, "n_charged"] == 2
    # the charged twin started from the uncharged replica's settle: none of its own
    results = workflow_run / "results"
    assert not (results / "tiny_rep_q_r1" / "equilibrate").exists()
    charge = json.loads((results / "tiny_rep_q_r1" / "charge" / "run.json").read_text())
    assert charge["source"] == "../../tiny_rep_r1/equilibrate/final.restart"
    assert charge["replica"] == 1 and charge["replica_seed"] is not None
    # its twin at another rate started from its charge relax: no settle or relax of its own
    fast = results / "tiny_rep_q_fast_r2"
    assert not (fast / "equilibrate").exists() and not (fast / "charge").exists()
    run = json.loads((fast / "compression" / "run.json").read_text())
    assert run["source"] == "../../tiny_rep_q_r2/charge/final.restart"
    for name in ("tiny_rep_compression.png", "tiny_rep_compression_snapshots.png",
                 "figure3.png"):
        assert (results / "figures" / name).stat().st_size > 10_000


def test_second_run_has_nothing_to_do(workflow_run):
    proc = snakemake(workflow_run, "--configfile", str(workflow_run / "tiny.yaml"), "-n")
    assert proc.returncode == 0
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_bad_config_fails_before_any_job(tmp_path):
    (tmp_path / "bad.yaml").write_text(TINY.replace("mass: 10 g", "mass: 10 mm"))
    proc = snakemake(tmp_path, "--configfile", str(tmp_path / "bad.yaml"))
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "scenes.tiny_j4.lattice.mass" in out and "not a mass" in out
    assert not (tmp_path / "results").exists()


def planned_rules(proc: subprocess.CompletedProcess) -> set[str]:
    """Rule names of the jobs a dry run (`-n`) plans."""
    out = proc.stdout + proc.stderr
    return {line.split()[1].rstrip(":") for line in out.splitlines()
            if line.startswith(("rule ", "localrule "))}


def test_editing_a_protocol_reruns_that_protocol_only(workflow_run):
    """A changed rate must not be silently ignored, nor redo the settle before it."""
    edited = workflow_run / "edited.yaml"
    edited.write_text(TINY.replace("compression: {strain: 0.05, rate: 20 cm/s",
                                   "compression: {strain: 0.05, rate: 10 cm/s"))
    proc = snakemake(workflow_run, "--configfile", str(edited), "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rules = planned_rules(proc)
    assert "compression" in rules and "analyse" in rules
    assert not rules & {"lattice", "equilibrate", "shear"}, rules


def test_editing_wall_sigma_reruns_the_lattice_and_all_after(workflow_run):
    """The floor gap defaults to the wall sigma: the lattice is built from it."""
    edited = workflow_run / "wall.yaml"
    edited.write_text(TINY.replace("contact: {}", "contact: {wall_sigma: 1.0 mm}", 1))  # tiny_act
    proc = snakemake(workflow_run, "--configfile", str(edited), "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rules = planned_rules(proc)
    assert {"lattice", "equilibrate", "actuation", "analyse_actuation"} <= rules, rules
    assert not rules & {"compression", "shear"}, rules  # the other scene is untouched


def test_switching_the_charge_model_reruns_the_actuation_not_the_settle(workflow_run):
    """Every settle reserves the sites' atom type, so the charge model is no settle input."""
    edited = workflow_run / "model.yaml"
    edited.write_text(TINY.replace("model: sites", "model: points"))
    proc = snakemake(workflow_run, "--configfile", str(edited), "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rules = planned_rules(proc)
    assert "actuation" in rules, rules
    assert not rules & {"lattice", "equilibrate", "compression", "shear"}, rules


def test_editing_the_loading_drag_reruns_the_actuation_not_the_settle(workflow_run):
    """The settle runs at settle.damping: dynamics.damping is no input of it."""
    edited = workflow_run / "drag.yaml"
    act = TINY.index("  tiny_act:")
    edited.write_text(TINY[:act] + TINY[act:].replace("damping: 100 us", "damping: 1 ms", 1))
    proc = snakemake(workflow_run, "--configfile", str(edited), "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rules = planned_rules(proc)
    assert {"actuation", "analyse_actuation"} <= rules, rules
    assert not rules & {"lattice", "equilibrate", "compression", "shear"}, rules


def test_a_variant_from_a_base_in_another_file_shares_its_settle(workflow_run):
    """`base:` names a scene of an earlier --configfile; the variant differs in its drag
    only, so it builds its own lattice files and starts from the base's finished settle."""
    overlay = workflow_run / "variant.yaml"
    overlay.write_text("scenes:\n  tiny_act_slow:\n    base: tiny_act\n"
                       "    dynamics: {damping: 1 ms}\n")
    target = "results/tiny_act_slow/actuation/summary.json"
    proc = snakemake(workflow_run, target, "--configfile", str(workflow_run / "tiny.yaml"),
                     str(overlay), "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    rules = planned_rules(proc)
    assert {"lattice", "actuation", "analyse_actuation"} <= rules, rules
    assert "equilibrate" not in rules, rules
    from pamflow.status import status

    rows = {(r.scene, r.stage): r for r in status(
        workflow_run, [workflow_run / "tiny.yaml", overlay])}
    settle = rows[("tiny_act_slow", "equilibrate")]
    assert (settle.state, settle.donor) == ("done", "tiny_act"), settle
    assert rows[("tiny_act_slow", "actuation")].state == "not started"


def test_respelling_a_unit_reruns_nothing(workflow_run):
    respelled = workflow_run / "respelled.yaml"
    respelled.write_text(TINY.replace("rate: 20 cm/s, output_every: 50}\n      shear",
                                      "rate: 200 mm/s, output_every: 50}\n      shear"))
    assert respelled.read_text() != TINY
    proc = snakemake(workflow_run, "--configfile", str(respelled), "-n")
    assert "Nothing to be done" in proc.stdout + proc.stderr, planned_rules(proc)


def test_actuation_writes_metrics_times_plot_and_movie(workflow_run):
    wd = workflow_run
    stage = wd / "results" / "tiny_act" / "actuation"
    assert not (wd / "results" / "tiny_act" / "charge").exists()  # charges on in actuation
    assert "read_data       sites.data add merge group sites" in (stage / "deck.lmp").read_text()
    summary = json.loads((stage / "summary.json").read_text())
    assert summary["charge_model"] == "sites" and summary["catenation_intact"] is True
    assert 0 < summary["actuation_time_s"] <= summary["duration_s"]
    import pandas as pd

    times = pd.read_csv(stage / "actuation_times.csv").set_index("metric")
    assert times.loc["rg_m", "change"] > 0  # like charges push the rings apart
    figures = wd / "results" / "figures"
    from PIL import Image

    assert (figures / "tiny_act_actuation.png").stat().st_size > 10_000
    with Image.open(figures / "tiny_act_actuation.gif") as gif:
        assert gif.n_frames == 11  # frames at 0, 300, ..., 3000 steps
    assert (wd / "logs" / "tiny_act" / "actuation_analysis.log").exists()
