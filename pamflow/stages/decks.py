"""One deck per stage, composed from the effect blocks of `pamflow.lammps.effects`.

Every deck runs with the stage folder as working directory, so `lmp -in deck.lmp` inside
results/<scene>/<stage>/ reproduces the stage by hand.
"""

from __future__ import annotations

from dataclasses import dataclass

from pamflow import __version__
from pamflow.lammps import effects as fx
from pamflow.lammps.deck import Deck, count, num
from pamflow.lammps.run import FAIL_MARK  # the mark the runner reads the failure by
from pamflow.scene import ActuationSpec, CompressionSpec, QuasistaticSpec, Scene, ShearSpec
from pamflow.stages.resume import (
    PART_TRAJ,
    QS_LEGS,
    QS_PARTIAL,
    RESUME_SERIES,
    RESUME_TRAJ,
    SERIES,
    SOFT_FLOOR_PARTIAL,
    SOFT_FLOOR_RESTART,
    ResumeFrom,
    qs_relax_name,
    qs_restart_name,
)

# The decks' format: a stage rule's param, so a change of what the decks simulate reruns the
# stages (Snakemake sees a rule's script, not the package behind it). Bump it when a deck
# change alters a stage's results or what its restart holds. 2: every settle reserves the
# sites' atom type, so charged twins of either model share the uncharged settle. 3: ring drag
# by fix viscous instead of rigid/small's langevin keyword (docs/lammps_bug/).
DECK_FORMAT = 3


@dataclass(frozen=True)
class StageInputs:
    """What a deck needs to know beyond the scene."""

    source: str  # relative path of the data file (first stage) or previous restart
    n_rings: int
    ring_extent: float  # largest distance between two points of one ring, m
    top_rings: tuple[int, ...] = ()  # shear: molecule ids held rigid at the top
    bottom_rings: tuple[int, ...] = ()  # shear: molecule ids held rigid at the bottom
    resume: ResumeFrom | None = None  # protocols: continue from this checkpoint
    probe: bool = False  # shear to failure: load only, until the monitors trip
    points_per_ring: int = 0  # surface points per ring (ids 1..n_rings*points_per_ring)
    site_type: int = 0  # atom type reserved for charge sites (model sites); 0: none
    site_mass: float = 0.0  # kg, per site
    sites_file: str | None = None  # charge stage, model sites: the data file of the sites

    @property
    def n_points(self) -> int:
        return self.n_rings * self.points_per_ring


def _outputs(inp: StageInputs) -> tuple[str, str]:
    """Series and trajectory file names: a resumed run writes its own, spliced on after."""
    if inp.probe:
        return "series.probe.txt", "traj.probe.dcd"
    if inp.resume is None:
        return SERIES, PART_TRAJ
    return RESUME_SERIES, RESUME_TRAJ


def _header(scene: Scene, stage: str, purpose: str) -> list[str]:
    lat = scene.lattice
    lines = [
        f"pamflow {__version__} | scene '{scene.name}' | stage '{stage}'",
        purpose,
        f"lattice {lat.topology}, R = {num(lat.R)} m, d = {num(lat.d)} m, "
        f"{lat.points} points/ring, ring mass {num(lat.mass)} kg",
        f"contact {scene.contact.law}: eps = {num(scene.contact.epsilon)} J, "
        f"sigma = {num(scene.contact.sigma)} m",
        "effects: " + ", ".join(effect_names(scene, stage)),
        "Run by hand from this folder: lmp -in deck.lmp",
    ]
    return lines


def effect_names(scene: Scene, stage: str) -> list[str]:
    """The effects a stage simulates (a settle has no charges yet)."""
    names = ["contact"]
    if scene.gravity is not None:
        names.append(f"gravity {num(scene.gravity.g)} m/s^2")
    q = scene.charge
    if q is not None and stage != "equilibrate":
        names.append(f"charge {num(q.amount)} C per {q.per}")
    return names


def _common(
    deck: Deck, scene: Scene, inp: StageInputs, restart: bool, coulomb: bool = True
) -> None:
    """System and pair blocks; Coulomb only where the scene is charged and charges are on."""
    # a resumed run reads its checkpoint, which already holds the charge sites
    fx.system_block(deck, inp.resume.checkpoint if inp.resume else inp.source,
                    restart or inp.resume is not None, inp.n_points, inp.site_type,
                    inp.site_mass, add_sites=None if inp.resume else inp.sites_file)
    fx.contact_block(deck, scene, inp.ring_extent, coulomb=coulomb and scene.charged,
                     site_type=inp.site_type)


def _settle_loop(
    deck: Deck, scene: Scene, inp: StageInputs, min_steps: int, max_steps: int, what: str,
    threshold: tuple[str, float, float | None] | None = None, label: str = "settle",
    continuing: bool | None = None, cap: str = "settle.max_steps",
    stage: str = "equilibrate",
) -> None:
    """Run in chunks until the kinetic energy per ring stays below the threshold.

    Stops the stage with FAIL_MARK and exit code 3 if max_steps pass without settling; the
    message names the config key of the cap (`cap`), whose raising continues the stage.

    Resumed from a checkpoint (inp.resume), the loop continues at the checkpoint's step: its
    chunks end at the same absolute steps (multiples of check_every) as in a run that went
    through, and it fails at the same max_steps; the count of calm checks restarts from 0
    (a resumed settle may take up to calm_checks - 1 checks more than the straight run).
    `continuing` (default: resumed) also makes a second loop of one run, e.g. after a soft
    floor, go on at the step the first one ended; `label` keeps the two loops' labels apart."""
    s = scene.settle
    key, ke, residual = threshold or scene.rest_threshold(stage)
    check_every = scene.check_every(stage)
    n_chunks = max(1, -(-max_steps // check_every))
    chunks = count(n_chunks)
    every, calm = count(check_every), count(s.calm_checks)
    min_steps, max_steps = count(min_steps), count(max_steps)
    run = f"  run           {every} post no"
    if continuing is None:
        continuing = inp.resume is not None
    # a loop variable cannot be redefined before it is exhausted: one per loop of a deck
    chunk = "chunk" if label == "settle" else f"{label}_chunk"
    done = "settled" if label == "settle" else f"{label}_settled"
    mark = "PAMFLOW_SETTLED" if label == "settle" else f"PAMFLOW_{label.upper()}_SETTLED"
    if continuing:
        left = f"{n_chunks}-floor(step/{every})"
        chunks = f"$(ternary({left}>0,{left},1))"
        run = f"  run           $({every}*(floor(step/{every})+1)) upto post no"
    why = ("" if residual is None else
           f" ({key}.residual_force {num(residual)}: the KE of a ring drifting at "
           f"{num(residual)} g TDAMP, where Langevin drag balances that fraction of "
           "its weight)")
    deck.add(
        f"{what}: run in chunks of {every} steps until KE per ring < "
        f"{num(ke)} J{why} for {calm} checks in a row (after >= "
        f"{min_steps} steps); fail after {max_steps} steps"
        + ("\nResumed: the chunks end at the same steps as before the interruption "
           "(multiples of\n" f"{every}); the calm count restarts from 0"
           if inp.resume is not None and continuing else ""),
        "variable        calm equal 0",
        f"label           {label}_loop",
        f"variable        {chunk} loop {chunks}",
        run,
        f'  if "${{ke_ring}} < {num(ke)}" then '
        '"variable calm equal $(v_calm+1)" else "variable calm equal 0"',
        f'  if "${{calm}} >= {calm} && $(step) >= {min_steps}" then "jump SELF {done}"',
        f"next            {chunk}",
        f"jump            SELF {label}_loop",
        f'print           "{FAIL_MARK} not settled after $(step) steps: KE per ring '
        f'${{ke_ring}} J > {num(ke)} J; raise {cap} to go on from the last checkpoint"',
        "quit            3",
        f"label           {done}",
        f'print           "{mark} step $(step) ke_ring ${{ke_ring}}"',
    )


def _ke_variable(deck: Deck, n_rings: int) -> None:
    deck.add(
        "Kinetic energy per ring: translational + rotational, over all rigid rings",
        f"variable        ke_ring equal (c_ket+c_ker)/{n_rings}",
    )


def _soft_first(scene: Scene, inp: StageInputs, stage: str) -> bool:
    """Whether this equilibrate deck starts on the soft floor (settle.soft_floor), i.e. it
    is not a run resumed after the soft part."""
    return (stage == "equilibrate" and scene.settle.soft_floor is not None
            and not (inp.resume is not None and inp.resume.soft_floor_done))


def _settle_timestep(scene: Scene, inp: StageInputs, stage: str) -> float:
    soft = scene.settle.soft_floor
    return soft.timestep if soft is not None and _soft_first(scene, inp, stage) else \
        scene.timestep(stage)


def _settle_dynamics(deck: Deck, scene: Scene, inp: StageInputs, stage: str) -> str | None:
    """A settle's forces and damped rigid-body motion of all rings (equilibrate and charge
    alike); returns the floor fix's name, None without a floor."""
    fx.gravity_block(deck, scene)
    soft = scene.settle.soft_floor if _soft_first(scene, inp, stage) else None
    wall = fx.floor_block(deck, scene, soft_epsilon=soft.wall_epsilon if soft else None)
    fx.rigid_block(deck, scene, scene.damping(stage),
                   masses=fx.type_masses(scene, inp.site_type, inp.site_mass))
    _ke_variable(deck, inp.n_rings)
    fx.timestep_block(deck, _settle_timestep(scene, inp, stage), resume=inp.resume is not None)
    return wall


def _settle_outputs(deck: Deck, scene: Scene, inp: StageInputs, stage: str,
                    names: list[str]) -> None:
    """A settle's series (ten rows per check), health checks and trajectory."""
    series, traj = _outputs(inp)
    fx.series_block(deck, scene.check_every(stage) // 10 or 1, names, series)
    fx.health_block(deck, scene, scene.check_every(stage) // 10 or 1,
                    _settle_timestep(scene, inp, stage))
    fx.trajectory_block(deck, scene.settle.dump_every, traj)


def _soft_floor_part(deck: Deck, scene: Scene, inp: StageInputs) -> None:
    """settle.soft_floor: settle on the soft floor, keep that state (soft_floor.restart,
    written then renamed, so a kill never leaves a torn one: a resumed run starts after it),
    then restore the true floor, timestep and speed monitor for the rest of the settle."""
    soft = scene.settle.soft_floor
    assert soft is not None
    s = scene.settle
    _settle_loop(deck, scene, inp, s.min_steps, s.max_steps,
                 f"Settle on the soft floor ({num(soft.wall_epsilon)} J, "
                 f"dt {num(soft.timestep)} s)", label="soft")
    deck.add(
        "Keep the soft-floor rest state: a run resumed after this point starts from it",
        *_write_then_rename(SOFT_FLOOR_PARTIAL, SOFT_FLOOR_RESTART),
    )
    fx.floor_block(deck, scene)
    dt = scene.timestep("equilibrate")
    deck.add(
        "Back to the true floor's timestep and its speed limit",
        f"timestep        {num(dt)}",
        fx.speed_halt(scene, s.check_every // 10 or 1, dt),
    )


def equilibrate_deck(scene: Scene, inp: StageInputs) -> Deck:
    deck = Deck(
        _header(
            scene,
            "equilibrate",
            "Settle the lattice under its effects until it is at rest "
            "(charges, if any, come in the charge stage).",
        )
    )
    _common(deck, scene, inp, restart=False, coulomb=False)
    wall = _settle_dynamics(deck, scene, inp, "equilibrate")
    deck.add(
        "Sample extent, for the series",
        "variable        zmax equal bound(all,zmax)",
        "variable        zmin equal bound(all,zmin)",
    )
    names = ["v_t", "v_ke_ring", "v_zmin", "v_zmax", "v_pe"]
    deck.add(
        "Time and potential energy, for the series",
        "variable        t equal time",
        "compute         epot all pe",
        "variable        pe equal c_epot",
    )
    if wall:
        names.append(f"f_{wall}[1]")
    _settle_outputs(deck, scene, inp, "equilibrate", names)
    soft = _soft_first(scene, inp, "equilibrate")
    if soft:
        _soft_floor_part(deck, scene, inp)
    _settle_loop(deck, scene, inp, scene.settle.min_steps, scene.settle.max_steps,
                 "Settle" + (" at the true floor" if scene.settle.soft_floor else ""),
                 continuing=True if soft else None)
    fx.finish_block(deck)
    return deck


def point_charge(scene: Scene, n_rings: int) -> float:
    """Charge on one point before any per-ring factor (C)."""
    assert scene.charge is not None
    npts = scene.lattice.points
    return scene.charge.ring_charge(npts, n_rings) / npts


def _charges(deck: Deck, scene: Scene, inp: StageInputs) -> None:
    """Switch the scene's charges on: on every point, or (sites) from the sites data file."""
    q = scene.charge
    assert q is not None
    if q.model == "sites":
        deck.add(f"Charges: {num(q.amount)} C per {q.per}"
                 + (" with per-ring factors" if q.ring_map else "")
                 + f", on {q.n_sites} sites per ring (set in {inp.sites_file})")
        return
    qp = point_charge(scene, inp.n_rings)
    lines = [f"set             group all charge {num(qp)}"]
    for ring, factor in sorted(q.ring_map.items()):
        lines.append(f"set             mol {ring} charge {num(qp * factor)}")
    deck.add(
        f"Charges: {num(q.amount)} C per {q.per}, uniform over each ring's points"
        + (" with per-ring factors" if q.ring_map else ""),
        *lines,
    )


def charge_deck(scene: Scene, inp: StageInputs) -> Deck:
    q = scene.charge
    assert q is not None, "charge stage of an uncharged scene"
    deck = Deck(
        _header(scene, "charge", "Insert the charges on the settled structure and relax again.")
    )
    _common(deck, scene, inp, restart=True)
    _charges(deck, scene, inp)
    wall = _settle_dynamics(deck, scene, inp, "charge")
    deck.add(
        "Sample extent, for the series",
        "variable        zmax equal bound(all,zmax)",
        "variable        zmin equal bound(all,zmin)",
        "variable        t equal time",
        "compute         epot all pe",
        "variable        pe equal c_epot",
    )
    names = ["v_t", "v_ke_ring", "v_zmin", "v_zmax", "v_pe"] + ([f"f_{wall}[1]"] if wall else [])
    _settle_outputs(deck, scene, inp, "charge", names)
    c = scene.charging
    _settle_loop(deck, scene, inp, c.steps, c.max_steps, "Relax", scene.rest_threshold("charge"),
                 cap="charging.max_steps", stage="charge")
    fx.finish_block(deck)
    return deck


def _leg_run(comment: str, resume: bool) -> tuple[str, ...]:
    """Run to the end of leg 1 (absolute step); a resumed run past it skips the leg."""
    if resume:
        return (comment + " (skipped if the checkpoint is already past it)",
                'if "$(step) < ${nleg}" then "run ${nleg} upto"')
    return (comment, "run             ${nleg} upto")


def _protocol_measure(deck: Deck, resume: ResumeFrom | None = None) -> None:
    if resume is not None:
        m = resume.measured
        deck.add(
            "Sample at protocol start, as measured by the interrupted run (protocol.json)",
            f"variable        h0 equal {m['h0']!r}",
            f"variable        zmin0 equal {m['zmin0']!r}",
            f"variable        zmax0 equal {m['zmax0']!r}",
            f"variable        area0 equal {m['area0']!r}",
        )
        return
    deck.add(
        "Sample at protocol start (frozen now with $(...), not re-evaluated later)",
        "variable        h0 equal $(bound(all,zmax)-bound(all,zmin))",
        "variable        zmin0 equal $(bound(all,zmin))",
        "variable        zmax0 equal $(bound(all,zmax))",
        "variable        area0 equal "
        "$((bound(all,xmax)-bound(all,xmin))*(bound(all,ymax)-bound(all,ymin)))",
    )


def _compression_walls(deck: Deck, scene: Scene, inp: StageInputs) -> str:
    """Gravity, the floor and the driven top wall (v_ztop), damped rigid rings, and the
    stress on the top wall; returns the wall fix's name."""
    fx.gravity_block(deck, scene)
    wall = fx.floor_block(deck, scene, top_variable="ztop")
    fx.rigid_block(deck, scene, scene.damping("compression"),
                   masses=fx.type_masses(scene, inp.site_type, inp.site_mass))
    _ke_variable(deck, inp.n_rings)
    deck.add(
        "Stress on the top wall: compressive force / footprint at protocol start (Pa)",
        "variable        t equal time",
        f"variable        fwall equal f_{wall}[2]  # force of the sample on the top wall, up",
        "variable        stress equal v_fwall/v_area0",
        "variable        leg equal 1",
    )
    return wall


def _nleg(spec: CompressionSpec | ShearSpec, r: dict | None) -> str:
    """The steps per leg: as measured by the interrupted run, or else rounded up to whole
    output intervals so the peak and the return to zero end an interval and no averaged row
    mixes the two legs."""
    if r:
        return f"variable        nleg equal {count(r['steps_per_leg'])}"
    return (f"variable        nleg equal $(ceil({spec.strain:.10g}*v_h0/(v_rate*dt)/"
            f"{count(spec.output_every)})*{count(spec.output_every)})")


def _protocol_deck(scene: Scene, inp: StageInputs, stage: str, purpose: str) -> Deck:
    """A protocol deck's start, the same for every protocol: header, the system read from
    the previous stage's restart, and the timestep (continued when resumed)."""
    deck = Deck(_header(scene, stage, purpose))
    _common(deck, scene, inp, restart=True)
    fx.timestep_block(deck, scene.timestep(stage), resume=inp.resume is not None)
    return deck


def _compression_legs(deck: Deck, resume: bool) -> None:
    """Loading down to the peak, then unloading back up at the same speed."""
    deck.add(*_leg_run("Loading: top wall down", resume=resume))
    deck.add(
        "Unloading: top wall back up at the same speed (absolute steps: the same numbers\n"
        "whether the run went through or was resumed from a checkpoint)",
        "variable        zlow equal $(v_ztop0-v_rate*dt*(v_nleg-v_s0))",
        "variable        s1 equal ${nleg}",
        "variable        ztop equal v_zlow+v_rate*dt*(step-v_s1)",
        "variable        leg equal -1",
        "run             $(2*v_nleg) upto",
    )


def compression_deck(scene: Scene, inp: StageInputs) -> Deck:
    spec = scene.protocols["compression"]
    assert isinstance(spec, CompressionSpec)
    if spec.quasistatic is not None:
        return quasistatic_compression_deck(scene, inp)
    c = scene.contact
    deck = _protocol_deck(scene, inp, "compression",
                          f"One loading-unloading cycle to strain {spec.strain:g} at "
                          f"{num(spec.rate)} m/s between two walls.")
    _protocol_measure(deck, inp.resume)
    r = inp.resume.measured if inp.resume else None
    deck.add(
        "Top wall: starts one wall sigma above the highest point (no first-step kick), moves\n"
        "down by strain*h0 at constant speed, then back up; the bottom wall stays at z = 0",
        f"variable        rate equal {num(spec.rate)}",
        f"variable        ztop0 equal {r['ztop0']!r}" if r else
        f"variable        ztop0 equal $(v_zmax0+{num(c.wall_sigma)})",
        _nleg(spec, r),
        "variable        s0 equal 0",
        "variable        ztop equal v_ztop0-v_rate*dt*(step-v_s0)",
        "variable        disp equal v_ztop0-v_ztop",
        "variable        strain equal v_disp/v_h0",
    )
    wall = _compression_walls(deck, scene, inp)
    series, traj = _outputs(inp)
    fx.series_block(
        deck,
        spec.output_every,
        ["v_t", "v_leg", "v_ztop", "v_strain", "v_fwall", "v_stress", f"f_{wall}[1]", "v_ke_ring"],
        series,
    )
    fx.health_block(deck, scene, spec.output_every, scene.timestep("compression"))
    fx.trajectory_block(deck, spec.dump_every, traj)
    if r is None:
        deck.add(
            "Protocol geometry, for the analysis (and for resuming from a checkpoint)",
            'print           """{"h0": ${h0}, "area0": ${area0}, "zmin0": ${zmin0}, '
            '"zmax0": ${zmax0}, "ztop0": ${ztop0}, "steps_per_leg": ${nleg}, '
            '"timestep": $(dt)}""" file protocol.json',
        )
    _compression_legs(deck, resume=r is not None)
    fx.finish_block(deck)
    return deck


def _write_then_rename(partial: str, name: str) -> tuple[str, str]:
    """Deck lines that keep the current state in `name`, never torn: a kill while writing
    leaves only `partial`."""
    return f"write_restart   {partial}", f"shell           mv {partial} {name}"


def _qs_leg_comment(spec: CompressionSpec, qs: QuasistaticSpec, loading: bool,
                    keep_every: int | None) -> str:
    """What one quasi-static leg does, step by step, for the reader of the deck."""
    n, every, calm = int(count(qs.increments)), count(qs.check_every), count(qs.calm_checks)
    max_steps, out_every = count(qs.max_steps), count(spec.output_every)
    thr = num(qs.ke_per_ring)
    what = "Loading" if loading else "Unloading"
    name = QS_LEGS[0] if loading else QS_LEGS[1]
    return (
        f"{what}: {n} increments of strain {spec.strain / n:.10g} "
        + ("down" if loading else "back up") + ". Each increment:\n"
        f"  1. move the top wall by dz at {num(spec.rate)} m/s ({'down' if loading else 'up'}; "
        "it stops at the target, ${nmove} steps in all),\n"
        "  2. hold it there (position frozen with $(...)) and relax in chunks of "
        f"{every} steps until KE per ring < {thr} J\n"
        f"     for {calm} checks in a row; fail after {max_steps} steps "
        "(an unrelaxed state is never reported as quasi-static),\n"
        + ("" if keep_every is None else
           f"     every {count(keep_every)} steps, after a check that found the rings moving, "
           f"keep the state in\n     {qs_relax_name(name, '<k>', '<chunk>')} (a killed run "
           "continues there),\n")
        +
        f"  3. sample: with v_sample = 1 up to the end of the next whole {out_every}-"
        "step output interval;\n     that interval's series row (its mean) is the relaxed "
        "state\n"
        "     (v_relaxed = 1 if KE per ring stayed below the threshold on every step of it; "
        "if not, relax again),\n"
        f"  4. keep the relaxed state in {qs_restart_name(name, '<k>')} (written, then renamed: "
        "never torn),\n     so that a run killed later continues after it; the previous "
        "increment's file goes"
    )


def _qs_leg(deck: Deck, spec: CompressionSpec, qs: QuasistaticSpec, loading: bool,
            relaxed: int, first: int = 1, chunk: int | None = None,
            keep_every: int | None = None) -> None:
    """One leg of a quasi-static compression: `increments` x (move, hold, relax, sample,
    keep), from increment `first` on (a resumed run: after the last one kept, or, with
    `chunk`, in increment `first`'s relaxation after that many chunks). Every `keep_every`
    steps (None: never) a relaxation keeps its state between two chunks.

    LAMMPS loops: the increment loop `k<leg>` holds the relaxation loop `chunk`, which either
    jumps out when calm or runs out (then FAIL_MARK and exit code 3)."""
    name = QS_LEGS[0] if loading else QS_LEGS[1]
    k = f"k{name}"
    kept = qs_restart_name(name, f"${{{k}}}")
    relaxing = qs_relax_name(name, f"${{{k}}}", "${chunk}")
    n, every, calm = int(count(qs.increments)), count(qs.check_every), count(qs.calm_checks)
    max_steps, out_every = count(qs.max_steps), count(spec.output_every)
    thr = num(qs.ke_per_ring)
    chunks = count(max(1, -(-qs.max_steps // qs.check_every)))
    # wall target after increment k: down k*dz (loading), up to (n-k)*dz below ztop0 (unloading)
    start, target = (f"v_ztop0-(v_{k}-1)*v_dz", f"v_ztop0-v_{k}*v_dz") if loading else \
        (f"v_ztop0-({n}-v_{k}+1)*v_dz", f"v_ztop0-({n}-v_{k})*v_dz")
    # at constant speed until the target, then there (LAMMPS has no max/min of two numbers)
    move = "ternary(v_zmove>v_ztarget,v_zmove,v_ztarget)" if loading else \
        "ternary(v_zmove<v_ztarget,v_zmove,v_ztarget)"
    sign = "-" if loading else "+"
    what = "Loading" if loading else "Unloading"
    deck.add(
        _qs_leg_comment(spec, qs, loading, keep_every),
        f"variable        leg equal {1 if loading else -1}",
        f"variable        {k} loop {first} {n}" if first > 1 else f"variable        {k} loop {n}",
    )
    if chunk is not None:
        deck.add(
            f"Resumed in increment {first}'s relaxation after chunk {chunk}: the wall is held "
            "at its target, the chunk loop\ncontinues with no calm checks counted (the state "
            "was kept after a check that found the rings moving)",
            "variable        calm equal 0",
            f"variable        chunk loop {chunk + 1} {chunks}",
            f"jump            SELF qs_{name}_relax",
        )
    keep = [] if keep_every is None else [
        f'  if "${{calm}} == 0 && $(step) >= ${{qsnext}} && ${{chunk}} < {chunks}" then '
        f'"jump SELF qs_{name}_keep_relaxing"',
        f"  label         qs_{name}_relax_next",
    ]
    deck.add(
        f"{what} increment ${{{k}}}: move the wall, hold it, relax in chunks",
        f"label           qs_{name}_step",
        f"variable        zstart equal $({start})",
        f"variable        ztarget equal $({target})",
        "variable        s0 equal $(step)",
        f"variable        zmove equal v_zstart{sign}v_rate*dt*(step-v_s0)",
        f"variable        ztop equal {move}",
        "run             ${nmove} post no",
        "variable        ztop equal $(v_ztarget)",
        "variable        calm equal 0",
        f"label           qs_{name}_relax",
        f"variable        chunk loop {chunks}",
        f"  run           {every} post no",
        f'  if "${{ke_ring}} < {thr}" then '
        '"variable calm equal $(v_calm+1)" else "variable calm equal 0"',
        f'  if "${{calm}} >= {calm}" then "jump SELF qs_{name}_calm"',
        *keep,
        "next            chunk",
        f"jump            SELF qs_{name}_relax",
        f'print           "{FAIL_MARK} quasi-static compression did not relax: {what.lower()} '
        f'increment ${{{k}}} of {n} still has KE per ring ${{ke_ring}} J > {thr} J after '
        f'{max_steps} steps (step $(step)); raise quasistatic.max_steps (the run goes on '
        'from its last kept state) or ke_per_ring"',
        "quit            3",
    )
    if keep_every is not None:
        deck.add(
            "Keep the relaxing state (written, then renamed: never torn); the previous one goes",
            f"label           qs_{name}_keep_relaxing",
            *_write_then_rename(QS_PARTIAL, relaxing),
            'if "${qsrelaxing} > 0" then "shell rm ${qsrelax}"',
            f"variable        qsrelax string {relaxing}",
            "variable        qsrelaxing equal 1",
            f"variable        qsnext equal $(step+{count(keep_every)})",
            f"jump            SELF qs_{name}_relax_next",
        )
    deck.add(
        f"Relaxed: sample the state, keep it in {qs_restart_name(name, '<k>')}",
        f"label           qs_{name}_calm",
        "variable        sample equal 1",
        f"run             $({out_every}*ceil(step/{out_every})+{out_every}) upto post no",
        "variable        sample equal 0",
        f'if "$(f_series[{relaxed}]) < 1" then "variable calm equal 0" '
        f'"jump SELF qs_{name}_relax"',
        f'print           "PAMFLOW_RELAXED {name} increment ${{{k}}} step $(step) '
        'strain $(v_strain) stress $(v_stress) ke_ring ${ke_ring}"',
        *_write_then_rename(QS_PARTIAL, kept),
        'if "${qskept} > 0" then "shell rm ${qsprev}"',
        'if "${qsrelaxing} > 0" then "shell rm ${qsrelax}"',
        "variable        qsrelaxing equal 0",
        f"variable        qsprev string {kept}",
        "variable        qskept equal 1",
        "variable        chunk delete",
        f"next            {k}",
        f"jump            SELF qs_{name}_step",
    )


def _qs_wall(deck: Deck, spec: CompressionSpec, wall_sigma: float, n: int,
             resume: ResumeFrom | None) -> None:
    """The top wall's start, increment dz and steps per move; it starts held at ztop0, or
    (resumed) where the last relaxed increment left it, with the first attempt's values."""
    if resume is None:
        ztop0 = f"$(v_zmax0+{num(wall_sigma)})"
        dz = f"$({spec.strain / n:.10g}*v_h0)"
        # steps per move, rounded up to whole output intervals (the wall stops at its target)
        nmove = (f"$(ceil(v_dz/(v_rate*dt)/{count(spec.output_every)})*"
                 f"{count(spec.output_every)})")
        held, where = "v_ztop0", ""
    else:
        m, (leg, k) = resume.measured, resume.increment or ("", 0)
        ztop0, dz, nmove = repr(m["ztop0"]), repr(m["dz"]), count(m["steps_per_move"])
        held = f"$(v_ztop0-{k if leg == QS_LEGS[0] else n - k}*v_dz)"
        when = "in" if resume.chunk is not None else "after"
        where = (f"\nResumed {when} {leg}ing increment {k} of {n}: the wall is held where "
                 "it left it, start values as the interrupted run measured them "
                 "(protocol.json)")
    deck.add(
        "Top wall: starts one wall sigma above the highest point (no first-step kick), moves\n"
        f"down in {n} increments of dz = strain*h0/{n} and back up the same way; the bottom "
        "wall stays at z = 0" + where,
        f"variable        rate equal {num(spec.rate)}",
        f"variable        ztop0 equal {ztop0}",
        f"variable        dz equal {dz}",
        f"variable        nmove equal {nmove}",
        f"variable        ztop equal {held}",
        "variable        disp equal v_ztop0-v_ztop",
        "variable        strain equal v_disp/v_h0",
    )


def quasistatic_compression_deck(scene: Scene, inp: StageInputs) -> Deck:
    """The compression in small strain steps, each relaxed before its state is sampled.

    With a strong Langevin drag (small TDAMP) the stress of a continuous cycle is partly
    drag on the moving rings; in a relaxed state the rings are at rest and the wall force is
    the structure's alone. Resumed (inp.resume with its increment), the deck reads the last
    relaxed increment's state and runs the increments after it."""
    spec = scene.protocols["compression"]
    assert isinstance(spec, CompressionSpec) and spec.quasistatic is not None
    r = inp.resume
    if r is not None and r.increment is None:
        raise ValueError("a quasi-static compression resumes only from a relaxed increment's "
                         "state (qs.<leg>.<k>.restart), not from a periodic checkpoint")
    qs = spec.quasistatic
    dt = scene.timestep("compression")
    n = int(count(qs.increments))
    relaxing = r is not None and r.chunk is not None
    prev = (r.kept if relaxing else r.checkpoint) if r else None  # the last relaxed state
    keep_every = scene.health.checkpoint_every if scene.health else None
    deck = _protocol_deck(
        scene, inp, "compression",
        f"Quasi-static loading-unloading cycle to strain {spec.strain:g} in {n} increments "
        f"per leg, each moved at {num(spec.rate)} m/s and relaxed to KE per ring < "
        f"{num(qs.ke_per_ring)} J"
        + ("" if qs.residual_force is None else
           f" (quasistatic.residual_force {qs.residual_force:g}: the KE of a ring drifting at "
           f"{qs.residual_force:g} g TDAMP)")
        + "; stress sampled in the relaxed states (v_relaxed = 1).",
    )
    _protocol_measure(deck, r)
    _qs_wall(deck, spec, scene.contact.wall_sigma, n, r)
    wall = _compression_walls(deck, scene, inp)
    deck.add(
        "Relaxed states: while the wall moves, or the rings still move, the wall force holds\n"
        "drag and inertia; only the sample taken after an increment relaxed is the structure's\n"
        "quasi-static stress. v_relaxed = 1 marks that row (the analysis keeps only those).",
        "variable        sample equal 0",
        f"variable        relaxed equal v_sample*(v_ke_ring<{num(qs.ke_per_ring)})",
    )
    deck.add(
        "qsprev: the last relaxed increment's state file, if qskept = 1 (removed once the "
        "next is kept);\nqsrelax: the relaxing increment's kept state, if qsrelaxing = 1 "
        "(removed once the next is kept\nor the increment relaxed); qsnext: the step after "
        "which the next relaxing state is kept",
        f"variable        qsprev string {prev or 'none'}",
        f"variable        qskept equal {1 if prev else 0}",
        f"variable        qsrelax string {r.checkpoint if relaxing else 'none'}",
        f"variable        qsrelaxing equal {1 if relaxing else 0}",
        f"variable        qsnext equal $(step+{count(keep_every or 0)})",
    )
    series, traj = _outputs(inp)
    names = ["v_t", "v_leg", "v_ztop", "v_strain", "v_fwall", "v_stress", f"f_{wall}[1]",
             "v_ke_ring", "v_relaxed"]
    fx.series_block(deck, spec.output_every, names, series)
    fx.health_block(deck, scene, spec.output_every, dt)
    fx.trajectory_block(deck, spec.dump_every, traj)
    relaxed = names.index("v_relaxed") + 1  # f_series[k]: the row just written
    if r is None:
        deck.add(
            "Protocol geometry, for the analysis (and for resuming)",
            'print           """{"h0": ${h0}, "area0": ${area0}, "zmin0": ${zmin0}, '
            '"zmax0": ${zmax0}, "ztop0": ${ztop0}, "quasistatic": true, '
            f'"increments": {n}, "dz": ${{dz}}, "steps_per_move": ${{nmove}}, '
            '"timestep": $(dt)}""" file protocol.json',
        )
        deck.add(
            "Start state: the wall held at ztop0 for one output interval; its series row "
            "(strain 0, the mean\nover those steps) is the curve's first point",
            f"run             {spec.output_every} post no",
        )
    leg, k = r.increment if r and r.increment else (QS_LEGS[0], 0)
    chunk = r.chunk if r else None
    first = k if chunk is not None else k + 1  # relaxing k, or k relaxed
    if leg == QS_LEGS[0] and first <= n:
        _qs_leg(deck, spec, qs, loading=True, relaxed=relaxed, first=first, chunk=chunk,
                keep_every=keep_every)
    on_unload = leg == QS_LEGS[1]
    if (unload_first := first if on_unload else 1) <= n:
        _qs_leg(deck, spec, qs, loading=False, relaxed=relaxed, first=unload_first,
                chunk=chunk if on_unload else None, keep_every=keep_every)
    fx.finish_block(deck)
    return deck


def shear_deck(scene: Scene, inp: StageInputs) -> Deck:
    spec = scene.protocols["shear"]
    assert isinstance(spec, ShearSpec)
    if not inp.top_rings or not inp.bottom_rings:
        raise ValueError("shear needs top and bottom ring layers")
    axis = spec.direction
    deck = _protocol_deck(scene, inp, "shear",
                          f"Simple shear along {axis} to strain {spec.strain:g} and back at "
                          f"{num(spec.rate)} m/s; top and bottom ring layers held rigid.")
    _shear_layers(deck, spec, inp)
    _protocol_measure(deck, inp.resume)
    r = inp.resume.measured if inp.resume else None
    deck.add(
        "Shear: the top layer translates at constant speed; strain = displacement / h0",
        f"variable        rate equal {num(spec.rate)}",
        _nleg(spec, r),
        "variable        s0 equal 0",
        "variable        disp equal v_rate*dt*(step-v_s0)",
        "variable        strain equal v_disp/v_h0",
    )
    _shear_mobile(deck, scene, inp, axis)
    series, traj = _outputs(inp)
    fx.series_block(
        deck,
        spec.output_every,
        ["v_t", "v_leg", "v_disp", "v_strain", "v_ftop", "v_fnorm", "v_stress", "v_ke_ring"],
        series,
    )
    fx.health_block(deck, scene, spec.output_every, scene.timestep("shear"))
    if inp.probe:  # the cycle's checkpoints must not be overwritten by the probe's states
        deck.add("Probe: no checkpoints", "restart         0")
    fx.trajectory_block(deck, spec.dump_every, traj)
    if r is None and not inp.probe:
        deck.add(
            "Protocol geometry, for the analysis (and for resuming from a checkpoint)",
            'print           """{"h0": ${h0}, "area0": ${area0}, "zmin0": ${zmin0}, '
            '"zmax0": ${zmax0}, "steps_per_leg": ${nleg}, "timestep": $(dt)}""" '
            "file protocol.json",
        )
    vel = {"x": f"{num(spec.rate)} 0 0", "y": f"0 {num(spec.rate)} 0"}[axis]
    deck.add("Loading: the top layer moves", f"fix             drive top move linear {vel}")
    deck.add(*_leg_run("Loading", resume=r is not None))
    if inp.probe:
        deck.add("Probe for the max sustainable strain: no unloading",
                 'print           "PAMFLOW_DONE"')
        return deck
    _shear_unload(deck, spec)
    fx.finish_block(deck)
    return deck


def _shear_layers(deck: Deck, spec: ShearSpec, inp: StageInputs) -> None:
    """The top and bottom ring layers, held rigid (at rest); the rest is 'mobile'."""
    deck.add(
        f"Layers held rigid: the {len(inp.top_rings)} top and {len(inp.bottom_rings)} bottom "
        f"rings (centres in the top and bottom {spec.layer:g} of the centre-height span)",
        "group           top molecule " + " ".join(map(str, inp.top_rings)),
        "group           bottom molecule " + " ".join(map(str, inp.bottom_rings)),
        "group           held union top bottom",
        "group           mobile subtract all held",
        "velocity        held set 0 0 0",
    )


def _shear_mobile(deck: Deck, scene: Scene, inp: StageInputs, axis: str) -> None:
    """Gravity, floor and damped rigid-body motion of the mobile rings only, and the force
    of the sample on the top layer (the measured stress)."""
    fx.gravity_block(deck, scene, group="mobile")
    fx.floor_block(deck, scene)
    fx.rigid_block(deck, scene, scene.dynamics.damping, group="mobile",
                   masses=fx.type_masses(scene, inp.site_type, inp.site_mass))
    _ke_variable(deck, inp.n_rings - len(inp.top_rings) - len(inp.bottom_rings))
    deck.add(
        "Force of the sample on the top layer (pair forces only: gravity acts on 'mobile')",
        f"compute         ftop top reduce sum f{axis} fz",
        "variable        t equal time",
        "variable        ftop equal c_ftop[1]",
        "variable        fnorm equal c_ftop[2]",
        "variable        stress equal -v_ftop/v_area0  # stress needed to drive the top layer",
        "variable        leg equal 1",
    )


def _shear_unload(deck: Deck, spec: ShearSpec) -> None:
    """Unloading: the top layer back to the start at the same speed."""
    back = {"x": f"{num(-spec.rate)} 0 0", "y": f"0 {num(-spec.rate)} 0"}[spec.direction]
    deck.add(
        "Unloading: back to the start at the same speed (absolute steps: the same numbers\n"
        "whether the run went through or was resumed from a checkpoint)",
        "unfix           drive",
        f"fix             drive top move linear {back}",
        "variable        dmax equal $(v_rate*dt*(v_nleg-v_s0))",
        "variable        s1 equal ${nleg}",
        "variable        disp equal v_dmax-v_rate*dt*(step-v_s1)",
        "variable        leg equal -1",
        "run             $(2*v_nleg) upto",
    )


def actuation_steps(scene: Scene) -> int:
    """Steps of the actuation run: its duration, rounded up to whole output intervals."""
    spec = scene.protocols["actuation"]
    assert isinstance(spec, ActuationSpec)
    dt = scene.timestep("actuation")
    return int(count(max(1, -(-round(spec.duration / dt) // spec.output_every))
                     * spec.output_every))


def actuation_deck(scene: Scene, inp: StageInputs) -> Deck:
    spec = scene.protocols["actuation"]
    assert isinstance(spec, ActuationSpec)
    dt = scene.timestep("actuation")
    steps = actuation_steps(scene)
    deck = Deck(
        _header(
            scene,
            "actuation",
            f"Electrostatic actuation: the charges come on in the settled structure, which "
            f"then moves freely for {num(steps * dt)} s (floor, gravity, no other walls).",
        )
    )
    _common(deck, scene, inp, restart=True)
    _charges(deck, scene, inp)
    fx.gravity_block(deck, scene)
    wall = fx.floor_block(deck, scene)
    fx.rigid_block(deck, scene, scene.damping("actuation"),
                   masses=fx.type_masses(scene, inp.site_type, inp.site_mass))
    _ke_variable(deck, inp.n_rings)
    fx.timestep_block(deck, dt, resume=inp.resume is not None)
    deck.add(
        "Shape metrics of the surface points: bounding box, centre-of-mass height, gyration\n"
        "(mass-weighted; compute gyration's vector is the tensor xx yy zz xy xz yz)",
        "variable        t equal time",
        *[f"variable        {a}{e} equal bound(points,{a}{e})"
          for a in "xyz" for e in ("min", "max")],
        "variable        comz equal xcm(points,z)",
        "compute         gyr points gyration",
    )
    names = ["v_t", "v_ke_ring", *[f"v_{a}{e}" for a in "xyz" for e in ("min", "max")],
             "v_comz", "c_gyr", *[f"c_gyr[{k}]" for k in range(1, 7)]]
    if wall:
        names.append(f"f_{wall}[1]")
    # sampled, not averaged: the analysis measures the shape change from the first row, the
    # state when the charges come on; the floor force here is not analysed
    series, traj = _outputs(inp)
    fx.series_block(deck, spec.output_every, names, series, average=False)
    fx.health_block(deck, scene, spec.output_every, dt)
    fx.trajectory_block(deck, spec.dump_every, traj)
    if inp.resume is not None:
        deck.add(f"Free motion under the charges, resumed: up to step {steps}",
                 f"run             {steps} upto")
    else:
        deck.add(f"Free motion under the charges: {steps} steps", f"run             {steps}")
    fx.finish_block(deck)
    return deck


DECK_BUILDERS = {
    "equilibrate": equilibrate_deck,
    "charge": charge_deck,
    "compression": compression_deck,
    "shear": shear_deck,
    "actuation": actuation_deck,
}
