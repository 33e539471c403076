"""Deck blocks, one per physical effect; a stage adds only the blocks its scene needs.

This module is where "simulate only what the scene calls for" is enforced: no Coulomb block
without a charge effect, no gravity fix without gravity, no walls outside a compression.
"""

from __future__ import annotations

from collections.abc import Sequence

from pamflow.lammps.deck import Deck, count, num
from pamflow.lammps.tables import WALL_TABLE_POINTS
from pamflow.layout import STAGE_FILES
from pamflow.scene import ChargeSpec, ContactSpec, Scene

WALL_TABLE = "walls.table"
SOFT_WALL_TABLE = "walls.soft.table"  # the softened floor of a settle's first part
WCA_SIGMA_FACTOR = 2.0 ** (-1.0 / 6.0)  # LJ sigma whose minimum sits at the contact sigma


def system_block(deck: Deck, source: str, restart: bool, n_points: int,
                 site_type: int = 0, site_mass: float = 0.0, add_sites: str | None = None) -> None:
    """Units, atom style and the starting configuration (data file or previous restart).

    `site_type` > 0 reserves the atom type of charge sites (model `sites`) in the first
    stage, charged scene or not, so that any settled state can take sites later (a charged
    twin sharing the settle, an actuation); `add_sites` is the data file of the sites the
    charge stage adds."""
    if restart:
        deck.add(
            "System: continue from the previous stage's restart (positions, velocities, charges)",
            "units           si",
            f"read_restart    {source}",
        )
    else:
        extra = " extra/atom/types 1" if site_type else ""
        deck.add(
            "System: one molecule per ring, its surface points consecutive (atom_style full)"
            + (f"\natom type {site_type} is reserved for charge sites (model sites), should "
               "charges come on later" if site_type else ""),
            "units           si",
            "atom_style      full",
            "atom_modify     map array",
            "boundary        f f f",  # fixed box with room to settle (see lattice.data)
            f"read_data       {source}{extra}",
            *([f"mass            {site_type} {num(site_mass)}"] if site_type else []),
        )
    if add_sites:
        deck.add(
            "Charge sites (model sites): the charge of each ring on sites in its plane, posed\n"
            "from the ring's settled pose; same molecule as the ring, so the rigid ring carries "
            "them",
            f"read_data       {add_sites} add merge group sites",
        )
    deck.add(
        "Surface points (atom ids 1..N*Np): walls, contacts, health checks and the trajectory "
        "act on them only",
        f"group           points id 1:{n_points}",
    )


def _contact_law(c: ContactSpec) -> tuple[str, str, str]:
    """The contact law as LAMMPS pair style, coefficients and a note for the reader."""
    if c.law == "wca":
        pair_contact = f"lj/cut {num(c.sigma)}"
        coeff = f"{num(c.epsilon)} {num(c.sigma * WCA_SIGMA_FACTOR)}"
        law_note = (
            "contact law wca: eps*[(s/r)^12 - 2(s/r)^6 + 1] for r < s "
            "(lj/cut with sigma_LJ = s/2^(1/6), cut and shifted at its minimum s)"
        )
    else:
        pair_contact = f"lepton {num(c.sigma)}"
        coeff = f'"eps*(sig/r)^12; eps={num(c.epsilon)}; sig={num(c.sigma)}"'
        law_note = (
            "contact law eq1 (the paper's Eq. 1): eps*(s/r)^12 for r < s, unshifted; "
            "the force jumps by 12 eps/s at r = s"
        )
    return pair_contact, coeff, law_note


def contact_block(deck: Deck, scene: Scene, ring_extent: float, coulomb: bool,
                  site_type: int = 0) -> None:
    """Ring-ring contacts (and Coulomb once charges are on) between distinct rings only.

    With charge sites (model `sites`, type `site_type`) the contacts act between the points'
    types and Coulomb between sites only; `neighbor multi` then bins each type by its own
    cutoff, so the points do not pay for the Coulomb cutoff."""
    c = scene.contact
    charge = scene.charge if coulomb else None
    sites = charge is not None and charge.model == "sites"
    pair_contact, coeff, law_note = _contact_law(c)
    style = pair_contact.split()[0]
    points = f"1*{site_type - 1}"  # the points' atom types, when there are sites
    if charge is None:  # (a reserved site type has no atoms yet: * * covers it harmlessly)
        lines = [f"pair_style      {pair_contact}", f"pair_coeff      * * {coeff}"]
        if c.law == "wca":
            lines.append("pair_modify     shift yes")
        deck.add(law_note, *lines)
    elif sites:
        lines = [
            f"pair_style      hybrid/overlay {pair_contact} coul/cut {num(charge.cutoff)}",
            f"pair_coeff      {points} {points} {style} {coeff}",
            f"pair_coeff      {points} {site_type} none",
            f"pair_coeff      {site_type} {site_type} coul/cut",
        ]
        if c.law == "wca":
            lines.append(f"pair_modify     pair {style} shift yes")
        deck.add(
            law_note + f"\nCoulomb between the charge sites (type {site_type}) of distinct "
            f"rings, cut at {num(charge.cutoff)} m; the surface points carry no charge",
            *lines,
        )
    else:
        lines = [
            f"pair_style      hybrid/overlay {pair_contact} coul/cut {num(charge.cutoff)}",
            f"pair_coeff      * * {style} {coeff}",
            "pair_coeff      * * coul/cut",
        ]
        if c.law == "wca":
            lines.append(f"pair_modify     pair {style} shift yes")
        deck.add(
            law_note + "\nCoulomb between every pair of charged points of distinct "
            f"rings, cut at {num(charge.cutoff)} m (the paper's model)",
            *lines,
        )
    _neighbours(deck, scene, ring_extent, charge, site_type)


# Neighbour pages large enough for a point's pairs when the Coulomb cutoff spans the
# sample (LAMMPS' defaults, one 2000 page 100000, are too small there)
MANY_PAIRS_PAGES = "one 20000 page 400000"


def _neighbours(deck: Deck, scene: Scene, ring_extent: float, charge: ChargeSpec | None,
                site_type: int) -> None:
    """Neighbour lists without intra-ring pairs, and ghosts out to the full ring extent."""
    c = scene.contact
    skin = scene.dynamics.neighbor_skin
    # Rigid bodies need ghost atoms out to the full ring extent, or LAMMPS stops with
    # "Rigid body extent > ghost atom cutoff".
    ghost = ring_extent + max(c.sigma, charge.cutoff if charge else 0.0) + skin
    if charge is not None and charge.model == "sites":
        deck.add(
            "Neighbours: points of one ring never interact (the ring is rigid); points and "
            "sites\nnever pair; per-type bins (multi) keep the contact lists short",
            f"neighbor        {num(skin)} multi",
            # multi bins the smallest collection (the points) at this size over the box plus
            # the Coulomb-sized ghost region: at (sigma + skin) / 2 that is ~1e9 bins (GBs and
            # seconds per rebuild); 2.5 x (sigma + skin) measured fastest on the 162-ring J4
            f"neigh_modify    binsize {num(2.5 * (c.sigma + skin))}",
            "neigh_modify    exclude molecule/intra all "
            + " ".join(f"exclude type {t} {site_type}" for t in range(1, site_type))
            + f" every 1 delay 0 check yes {MANY_PAIRS_PAGES}",
            f"comm_modify     cutoff {num(ghost)}",
        )
        return
    deck.add(
        "Neighbours: points of one ring never interact (the ring is rigid)",
        *neighbour_lines(skin, ghost, many_pairs=charge is not None),
    )


def neighbour_lines(skin: float, ghost: float | None, many_pairs: bool) -> list[str]:
    """Binned neighbour lists of rigid rings: no pairs within one ring, rebuilt when an atom
    has moved half the `skin`; larger pages where every charged pair is listed
    (`many_pairs`: the Coulomb cutoff spans the sample); ghosts out to `ghost` metres
    (None: LAMMPS' default, the largest pair cutoff plus the skin)."""
    lines = [f"neighbor        {num(skin)} bin",
             "neigh_modify    exclude molecule/intra all every 1 delay 0 check yes"
             + (f" {MANY_PAIRS_PAGES}" if many_pairs else "")]
    if ghost is not None:
        lines.append(f"comm_modify     cutoff {num(ghost)}")
    return lines


def gravity_block(deck: Deck, scene: Scene, group: str = "all") -> None:
    if scene.gravity is None:
        return
    deck.add(
        "Gravity: a constant downward acceleration on every point",
        f"fix             gravity {group} gravity {num(scene.gravity.g)} vector 0 0 -1",
    )


def floor_block(deck: Deck, scene: Scene, top_variable: str | None = None,
                soft_epsilon: float | None = None) -> str | None:
    """The floor at z = 0 (with gravity), and the moving top wall during a compression;
    `soft_epsilon`: the softened floor of a settle's first part (SOFT_WALL_TABLE).

    Returns the fix ID, whose f_ID[k] is the force on face k."""
    if scene.gravity is None and top_variable is None:
        return None
    c = scene.contact
    table, eps = (WALL_TABLE, c.wall_epsilon) if soft_epsilon is None else \
        (SOFT_WALL_TABLE, soft_epsilon)
    faces = [f"zlo 0.0 {table} WALL {num(c.wall_sigma)}"]
    if top_variable is not None:
        faces.append(f"zhi v_{top_variable} {table} WALL {num(c.wall_sigma)}")
    title = "Walls" if soft_epsilon is None else "Soft floor (settle.soft_floor)"
    comment = (f"{title}: law {c.law}, eps = {num(eps)} J, sigma = {num(c.wall_sigma)} m, "
               f"tabulated in {table}")
    if top_variable is not None:
        comment += "\nbottom wall fixed at z = 0 (the floor), top wall driven by v_" + top_variable
    deck.add(comment, f"fix             walls points wall/table linear {WALL_TABLE_POINTS} "
             + " ".join(faces))
    return "walls"


def type_masses(scene: Scene, site_type: int = 0, site_mass: float = 0.0) -> tuple[float, ...]:
    """Mass (kg) of each atom type of a scene's system: type 1 the points (the lattice
    builder gives all rings the scene's mass, so one point type), then the charge sites."""
    point = scene.lattice.mass / scene.lattice.points
    if not site_type:
        return (point,)
    if site_type != 2:
        raise ValueError(f"charge sites of type {site_type}: expected 2 (one point type)")
    return (point, site_mass)


def rigid_block(deck: Deck, scene: Scene, damping: float, group: str = "all",
                masses: Sequence[float] | None = None) -> None:
    """Rigid rings with a pure drag of time constant TDAMP: -m v / TDAMP on every atom.

    `fix viscous` with gamma = m/TDAMP per atom type (`masses`, kg per type from 1; default
    the scene's points) sums on a ring to -M v_cm/TDAMP and a torque -I w/TDAMP, the drag
    of `fix rigid/small ... langevin 0 0 TDAMP`, which pamflow no longer uses: in LAMMPS
    22 Jul 2025 (Update 4) that keyword's first step adds a per-body array it has not yet
    written to the ring forces and torques (heap leftovers: NaN on 2 of the paper T-shape's
    192 rings; docs/lammps_bug/README.md). From the first step on the two drags integrate
    alike (the keyword also lacks the drag in the first half-step)."""
    m = tuple(masses) if masses is not None else type_masses(scene)
    scale = "".join(f" scale {t} {num(mt / m[0])}" for t, mt in enumerate(m[1:], start=2))
    deck.add(
        f"Rigid rings with a drag of time constant TDAMP = {num(damping)} s: -m v/TDAMP on "
        "every atom\n(gamma = m/TDAMP per type), i.e. -M v_cm/TDAMP and -I w/TDAMP per ring. "
        "Not rigid/small's\nown langevin keyword: its first step adds an uninitialised "
        "per-body array to the\nring forces (docs/lammps_bug/README.md)",
        f"fix             drag {group} viscous {num(m[0] / damping)}{scale}",
        f"fix             rings {group} rigid/small molecule",
        "compute         ket all ke/rigid rings",
        "compute         ker all erotate/rigid rings",
    )


def timestep_block(deck: Deck, dt: float, resume: bool = False) -> None:
    if resume:  # the checkpoint carries the step count of the interrupted run
        deck.add("Integration (resumed: the step count continues)", f"timestep        {num(dt)}")
    else:
        deck.add("Integration", f"timestep        {num(dt)}", "reset_timestep  0")


def trajectory_block(deck: Deck, every: int, filename: str) -> None:
    deck.add(
        "Trajectory: DCD with unwrapped coordinates; topology is the lattice data file\n"
        "(pamflow renames traj.part.dcd to traj.dcd when the stage completes)",
        f"dump            traj points dcd {count(every)} {filename}",
        "dump_modify     traj unwrap yes",
    )


def series_block(deck: Deck, every: int, names: list[str], filename: str = "series.txt",
                 average: bool = True) -> None:
    """The stage's time series (read into thermo.csv); thermo prints the same to the log.

    With `average` (every stage but the actuation) each value in the series file is the mean
    over all `every` steps of its output interval (`ave/time 1 every every`), not one sample:
    an Eq. 1 force jumps by 12 eps/sigma when a point crosses r = sigma, and one sample per
    interval is mostly that jump. Time, positions and strain are averaged with the
    forces, so the row at step S is the mean over steps S-every+1..S and stands for time
    (S - (every-1)/2) dt, its strain and stress of that same moment. Flags (leg, relaxed)
    are exactly 1 or -1 only for an interval wholly inside one leg / one relaxed sample: the
    decks align those to whole intervals. There is no row at the stage's first step (an
    interval has to pass first). The potential energy is averaged too: tallying energies
    every step cost ~6 % CPU on the 2x2x2 J4 cube's settle, the whole per-step series ~16 %
    (benchmarks/series_average_cost.py), cheaper than a second fix and file to merge.
    Without `average`, one sample every `every` steps, starting at the first step. The log's
    thermo lines are instantaneous values at the output steps either way."""
    values = " ".join(names)
    every = count(every)
    if average:
        comment = ("Output: the series file is what pamflow reads, each value the mean over "
                   "every step of its\ninterval (one sample of an Eq. 1 force is mostly its "
                   "jump at r = sigma); thermo prints\ninstantaneous values to the log")
        fix = f"fix             series all ave/time 1 {every} {every} {values} file {filename}"
    else:
        comment = "Output: the series file is what pamflow reads; thermo repeats it in the log"
        fix = f"fix             series all ave/time {every} 1 {every} {values} file {filename}"
    deck.add(
        comment,
        fix,
        f"thermo_style    custom step {values}",
        f"thermo          {every}",
        "thermo_modify   norm no lost error flush yes",
    )


def eq1_hint(scene: Scene, dt: float) -> str:
    """Why an eq1 scene fails to settle or blows up (empty for other laws)."""
    c = scene.contact
    if c.law != "eq1":
        return ""
    return (f"(contact law eq1: its force jumps by 12 eps/sigma = {12 * c.epsilon / c.sigma:.3g}"
            f" N at r = sigma at dt = {num(dt)} s, so resting contacts chatter across r = sigma"
            " and pump energy in; settle with settle.contact_law: wca)")


def health_block(deck: Deck, scene: Scene, every: int, dt: float) -> None:
    """Stop the run (LAMMPS ERROR via fix halt) when the dynamics is no longer trustworthy,
    and keep two alternating checkpoints so the last good state survives the stop.

    - closest points of distinct rings below health.min_distance * sigma: the stiff contact
      has been overrun and rings may pass through each other;
    - any point faster than health.max_step * sigma / dt: it crosses a contact in a few
      steps (a timestep past the stability limit, or an explosion).
    Catenation is checked by pamflow on the final state (pamflow.stages.health)."""
    h = scene.health
    limit = h.min_distance * scene.contact.sigma
    vmax = h.max_step * scene.contact.sigma / dt
    h_every, every = every, count(every)
    deck.add(
        f"Health: closest pair of points of distinct rings must stay above {num(limit)} m "
        f"({h.min_distance:g} sigma), checked every {every} steps",
        "compute         pairdist points pair/local dist",
        "compute         rmin all reduce min c_pairdist inputs local",
        "variable        rmin equal c_rmin",
        f"fix             health_distance all halt {every} v_rmin < {num(limit)} "
        "error hard message yes",
    )
    deck.add(
        f"Health: no point faster than {num(vmax)} m/s ({h.max_step:g} sigma per step)",
        "variable        speed2 atom vx*vx+vy*vy+vz*vz",
        "compute         speed2max all reduce max v_speed2",
        "variable        vmax equal sqrt(c_speed2max)",
        speed_halt(scene, h_every, dt),
    )
    deck.add(
        "Checkpoints: two alternating restart files; after a stop the newer one is the last "
        "state that passed the health checks",
        f"restart         {count(h.checkpoint_every)} checkpoint.a.restart checkpoint.b.restart",
    )


def speed_halt(scene: Scene, every: int, dt: float) -> str:
    """The speed monitor of health_block at timestep dt (re-issued when dt changes)."""
    vmax = scene.health.max_step * scene.contact.sigma / dt
    return (f"fix             health_speed all halt {count(every)} v_vmax > {num(vmax)} "
            "error hard message yes")


def finish_block(deck: Deck) -> None:
    deck.add(
        "Final state: restart for the next stage, data file for analysis",
        f"write_restart   {STAGE_FILES['restart']}",
        f"write_data      {STAGE_FILES['state']} nocoeff",
        'print           "PAMFLOW_DONE"',
    )
