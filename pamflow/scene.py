"""A scene is one physical experiment: geometry, the effects it switches on, its protocols.

Everything here is in SI units (floats), already validated; `pamflow.config` builds scenes
from the YAML config. The stage chain and the generated LAMMPS decks read only these objects,
so what a scene does not list is never simulated.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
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


@dataclass(frozen=True)
class ContactSpec:
    law: str  # "wca" (force-continuous) or "eq1" (the paper's)
    epsilon: float  # J
    sigma: float  # m
    wall_epsilon: float  # J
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


# Optional fields added after results existed. Left out of a stage's params while unset, so
# a scene that does not use them keeps its params and Snakemake reruns nothing.
LATER_FIELDS = ("residual_force", "quasistatic")


def _params(spec: Any) -> dict[str, Any]:
    """A spec as Snakemake params: its fields, less the LATER_FIELDS it leaves unset."""
    return {k: v for k, v in asdict(spec).items() if not (k in LATER_FIELDS and v is None)}


@dataclass(frozen=True)
class Dynamics:
    timestep: float  # s
    damping: float  # Langevin TDAMP during loading, s
    seed: int
    neighbor_skin: float  # m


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


@dataclass(frozen=True)
class ChargingSpec:
    steps: int
    max_steps: int


@dataclass(frozen=True)
class QuasistaticSpec:
    """A compression in small strain steps, each relaxed before its state is sampled."""

    increments: int  # strain steps per leg
    ke_per_ring: float  # J: relaxed below this ...
    calm_checks: int  # ... for this many consecutive checks
    check_every: int  # steps between checks
    max_steps: int  # relaxation cap per increment: the stage fails past it
    damping: float | None = None  # Langevin TDAMP, s (None: dynamics.damping)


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
    settle: SettleSpec
    charging: ChargingSpec
    protocols: dict[str, Protocol]
    health: HealthSpec = HealthSpec(min_distance=0.5)
    paper: str | None = None  # the paper figure this scene reproduces
    description: str = ""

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
        if stage in PREPARATION_STAGES:
            return self.settle.damping
        spec = self.protocols.get(stage)
        tdamp = getattr(spec, "damping", None) if spec is not None else None
        return tdamp if tdamp is not None else self.dynamics.damping

    def stage_settings(self, stage: str) -> dict[str, Any]:
        """The scene values a stage's run depends on, in SI (Snakemake `params`).

        Snakemake reruns a job whose params changed, so editing a protocol's rate reruns
        that protocol (and its analysis) but not the settle before it; a change of units
        spelling (`1 cm/s` vs `10 mm/s`) changes nothing here and reruns nothing."""
        settings: dict[str, Any] = {"lattice": asdict(self.lattice)}
        if stage == "lattice":
            return settings
        settings |= {"contact": asdict(self.contact),
                     "gravity": asdict(self.gravity) if self.gravity else None,
                     "dynamics": asdict(self.dynamics), "settle": _params(self.settle),
                     "health": asdict(self.health)}
        if stage == "equilibrate":
            return settings
        settings |= {"charge": asdict(self.charge) if self.charge else None,
                     "charging": asdict(self.charging)}
        if stage in PROTOCOLS:
            settings[stage] = _params(self.protocols[stage])
        return settings

