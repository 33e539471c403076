"""`snakemake -n charge_map` plans the demo map as ordinary stage jobs, and
`charge_map_planned` the paper-size one with its computed SLURM-style resources."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pamflow import resources
from pamflow.charge_map import charge_map_points, charge_map_scenes

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.workflow


def job_counts(stdout: str) -> dict[str, int]:
    table = stdout.split("Job stats:")[1].split("Reasons:")[0]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}

SNAKEFILE = REPO / "workflow" / "Snakefile"


def test_dry_run_plans_every_point_as_ordinary_scene_jobs(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(SNAKEFILE), "--directory",
         str(tmp_path), "--configfile", str(REPO / "config" / "config.yaml"), "-n",
         "charge_map", "charge_map_planned"],
        capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    section = config["charge_map"]
    points = charge_map_points(config)
    planned = charge_map_points(config, planned=True)
    runs = len(points) * section["replicas"] + len(planned) * section["planned_replicas"]
    counts = job_counts(proc.stdout)
    assert counts["charge_map"] == 1 and counts["charge_map_planned"] == 1
    assert counts["lattice"] == counts["compression"] == counts["analyse"] == runs
    charged = sum(p["role"] == "charged" for p in points) * section["replicas"] + \
        sum(p["role"] == "charged" for p in planned) * section["planned_replicas"]
    assert counts["charge"] == charged
    # a planned (162-ring) charged relax asks for the wall time its own size needs
    name = "cmap_J4_3x3x3_dR0p3_G5_r1"
    block = next(b for b in proc.stdout.split("\n\n")
                 if "rule charge:" in b and f"scene={name}\n" in b + "\n")
    runtime = int(re.search(r"runtime=(\d+)", block)[1])
    assert runtime == resources.runtime_min(charge_map_scenes(config)[name], "charge")


def test_a_d_over_R_beyond_the_limit_stops_the_dry_run_naming_the_key(tmp_path):
    config = yaml.safe_load((REPO / "config" / "charge_map_smoke.yaml").read_text())
    config["charge_map"]["topologies"]["J4"]["d_over_R"] = [0.24, 0.4]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(SNAKEFILE), "--directory",
         str(tmp_path), "-n", "charge_map", "--configfile", str(bad)],
        capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert "config key 'charge_map.topologies.J4.d_over_R.1'" in proc.stdout + proc.stderr
    assert not (tmp_path / "results").exists()
