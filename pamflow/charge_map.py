"""The d/R x charge stiffening map: which runs a config's `charge_map` section asks for.

The paper's closing conjecture (smaller d/R stiffens more under charge) compares two
topologies at two d/R and one charge each. The map sweeps, per topology, the tube thickness
d at a fixed ring radius R, sample size and mass, and the charge, each point with
replicas; every run is an ordinary scene `cmap_<topology>_<cells>_dR<d/R>_G<group>_r<k>`.

Comparable across d/R, by construction:

* **Similar rings.** Only d/R changes the ring's shape. The contact sigma keeps the reference
  scene's sigma/d (the paper's Fig. 3 rings both have sigma/d ~ 1.4), the contact epsilon its
  epsilon/sigma (the contact's force scale, so the weight over it, m g sigma / epsilon, is
  the reference's at every d/R), and the surface points its spacing/sigma (the bumps of the
  surface, README "Accuracy and cost": points are geometry), so the number of points grows
  as Rm/d at small d/R. The walls (the loading apparatus), mass, R, damping and protocol stay
  as the reference scene has them.
* **One charge group.** The charge axis is the Coulomb push between two neighbouring
  (linked) rings at their centre spacing L over a ring's weight,
  G = Q^2 / (4 pi eps0 L^2) / (m g), with Q the charge per ring. L = (L/Rm) Rm, Rm = R + d/2,
  so at equal G a thicker ring carries a little more charge. Every d/R sees the same G
  values (`groups`, plus G = 0, the uncharged twin); the table gives Q in coulombs beside G.

The limit of d/R is the net's with the contact's shell: pamflow refuses linked rings whose
surfaces start closer than START_GAP x sigma (pamflow.config), and the best centreline
clearance is c Rm (c = 0.586 J4, 0.423 T6, pamflow.geometry.best_edge_ratio), so at
sigma = k d the largest d/R is c / (1 + START_GAP k - c/2) (0.321 J4, 0.226 T6 at the
paper's k); the tube-overlap limit c / (1 - c/2) (0.828, 0.536) is its k -> 0 end.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from typing import Any

from pamflow.errors import ConfigError
from pamflow.scene import Scene
from pamflow.sweep import point_raw, sweep_scenes

ROLES = ("uncharged", "charged")


def coulomb_group(charge: float, spacing: float, mass: float, g: float) -> float:
    """G = Q^2 / (4 pi eps0 L^2) / (m g): the Coulomb push between two rings of charge Q
    (C) at centre spacing L (m) over the weight of one ring of mass m (kg)."""
    from pamflow.electrostatics import COULOMB_K

    return COULOMB_K * charge**2 / spacing**2 / (mass * g)


def charge_for_group(group: float, spacing: float, mass: float, g: float) -> float:
    """The charge per ring Q (C) whose group at spacing L is `group` (the inverse of
    coulomb_group)."""
    from pamflow.electrostatics import COULOMB_K

    return spacing * math.sqrt(group * mass * g / COULOMB_K)


def d_over_R_limit(topology: str, sigma_over_d: float) -> float:
    """Largest d/R at which linked rings start at least START_GAP x sigma apart, with
    sigma = sigma_over_d x d, at the clearance-maximising edge length (module docstring)."""
    from pamflow.config import START_GAP
    from pamflow.geometry import best_edge_ratio

    c = best_edge_ratio(topology)[1]
    return c / (1.0 + START_GAP * sigma_over_d - c / 2.0)


def label(value: float) -> str:
    """A number as a name part: 0.3 -> 0p3, 2 -> 2 (scene names allow no dots)."""
    return f"{value:g}".replace(".", "p").replace("-", "m")


def point_name(topology: str, cells: list[int], d_over_R: float, group: float) -> str:
    """The (config) scene of one map point: its replicas are <name>_r1 ..."""
    size = "x".join(str(int(c)) for c in cells)
    return f"cmap_{topology}_{size}_dR{label(d_over_R)}_G{label(group)}"


def _reference(spec: Mapping[str, Any], topology: str, where: str) -> Scene:
    """The reference scene of a topology (its cells, R, d, sigma, points, mass, g in SI)."""
    from pamflow.config import load_scenes

    lattice = spec["scene"].get("lattice", {})
    if lattice.get("topology", topology) != topology:
        raise ConfigError(f"{where}.scene.lattice.topology",
                          f"is {lattice['topology']!r} under the {topology} key")
    if lattice.get("edge_length", "auto") != "auto":
        raise ConfigError(f"{where}.scene.lattice.edge_length",
                          "the map varies d at the clearance-maximising spacing: leave it auto")
    if "charge" in spec["scene"].get("effects", {}):
        raise ConfigError(f"{where}.scene.effects.charge",
                          "the reference scene is uncharged: the map sets the charge")
    try:
        ref = load_scenes({"scenes": {"reference": {**spec["scene"], "replicas": 1}}})
    except ConfigError as exc:
        raise ConfigError(f"{where}.scene.{exc.key.removeprefix('scenes.reference.')}",
                          exc.reason) from None
    scene = ref["reference"]
    if "compression" not in scene.protocols:
        raise ConfigError(f"{where}.scene.protocols",
                          "the map compares compression moduli: give a compression")
    if scene.gravity is None:
        raise ConfigError(f"{where}.scene.effects.gravity",
                          "the charge group compares the Coulomb push with a ring's weight: "
                          "the map needs gravity")
    return scene


def _grid(config: Mapping[str, Any]) -> tuple[Mapping[str, Any], list[float]]:
    """The section with its schema defaults, and its groups with G = 0 first."""
    from pamflow.config import validate

    section = validate(config)["charge_map"]
    groups = [float(x) for x in section["groups"]]
    if len(set(groups)) != len(groups):
        raise ConfigError("charge_map.groups", f"values repeat: {groups}")
    return section, [0.0, *sorted(groups)]


def charge_map_points(config: Mapping[str, Any], planned: bool = False
                      ) -> list[dict[str, Any]]:
    """Every point of the map (planned: at the planned sizes instead), uncharged first per
    d/R: topology, cells, d/R, group G, role, scene, and the point's physical values in SI
    (d, sigma, points, charge per ring Q, spacing L, mass, g)."""
    if not config.get("charge_map"):
        return []
    from pamflow.geometry import best_edge_ratio, mean_point_spacing
    from pamflow.geometry.torus import torus_area

    section, groups = _grid(config)
    out = []
    for topology, spec in section["topologies"].items():
        where = f"charge_map.topologies.{topology}"
        ref = _reference(spec, topology, where)
        lat = ref.lattice
        cells = list(spec.get("planned_cells") or []) if planned else list(lat.cells or [])
        if planned and not cells:
            continue
        k = ref.contact.sigma / lat.d
        spacing_over_sigma = mean_point_spacing(lat.R, lat.d, lat.points) / ref.contact.sigma
        limit = d_over_R_limit(topology, k)
        values = [float(x) for x in spec["d_over_R"]]
        for i, x in enumerate(values):
            if not 0.0 < x <= limit:
                raise ConfigError(
                    f"{where}.d_over_R.{i}",
                    f"d/R = {x:g} is outside (0, {limit:.4f}]: at sigma/d = {k:.3g} (the "
                    f"reference scene's) linked {topology} rings would start closer than the "
                    f"refusal gap (the tube-overlap limit is "
                    f"{d_over_R_limit(topology, 0.0):.3f} only as sigma -> 0)")
        if len(set(values)) != len(values):
            raise ConfigError(f"{where}.d_over_R", f"values repeat: {values}")
        assert ref.gravity is not None  # _reference refuses a map without gravity
        for x in sorted(values):
            d = x * lat.R
            sigma = k * d
            epsilon = ref.contact.epsilon * sigma / ref.contact.sigma
            points = math.ceil(torus_area(lat.R, d) / (spacing_over_sigma * sigma) ** 2 - 1e-9)
            spacing = best_edge_ratio(topology)[0] * (lat.R + d / 2.0)
            for group in groups:
                q = charge_for_group(group, spacing, lat.mass, ref.gravity.g)
                out.append({"topology": topology, "cells": cells, "d_over_R": x,
                            "group": group, "role": "charged" if group > 0 else "uncharged",
                            "scene": point_name(topology, cells, x, group),
                            "uncharged_scene": point_name(topology, cells, x, 0.0),
                            "d_m": d, "sigma_m": sigma, "epsilon_J": epsilon,
                            "points": points,
                            "charge_C": q, "spacing_m": spacing, "mass_kg": lat.mass,
                            "g_m_s2": ref.gravity.g})
    return out


def charge_map_scenes(config: Mapping[str, Any], planned: bool = True) -> dict[str, Scene]:
    """Every run of the map (with `planned`, the planned sizes too), by name."""
    section = config.get("charge_map")
    if not section:
        return {}
    section = _grid(config)[0]
    raws: dict[str, Any] = {}
    runs = [(p, section["replicas"]) for p in charge_map_points(config)]
    if planned:
        runs += [(p, section["planned_replicas"]) for p in charge_map_points(config, True)]
    for point, replicas in runs:
        spec = section["topologies"][point["topology"]]
        settings = {"lattice.cells": point["cells"], "lattice.d": f"{point['d_m']!r} m",
                    "lattice.points": point["points"],
                    "effects.contact.sigma": f"{point['sigma_m']!r} m",
                    "effects.contact.epsilon": f"{point['epsilon_J']!r} J"}
        charge = None
        if point["role"] == "charged":
            charge = {**section["charge"], **spec.get("charge", {}),
                      "amount": f"{point['charge_C']!r} C", "per": "ring"}
        raws[point["scene"]] = point_raw(_with_contact(spec["scene"]), replicas,
                                         f"charge_map.topologies.{point['topology']}",
                                         settings, charge)
    scenes = sweep_scenes(config, raws)
    _check_applied(scenes, runs)
    return scenes


def _with_contact(scene: Mapping[str, Any]) -> dict[str, Any]:
    """The reference scene with its default effects written out: a setting never switches an
    effect on (pamflow.settings), so an implicit contact would keep its default sigma."""
    raw = copy.deepcopy(dict(scene))
    effects = raw.setdefault("effects", {"contact": {}, "gravity": {}})
    effects.setdefault("contact", {})
    return raw


def _check_applied(scenes: Mapping[str, Scene], runs: list[tuple[dict[str, Any], int]]
                   ) -> None:
    """Every run has its point's d, sigma, epsilon, points and charge (a value the map
    computed but the scene did not take would make the table lie)."""
    for point, _ in runs:
        scene = next(s for s in scenes.values() if s.ensemble_name == point["scene"])
        got = (scene.lattice.d, scene.contact.sigma, scene.contact.epsilon,
               scene.lattice.points, scene.charge.amount if scene.charge else 0.0)
        want = (point["d_m"], point["sigma_m"], point["epsilon_J"], point["points"],
                point["charge_C"])
        if not all(math.isclose(a, b, rel_tol=1e-9) for a, b in zip(got, want, strict=True)):
            raise ConfigError(f"charge_map.topologies.{point['topology']}.scene",
                              f"run {point['scene']} has d, sigma, epsilon, points, Q = {got}, "
                              f"not the map's {want}")
