"""Cost of one strain cycle of a fixed stage under each preset, measured in one run.

Takes one scene of a config (default: j4_charged of config/config.yaml under the study's
fixed physics, `study.set`), applies each preset of the config in turn, builds its lattice
and runs its real preparation stages (settle, charge) to the end. Then, with --full, it
runs the whole protocol stage and reads LAMMPS' loop time of the cycle; without, it times
`--steps` steps of the real protocol deck from the settled state and multiplies ms/step by
the steps of one loading-unloading cycle (2 strain h0 / (rate dt), h0 the settled height).
Either way the cost per cycle counts both the cost per step and the preset's timestep.
Prints the ratios against the first preset (the paper's numerics). Nothing is asserted.

    python benchmarks/preset_cost.py [--config config/config.yaml] [--scene j4_charged]
                                     [--presets paper balanced fast] [--steps 20000] [--full]
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import pandas as pd
import yaml
from timing import time_stage  # benchmarks/timing.py

from pamflow.config import load_scenes, validate
from pamflow.lammps.data_file import surface_point_positions
from pamflow.lammps.run import loop_times
from pamflow.lattice_files import build_lattice_files
from pamflow.settings import apply_settings
from pamflow.stages.runner import run_stage

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--config", default=str(REPO / "config" / "config.yaml"))
    p.add_argument("--scene", default="j4_charged")
    p.add_argument("--presets", nargs="*", help="default: every preset of the config")
    p.add_argument("--protocol", default="compression")
    p.add_argument("--steps", type=int, default=20000, help="timed steps of the protocol")
    p.add_argument("--full", action="store_true", help="run whole cycles instead")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--no-study-set", action="store_true", help="do not apply study.set")
    p.add_argument("--workdir", help="keep the runs here (default: a temporary folder)")
    args = p.parse_args()
    config = validate(yaml.safe_load(Path(args.config).read_text()))
    presets = args.presets or list(config["presets"])
    raw = config["scenes"][args.scene]
    if not args.no_study_set and config.get("study"):
        raw = apply_settings(raw, config["study"]["set"], "study.set")
    # one realisation per preset (a cost, not an ensemble): a scene's `replicas` would
    # otherwise expand every preset into its replicas, out of step with `presets`
    runs = {f"{args.scene}_{name}": raw | {"preset": name, "replicas": 1} for name in presets}
    scenes = load_scenes({"scenes": runs, "presets": config["presets"]})
    assert list(scenes) == list(runs), f"expected one scene per preset, got {list(scenes)}"
    rows = []
    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        res = Path(tmp)
        for preset, (name, scene) in zip(presets, scenes.items(), strict=True):
            build_lattice_files(scene, res / name / "lattice")
            for stage in scene.preparation_stages:
                run_stage(scene, stage, res, threads=args.threads)
            prev = res / name / scene.preparation_stages[-1]
            z = surface_point_positions(prev / "final.data", res / name / "lattice",
                                        scene.lattice.points)[:, 2]
            spec = scene.protocols[args.protocol]
            dt = scene.timestep(args.protocol)
            steps = 2 * math.ceil(spec.strain * float(z.max() - z.min()) / (spec.rate * dt))
            if args.full:
                run_stage(scene, args.protocol, res, threads=args.threads)
                loops = loop_times((res / name / args.protocol / "log.lammps").read_text())
                steps = sum(n for _, n in loops)
                ms = 1e3 * sum(t for t, _ in loops) / steps
            else:
                ms = time_stage(scene, args.protocol, res, args.steps, args.threads)
            q = scene.charge
            charge = "none" if q is None else f"{q.model} {q.n_sites or ''}".strip()
            rows.append({"preset": preset, "timestep_us": dt * 1e6, "ms_per_step": ms,
                         "steps_per_cycle": steps, "s_per_cycle": ms * steps / 1e3,
                         "charge": charge})
            print(f"{preset:10s} {ms:9.4f} ms/step at dt {dt * 1e6:g} us "
                  f"-> {ms * steps / 1e3:9.1f} s per cycle", flush=True)
    table = pd.DataFrame(rows)
    ref = table.iloc[0]
    table["speedup_per_step"] = ref["ms_per_step"] / table["ms_per_step"]
    table["speedup_per_cycle"] = ref["s_per_cycle"] / table["s_per_cycle"]
    print(f"\n{args.scene}, stage {args.protocol}, {args.threads} thread(s), "
          + ("whole cycles" if args.full else f"{args.steps} timed steps")
          + f"; ratios against '{ref['preset']}'")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))


if __name__ == "__main__":
    main()
