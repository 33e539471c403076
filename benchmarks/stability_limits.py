"""Largest stable compression timestep of the demo scenes, measured on their settled states.

For each scene, copies `results/<scene>/{lattice,equilibrate}` (run `make run` first) into a
scratch folder and runs its compression cycle at a series of timesteps (TDAMP raised to
10 ms so the Langevin term does not limit dt). Prints, per timestep, whether the cycle
completed or which monitor stopped it, and the modulus it gave. Nothing is asserted.

    python benchmarks/stability_limits.py [--scenes j4_cube t6_cube] [--dt 1 2 5 10 20]
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import tempfile
import time
from pathlib import Path

from pamflow.analysis.protocol import analyse_protocol
from pamflow.config import load_config_file
from pamflow.errors import StageError
from pamflow.layout import ProtocolFiles
from pamflow.stages.runner import run_stage

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--config", type=Path, default=REPO / "config" / "config.yaml")
    p.add_argument("--results", type=Path, default=REPO / "results")
    p.add_argument("--scenes", nargs="*", default=["j4_cube", "t6_cube"])
    p.add_argument("--dt", nargs="*", type=float, default=[1, 2, 5, 10, 20], help="us")
    args = p.parse_args()
    scenes = load_config_file(args.config)
    print(f"{'scene':10s} {'dt us':>6s} {'outcome':>44s} {'steps':>7s} {'wall s':>7s} "
          f"{'modulus MPa':>11s}")
    for name in args.scenes:
        base = scenes[name]
        for dt_us in args.dt:
            spec = dataclasses.replace(base.protocols["compression"], timestep=dt_us * 1e-6)
            scene = dataclasses.replace(
                base, protocols={"compression": spec},
                dynamics=dataclasses.replace(base.dynamics, damping=10e-3))
            with tempfile.TemporaryDirectory() as tmp:
                res = Path(tmp)
                for stage in ("lattice", "equilibrate"):
                    shutil.copytree(args.results / name / stage, res / name / stage)
                t0 = time.perf_counter()
                try:
                    info = run_stage(scene, "compression", res, threads=1)
                    row = analyse_protocol(scene, "compression", ProtocolFiles.in_layout(
                        res, name, "compression"))["row"]
                    outcome, steps, modulus = "completed", info["steps"], row["modulus_MPa"]
                except StageError as err:
                    cause = err.cause
                    outcome = ("speed monitor" if "faster than" in cause else
                               "distance monitor" if "closer than" in cause else
                               "point reached a wall" if "reached a wall" in cause else
                               cause[:44])
                    steps, modulus = 0, float("nan")
                print(f"{name:10s} {dt_us:6g} {outcome:>44s} {steps:7d} "
                      f"{time.perf_counter() - t0:7.1f} {modulus:11.3g}", flush=True)


if __name__ == "__main__":
    main()
