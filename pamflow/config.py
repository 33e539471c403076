"""Read, validate and convert the workflow config into `Scene` objects.

Two layers, both run before any job starts:
1. the JSON schema (workflow/schemas/config.schema.yaml) checks structure, types and fills
   defaults, naming the key that is wrong;
2. `scene_from_config` parses units (pint) and checks physics: sizes > 0, strain < 1,
   timestep > 0 and well below the damping time, d/R within the net's limit.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import replace
from functools import lru_cache
from pathlib import Path
from typing import Any

import jsonschema
import numpy as np
import yaml

from pamflow.errors import ConfigError, PamflowError
from pamflow.scene import (
    PREPARATION_STAGES,
    ActuationSpec,
    ChargeSpec,
    ChargingSpec,
    CompressionSpec,
    ContactSpec,
    Dynamics,
    GravitySpec,
    HealthSpec,
    LatticeSpec,
    Protocol,
    QuasistaticSpec,
    Scene,
    SettleSpec,
    ShearSpec,
    SoftFloorSpec,
    drift_ke,
)
from pamflow.units import to_si

REPO_ROOT = Path(__file__).resolve().parent.parent
SCHEMA_PATH = REPO_ROOT / "workflow" / "schemas" / "config.schema.yaml"

# Langevin damping is unstable when TDAMP approaches the timestep (DESIGN.md §9).
MIN_DAMPING_OVER_TIMESTEP = 5.0
VERLET_LIMIT = 2.0  # omega * dt of the stiffest contact (see contact_omega)


def load_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML config, turning a syntax error into a ConfigError with the line."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise ConfigError(str(path), f"malformed YAML{where}: {exc}") from None
    if not isinstance(data, dict):
        raise ConfigError(str(path), "the config must be a mapping with a 'scenes' key")
    return data


@lru_cache(maxsize=1)
def _schema() -> dict[str, Any]:
    """The workflow's schema, which the package reads from the clone it is installed from
    (the catalog and Snakemake's validate want it in workflow/schemas, not in the package)."""
    if not SCHEMA_PATH.exists():
        raise PamflowError(f"the config schema {SCHEMA_PATH} is missing: install pamflow from "
                           "a clone of its repository (pip install -e <clone>), which holds "
                           "the workflow beside the package")
    return yaml.safe_load(SCHEMA_PATH.read_text())


@lru_cache(maxsize=1)
def _validator() -> jsonschema.Draft202012Validator:
    """One default-filling validator per process (a study validates each of its runs)."""
    schema = _schema()
    return _default_setting_validator(schema)(schema)


def _wants_integer(schema: Any, root: Mapping[str, Any] | None = None) -> bool:
    """Whether a (sub)schema asks for an integer (type integer, or one branch of oneOf/anyOf),
    following a local `$ref` ("#/$defs/...") into `root`."""
    if not isinstance(schema, dict):
        return False
    ref = schema.get("$ref")
    if isinstance(ref, str) and ref.startswith("#/") and root is not None:
        target: Any = root
        for part in ref[2:].split("/"):
            target = target.get(part, {}) if isinstance(target, dict) else {}
        if _wants_integer(target, root):
            return True
    t = schema.get("type")
    if t == "integer" or (isinstance(t, list) and "integer" in t):
        return True
    return any(_wants_integer(s, root)
               for s in [*schema.get("oneOf", []), *schema.get("anyOf", [])])


def _integral_float(value: Any) -> bool:
    return isinstance(value, float) and value.is_integer()


def _default_setting_validator(root: Mapping[str, Any]) -> type:
    """A Draft 2020-12 validator that fills `default`s (copied, never shared) and casts the
    integral floats of integer keys to int (50.0 -> 50: JSON Schema's integer type admits
    50.0, LAMMPS does not; 50.5 fails the type check, naming the key); `root` is the schema
    whose local `$ref`s an integer key may point through."""
    base = jsonschema.Draft202012Validator
    validate_properties = base.VALIDATORS["properties"]
    validate_items = base.VALIDATORS["items"]

    def set_defaults(validator, properties, instance, schema):  # type: ignore[no-untyped-def]
        if isinstance(instance, dict):
            for prop, sub in properties.items():
                if isinstance(sub, dict) and "default" in sub:
                    instance.setdefault(prop, copy.deepcopy(sub["default"]))
        yield from validate_properties(validator, properties, instance, schema)
        if isinstance(instance, dict):
            for prop, sub in properties.items():
                if (_wants_integer(sub, root)
                        and _integral_float(instance.get(prop))):
                    instance[prop] = int(instance[prop])

    def cast_items(validator, items, instance, schema):  # type: ignore[no-untyped-def]
        yield from validate_items(validator, items, instance, schema)
        if isinstance(instance, list) and _wants_integer(items, root):
            instance[:] = [int(v) if _integral_float(v) else v for v in instance]

    return jsonschema.validators.extend(base, {"properties": set_defaults, "items": cast_items})


def validate(config: Mapping[str, Any]) -> dict[str, Any]:
    """Return a validated deep copy of `config` with its scenes' bases resolved
    (`pamflow.settings.expand_bases`) and defaults filled in."""
    from pamflow.settings import expand_bases

    data = copy.deepcopy(expand_bases(config))
    errors = sorted(_validator().iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        err = min(errors, key=lambda e: len(e.absolute_path))
        err = _deepest(err)
        key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
        raise ConfigError(key, err.message)
    return data


def _deepest(err: jsonschema.ValidationError) -> jsonschema.ValidationError:
    """For oneOf/anyOf-style errors, the most specific cause is the useful one."""
    while err.context:
        err = max(err.context, key=lambda e: len(e.absolute_path))
    return err


def _check_positive(value: float, key: str) -> float:
    if not value > 0:
        raise ConfigError(key, f"must be > 0, got {value:g} (SI)")
    return value


def _q(section: Mapping[str, Any], name: str, dimension: str, prefix: str) -> float:
    return to_si(section[name], dimension, f"{prefix}.{name}")


def _qpos(section: Mapping[str, Any], name: str, dimension: str, prefix: str) -> float:
    return _check_positive(_q(section, name, dimension, prefix), f"{prefix}.{name}")


def _lattice(raw: Mapping[str, Any], p: str) -> LatticeSpec:
    shape_keys = [k for k in ("cells", "boxes", "trim") if k in raw]
    if not shape_keys:
        raise ConfigError(p, "give the shape: 'cells', 'boxes' or 'trim'")
    if "cells" in raw and "boxes" in raw:
        raise ConfigError(f"{p}.boxes", "give either 'cells' or 'boxes', not both")
    boxes = None
    if "boxes" in raw:
        boxes = []
        for i, (lo, hi) in enumerate(raw["boxes"]):
            if any(h <= lo_ for lo_, h in zip(lo, hi, strict=True)):
                raise ConfigError(f"{p}.boxes.{i}", f"empty box {lo} .. {hi} (need hi > lo)")
            boxes.append((tuple(lo), tuple(hi)))
        boxes = tuple(boxes)
    trim = None
    if "trim" in raw:
        lo = tuple(to_si(v, "length", f"{p}.trim.lo.{i}") for i, v in enumerate(raw["trim"]["lo"]))
        hi = tuple(to_si(v, "length", f"{p}.trim.hi.{i}") for i, v in enumerate(raw["trim"]["hi"]))
        if any(h <= lo_ for lo_, h in zip(lo, hi, strict=True)):
            raise ConfigError(f"{p}.trim", "need hi > lo in every direction")
        trim = (lo, hi)
    edge = raw.get("edge_length", "auto")
    edge_length = None if edge == "auto" else _qpos(raw, "edge_length", "length", p)
    floor_gap = _qpos(raw, "floor_gap", "length", p) if "floor_gap" in raw else None
    return LatticeSpec(
        topology=raw["topology"],
        R=_qpos(raw, "R", "length", p),
        d=_qpos(raw, "d", "length", p),
        points=int(raw["points"]),
        mass=_qpos(raw, "mass", "mass", p),
        cells=tuple(raw["cells"]) if "cells" in raw else None,
        boxes=boxes,
        trim=trim,
        edge_length=edge_length,
        floor_gap=floor_gap,
    )


START_GAP = 0.8  # smallest initial surface gap between linked rings, in units of sigma


def _check_geometry(lat: LatticeSpec, contact: ContactSpec, p: str) -> None:
    """Refuse geometries the builder would refuse, but now, before any job runs."""
    from pamflow.geometry import max_d_over_R, mean_point_spacing

    limit = max_d_over_R(lat.topology)
    if lat.edge_length is None and lat.d / lat.R >= limit:
        raise ConfigError(
            f"{p}.d",
            f"d/R = {lat.d / lat.R:.3f} exceeds the {lat.topology} limit {limit:.3f}: "
            "neighbouring tubes would overlap",
        )
    spacing = mean_point_spacing(lat.R, lat.d, lat.points)
    if spacing > 2.0 * contact.sigma:
        raise ConfigError(
            f"{p}.points",
            f"{lat.points} points per ring are {spacing * 1e3:.3g} mm apart, more than twice "
            f"the contact sigma ({contact.sigma * 1e3:.3g} mm): rings could pass through "
            "each other; use more points or a larger sigma",
        )
    # Points of distinct rings start at least the surface gap apart. Closer than
    # START_GAP * sigma the overlap energy per point pair exceeds ~10 eps (wca), i.e. a ring
    # starts with m/s speeds and the first steps blow the lattice apart.
    from pamflow.geometry.spacing import best_edge_ratio, net_clearance
    from pamflow.geometry.torus import centreline_radius

    Rm = centreline_radius(lat.R, lat.d)
    ratio = best_edge_ratio(lat.topology)[0] if lat.edge_length is None else lat.edge_length / Rm
    gap = net_clearance(lat.topology, ratio) * Rm - lat.d
    if gap < START_GAP * contact.sigma:
        raise ConfigError(
            f"{p}.d",
            f"linked rings start with surfaces {gap * 1e3:.3g} mm apart, less than "
            f"{START_GAP:g} x sigma = {START_GAP * contact.sigma * 1e3:.3g} mm: the contacts "
            "would start deeply overlapped and blow the lattice apart; use a smaller d or sigma",
        )


# Sites per ring for `n_sites: auto`: the fewest whose RMS per-ring torque error against the
# points model stays below 0.5 % in the settled Fig. 3 samples, the state charges come on in
# (README "Charge models"; benchmarks/charge_model_errors.py --settled): J4 0.25 % at 14
# (0.47 % at 13, 0.75 % at 12), T6 0.37 % at 24 (0.48 % at 22, 1.1 % at 18); force <= 0.03 %.
AUTO_SITES = {"J4": 14, "T6": 24}


def _n_sites(q: Mapping[str, Any], topology: str) -> int:
    if q["model"] != "sites":
        return 0
    n = q.get("n_sites", "auto")
    return AUTO_SITES[topology] if n == "auto" else int(n)


def _actuation(spec: Mapping[str, Any], pp: str, charged: bool) -> ActuationSpec:
    if not charged:
        raise ConfigError(pp, "an actuation needs effects.charge (it switches the charges on)")
    return ActuationSpec(
        duration=_qpos(spec, "duration", "time", pp),
        damping=_qpos(spec, "damping", "time", pp) if "damping" in spec else None,
        timestep=_qpos(spec, "timestep", "time", pp) if "timestep" in spec else None,
        output_every=spec["output_every"],
        dump_every=spec["dump_every"],
        fraction=float(spec["fraction"]),
    )


def _quasistatic(spec: Mapping[str, Any], pp: str, output_every: int, mass: float,
                 gravity: GravitySpec | None, loading_damping: float) -> QuasistaticSpec:
    """The increments and their rest threshold (the settle's rules, at the hold's TDAMP)."""
    damping = _qpos(spec, "damping", "time", pp) if "damping" in spec else None
    return QuasistaticSpec(
        increments=int(spec["increments"]),
        ke_per_ring=_rest_threshold(spec, pp, mass, gravity,
                                    damping if damping is not None else loading_damping),
        calm_checks=int(spec["calm_checks"]),
        check_every=int(spec.get("check_every", output_every)),
        max_steps=int(spec["max_steps"]),
        damping=damping,
        residual_force=float(spec["residual_force"]) if "residual_force" in spec else None,
    )


DEFAULT_KE_PER_RING = "1e-10 J"


def _rest_threshold(s: Mapping[str, Any], sp: str, mass: float, gravity: GravitySpec | None,
                    damping: float) -> float:
    """A rest threshold, KE per ring (J), of a settle, charge relax or quasi-static hold:
    given, or from `residual_force` f.

    Under Langevin drag a ring that is still pushed by a net force F drifts at F TDAMP / m,
    so a fixed KE threshold means a residual force that grows as 1/TDAMP: 1e-10 J on a 10 g
    ring leaves 14 % of its weight unbalanced at TDAMP 100 us and 0.14 % at 10 ms (and at
    10 us the settle stops at once). `residual_force` fixes the force instead: KE < 1/2 m
    (f g TDAMP)^2."""
    if "residual_force" not in s:
        return _qpos({"ke_per_ring": s.get("ke_per_ring", DEFAULT_KE_PER_RING)},
                     "ke_per_ring", "energy", sp)
    if "ke_per_ring" in s:
        raise ConfigError(f"{sp}.residual_force", "give ke_per_ring or residual_force, not "
                                                  "both (each sets the rest threshold)")
    if gravity is None:
        raise ConfigError(f"{sp}.residual_force", "is a fraction of the ring's weight and the "
                                                  "scene has no gravity; give ke_per_ring")
    return drift_ke(mass, float(s["residual_force"]), gravity.g, damping)


def _charging(c: Mapping[str, Any], cp: str, mass: float, gravity: GravitySpec | None,
              settle: SettleSpec) -> ChargingSpec:
    """The charge stage's step limits, its own drag time and check interval if given, and its
    own rest threshold if given (same rules as the settle's, at the relax's damping; without
    one, Scene.rest_threshold holds the settle's criterion at that damping)."""
    damping = _qpos(c, "damping", "time", cp) if "damping" in c else None
    own = "residual_force" in c or "ke_per_ring" in c
    tdamp = damping if damping is not None else settle.damping
    return ChargingSpec(
        steps=c["steps"], max_steps=c["max_steps"],
        ke_per_ring=_rest_threshold(c, cp, mass, gravity, tdamp) if own else None,
        residual_force=float(c["residual_force"]) if "residual_force" in c else None,
        damping=damping, check_every=c.get("check_every"))


def _contact(effects: Mapping[str, Any], p: str) -> ContactSpec:
    """The contact law, which every scene needs (rings must not interpenetrate)."""
    if "contact" not in effects:
        raise ConfigError(
            f"{p}.effects", "every scene needs 'contact' (rings must not interpenetrate)"
        )
    c = effects["contact"]
    cp = f"{p}.effects.contact"
    return ContactSpec(
        law=c["law"],
        epsilon=_qpos(c, "epsilon", "energy", cp),
        sigma=_qpos(c, "sigma", "length", cp),
        wall_epsilon=_qpos(c, "wall_epsilon", "energy", cp),
        wall_sigma=_qpos(c, "wall_sigma", "length", cp),
    )


def _gravity(effects: Mapping[str, Any], p: str) -> GravitySpec | None:
    """Gravity, or None when absent or g = 0 (a zero pull is no effect)."""
    if "gravity" not in effects:
        return None
    g = _q(effects["gravity"], "g", "acceleration", f"{p}.effects.gravity")
    if g < 0:
        raise ConfigError(f"{p}.effects.gravity.g", "must be >= 0 (it points down, -z)")
    return GravitySpec(g=g) if g > 0 else None


def _charge(effects: Mapping[str, Any], topology: str, p: str) -> ChargeSpec | None:
    """The charge effect, or None; a zero amount is refused (remove the effect instead)."""
    if "charge" not in effects:
        return None
    q = effects["charge"]
    qp = f"{p}.effects.charge"
    amount = _q(q, "amount", "charge", qp)
    if amount == 0:
        raise ConfigError(f"{qp}.amount", "is zero: remove the charge effect instead")
    ring_map = {}
    for k, v in q.get("ring_map", {}).items():
        try:
            ring_map[int(k)] = float(v)
        except ValueError:
            raise ConfigError(f"{qp}.ring_map.{k}", "ring ids are integers (1-based)") from None
    return ChargeSpec(
        model=q["model"],
        amount=amount,
        per=q["per"],
        cutoff=_qpos(q, "cutoff", "length", qp),
        ring_map=ring_map,
        n_sites=_n_sites(q, topology),
    )


def _dynamics(dyn: Mapping[str, Any], dp: str) -> Dynamics:
    """The integration settings of the protocols."""
    return Dynamics(
        timestep=_qpos(dyn, "timestep", "time", dp),
        damping=_qpos(dyn, "damping", "time", dp),
        seed=int(dyn["seed"]),
        neighbor_skin=_qpos(dyn, "neighbor_skin", "length", dp),
    )


def _settle(s: Mapping[str, Any], sp: str, mass: float, gravity: GravitySpec | None) -> SettleSpec:
    """The settle loop's settings; its rest threshold may depend on the ring's weight."""
    settle_damping = _qpos(s, "damping", "time", sp)
    settle = SettleSpec(
        damping=settle_damping,
        timestep=_qpos(s, "timestep", "time", sp) if "timestep" in s else None,
        contact_law=s.get("contact_law"),
        ke_per_ring=_rest_threshold(s, sp, mass, gravity, settle_damping),
        residual_force=float(s["residual_force"]) if "residual_force" in s else None,
        check_every=s["check_every"],
        calm_checks=s["calm_checks"],
        min_steps=s["min_steps"],
        max_steps=s["max_steps"],
        dump_every=s["dump_every"],
        soft_floor=_soft_floor(s["soft_floor"], f"{sp}.soft_floor") if "soft_floor" in s else None,
    )
    if settle.max_steps <= settle.min_steps:
        raise ConfigError(f"{sp}.max_steps", "must exceed settle.min_steps")
    return settle


def _soft_floor(f: Mapping[str, Any], fp: str) -> SoftFloorSpec:
    return SoftFloorSpec(wall_epsilon=_qpos(f, "wall_epsilon", "energy", fp),
                         timestep=_qpos(f, "timestep", "time", fp))


def _check_soft_floor(scene: Scene, p: str) -> None:
    """A soft floor must be softer than the floor, under a floor, and its timestep stable
    for the soft floor, the ring contacts and the settle's drag."""
    soft = scene.settle.soft_floor
    if soft is None:
        return
    fp = f"{p}.settle.soft_floor"
    if scene.gravity is None:
        raise ConfigError(fp, "a settle without gravity has no floor to soften")
    if soft.wall_epsilon >= scene.contact.wall_epsilon:
        raise ConfigError(f"{fp}.wall_epsilon", f"{soft.wall_epsilon:.3g} J is not softer than "
                          "the floor (effects.contact.wall_epsilon "
                          f"{scene.contact.wall_epsilon:.3g} J)")
    soft_scene = replace(scene, contact=replace(scene.contact, wall_epsilon=soft.wall_epsilon))
    _check_stable(soft.timestep, scene.settle.damping, contact_omega(soft_scene),
                  what="soft-floor settle", mass=scene.lattice.mass,
                  dt_key=f"{fp}.timestep", damping_key=f"{fp}.timestep",
                  softer={"wall": f"soft floor ({fp}.wall_epsilon)",
                          "ring": "contact (effects.contact.epsilon)"})


def _protocol(proto: str, spec: Mapping[str, Any], pp: str, charged: bool, mass: float,
              gravity: GravitySpec | None, loading_damping: float) -> Protocol:
    """One protocol's spec (actuation, compression or shear) from its config section."""
    if proto == "actuation":
        return _actuation(spec, pp, charged)
    if spec["strain"] >= 1:
        raise ConfigError(f"{pp}.strain", f"must be < 1 (a fraction), got {spec['strain']}")
    dt = _qpos(spec, "timestep", "time", pp) if "timestep" in spec else None
    common = dict(
        strain=float(spec["strain"]),
        rate=_qpos(spec, "rate", "speed", pp),
        timestep=dt,
        output_every=spec["output_every"],
        dump_every=spec["dump_every"],
    )
    if proto == "compression":
        qs = _quasistatic(spec["quasistatic"], f"{pp}.quasistatic", spec["output_every"],
                          mass, gravity, loading_damping) if "quasistatic" in spec else None
        return CompressionSpec(**common, quasistatic=qs)
    return ShearSpec(direction=spec["direction"], layer=spec["layer"],
                     to_failure=bool(spec["to_failure"]),
                     failure_margin=float(spec["failure_margin"]), **common)


def scene_from_config(name: str, raw: Mapping[str, Any]) -> Scene:
    """Build one Scene from its validated, default-filled config section."""
    p = f"scenes.{name}"
    effects = raw["effects"]
    contact = _contact(effects, p)
    gravity = _gravity(effects, p)
    charge = _charge(effects, raw["lattice"]["topology"], p)
    dynamics = _dynamics(raw["dynamics"], f"{p}.dynamics")
    lattice = _lattice(raw["lattice"], f"{p}.lattice")
    _check_geometry(lattice, contact, f"{p}.lattice")
    settle = _settle(raw["settle"], f"{p}.settle", lattice.mass, gravity)
    protocols: dict[str, Protocol] = {
        proto: _protocol(proto, spec, f"{p}.protocols.{proto}", charge is not None,
                         lattice.mass, gravity, dynamics.damping)
        for proto, spec in raw.get("protocols", {}).items()
    }
    scene = Scene(
        name=name,
        lattice=lattice,
        contact=contact,
        gravity=gravity,
        charge=charge,
        dynamics=dynamics,
        settle=settle,
        charging=_charging(raw["charging"], f"{p}.charging", lattice.mass, gravity, settle),
        protocols=protocols,
        paper=raw.get("paper"),
        health=HealthSpec(min_distance=float(raw["health"]["min_distance"]),
                          max_step=float(raw["health"]["max_step"]),
                          checkpoint_every=int(raw["health"]["checkpoint_every"])),
        description=raw.get("description", ""),
    )
    _check_timesteps(scene, p)
    _check_soft_floor(scene, p)
    return scene


def contact_omega(scene: Scene) -> dict[str, float]:
    """Angular frequency (rad/s) of a ring bouncing on the stiffest contacts, at r = sigma.

    The 12-power repulsion has stiffness k = 156 eps / sigma^2 there (both laws); a whole
    ring (mass m) on a wall gives omega = sqrt(k / m), two rings sqrt(2 k / m). Velocity
    Verlet is unstable for omega * dt > 2. Measured limits agree (TDAMP 10 ms, wall eps 1 J,
    10 g rings): tiny J4 cell stable at dt 12 us (omega dt 1.7), speed monitor trips at 15 us
    (2.1); J4 cube 10 us stable (1.4), 20 us fails; T6 cube (wall sigma 0.5 mm) 5 us stable
    (1.2), 10 us fails (2.5)."""
    c, m = scene.contact, scene.lattice.mass
    return {"wall": math.sqrt(156.0 * c.wall_epsilon / c.wall_sigma**2 / m),
            "ring": math.sqrt(2.0 * 156.0 * c.epsilon / c.sigma**2 / m)}


def _timestep_key(scene: Scene, stage: str, p: str) -> str:
    if stage in PREPARATION_STAGES:
        return f"{p}.settle.timestep" if scene.settle.timestep is not None else \
            f"{p}.dynamics.timestep"
    if getattr(scene.protocols[stage], "timestep", None) is not None:
        return f"{p}.protocols.{stage}.timestep"
    return f"{p}.dynamics.timestep"


def _check_stable(dt: float, damping: float, omega: Mapping[str, float], *, what: str,
                  mass: float, dt_key: str, damping_key: str, softer: Mapping[str, str]) -> None:
    """A timestep must keep the Langevin term (damping >= 5 dt) and velocity Verlet on every
    contact in `omega` (omega*dt < 2) stable; `softer` names, per contact, what to soften."""
    if damping < MIN_DAMPING_OVER_TIMESTEP * dt * (1 - 1e-9):
        raise ConfigError(
            damping_key,
            f"damping time {damping:.3g} s is less than {MIN_DAMPING_OVER_TIMESTEP:g} x the "
            f"{what} timestep {dt:.3g} s: the Langevin term is unstable there")
    for contact, w in omega.items():
        if w * dt >= VERLET_LIMIT:
            raise ConfigError(
                dt_key,
                f"the {what} timestep {dt:.3g} s is past the stability limit of the "
                f"{contact} contact: a {mass:.3g} kg ring on it oscillates at "
                f"omega = {w:.3g} rad/s and omega*dt = {w * dt:.2f} >= {VERLET_LIMIT:g}; "
                f"use dt < {VERLET_LIMIT / w:.3g} s or a softer {softer[contact]}")


def _check_timesteps(scene: Scene, p: str) -> None:
    omega = contact_omega(scene)
    softer = {"wall": "wall (effects.contact.wall_epsilon)",
              "ring": "contact (effects.contact.epsilon)"}
    for stage in scene.stages:
        own = stage not in PREPARATION_STAGES and \
            getattr(scene.protocols[stage], "damping", None) is not None
        damping_key = (f"{p}.charging.damping" if stage == "charge" and scene.charging
                       is not None and scene.charging.damping is not None else
                       f"{p}.settle.damping" if stage in PREPARATION_STAGES else
                       f"{p}.protocols.actuation.damping" if stage == "actuation" and own else
                       f"{p}.protocols.compression.quasistatic.damping" if stage == "compression"
                       and own else f"{p}.dynamics.damping")
        walls = scene.gravity is not None or stage == "compression"
        _check_stable(scene.timestep(stage), scene.damping(stage),
                      {k: w for k, w in omega.items() if k != "wall" or walls},
                      what=stage, mass=scene.lattice.mass,
                      dt_key=_timestep_key(scene, stage, p), damping_key=damping_key,
                      softer=softer)


def load_scenes(config: Mapping[str, Any]) -> dict[str, Scene]:
    """Validate the whole config and return its scenes by name (fails on the first error).

    Bases are resolved first (`validate`), then presets applied
    (`pamflow.settings.expand_presets`), so their values pass the same checks as
    hand-written ones."""
    from pamflow.settings import expand_presets

    data = validate(expand_presets(validate(config)))
    scenes: dict[str, Scene] = {}
    for name, raw in data["scenes"].items():
        for scene in replicas_of(scene_from_config(name, raw), raw["replicas"],
                                 raw["replica_jitter"]):
            if scene.name in scenes or scene.name in data["scenes"] and scene.name != name:
                raise ConfigError(f"scenes.{name}.replicas", f"replica '{scene.name}' has the "
                                  "name of another scene: rename one")
            scenes[scene.name] = scene
    check_figures(data, ensembles(scenes))
    return scenes


def replica_seed(seed: int, replica: int) -> int:
    """The lattice seed of replica `replica` (1-based) of a scene whose dynamics seed is
    `seed`: distinct for every pair, reproducible."""
    return int(np.random.SeedSequence([seed, replica]).generate_state(1)[0])


def replicas_of(scene: Scene, n: int, jitter: float) -> list[Scene]:
    """The scene itself (n = 1) or its n replicas <name>_r1 ... <name>_rn."""
    if n == 1:
        return [scene]
    return [replace(scene, name=f"{scene.name}_r{i}", ensemble=scene.name, replica=i,
                    lattice=replace(scene.lattice, replica_seed=replica_seed(
                        scene.dynamics.seed, i), replica_jitter=jitter))
            for i in range(1, n + 1)]


def ensembles(scenes: Mapping[str, Scene]) -> dict[str, list[Scene]]:
    """The scenes grouped by the config scene they realise (one each without replicas)."""
    out: dict[str, list[Scene]] = {}
    for scene in scenes.values():
        out.setdefault(scene.ensemble_name, []).append(scene)
    return out


def load_config_files(*paths: str | Path) -> dict[str, Any]:
    """The raw config of one or more files, each merged onto the ones before it as
    `snakemake --configfile a b` merges them (a scene's `base` may be in an earlier file)."""
    from pamflow.settings import merge

    data: dict[str, Any] = {}
    for path in paths:
        data = merge(data, load_yaml(path))
    return data


def load_config_file(*paths: str | Path) -> dict[str, Scene]:
    """The scenes of one or more config files, merged as `load_config_files` merges them."""
    return load_scenes(load_config_files(*paths))


def check_figures(data: Mapping[str, Any], ensembles: Mapping[str, list[Scene]]
                  ) -> dict[str, Any]:
    """The composite figures may only name (config) scenes that exist and run what the figure
    shows."""
    scenes = {name: members[0] for name, members in ensembles.items()}
    figures = data.get("figures", {})
    needs = {"figure2": ("compression", "shear"), "figure3": ("compression",)}
    for fig, spec in figures.items():
        for topology, ref in spec.items():
            names = ref.items() if isinstance(ref, dict) else [("", ref)]
            for role, name in names:
                key = ".".join(k for k in ("figures", fig, topology, role) if k)
                if name not in scenes:
                    raise ConfigError(key, f"no scene named '{name}' (scenes: "
                                           f"{', '.join(sorted(scenes))})")
                scene = scenes[name]
                if scene.lattice.topology != topology:
                    raise ConfigError(key, f"scene '{name}' is {scene.lattice.topology}, "
                                           f"not {topology}")
                for proto in needs[fig]:
                    if proto not in scene.protocols:
                        raise ConfigError(key, f"scene '{name}' has no {proto} protocol, "
                                               f"which {fig} shows")
                if role and scene.charged != (role == "charged"):
                    raise ConfigError(key, f"scene '{name}' is "
                                           f"{'charged' if scene.charged else 'uncharged'}")
    return figures
