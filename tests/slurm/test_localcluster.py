"""A slurm.conf left by a killed test run does not block the next one; a live one does."""

from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

from .localcluster import MARK, conf_daemons_alive


def _conf(run: Path) -> str:
    return (f"{MARK}\nClusterName=pamflowtest\nSlurmctldPidFile={run / 'slurmctld.pid'}\n"
            f"SlurmdPidFile={run / 'slurmd.pid'}\n")


def test_a_conf_whose_daemons_are_gone_is_stale(tmp_path):
    assert conf_daemons_alive(_conf(tmp_path / "deleted")) == []  # its folder went with it
    proc = subprocess.Popen(["sleep", "0"])
    proc.wait()
    (tmp_path / "slurmctld.pid").write_text(f"{proc.pid}\n")  # a pid no longer running
    (tmp_path / "slurmd.pid").write_text(f"{os.getpid()}\n")  # running, but not a slurm daemon
    assert conf_daemons_alive(_conf(tmp_path)) == []


def test_a_conf_whose_slurmctld_runs_is_live(tmp_path):
    exe = tmp_path / "slurmctld"
    exe.symlink_to("/bin/sleep")  # a process named slurmctld
    proc = subprocess.Popen([str(exe), "30"])
    try:
        (tmp_path / "slurmctld.pid").write_text(f"{proc.pid}\n")
        for _ in range(50):  # comm is the name once exec is done
            if Path(f"/proc/{proc.pid}/comm").read_text().strip() == "slurmctld":
                break
            time.sleep(0.02)
        assert conf_daemons_alive(_conf(tmp_path)) == [proc.pid]
    finally:
        proc.kill()
        proc.wait()
