"""A one-node SLURM cluster on localhost for the executor test (Debian's slurmctld, slurmd,
munge; SLURM 22.05 here).

Everything it starts lives in a temporary folder: the munge key and socket, the state and
spool folders, logs, pid files. One file goes outside it: /etc/slurm/slurm.conf, because the
job-step side of snakemake-executor-plugin-slurm (the nested `srun` in each job) drops every
SLURM_* variable, SLURM_CONF included, so `srun` inside a job only finds the default path.
The file is written only if none is there (a real cluster's file is never touched) or if the
one there was left by a killed run of this module (its daemons are gone), and removed at the
end. No accounting daemon: `sacct` has nothing to ask, so the executor runs with
`--slurm-status-command squeue`, and MinJobAge is an hour so that finished jobs stay visible
to squeue until the executor has seen them.

`LocalSlurm.unavailable()` says why a cluster cannot be stood up here (None if it can);
`LocalSlurm.start()` raises ClusterError with the daemons' log tails when they do not come up.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path

SYSTEM_CONF = Path("/etc/slurm/slurm.conf")
BINARIES = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "srun", "sinfo",
            "scontrol", "scancel")
MARK = "# written by pamflow tests/slurm/localcluster.py"


class ClusterError(RuntimeError):
    pass


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _mem_available_mb() -> int:
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemAvailable:"):
            return int(line.split()[1]) // 1024
    raise ClusterError("no MemAvailable in /proc/meminfo")


def _read_pid(pidfile: Path) -> int | None:
    """The pid a daemon's pid file holds, or None (no file, or not a pid)."""
    try:
        return int(pidfile.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return None


def conf_daemons_alive(conf: str) -> list[int]:
    """Pids of the slurmctld/slurmd that a slurm.conf of this module names and that still run.

    None running means the conf was left by a killed test run (its stop() never ran), so it
    is stale and start() writes over it."""
    alive = []
    for line in conf.splitlines():
        key, _, value = line.partition("=")
        if key not in ("SlurmctldPidFile", "SlurmdPidFile"):
            continue
        pid = _read_pid(Path(value.strip()))
        try:
            comm = Path(f"/proc/{pid}/comm").read_text().strip() if pid else ""
        except OSError:
            continue
        if comm.startswith("slurm"):
            alive.append(pid)
    return alive


class LocalSlurm:
    def __init__(self, cpus: int | None = None):
        self.cpus = cpus or os.cpu_count() or 1
        self.host = socket.gethostname().split(".")[0]
        self.dir: Path | None = None
        self.env: dict[str, str] = {}
        self._wrote_conf = False

    @staticmethod
    def unavailable() -> str | None:
        """Why no local cluster can be stood up here, or None."""
        missing = [b for b in BINARIES if shutil.which(b) is None]
        if missing:
            return (f"SLURM/munge not installed ({', '.join(missing)} not found; Debian: "
                    "apt-get install slurmctld slurmd slurm-client munge)")
        if os.geteuid() != 0:
            return "not root: slurmd and munged of a throwaway cluster need root"
        if SYSTEM_CONF.exists() and MARK not in SYSTEM_CONF.read_text(errors="replace"):
            return f"{SYSTEM_CONF} exists (a real cluster's config): not replacing it"
        if SYSTEM_CONF.exists() and conf_daemons_alive(SYSTEM_CONF.read_text()):
            return (f"{SYSTEM_CONF} of another local test cluster is in place, its daemons "
                    "running (one at a time)")
        if not os.access(SYSTEM_CONF.parent if SYSTEM_CONF.parent.exists() else "/etc", os.W_OK):
            return f"cannot write {SYSTEM_CONF}"
        return None

    # -- start / stop ---------------------------------------------------------------------
    def start(self) -> LocalSlurm:
        d = Path(tempfile.mkdtemp(prefix="pamflow-slurm-"))
        self.dir = d
        d.chmod(0o755)  # munged wants its socket folder (and parents) reachable by all
        for sub, mode in (("munge", 0o700), ("run", 0o755), ("state", 0o755),
                          ("spool", 0o755), ("log", 0o755)):
            (d / sub).mkdir(mode=mode)
            (d / sub).chmod(mode)
        key, sock = d / "munge" / "munge.key", d / "run" / "munge.sock"
        self._run(["mungekey", "--create", "--keyfile", str(key)])
        self._run(["munged", f"--key-file={key}", f"--socket={sock}",
                   f"--pid-file={d / 'run' / 'munged.pid'}",
                   f"--log-file={d / 'log' / 'munged.log'}",
                   f"--seed-file={d / 'munge' / 'munged.seed'}"])
        conf = self.slurm_conf(sock)
        (d / "slurm.conf").write_text(conf)
        SYSTEM_CONF.parent.mkdir(parents=True, exist_ok=True)
        SYSTEM_CONF.write_text(conf)
        self._wrote_conf = True
        self.env = dict(os.environ, SLURM_CONF=str(SYSTEM_CONF))
        self._run(["slurmctld", "-f", str(SYSTEM_CONF)])
        self._run(["slurmd", "-f", str(SYSTEM_CONF)])
        self._wait_idle(timeout=60)
        return self

    def slurm_conf(self, munge_socket: Path) -> str:
        assert self.dir is not None
        d = self.dir
        mem = max(1000, int(0.8 * _mem_available_mb()))
        return f"""{MARK}
ClusterName=pamflowtest
SlurmctldHost={self.host}
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={d / 'state'}
SlurmdSpoolDir={d / 'spool'}
SlurmctldPidFile={d / 'run' / 'slurmctld.pid'}
SlurmdPidFile={d / 'run' / 'slurmd.pid'}
SlurmctldLogFile={d / 'log' / 'slurmctld.log'}
SlurmdLogFile={d / 'log' / 'slurmd.log'}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MinJobAge=3600
ReturnToService=2
NodeName={self.host} CPUs={self.cpus} RealMemory={mem} State=UNKNOWN
PartitionName=main Nodes={self.host} Default=YES MaxTime=INFINITE State=UP
"""

    def stop(self) -> None:
        """Cancel what is left, stop slurmd, slurmctld and munged by their pid files, remove
        the system slurm.conf this cluster wrote."""
        if self.dir is None:
            return
        if self.env:
            subprocess.run(["scancel", "--user", "root"], env=self.env, capture_output=True,
                           timeout=30, check=False)
        for name in ("slurmd", "slurmctld", "munged"):
            self._kill(self.dir / "run" / f"{name}.pid")
        if self._wrote_conf and SYSTEM_CONF.exists() and MARK in SYSTEM_CONF.read_text():
            SYSTEM_CONF.unlink()
        self._wrote_conf = False

    def cleanup(self) -> None:
        if self.dir is not None:
            shutil.rmtree(self.dir, ignore_errors=True)
            self.dir = None

    def __enter__(self) -> LocalSlurm:
        try:
            return self.start()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc: object) -> None:
        self.stop()

    # -- helpers --------------------------------------------------------------------------
    def logs(self, lines: int = 30) -> str:
        if self.dir is None:
            return ""
        out = []
        for f in sorted((self.dir / "log").glob("*.log")):
            tail = f.read_text(errors="replace").splitlines()[-lines:]
            out.append(f"--- {f.name}\n" + "\n".join(tail))
        return "\n".join(out)

    def _run(self, cmd: list[str]) -> None:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=60,
                              env=self.env or None)
        if proc.returncode != 0:
            raise ClusterError(f"{' '.join(cmd)} failed ({proc.returncode}): "
                               f"{proc.stderr.strip()}\n{self.logs()}")

    def _wait_idle(self, timeout: float) -> None:
        end, state = time.monotonic() + timeout, ""
        while time.monotonic() < end:
            proc = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True,
                                  text=True, env=self.env, timeout=30)
            state = (proc.stdout + proc.stderr).strip()
            if proc.returncode == 0 and state == "idle":
                return
            time.sleep(1)
        raise ClusterError(f"node not idle after {timeout:.0f} s (sinfo: {state!r})\n"
                           + self.logs())

    @staticmethod
    def _kill(pidfile: Path, timeout: float = 20) -> None:
        pid = _read_pid(pidfile)
        if pid is None:
            return
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            return
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                return
            time.sleep(0.2)
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
