"""Cost of one strain cycle of a fixed stage under each preset, measured in one run.

Takes one scene of a config (default: j4_charged of config/config.yaml under the study's
fixed physics, `study.set`), applies each preset of the config in turn, builds its lattice,
runs short pieces of the preparation decks and then times `--steps` steps of the real
protocol deck (default compression) with LAMMPS' own loop timer. The cost of one cycle is
ms/step x the steps of one loading-unloading cycle (2 strain h0 / (rate dt), h0 the built
lattice's height), so it counts both the cost per step and the preset's timestep. Prints
the ratios against the first preset (the paper's numerics). Nothing is asserted.

    python benchmarks/preset_cost.py [--config config/config.yaml] [--scene j4_charged]
                                     [--presets paper balanced fast] [--steps 2000]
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
from pamflow.lattice_files import build_lattice_files
from pamflow.settings import apply_settings

REPO = Path(__file__).resolve().parent.parent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--config", default=str(REPO / "config" / "config.yaml"))
    p.add_argument("--scene", default="j4_charged")
    p.add_argument("--presets", nargs="*", help="default: every preset of the config")
    p.add_argument("--protocol", default="compression")
    p.add_argument("--steps", type=int, default=2000, help="timed steps of the protocol")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--no-study-set", action="store_true", help="do not apply study.set")
    p.add_argument("--workdir", help="keep the runs here (default: a temporary folder)")
    args = p.parse_args()
    config = validate(yaml.safe_load(Path(args.config).read_text()))
    presets = args.presets or list(config["presets"])
    raw = config["scenes"][args.scene]
    if not args.no_study_set and config.get("study"):
        raw = apply_settings(raw, config["study"]["set"], "study.set")
    runs = {f"{args.scene}_{name}": raw | {"preset": name} for name in presets}
    scenes = load_scenes({"scenes": runs, "presets": config["presets"]})
    rows = []
    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        res = Path(tmp)
        for preset, (name, scene) in zip(presets, scenes.items(), strict=True):
            build_lattice_files(scene, res / name / "lattice")
            for stage in scene.preparation_stages:
                time_stage(scene, stage, res, 200, args.threads)
            ms = time_stage(scene, args.protocol, res, args.steps, args.threads)
            atoms = pd.read_csv(res / name / "lattice" / "rings.csv")
            h0 = float(atoms["z_m"].max() - atoms["z_m"].min()) + 2 * (
                scene.lattice.R + scene.lattice.d)
            spec = scene.protocols[args.protocol]
            dt = scene.timestep(args.protocol)
            steps = 2 * math.ceil(spec.strain * h0 / (spec.rate * dt))
            rows.append({"preset": preset, "timestep_us": dt * 1e6, "ms_per_step": ms,
                         "steps_per_cycle": steps, "s_per_cycle": ms * steps / 1e3,
                         "charge": (f"{scene.charge.model}"
                                    + (f" {scene.charge.n_sites}" if scene.charge.n_sites
                                       else "")) if scene.charge else "none"})
            print(f"{preset:10s} {ms:9.4f} ms/step at dt {dt * 1e6:g} us "
                  f"-> {ms * steps / 1e3:9.1f} s per cycle", flush=True)
    table = pd.DataFrame(rows)
    ref = table.iloc[0]
    table["speedup_per_step"] = ref["ms_per_step"] / table["ms_per_step"]
    table["speedup_per_cycle"] = ref["s_per_cycle"] / table["s_per_cycle"]
    print(f"\n{args.scene}, stage {args.protocol}, {args.threads} thread(s), "
          f"{args.steps} timed steps; ratios against '{ref['preset']}'")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))


if __name__ == "__main__":
    main()
