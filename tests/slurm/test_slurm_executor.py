"""Scenes of config/ci.yaml through `snakemake --executor slurm` on a real one-node SLURM
cluster.

The cluster (slurmctld, slurmd, munge; tests/slurm/localcluster.py) is stood up for this
module and stopped after it. Every LAMMPS stage runs as a SLURM job; the moduli must equal a
local run's bit for bit (threads: 1) and the committed reference. The scenes are those of
config/ci.yaml that run every stage kind (lattice, settle, charge relax, compression, shear);
the rest (the ensemble and the all-points charged relaxes, ~9 of the ~11 min a full run takes
on 2 cores) add nothing the executor does differently. Where no cluster can be stood
up the test skips with the reason; with PAMFLOW_REQUIRE_SLURM=1 (set by .ci/run once the
packages are installed) it fails instead, so CI cannot pass without running it.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from pamflow.config import load_scenes, load_yaml
from pamflow.regression import CI_CONFIG, KEYS, REFERENCE, compare
from pamflow.scene import stage_runs

from .localcluster import ClusterError, LocalSlurm

REPO = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.workflow, pytest.mark.slurm]
REQUIRED = os.environ.get("PAMFLOW_REQUIRE_SLURM") == "1"


SLURM_SCENES = ("ci_j4", "ci_j4_sites")  # every stage kind: settle, charge, compression, shear


def _slurm_config() -> dict:
    """config/ci.yaml cut to SLURM_SCENES (its composite figures name scenes left out)."""
    data = load_yaml(CI_CONFIG)
    data["scenes"] = {name: data["scenes"][name] for name in SLURM_SCENES}
    data.pop("figures", None)
    return data


def _cluster_jobs(config: dict) -> dict[str, int]:
    """SLURM jobs a config asks for, by rule: a lattice and every stage each scene runs (a
    shared settle once)."""
    from collections import Counter

    runs = stage_runs(load_scenes(config))
    return dict(Counter(["lattice"] * len(runs) + [st for sts in runs.values() for st in sts]))


SLURM_CONFIG = _slurm_config()
CI_CLUSTER_JOBS = _cluster_jobs(SLURM_CONFIG)


def _no_cluster(reason: str):  # type: ignore[no-untyped-def]
    if REQUIRED:
        pytest.fail(f"PAMFLOW_REQUIRE_SLURM=1 but no SLURM cluster: {reason}")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def cluster():
    reason = LocalSlurm.unavailable()
    if reason:
        _no_cluster(reason)
    c = LocalSlurm()
    try:
        c.start()
    except (ClusterError, OSError, subprocess.SubprocessError) as err:
        c.stop()
        _no_cluster(f"cannot start the local SLURM daemons: {err}")
    yield c
    c.stop()
    c.cleanup()


@pytest.fixture(scope="module")
def slurm_run(cluster, tmp_path_factory):
    wd = tmp_path_factory.mktemp("slurm")
    config = wd / "ci_slurm.yaml"
    config.write_text(yaml.safe_dump(SLURM_CONFIG, sort_keys=False))
    cmd = [sys.executable, "-m", "snakemake", "-s", str(REPO / "workflow" / "Snakefile"),
           "--directory", str(wd), "--configfile", str(config),
           "--executor", "slurm", "--profile", str(REPO / "profiles" / "slurm"),
           # this cluster has no accounts and no accounting database (no sacct)
           "--slurm-no-account", "--slurm-status-command", "squeue",
           "--slurm-init-seconds-before-status-checks", "2",
           "results/tables/moduli.csv"]
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=cluster.env, timeout=1500,
                          cwd=wd)
    wall = time.monotonic() - start
    assert proc.returncode == 0, (proc.stderr[-4000:] + "\n" + cluster.logs())
    jobs = subprocess.run(["squeue", "--states=all", "--noheader", "--format=%j|%T|%C|%m"],
                          capture_output=True, text=True, env=cluster.env, check=True).stdout
    print(f"SLURM run of {', '.join(SLURM_SCENES)} (config/ci.yaml): {wall:.0f} s")
    return wd, proc, jobs.split()


def test_the_slurm_scenes_run_every_stage_kind():
    assert set(CI_CLUSTER_JOBS) == {"lattice", "equilibrate", "charge", "compression", "shear"}


def test_every_lammps_stage_ran_as_a_completed_slurm_job(slurm_run):
    _, proc, jobs = slurm_run
    states = [j.split("|")[1] for j in jobs]
    assert len(jobs) == sum(CI_CLUSTER_JOBS.values()), jobs
    assert set(states) == {"COMPLETED"}, jobs
    log = proc.stderr
    for rule, n in CI_CLUSTER_JOBS.items():
        assert log.count(f"\nrule {rule}:") == n, rule
    for rule in ("analyse", "tables"):
        assert f"localrule {rule}:" in log
    assert "submitted with SLURM jobid" in log


def test_slurm_moduli_equal_the_local_run_and_the_reference(slurm_run, ci_moduli):
    wd, _, _ = slurm_run
    got = pd.read_csv(wd / "results" / "tables" / "moduli.csv")
    assert set(got["scene"]) == set(SLURM_SCENES)
    reference = pd.read_csv(REFERENCE)
    reference = reference[reference["run"].isin(got["run"])]
    assert not compare(got, reference), compare(got, reference)
    local = ci_moduli[ci_moduli["run"].isin(got["run"])]
    # every column bit for bit, but the LAMMPS wall time of the run
    a, b = (t.drop(columns="wall_time_s").sort_values(KEYS).reset_index(drop=True)
            for t in (got, local))
    assert len(a) == 3, a  # ci_j4 compression and shear, ci_j4_sites compression
    assert len(a.columns) > 10
    pd.testing.assert_frame_equal(a, b, check_exact=True)
