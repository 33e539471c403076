"""A scene is one physical experiment: geometry, the effects it switches on, its protocols.

Everything here is in SI units (floats), already validated; `pamflow.config` builds scenes
from the YAML config. The stage chain and the generated LAMMPS decks read only these objects,
so what a scene does not list is never simulated.
"""

from __future__ import annotations

import math
import typing
from dataclasses import MISSING, dataclass, field, fields, is_dataclass, replace
from typing import Any

# Stage order of the chain; protocols run from the last preparation stage's restart.
PREPARATION_STAGES = ("equilibrate", "charge")
PROTOCOLS = ("compression", "shear", "actuation")
MECHANICAL = ("compression", "shear")  # loading cycles, analysed into stress-strain curves


@dataclass(frozen=True)
class LatticeSpec:
    topology: str
    R: float  # inner (hole) radius, m
    d: float  # tube thickness, m
    points: int  # surface points per ring
    mass: float  # mass of one ring, kg
    cells: tuple[int, int, int] | None = None
    boxes: tuple[tuple[tuple[int, int, int], tuple[int, int, int]], ...] | None = None
    trim: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None
    edge_length: float | None = None  # None: clearance-maximising
    floor_gap: float | None = None  # None: the wall sigma
    # a replica (pamflow.geometry.lattice.realise): None for the lattice as built
    replica_seed: int | None = None
    replica_jitter: float = 0.0  # fraction of half the smallest surface gap


@dataclass(frozen=True)
class ContactSpec:
    law: str | None  # "wca" (force-continuous) or "eq1" (the paper's); None in a lattice view
    epsilon: float | None  # J (None in a lattice view)
    sigma: float  # m
    wall_epsilon: float | None  # J (None in a lattice view)
    wall_sigma: float  # m


@dataclass(frozen=True)
class GravitySpec:
    g: float  # m/s^2, > 0


@dataclass(frozen=True)
class ChargeSpec:
    model: str  # "points" (every surface point charged) or "sites"
    amount: float  # C, per `per`
    per: str  # "point", "ring" or "total"
    cutoff: float  # m
    ring_map: dict[int, float] = field(default_factory=dict)  # 1-based ring id -> factor
    n_sites: int = 0  # charge sites per ring (model "sites"; 0 for "points")

    def ring_charge(self, points_per_ring: int, n_rings: int) -> float:
        """Charge of one ring (C) before its ring_map factor: `amount` per point, ring or
        the whole structure."""
        return {"point": self.amount * points_per_ring, "ring": self.amount,
                "total": self.amount / n_rings}[self.per]


@dataclass(frozen=True)
class Dynamics:
    timestep: float  # s
    damping: float  # Langevin TDAMP during loading, s
    seed: int
    neighbor_skin: float  # m


@dataclass(frozen=True)
class SoftFloorSpec:
    """A settle's first part: the floor wall softened to `wall_epsilon`, at a timestep
    only the soft floor allows; the settle then finishes at the true floor and timestep."""

    wall_epsilon: float  # J
    timestep: float  # s


@dataclass(frozen=True)
class SettleSpec:
    damping: float  # Langevin TDAMP while settling, s
    timestep: float | None  # None: dynamics.timestep
    ke_per_ring: float  # J
    check_every: int
    calm_checks: int
    min_steps: int
    max_steps: int
    dump_every: int
    contact_law: str | None = None  # None: the scene's contact law
    # the fraction of a ring's weight ke_per_ring was derived from (None: ke_per_ring given)
    residual_force: float | None = None
    soft_floor: SoftFloorSpec | None = None  # equilibrate: settle on a soft floor first


def drift_ke(mass: float, residual_force: float, g: float, damping: float) -> float:
    """KE (J) of a ring of `mass` that Langevin drag of time `damping` holds at the drift
    speed f g TDAMP, i.e. pushed by the fraction f = `residual_force` of its weight."""
    return 0.5 * mass * (residual_force * g * damping) ** 2


@dataclass(frozen=True)
class ChargingSpec:
    steps: int
    max_steps: int
    # the charged relax's own rest threshold (None: the settle's): KE per ring (J), and the
    # fraction of the weight it was derived from
    ke_per_ring: float | None = None
    residual_force: float | None = None
    # the charged relax's own drag time TDAMP, s (None: settle.damping); with it the rest
    # threshold is the settle's residual force at this damping unless the relax sets its own
    # (Scene.rest_threshold)
    damping: float | None = None
    # steps between the relax's KE checks (None: settle.check_every); its series and health
    # checks run every tenth of them
    check_every: int | None = None


@dataclass(frozen=True)
class QuasistaticSpec:
    """A compression in small strain steps, each relaxed before its state is sampled."""

    increments: int  # strain steps per leg
    ke_per_ring: float  # J: relaxed below this ...
    calm_checks: int  # ... for this many consecutive checks
    check_every: int  # steps between checks
    max_steps: int  # relaxation cap per increment: the stage fails past it
    damping: float | None = None  # Langevin TDAMP, s (None: dynamics.damping)
    residual_force: float | None = None  # the fraction of a ring's weight ke_per_ring is from


@dataclass(frozen=True)
class CompressionSpec:
    strain: float
    rate: float  # m/s
    timestep: float | None
    output_every: int
    dump_every: int
    quasistatic: QuasistaticSpec | None = None  # None: the continuous cycle

    @property
    def damping(self) -> float | None:
        """Langevin TDAMP of the stage, s (None: dynamics.damping)."""
        return self.quasistatic.damping if self.quasistatic is not None else None


@dataclass(frozen=True)
class ShearSpec:
    strain: float
    rate: float  # m/s
    direction: str
    layer: float  # fraction of the height held rigid at top and bottom
    timestep: float | None
    output_every: int
    dump_every: int
    to_failure: bool = False  # probe for the max sustainable strain first
    failure_margin: float = 0.9  # cycle amplitude / max sustainable strain


@dataclass(frozen=True)
class ActuationSpec:
    duration: float  # s of simulated time after the charges come on
    damping: float | None  # Langevin TDAMP, s (None: dynamics.damping)
    timestep: float | None
    output_every: int
    dump_every: int
    fraction: float = 0.9  # actuation time: time to this fraction of the final change


Protocol = CompressionSpec | ShearSpec | ActuationSpec


@dataclass(frozen=True)
class HealthSpec:
    min_distance: float  # fraction of the contact sigma
    max_step: float = 0.05  # fraction of sigma a point may move in one step
    checkpoint_every: int = 20000  # steps between alternating checkpoint restarts


@dataclass(frozen=True)
class Scene:
    name: str
    lattice: LatticeSpec
    contact: ContactSpec
    gravity: GravitySpec | None
    charge: ChargeSpec | None
    dynamics: Dynamics
    settle: SettleSpec | None  # None only in a stage view that does not read it
    charging: ChargingSpec | None  # (idem)
    protocols: dict[str, Protocol]
    health: HealthSpec | None = HealthSpec(min_distance=0.5)  # (idem)
    paper: str | None = None  # the paper figure this scene reproduces
    description: str = ""
    ensemble: str | None = None  # the config scene this replica realises (None: itself)
    replica: int | None = None  # 1-based replica number (None: a scene without replicas)

    @property
    def ensemble_name(self) -> str:
        """The config scene's name, shared by all its replicas (tables group by it)."""
        return self.ensemble or self.name

    @property
    def charged(self) -> bool:
        return self.charge is not None

    @property
    def preparation_stages(self) -> list[str]:
        """Stages before the protocols: equilibrate, then charge if the scene is charged and
        has a loading cycle (an actuation inserts the charges itself)."""
        charge = self.charged and any(p in self.protocols for p in MECHANICAL)
        return ["equilibrate", "charge"] if charge else ["equilibrate"]

    @property
    def stages(self) -> list[str]:
        return self.preparation_stages + [p for p in PROTOCOLS if p in self.protocols]

    def previous_stage(self, stage: str) -> str:
        """The stage whose restart `stage` starts from ('lattice' for the first one)."""
        if stage == "actuation":  # charges come on in the settled, uncharged structure
            return "equilibrate"
        if stage in PROTOCOLS:
            return self.preparation_stages[-1]
        i = self.preparation_stages.index(stage)
        return "lattice" if i == 0 else self.preparation_stages[i - 1]

    def for_stage(self, stage: str) -> Scene:
        """The scene as a stage simulates it: settle.contact_law, if set, replaces the
        contact law (pairs and walls) in the preparation stages."""
        law = self.settle.contact_law
        if stage in PREPARATION_STAGES and law is not None and law != self.contact.law:
            return replace(self, contact=replace(self.contact, law=law))
        return self

    def timestep(self, stage: str) -> float:
        if stage in PREPARATION_STAGES and self.settle.timestep is not None:
            return self.settle.timestep
        spec = self.protocols.get(stage)
        dt = getattr(spec, "timestep", None) if spec is not None else None
        return dt if dt is not None else self.dynamics.timestep

    def damping(self, stage: str) -> float:
        """Langevin TDAMP of a stage (s)."""
        if stage == "charge" and self.charging is not None and self.charging.damping is not None:
            return self.charging.damping
        if stage in PREPARATION_STAGES:
            return self.settle.damping
        spec = self.protocols.get(stage)
        tdamp = getattr(spec, "damping", None) if spec is not None else None
        return tdamp if tdamp is not None else self.dynamics.damping

    def check_every(self, stage: str) -> int:
        """Steps between the KE checks of a settle stage (equilibrate, charge)."""
        c = self.charging
        if stage == "charge" and c is not None and c.check_every is not None:
            return c.check_every
        return self.settle.check_every

    def rest_threshold(self, stage: str) -> tuple[str, float, float | None]:
        """The rest criterion of a settle stage (equilibrate, charge): the config section it
        comes from, the KE per ring (J) and the residual force it was derived from (None: a KE
        was given). The charge relax has its own when `charging` sets one or its own damping."""
        c, s = self.charging, self.settle
        if stage == "charge" and c is not None and c.ke_per_ring is not None:
            return "charging", c.ke_per_ring, c.residual_force
        if stage == "charge" and c is not None and c.damping is not None and \
                s.residual_force is not None and self.gravity is not None:
            # the settle's residual force, held at the relax's own damping
            return "settle", drift_ke(self.lattice.mass, s.residual_force, self.gravity.g,
                                      c.damping), s.residual_force
        return "settle", s.ke_per_ring, s.residual_force

    def _preparation_dynamics(self) -> Dynamics:
        """dynamics as a settle or charge relax reads it: seed and skin, not the loading's
        TDAMP, nor its timestep where the settle sets its own."""
        dt = math.nan if self.settle.timestep is not None else self.dynamics.timestep
        return replace(self.dynamics, damping=math.nan, timestep=dt)

    def stage_view(self, stage: str) -> Scene:
        """The scene as `stage` reads it, and nothing more: the one value that both feeds the
        stage's Snakemake params (its rerun trigger) and builds its deck.

        Parts the stage does not read are None, and the loading dynamics a preparation stage
        does not use (its TDAMP and timestep are the settle's) are NaN (the deck writer
        refuses a NaN): a builder that reads one fails at once instead of leaving a
        dependency out of the params. A settle reads no charge (every settle reserves the
        atom type of charge sites, charged or not), so an uncharged scene and its charged
        twins, `points` or `sites`, settle alike (`shared_settles`), and so do scenes that
        differ only in their protocols' drag or timestep."""
        if stage == "lattice":  # the builder reads the contact's sigma and wall_sigma only
            contact = replace(self.contact, law=None, epsilon=None, wall_epsilon=None)
            return replace(self, contact=contact, gravity=None, charge=None, dynamics=None,
                           settle=None, charging=None, protocols={}, health=None, paper=None,
                           description="")
        view = replace(self.for_stage(stage), description="")
        if stage in PREPARATION_STAGES:
            view = replace(view, dynamics=self._preparation_dynamics())
        if stage == "equilibrate":  # nor which paper figure the scene is for (analysis reads it)
            return replace(view, charge=None, charging=None, protocols={}, paper=None)
        if stage == "charge":
            return replace(view, protocols={}, paper=None)
        if stage not in self.protocols:
            raise ValueError(f"scene '{self.name}' has no stage '{stage}'")
        charged = stage == "actuation" or "charge" in self.preparation_stages
        return replace(view, charge=self.charge if charged else None, charging=None,
                       protocols={stage: self.protocols[stage]})


PROTOCOL_SPECS: dict[str, type] = {"compression": CompressionSpec, "shear": ShearSpec,
                                   "actuation": ActuationSpec}


def scene_params(scene: Scene) -> dict[str, Any]:
    """A scene (or stage view) as plain Python values for Snakemake params; fields at their
    default are left out, so adding a field with a default reruns nothing."""
    return _plain(scene)


def _plain(value: Any) -> Any:
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: _plain(getattr(value, f.name)) for f in fields(value)
                if f.default is MISSING or getattr(value, f.name) != f.default}
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def scene_from_params(params: dict[str, Any]) -> Scene:
    """The scene (or stage view) `scene_params` made these params from."""
    return _build(Scene, params)


def _build(cls: type, values: dict[str, Any]) -> Any:
    hints = typing.get_type_hints(cls)
    kwargs = {}
    for name, value in values.items():
        if name == "protocols" and cls is Scene:
            value = {k: _build(PROTOCOL_SPECS[k], v) for k, v in value.items()}
        elif isinstance(value, dict):
            target = next((t for t in typing.get_args(hints[name]) or (hints[name],)
                           if is_dataclass(t)), None)
            if target is not None:
                value = _build(target, value)
        kwargs[name] = value
    return cls(**kwargs)


# Preparation stages a scene can take from another scene's identical run.
SHAREABLE_STAGES = ("equilibrate", "charge")


def stage_key(scene: Scene, stage: str) -> str:
    """What makes two scenes' runs of `stage` the same run: their stage views of it and of
    every stage before it, less the names (a lattice data file carries its scene's name only
    in its title)."""
    def anonymous(view: Scene) -> Scene:
        return replace(view, name="", ensemble=None, replica=None)
    upto = ["lattice", *scene.stages[:scene.stages.index(stage) + 1]]
    return repr([scene_params(anonymous(scene.stage_view(s))) for s in upto])


def settle_key(scene: Scene) -> str:
    """What makes two scenes' lattice and settle the same run (stage_key of the settle)."""
    return stage_key(scene, "equilibrate")


def shared_stages(scenes: dict[str, Scene]) -> dict[str, dict[str, str]]:
    """For every scene and each of its SHAREABLE_STAGES, the scene whose run of it the scene
    uses: itself, or the first scene (in config order) whose run of that stage and of every
    stage before it is the same (the uncharged twin's settle for a charged scene; a charged
    scene's charge relax for its quasi-static twin), which is then simulated once."""
    first: dict[tuple[str, str], str] = {}
    return {name: {st: first.setdefault((st, stage_key(scene, st)), name)
                   for st in SHAREABLE_STAGES if st in scene.stages}
            for name, scene in scenes.items()}


def shared_settles(scenes: dict[str, Scene]) -> dict[str, str]:
    """For every scene, the scene whose settle it starts from (shared_stages' settle)."""
    return {name: own.get("equilibrate", name) for name, own in shared_stages(scenes).items()}


def stage_runs(scenes: dict[str, Scene]) -> dict[str, list[str]]:
    """The stages each scene runs itself: all of them, less those it shares."""
    donors = shared_stages(scenes)
    return {name: [st for st in scene.stages if donors[name].get(st, name) == name]
            for name, scene in scenes.items()}

