# pamflow demo config: small scenes that run end to end with `snakemake --cores 2` in minutes.
# Geometry and contact values are the paper's Fig. 3 rings (paper_values.yaml); the samples
# are smaller and loading is faster than in the paper so the demo stays short. Every key is
# documented in config/README.md; config/paper.yaml holds the paper's own scenes.

# Rest state (README, "Rest state"): every scene settles at TDAMP 1 ms until the force left
# on a ring is below 1 % of its weight (settle.residual_force). Up to 1 ms the settled state is
# a smooth function of the build (replicas of the drop agree to 2e-3 in modulus; at the old
# 10 ms default a 5 um change of the drop moved the modulus x70); it is not the paper's TDAMP
# 10 us state (config/paper.yaml settles at 100 us, which is), but 26x cheaper to reach.
x-settle-j4: &settle_j4 {timestep: 5 us, damping: 1 ms, residual_force: 0.01, max_steps: 4000000}
x-settle-t6: &settle_t6 {timestep: 2 us, damping: 1 ms, residual_force: 0.01, max_steps: 8000000}
# The actuation scenes start from a light settle (TDAMP 10 ms, same 1 % criterion): at 1 ms the
# 78-ring ladder took 1.07e6 steps (627 s) and the 30-ring T-shape (400 points per ring) was
# still 2e3 x above its threshold after 6e4 steps; their start shape is one draw of a packing.
x-settle-act: &settle_act {timestep: 5 us, damping: 10 ms, residual_force: 0.01}

# One LAMMPS thread per job: the demo's samples (360-1 800 points) gain nothing from a second
# OpenMP thread, two 1-thread jobs keep both cores busy, and 1 thread makes every run
# bit-reproducible (2 threads vary the summation order from run to run).
threads: 1

scenes:
  j4_cube:
    description: uncharged J4 (NbO) cube, compression and shear cycles
    lattice: {topology: J4, cells: [2, 2, 2], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_j4
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}
      shear: {strain: 0.5, rate: 10 cm/s, to_failure: true}  # cycle to 0.9 x the max sustainable strain

  t6_cube:
    description: uncharged T6 (polybenzene) cube, compression and shear cycles
    lattice: {topology: T6, cells: [2, 2, 2], R: 2.35 mm, d: 0.37 mm, points: 95, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_t6  # wall sigma 0.5 mm: stiffer floor contact
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}
      shear: {strain: 0.5, rate: 10 cm/s, to_failure: true}  # cycle to 0.9 x the max sustainable strain

  j4_cell:
    replicas: 5  # independent realisations: tables give mean and 95 % CI
    description: one J4 cell, uncharged twin of j4_charged (stiffening reference)
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_j4
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  j4_charged:
    replicas: 5  # independent realisations: tables give mean and 95 % CI
    description: one J4 cell, the paper's 1 nC per point (on 12 sites per ring), compression
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      # on 12 sites per ring (model sites: in the settled cell per-ring force 0.2-0.3 % and
      # torque 0.9 % off every point charged, README "Charge models"; a tenth of the cost
      # per charged step here)
      charge: {model: sites, n_sites: 12, amount: 1 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_j4
    # charged, the rings stay restless near rest (KE per ring swinging 5-75 x the 1 % threshold
    # after 4.5e5 steps in a T6 layer): the charged relax stops at 5 % of the weight
    charging: {residual_force: 0.05, max_steps: 600000}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  t6_layer:
    replicas: 5  # independent realisations: tables give mean and 95 % CI
    description: T6 2x2x1 cells (12 rings), uncharged twin of t6_charged
    paper: figure3
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_t6
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  t6_charged:
    replicas: 5  # independent realisations: tables give mean and 95 % CI
    description: T6 2x2x1 cells, 0.3 nC on every point (1 nC blows this small sample apart), compression
    paper: figure3
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, n_sites: 18, amount: 0.3 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: *settle_t6
    charging: {residual_force: 0.05, max_steps: 1500000}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  t_shape:
    description: >
      reduced J4 T-shape (30 rings, paper 192) of the paper's rings (R 6.2 mm, d 3.7 mm, 2 g),
      1 uC per ring on 14 charge sites per ring (auto); free actuation on the floor
    paper: T_shape
    lattice:
      topology: J4
      boxes: [[[1, 0, 0], [2, 2, 1]], [[0, 2, 0], [3, 3, 1]]]  # lying flat: stem 1x2, bar 3x1
      R: 6.2 mm
      d: 3.7 mm
      # 400 points (1.2 mm apart, ~sigma): with 150 (2.0 mm) a ring slipped through another
      # between points at ~40 ms under the Coulomb push (the catenation check stopped the stage)
      points: 400
      mass: 2 g
    effects:
      # floor softer than the compression walls' 1 J: a 2 g ring on a 1 J wall rings at
      # omega = 3.2e5 rad/s, near the Verlet limit at the 5 us settle step
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 0.1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: *settle_act
    protocols:
      actuation: {duration: 60 ms, output_every: 100, dump_every: 1200}

  ladder:
    description: >
      reduced J4 ladder (78 rings: two 5-cell rails, 3 rungs; paper 540) of the Fig. 3 rings
      (1 g), 0.1 uC per ring on 14 charge sites per ring (auto); free actuation on the floor
    paper: ladder
    lattice:
      topology: J4
      boxes: [[[0, 0, 0], [5, 1, 1]], [[0, 2, 0], [5, 3, 1]],
              [[0, 1, 0], [1, 2, 1]], [[2, 1, 0], [3, 2, 1]], [[4, 1, 0], [5, 2, 1]]]
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 1 g
    effects:
      # floor softer than 1 J: a 1 g ring on a 1 J wall is past the Verlet limit at 5 us
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 0.1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 0.1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: *settle_act
    protocols:
      actuation: {duration: 120 ms, output_every: 500, dump_every: 4000}

# Composite figures (and stiffening.csv) from the scenes above.
figures:
  figure2: {J4: j4_cube, T6: t6_cube}
  figure3:
    J4: {uncharged: j4_cell, charged: j4_charged}
    T6: {uncharged: t6_layer, charged: t6_charged}

# Numerics presets (config/README.md, "Presets"): a scene picks one with `preset: <name>`;
# its settings replace the scene's values for the keys it lists. They change numerics only
# (timestep, charge model, cutoff), never the physics a scene defines (geometry, contact,
# charge, TDAMP, rate). Errors and costs measured by `snakemake --cores 2 accuracy_cost`.
presets:
  # Each samples the compression every 100 us and dumps every 2 ms of simulated time, so
  # their curves are compared at the same instants.
  paper:
    description: the paper's numerics (Fig. 2 compression timestep 0.1 us, every point charged)
    set: {dynamics.timestep: 0.1 us, effects.charge.model: points,
          protocols.compression.output_every: 1000, protocols.compression.dump_every: 20000}
  balanced:
    description: >
      20x the paper's timestep (TDAMP/5 at the paper's 10 us), auto's 14 (J4) / 24 (T6)
      charge sites per ring
    set: {dynamics.timestep: 2 us, effects.charge.model: sites, effects.charge.n_sites: auto,
          protocols.compression.output_every: 50, protocols.compression.dump_every: 1000}
  fast:
    description: >
      balanced, with 6 charge sites per ring, a 5 cm Coulomb cutoff and a looser settle
      (KE per ring 1e-9 J once instead of 1e-10 J three checks in a row)
    set: {dynamics.timestep: 2 us, effects.charge.model: sites, effects.charge.n_sites: 6,
          effects.charge.cutoff: 5 cm, protocols.compression.output_every: 50,
          protocols.compression.dump_every: 1000, settle.ke_per_ring: 1e-9 J,
          settle.calm_checks: 1}

# The accuracy-cost study (`snakemake --cores 2 accuracy_cost`, results/study/): the demo
# cells below under the paper's loading physics (TDAMP 10 us, 1 cm/s), one knob at a time,
# the most accurate setting of each sweep first; then the presets side by side.
study:
  protocol: compression
  threads: 1
  set: {dynamics.damping: 10 us, protocols.compression.rate: 1 cm/s}
  presets: [paper, balanced, fast]
  # the charged cell is not among them: its loading response is a series of ring contacts
  # whose timing no setting reproduces (README, "Accuracy and cost"); its charge knobs
  # compare the charged equilibrium instead, and benchmarks/preset_cost.py times its presets
  preset_scenes: [j4_cell, t6_layer]
  sweeps:
    j4_cell:
      timestep:
        # output and dumps at the same simulated times for every timestep (100 us, 2 ms):
        # sampled every 100 steps instead, the 0.1 us run catches the wall's start transient
        # (a 10 us stress spike) and the 1-2 us runs do not, which biased the modulus fit
        labels: [0.1us, 0.25us, 0.5us, 1us, 2us]
        values:
          - {dynamics.timestep: 0.1 us, protocols.compression.output_every: 1000,
             protocols.compression.dump_every: 20000}
          - {dynamics.timestep: 0.25 us, protocols.compression.output_every: 400,
             protocols.compression.dump_every: 8000}
          - {dynamics.timestep: 0.5 us, protocols.compression.output_every: 200,
             protocols.compression.dump_every: 4000}
          - {dynamics.timestep: 1 us, protocols.compression.output_every: 100,
             protocols.compression.dump_every: 2000}
          - {dynamics.timestep: 2 us, protocols.compression.output_every: 50,
             protocols.compression.dump_every: 1000}
      points: {key: lattice.points, values: [150, 100, 60, 40, 30]}
      rate:
        # first the quasi-static limit: 10 strain steps per leg, each relaxed (TDAMP 100 us
        # while relaxing; at 10 us, or to 1e-10 J per ring, the 6-ring cell kept creeping
        # past 1e6 steps in an increment) to 1e-9 J per ring
        labels: [quasistatic, 0.25cm_s, 0.5cm_s, 1cm_s, 2cm_s, 5cm_s]
        values:
          - protocols.compression.quasistatic: {increments: 10, ke_per_ring: 1e-9 J,
                                                check_every: 1000, max_steps: 3000000,
                                                damping: 100 us}
          - {protocols.compression.rate: 0.25 cm/s}
          - {protocols.compression.rate: 0.5 cm/s}
          - {protocols.compression.rate: 1 cm/s}
          - {protocols.compression.rate: 2 cm/s}
          - {protocols.compression.rate: 5 cm/s}
      settle:
        # One rest criterion for every damping: the force left on a ring below 0.2 % of its
        # weight (settle.residual_force; a fixed ke_per_ring stops a 100 us settle at 14 % of
        # the weight unbalanced and a 10 us one at once). Overdamped (TDAMP <= 100 us here)
        # the rings follow one path at a speed proportional to TDAMP, so 50 us and 100 us end
        # in the state the paper's 10 us would reach after ~25x the steps of 100 us
        # (config/settle_paths.yaml, README "Accuracy and cost"); 300 us and up do not.
        # Checks every 0.05 s x 100 us / TDAMP of simulated time.
        labels: [50us, 100us, 300us, 1ms, 3ms, 10ms]
        values:
          - {settle.damping: 50 us, settle.residual_force: 0.002, settle.check_every: 20000,
             settle.max_steps: 20000000}
          - {settle.damping: 100 us, settle.residual_force: 0.002, settle.check_every: 10000,
             settle.max_steps: 10000000}
          - {settle.damping: 300 us, settle.residual_force: 0.002, settle.check_every: 3300,
             settle.max_steps: 4000000}
          - {settle.damping: 1 ms, settle.residual_force: 0.002, settle.max_steps: 2000000}
          - {settle.damping: 3 ms, settle.residual_force: 0.002, settle.max_steps: 2000000}
          - {settle.damping: 10 ms, settle.residual_force: 0.002, settle.max_steps: 2000000}
    t6_layer:
      timestep:
        # output and dumps at the same simulated times for every timestep (100 us, 2 ms):
        # sampled every 100 steps instead, the 0.1 us run catches the wall's start transient
        # (a 10 us stress spike) and the 1-2 us runs do not, which biased the modulus fit
        labels: [0.1us, 0.25us, 0.5us, 1us, 2us]
        values:
          - {dynamics.timestep: 0.1 us, protocols.compression.output_every: 1000,
             protocols.compression.dump_every: 20000}
          - {dynamics.timestep: 0.25 us, protocols.compression.output_every: 400,
             protocols.compression.dump_every: 8000}
          - {dynamics.timestep: 0.5 us, protocols.compression.output_every: 200,
             protocols.compression.dump_every: 4000}
          - {dynamics.timestep: 1 us, protocols.compression.output_every: 100,
             protocols.compression.dump_every: 2000}
          - {dynamics.timestep: 2 us, protocols.compression.output_every: 50,
             protocols.compression.dump_every: 1000}
      rate:
        # first the quasi-static limit: 10 strain steps per leg, each relaxed (TDAMP 100 us
        # while relaxing: at 10 us the relaxation is an overdamped creep) to 1e-10 J per ring
        labels: [quasistatic, 0.25cm_s, 0.5cm_s, 1cm_s, 2cm_s, 5cm_s]
        values:
          - protocols.compression.quasistatic: {increments: 10, check_every: 1000,
                                                max_steps: 1000000, damping: 100 us}
          - {protocols.compression.rate: 0.25 cm/s}
          - {protocols.compression.rate: 0.5 cm/s}
          - {protocols.compression.rate: 1 cm/s}
          - {protocols.compression.rate: 2 cm/s}
          - {protocols.compression.rate: 5 cm/s}
    j4_charged:
      charge:
        labels: [points, sites24, sites12, sites8, sites6, sites4]
        values:
          - {effects.charge.model: points}
          - {effects.charge.model: sites, effects.charge.n_sites: 24}
          - {effects.charge.model: sites, effects.charge.n_sites: 12}
          - {effects.charge.model: sites, effects.charge.n_sites: 8}
          - {effects.charge.model: sites, effects.charge.n_sites: 6}
          - {effects.charge.model: sites, effects.charge.n_sites: 4}
      cutoff:
        labels: [20cm, 5cm, 2cm, 1cm]
        values:
          - {effects.charge.model: sites, effects.charge.cutoff: 20 cm}
          - {effects.charge.model: sites, effects.charge.cutoff: 5 cm}
          - {effects.charge.model: sites, effects.charge.cutoff: 2 cm}
          - {effects.charge.model: sites, effects.charge.cutoff: 1 cm}

# Convergence in sample size (`snakemake --cores 2 convergence`, results/convergence/): the
# paper's Fig. 3 rings (100 / 95 points) at growing sizes, uncharged and charged (the paper's
# 1 nC per point, T6 0.3 nC: 1 nC blows the small T6 samples apart), on `auto` sites per ring
# (14 J4 / 24 T6: within 0.5 % of every point charged in settled samples), 3 replicas each,
# settled and loaded like the demo cells. `sizes` run with `convergence`; planned_sizes only with `convergence_planned`
# (plan them with -n, or under SLURM).
x-conv-j4: &conv_j4
  lattice: {topology: J4, R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
  effects:
    contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
    gravity: {g: 9.81 m/s^2}
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: *settle_j4
  charging: {residual_force: 0.05, max_steps: 600000}
  protocols:
    compression: {strain: 0.1, rate: 5 cm/s}
x-conv-t6: &conv_t6
  lattice: {topology: T6, R: 2.35 mm, d: 0.37 mm, points: 95, mass: 10 g}
  effects:
    contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
    gravity: {g: 9.81 m/s^2}
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: *settle_t6
  charging: {residual_force: 0.05, max_steps: 1500000}
  protocols:
    compression: {strain: 0.1, rate: 5 cm/s}
convergence:
  replicas: 3
  charge: {model: sites, amount: 1 nC, per: point, cutoff: 20 cm}
  topologies:
    J4:
      scene: *conv_j4
      sizes: [[1, 1, 1], [2, 1, 1], [2, 2, 1], [2, 2, 2]]  # 6, 12, 24, 48 rings
      planned_sizes: [[3, 3, 3]]                        # 162 (the paper's Fig. 3)
      # every J4 point also quasi-statically, on the same settle and charge relax: at 5 cm/s
      # and TDAMP 100 us a ring moving with the wall feels a drag of 50x its weight, so the
      # rate modulus is mostly drag. A 2 % cycle (the modulus fit's window) in 0.5 % steps,
      # each relaxed like the charge relax (TDAMP 1 ms, force left on a ring below 5 % of its
      # weight; to 1 % one increment took 3e5 steps uncharged and > 1.5e6 charged)
      quasistatic:
        strain: 0.02
        relax: {increments: 4, residual_force: 0.05, damping: 1 ms, check_every: 1000,
                max_steps: 2000000}
    T6:
      scene: *conv_t6
      charge: {model: sites, amount: 0.3 nC, per: point, cutoff: 20 cm}
      sizes: [[2, 2, 1]]                                # 12 rings
      planned_sizes: [[2, 2, 2], [3, 3, 2], [3, 3, 3]]  # 28, 68, 104

# The d/R x charge stiffening map (`snakemake --cores 2 charge_map`, results/charge_map/):
# per topology the demo cell (J4 1 cell, 6 rings; T6 2x2x1, 12 rings; 60 points at the
# reference d) at four d/R, d = (d/R) R at the Fig. 3 R, with the contact sigma / d, epsilon /
# sigma and point spacing / sigma of the reference kept (similar rings: points grow as Rm/d), uncharged
# and charged to G = Q^2/(4 pi eps0 L^2)/(m g) = 0.5, 2 and 5 (Q per ring on 12 / 18 sites,
# L the centre spacing of linked rings), 3 replicas each, settled, relaxed and loaded like
# the demo cells. d/R stops below the limit the contact shell leaves (0.321 J4, 0.226 T6 at
# sigma/d 1.4 / 1.35; README "d/R x charge map"). charge_map_planned plans the same map at
# the paper's sizes (3x3x3 cells) with 5 replicas (plan it with -n, or under SLURM).
x-cmap-j4: &cmap_j4
  lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
  effects:
    contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
    gravity: {g: 9.81 m/s^2}
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: *settle_j4
  charging: {residual_force: 0.05, max_steps: 600000}
  protocols:
    compression: {strain: 0.1, rate: 5 cm/s}
x-cmap-t6: &cmap_t6
  lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
  effects:
    contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
    gravity: {g: 9.81 m/s^2}
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: *settle_t6
  charging: {residual_force: 0.05, max_steps: 1500000}
  protocols:
    compression: {strain: 0.1, rate: 5 cm/s}
charge_map:
  replicas: 3
  planned_replicas: 5
  groups: [0.5, 2, 5]
  charge: {model: sites, n_sites: auto, cutoff: 20 cm}
  # The map in docs/charge_map ran on 12 (J4) / 18 (T6) sites per ring, the counts kept here.
  # In these settled 60-point cells they are 0.9 % (J4) and 2.1-2.7 % (T6) off every point
  # charged in torque, and each run says so (README "Charge models"); at the planned paper
  # sizes drop them for auto's 14 / 24.
  topologies:
    J4:
      scene: *cmap_j4
      charge: {n_sites: 12}
      d_over_R: [0.12, 0.16, 0.24, 0.30]  # 0.30: the paper's J4 (0.2985)
      planned_cells: [3, 3, 3]            # 162 rings, the paper's Fig. 3 J4
    T6:
      scene: *cmap_t6
      charge: {n_sites: 18}
      d_over_R: [0.08, 0.12, 0.16, 0.20]  # 0.16: the paper's T6 (0.157)
      planned_cells: [3, 3, 3]            # 104 rings
