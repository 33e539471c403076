"""Command line for use outside Snakemake: `pamflow build-lattice ...`, `pamflow check-config`,
`pamflow status`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from pamflow.errors import PamflowError
from pamflow.units import to_si


def _build_lattice(args: argparse.Namespace) -> int:
    from pamflow.geometry import build_lattice
    from pamflow.lattice_files import write_lattice

    boxes = None
    if args.box:
        boxes = [((b[0], b[1], b[2]), (b[3], b[4], b[5])) for b in args.box]
    trim = None
    if args.trim:
        vals = [to_si(v, "length", "--trim") for v in args.trim]
        trim = (tuple(vals[:3]), tuple(vals[3:]))
    edge = (
        None
        if args.edge_length in (None, "auto")
        else to_si(args.edge_length, "length", "--edge-length")
    )
    lattice = build_lattice(
        args.topology,
        to_si(args.R, "length", "--R"),
        to_si(args.d, "length", "--d"),
        cells=tuple(args.cells) if args.cells else None,
        boxes=boxes,
        trim=trim,
        edge_length=edge,
    )
    report = write_lattice(
        lattice,
        args.points,
        to_si(args.mass, "mass", "--mass"),
        Path(args.out),
        to_si(args.floor_gap, "length", "--floor-gap"),
        title=f"{args.topology} lattice",
    )
    print(json.dumps({k: report[k] for k in ("rings", "edges", "links_per_ring")}, indent=1))
    print(f"wrote {args.out}/lattice.data, rings.csv, topology.json, lattice.png")
    return 0


def _check_config(args: argparse.Namespace) -> int:
    """The scenes, then the sweeps' runs (convergence, charge_map): a bad sweep value
    (e.g. a d/R beyond the net's limit) fails here, as it would before any job."""
    from pamflow.config import load_config_file, load_config_files
    from pamflow.sweep import all_sweep_scenes

    scenes = load_config_file(*args.config)
    for name, scene in scenes.items():
        print(f"{name}: {scene.lattice.topology}, stages {' -> '.join(scene.stages)}")
    sweeps = all_sweep_scenes(load_config_files(*args.config))
    for prefix, section in (("conv_", "convergence"), ("cmap_", "charge_map")):
        runs = [n for n in sweeps if n.startswith(prefix)]
        if runs:
            print(f"{section}: {len(runs)} runs (planned sizes included)")
    return 0


def _status(args: argparse.Namespace) -> int:
    from pamflow.status import WORKFLOW, format_table, status

    rows = status(Path(args.directory), args.configfile,
                  Path(args.snakefile) if args.snakefile else WORKFLOW, args.stale_after,
                  args.target)
    print(format_table(rows))
    return 0


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pamflow", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build-lattice", help="build and verify a ring lattice")
    b.add_argument("--topology", required=True, choices=["J4", "T6"])
    b.add_argument("--cells", type=int, nargs=3, metavar=("NX", "NY", "NZ"))
    b.add_argument(
        "--box",
        type=int,
        nargs=6,
        action="append",
        metavar=("X0", "Y0", "Z0", "X1", "Y1", "Z1"),
        help="a cell box (half-open); repeat for a union (T-shape, ladder)",
    )
    b.add_argument(
        "--trim",
        nargs=6,
        metavar=("XLO", "YLO", "ZLO", "XHI", "YHI", "ZHI"),
        help="keep rings whose centres lie in this box (lengths with units)",
    )
    b.add_argument("--R", required=True, help="inner ring radius, e.g. 2.68mm")
    b.add_argument("--d", required=True, help="tube thickness, e.g. 0.80mm")
    b.add_argument("--points", type=int, required=True, help="surface points per ring")
    b.add_argument("--mass", default="10 g", help="mass of one ring (default 10 g)")
    b.add_argument("--edge-length", default="auto", help="linked-centre distance or 'auto'")
    b.add_argument(
        "--floor-gap",
        default="0.89 mm",
        help="lowest point above z = 0 (default 0.89 mm, the paper's wall sigma)",
    )
    b.add_argument("--out", required=True, help="output folder")
    b.set_defaults(func=_build_lattice)
    c = sub.add_parser("check-config", help="validate a config and list its scenes' stages")
    c.add_argument("config", nargs="+", help="config file(s), merged in order as "
                   "snakemake --configfile merges them")
    c.set_defaults(func=_check_config)
    s = sub.add_parser("status", help="scene x stage: done, running, failed, out of date, "
                       "not started (Snakemake's --summary decides what would rerun)")
    s.add_argument("--configfile", nargs="+", help="the run's config file(s), in the order "
                   "given to snakemake (default: config/config.yaml in the directory, like the "
                   "workflow)")
    s.add_argument("--directory", "-d", default=".", help="the run's working directory "
                   "(results/, logs/, .snakemake/; default: here)")
    s.add_argument("--snakefile", help="the workflow (default: pamflow's workflow/Snakefile)")
    s.add_argument("--stale-after", type=float, default=None, metavar="SECONDS",
                   help="a stage without run.json whose log and files were written within this "
                   "many seconds is running, older is stopped (default: 4 progress intervals, "
                   "at least 120 s)")
    s.add_argument("target", nargs="?", default=None,
                   help="a sweep target whose runs to show (convergence, charge_map, or their "
                   "_planned); default: the config's scenes")
    s.set_defaults(func=_status)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.command == "build-lattice" and not (args.cells or args.box or args.trim):
        parser().error("give --cells, --box or --trim")
    try:
        return args.func(args)
    except PamflowError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:  # GeometryError is a ValueError with a readable message
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
