"""Convergence in sample size: which runs a config's `convergence` section asks for.

Per topology one scene (the paper's Fig. 3 rings) is built at growing sizes, uncharged and
charged, each with replicas; every run is an ordinary scene (conv_<topology>_<size>_<role>
_r<k>) run by the ordinary rules, so the sizes run side by side locally and as separate jobs
under SLURM. With a topology's `quasistatic` spec its points also run quasi-statically
(conv_<topology>_<size>_<role>_qs_r<k>: the same lattice and settle, so it shares the settle
of the rate run; the compression relaxed at each strain increment, so drag and inertia are
out of the stress). `sizes` run with the `convergence` target; `planned_sizes` only with
`convergence_planned` (plan them with `snakemake convergence_planned -n`, or under SLURM).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pamflow.scene import Scene
from pamflow.sweep import point_raw, sweep_scenes

ROLES = ("uncharged", "charged")
PROTOCOLS = ("rate", "quasistatic")  # the scene's own compression rate; relaxed increments


def size_label(cells: list[int]) -> str:
    return "x".join(str(int(c)) for c in cells)


def point_name(topology: str, cells: list[int], role: str, protocol: str = "rate") -> str:
    """The (config) scene of one convergence point: its replicas are <name>_r1 ..."""
    qs = "_qs" if protocol == "quasistatic" else ""
    return f"conv_{topology}_{size_label(cells)}_{role}{qs}"


def convergence_points(config: Mapping[str, Any], planned: bool = False
                       ) -> list[dict[str, Any]]:
    """(topology, cells, role, protocol, scene) of every point; `planned` adds the planned
    sizes; protocol `quasistatic` only where the section has a `quasistatic` spec."""
    section = config.get("convergence")
    if not section:
        return []
    points = []
    for topology, spec in section["topologies"].items():
        protocols = PROTOCOLS if spec.get("quasistatic") else PROTOCOLS[:1]
        sizes = list(spec["sizes"]) + (list(spec.get("planned_sizes", [])) if planned else [])
        for cells in sizes:
            for protocol in protocols:
                for role in ROLES:
                    points.append({"topology": topology, "cells": list(cells), "role": role,
                                   "protocol": protocol,
                                   "scene": point_name(topology, cells, role, protocol)})
    return points


def convergence_scenes(config: Mapping[str, Any], planned: bool = True) -> dict[str, Scene]:
    """Every run of the section (validated like any scene, presets applied), by name."""
    section = config.get("convergence")
    if not section:
        return {}
    raws: dict[str, Any] = {}
    for point in convergence_points(config, planned):
        spec = section["topologies"][point["topology"]]
        charge = spec.get("charge", section["charge"]) if point["role"] == "charged" else None
        settings: dict[str, Any] = {"lattice.cells": point["cells"]}
        if point["protocol"] == "quasistatic":
            qs = spec["quasistatic"]
            settings["protocols.compression.quasistatic"] = qs["relax"]
            if "strain" in qs:
                settings["protocols.compression.strain"] = qs["strain"]
        raws[point["scene"]] = point_raw(
            spec["scene"], section.get("replicas", 3),
            f"convergence.topologies.{point['topology']}", settings, charge)
    return sweep_scenes(config, raws)
