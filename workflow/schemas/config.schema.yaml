$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  pamflow configuration. Every quantity is a string with units ("2.68 mm", "10 g", "1 us");
  dimensions are checked by pamflow.config after this schema has filled in the defaults.
  config/README.md documents every key.
type: object
additionalProperties: false
patternProperties:
  "^x-": {description: "free blocks for YAML anchors (&name / <<: *name), ignored"}

$defs:
  n_sites:
    description: sites per ring of the sites charge model, or auto (14 J4, 24 T6)
    oneOf:
      - {type: integer, minimum: 3}
      - {type: string, enum: [auto]}
  quantity:
    type: string
    pattern: "^\\s*[-+]?[0-9.]+([eE][-+]?[0-9]+)?\\s*[A-Za-z].*\\Z"
    description: a number followed by its unit, e.g. "2.68 mm"
  cell_box:
    type: array
    description: half-open range of cells [[x0, y0, z0], [x1, y1, z1]]
    items: {type: array, items: {type: integer}, minItems: 3, maxItems: 3}
    minItems: 2
    maxItems: 2
  length_box:
    type: object
    additionalProperties: false
    required: [lo, hi]
    properties:
      lo: {type: array, items: {$ref: "#/$defs/quantity"}, minItems: 3, maxItems: 3}
      hi: {type: array, items: {$ref: "#/$defs/quantity"}, minItems: 3, maxItems: 3}

  lattice:
    type: object
    additionalProperties: false
    required: [topology, R, d, points, mass]
    properties:
      topology: {type: string, enum: [J4, T6], description: crystal net of the ring centres}
      cells:
        type: array
        items: {type: integer, minimum: 1}
        minItems: 3
        maxItems: 3
        description: cuboid of nx x ny x nz cubic cells
      boxes:
        type: array
        items: {$ref: "#/$defs/cell_box"}
        minItems: 1
        description: union of cell boxes (T-shape, ladder)
      trim: {$ref: "#/$defs/length_box"}
      R: {$ref: "#/$defs/quantity", description: inner (hole) radius of a ring}
      d: {$ref: "#/$defs/quantity", description: tube thickness of a ring}
      points: {type: integer, minimum: 4, description: surface points per ring}
      mass: {$ref: "#/$defs/quantity", description: mass of one ring}
      edge_length:
        type: string
        default: auto
        description: ring-centre distance of linked rings; "auto" maximises clearance
      floor_gap:
        $ref: "#/$defs/quantity"
        description: >
          height of the lowest surface point above the floor at build time; default is the
          wall sigma (walls closer than sigma give huge first-step forces)

  contact:
    type: object
    additionalProperties: false
    properties:
      law:
        type: string
        enum: [wca, eq1]
        default: wca
        description: >
          eq1 = the paper's eps*(sigma/r)^12 cut at sigma (force jumps by 12 eps/sigma at r = sigma);
          wca = eps*[(sigma/r)^12 - 2 (sigma/r)^6 + 1] cut at sigma (force-continuous, default)
      epsilon: {$ref: "#/$defs/quantity", default: "0.01 J"}
      sigma: {$ref: "#/$defs/quantity", default: "1.12 mm"}
      wall_epsilon: {$ref: "#/$defs/quantity", default: "1 J"}
      wall_sigma: {$ref: "#/$defs/quantity", default: "0.89 mm"}

  gravity:
    type: object
    additionalProperties: false
    properties:
      g: {$ref: "#/$defs/quantity", default: "9.81 m/s^2"}

  charge:
    type: object
    additionalProperties: false
    required: [amount]
    properties:
      model:
        type: string
        enum: [points, sites]
        default: points
        description: >
          points: every surface point carries the ring's charge / Np (the paper's model, all
          pairs within the cutoff); sites: n_sites charges per ring on the circle of radius
          sqrt(Rm^2 + r^2/2) in the ring plane (matches the surface charge's quadrupole), the
          surface points keep the contacts (see README, "Charge models", for its error)
      n_sites:
        $ref: "#/$defs/n_sites"
        default: auto
        description: >
          sites per ring for model sites; auto = 14 (J4) or 24 (T6), the fewest whose per-ring
          force and torque errors stay below 0.5 % in the settled Fig. 3 samples
      amount: {$ref: "#/$defs/quantity", description: charge per 'per' unit}
      per: {type: string, enum: [point, ring, total], default: point}
      cutoff: {$ref: "#/$defs/quantity", default: "20 cm"}
      ring_map:
        type: object
        additionalProperties: {type: number}
        description: "optional per-ring factors {ring id (1-based): factor}; unlisted rings get 1"

  effects:
    type: object
    additionalProperties: false
    description: the physics a scene switches on; an effect that is absent is not simulated
    properties:
      contact: {$ref: "#/$defs/contact", default: {}}
      gravity: {$ref: "#/$defs/gravity"}
      charge: {$ref: "#/$defs/charge"}

  dynamics:
    type: object
    additionalProperties: false
    properties:
      timestep: {$ref: "#/$defs/quantity", default: "1 us"}
      damping: {$ref: "#/$defs/quantity", default: "10 us", description: Langevin TDAMP during loading}
      seed: {type: integer, minimum: 1, default: 12345}
      neighbor_skin: {$ref: "#/$defs/quantity", default: "0.2 mm"}

  settle:
    type: object
    additionalProperties: false
    properties:
      damping: {$ref: "#/$defs/quantity", default: "20 ms", description: Langevin TDAMP while settling}
      timestep: {$ref: "#/$defs/quantity", description: overrides dynamics.timestep while settling}
      contact_law:
        enum: [wca, eq1]
        description: >
          contact law while settling and charging (default: the scene's law). eq1 has no rest
          state in discrete time (its force jumps by 12 eps/sigma at r = sigma, so resting
          contacts chatter and the KE never reaches the threshold): eq1 scenes settle with wca
      ke_per_ring:
        $ref: "#/$defs/quantity"
        description: >
          rest threshold on the kinetic energy per ring (default 1e-10 J; give this or
          residual_force, not both)
      residual_force:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        description: >
          rest threshold as the force left on a ring, a fraction of its weight: KE per ring
          below 1/2 m (f g TDAMP)^2, the KE of a ring that Langevin drag holds at the drift
          speed f g TDAMP. Means the same at every settle damping, unlike ke_per_ring
          (needs gravity)
      soft_floor:
        type: object
        additionalProperties: false
        required: [wall_epsilon, timestep]
        description: >
          settle first on a floor wall softened to wall_epsilon (below
          effects.contact.wall_epsilon), at a timestep only the soft floor allows, until the
          rest threshold holds; then finish at the true floor and settle timestep from that
          state. The floor is the stiffest contact, so it caps the settle timestep; the rest
          state is the same within the settle tolerance (README, "Rest state"), so this is a
          numerical knob (equilibrate stage only)
        properties:
          wall_epsilon: {$ref: "#/$defs/quantity", description: the soft floor's epsilon}
          timestep: {$ref: "#/$defs/quantity", description: timestep on the soft floor}
      check_every: {type: integer, minimum: 1, default: 1000}
      calm_checks: {type: integer, minimum: 1, default: 3, description: consecutive checks below threshold}
      min_steps: {type: integer, minimum: 0, default: 5000}
      max_steps: {type: integer, minimum: 1, default: 400000}
      dump_every: {type: integer, minimum: 1, default: 2000}

  compression:
    type: object
    additionalProperties: false
    properties:
      strain: {type: number, exclusiveMinimum: 0, default: 0.1}
      rate: {$ref: "#/$defs/quantity", default: "1 cm/s", description: top wall speed}
      timestep: {$ref: "#/$defs/quantity", description: overrides dynamics.timestep}
      output_every: {type: integer, minimum: 1, default: 100}
      dump_every: {type: integer, minimum: 1, default: 2000}
      quasistatic: {$ref: "#/$defs/quasistatic"}

  quasistatic:
    type: object
    additionalProperties: false
    description: >
      quasi-static compression: the strain in 'increments' steps per leg, the top wall moved
      at 'rate' and then held until the sample is at rest; the stress is sampled only in the
      relaxed states (absent: one continuous cycle at constant speed)
    properties:
      increments: {type: integer, minimum: 2, default: 20, description: strain steps per leg}
      ke_per_ring: {$ref: "#/$defs/quantity",
                    description: "relaxed when the kinetic energy per ring is below this
                      (default 1e-10 J, the settle's default)"}
      residual_force:
        type: number
        exclusiveMinimum: 0
        description: >
          instead of ke_per_ring: relaxed when the KE per ring is below 1/2 m (f g TDAMP)^2,
          a ring drifting under this fraction f of its weight at the hold's TDAMP (as
          settle.residual_force)
      calm_checks: {type: integer, minimum: 1, default: 2, description: consecutive checks below threshold}
      check_every: {type: integer, minimum: 1,
                    description: steps between relaxation checks (default the protocol's output_every)}
      max_steps: {type: integer, minimum: 1, default: 200000,
                  description: relaxation cap per increment; the stage fails if it is reached}
      damping: {$ref: "#/$defs/quantity", description: Langevin TDAMP (default dynamics.damping)}

  shear:
    type: object
    additionalProperties: false
    properties:
      strain: {type: number, exclusiveMinimum: 0, default: 0.3}
      rate: {$ref: "#/$defs/quantity", default: "1 cm/s", description: top layer speed}
      direction: {type: string, enum: [x, y], default: x}
      layer: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.2,
              description: fraction of the sample height held rigid at top and at bottom}
      to_failure:
        type: boolean
        default: false
        description: >
          shear to failure: first load (no unloading) up to 'strain' until the health monitors
          trip, record the strain of the last good output as the max sustainable strain, then
          run the loading-unloading cycle to failure_margin x that strain
      failure_margin: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.9,
                       description: cycle amplitude as a fraction of the max sustainable strain}
      timestep: {$ref: "#/$defs/quantity", description: overrides dynamics.timestep}
      output_every: {type: integer, minimum: 1, default: 100}
      dump_every: {type: integer, minimum: 1, default: 2000}

  actuation:
    type: object
    additionalProperties: false
    description: >
      electrostatic actuation: the scene's charges switched on in the settled (uncharged)
      structure, which then moves freely under them, gravity and the floor for 'duration'
    properties:
      duration: {$ref: "#/$defs/quantity", default: "20 ms", description: simulated time after switch-on}
      damping: {$ref: "#/$defs/quantity", description: Langevin TDAMP (default dynamics.damping)}
      timestep: {$ref: "#/$defs/quantity", description: overrides dynamics.timestep}
      output_every: {type: integer, minimum: 1, default: 100}
      dump_every: {type: integer, minimum: 1, default: 1000, description: trajectory frames (the movie)}
      fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.9,
                 description: actuation time = time to this fraction of a shape metric's final change}

  charging:
    type: object
    additionalProperties: false
    properties:
      steps: {type: integer, minimum: 0, default: 5000, description: minimum relaxation steps}
      max_steps: {type: integer, minimum: 1, default: 200000}
      damping:
        $ref: "#/$defs/quantity"
        description: >
          the charged relax's own Langevin TDAMP (default settle.damping); a settle criterion
          given as residual_force then holds at this damping
      check_every:
        type: integer
        minimum: 1
        description: >
          steps between the charged relax's KE checks (default settle.check_every); its series
          and health checks run every tenth of them
      ke_per_ring:
        $ref: "#/$defs/quantity"
        description: the charged relax's own KE-per-ring threshold (default the settle's)
      residual_force:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        description: >
          the charged relax's own rest threshold as a fraction of the ring's weight (default
          the settle's criterion); same rule as settle.residual_force

  health:
    type: object
    additionalProperties: false
    properties:
      min_distance:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.5
        description: >
          stop a stage when points of two rings come closer than this fraction of the
          contact sigma (the contact has been overrun; rings may pass through each other)
      max_step:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.05
        description: >
          stop a stage when any point moves more than this fraction of the contact sigma in
          one timestep (speed limit max_step*sigma/dt): faster, a contact is crossed in a few
          steps and the integration is no longer trustworthy
      checkpoint_every:
        type: integer
        minimum: 1
        default: 20000
        description: >
          steps between the two alternating checkpoint restarts (checkpoint.a/.b.restart) a
          stage keeps in its folder; after a trip or a crash the newer one is the last good state

  settings:
    type: object
    description: >
      dotted scene keys -> values, e.g. {dynamics.timestep: 1 us, effects.charge.model: sites};
      each replaces the value at that path of a scene
    propertyNames: {pattern: "^[a-z_]+(\\.[a-z_]+)+\\Z"}

  preset:
    type: object
    additionalProperties: false
    required: [set]
    properties:
      description: {type: string}
      set: {$ref: "#/$defs/settings"}

  knob:
    type: object
    additionalProperties: false
    required: [values]
    properties:
      key: {type: string, pattern: "^[a-z_]+(\\.[a-z_]+)+\\Z",
            description: the dotted scene key this knob sets (omit when values are settings maps)}
      values:
        type: array
        minItems: 2
        description: >
          the settings of the sweep, the most accurate first (the errors are measured against
          it); a value is one value of 'key', or a settings map of several keys
      labels:
        type: array
        items: {type: string, pattern: "^[A-Za-z0-9._+-]+\\Z"}
        description: names of the values in run names and plots (default from the values)

  study:
    type: object
    additionalProperties: false
    required: [sweeps]
    properties:
      protocol: {type: string, enum: [compression, shear], default: compression}
      threads:
        type: integer
        minimum: 1
        default: 1
        description: >
          LAMMPS threads of every study run (1: bit-reproducible, and the fastest for tiny
          scenes; the study runs two jobs side by side on 2 cores)
      set:
        $ref: "#/$defs/settings"
        default: {}
        description: settings applied to every study run (the physics the study holds fixed)
      presets:
        type: array
        items: {type: string}
        default: []
        description: presets run on every reference scene (their errors against the first)
      preset_scenes:
        type: array
        items: {type: string}
        description: the reference scenes the presets run on (default every one in sweeps)
      sweeps:
        type: object
        description: "reference scene name -> {knob name -> knob}"
        additionalProperties:
          type: object
          additionalProperties: {$ref: "#/$defs/knob"}
          propertyNames: {pattern: "^[a-z][a-z0-9_]*\\Z"}

  charge_pair:
    type: object
    additionalProperties: false
    required: [uncharged, charged]
    properties:
      uncharged: {type: string}
      charged: {type: string}

  scene:
    type: object
    additionalProperties: false
    required: [lattice]
    properties:
      description: {type: string}
      base:
        type: string
        description: >
          name of another scene (in this file or an earlier --configfile) this one starts
          from: its keys, with this scene's own merged in, mapping by mapping; resolved before
          validation (config/README.md, "Variants of a scene")
      preset:
        type: string
        description: >
          name of a numerics preset from the top-level 'presets'; its settings replace the
          scene's own values for the keys it lists (config/README.md, "Presets")
      paper:
        type: string
        enum: [figure2, figure3, T_shape, ladder]
        description: >
          the paper figure this scene reproduces (its reported values join moduli.csv), or the
          paper's actuation scene (T_shape, ladder: its actuation time joins the summary)
      replicas:
        type: integer
        minimum: 1
        default: 1
        description: >
          independent realisations of the scene, each an ordinary scene <name>_r1 ...
          <name>_rN: every ring's points turned about its own axis by a random phase and every
          ring centre moved within a ball of replica_jitter x half the smallest surface gap
          (seeded by dynamics.seed and the replica number); tables give mean and CI over them
      replica_jitter:
        type: number
        minimum: 0
        exclusiveMaximum: 1
        default: 0.1
        description: ring-centre jitter of a replica, as a fraction of half the smallest gap
      lattice: {$ref: "#/$defs/lattice"}
      effects: {$ref: "#/$defs/effects", default: {contact: {}, gravity: {}}}
      dynamics: {$ref: "#/$defs/dynamics", default: {}}
      settle: {$ref: "#/$defs/settle", default: {}}
      charging: {$ref: "#/$defs/charging", default: {}}
      health: {$ref: "#/$defs/health", default: {}}
      protocols:
        type: object
        additionalProperties: false
        default: {}
        properties:
          compression: {$ref: "#/$defs/compression"}
          shear: {$ref: "#/$defs/shear"}
          actuation: {$ref: "#/$defs/actuation"}

properties:
  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      fit_strain_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.02,
                       description: the modulus is the loading-branch slope for strain <= this}
      poor_fit_r2:
        type: number
        minimum: 0
        maximum: 1
        default: 0.5
        description: >
          a replica's modulus fit is poor below this R² (the line explains less than half the
          stress variance); counted in summary.csv, not dropped
      onset_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1,
                       description: shear onset = first strain where |stress| > this x peak}
      catenation_every: {type: integer, minimum: 1, default: 1,
                         description: check the linking of every lattice edge in every n-th frame}
  figures:
    type: object
    additionalProperties: false
    default: {}
    description: which scenes make up the composite figures (scene names from 'scenes')
    properties:
      figure2:
        type: object
        additionalProperties: false
        description: compression and shear of uncharged scenes, one column per topology
        properties:
          J4: {type: string}
          T6: {type: string}
      figure3:
        type: object
        additionalProperties: false
        description: uncharged vs charged compression per topology (and stiffening.csv)
        properties:
          J4: {$ref: "#/$defs/charge_pair"}
          T6: {$ref: "#/$defs/charge_pair"}
  scenes:
    type: object
    minProperties: 1
    additionalProperties: {$ref: "#/$defs/scene"}
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_-]*\\Z"}
  presets:
    type: object
    default: {}
    additionalProperties: {$ref: "#/$defs/preset"}
    propertyNames: {pattern: "^[a-z][a-z0-9_]*\\Z"}
    description: named bundles of numerical settings (timestep, charge model, ...) a scene can pick
  study: {$ref: "#/$defs/study"}
  convergence:
    type: object
    additionalProperties: false
    required: [topologies, charge]
    description: >
      convergence in sample size (`snakemake --cores 2 convergence`): per topology one scene
      at growing sizes, uncharged and charged (the `charge` effect), with replicas
    properties:
      replicas: {type: integer, minimum: 2, default: 3}
      charge: {type: object, description: the charge effect of the charged runs}
      topologies:
        type: object
        additionalProperties: false
        minProperties: 1
        patternProperties:
          "^(J4|T6)$":
            type: object
            additionalProperties: false
            required: [scene, sizes]
            properties:
              scene: {type: object, description: a scene (its lattice without cells)}
              charge: {type: object, description: this topology's charge effect}
              sizes:
                type: array
                minItems: 1
                items: {type: array, items: {type: integer, minimum: 1}, minItems: 3, maxItems: 3}
                description: cells of the sizes the convergence target runs
              planned_sizes:
                type: array
                items: {type: array, items: {type: integer, minimum: 1}, minItems: 3, maxItems: 3}
                default: []
                description: larger sizes only planned (convergence_planned), e.g. for SLURM
              quasistatic:
                type: object
                additionalProperties: false
                required: [relax]
                description: >
                  with it, every point of this topology also runs its compression
                  quasi-statically, on the same settle and charge relax: the table gets a row
                  per size and protocol
                properties:
                  strain: {type: number, exclusiveMinimum: 0,
                           description: "amplitude of the relaxed cycle (default: the scene's)"}
                  relax: {$ref: "#/$defs/quasistatic"}
  charge_map:
    type: object
    additionalProperties: false
    required: [topologies, groups]
    description: >
      the d/R x charge stiffening map (`snakemake --cores 2 charge_map`): per topology the
      reference scene at each d/R (sigma/d, epsilon/sigma and spacing/sigma kept), uncharged
      and charged to each value of the group G = Q^2/(4 pi eps0 L^2)/(m g), with replicas
    properties:
      replicas: {type: integer, minimum: 2, default: 3}
      planned_replicas: {type: integer, minimum: 2, default: 5,
                         description: replicas per point of the planned map (charge_map_planned)}
      groups:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        description: the charged values of G (G = 0, the uncharged twin, is always added)
      charge:
        type: object
        additionalProperties: false
        default: {}
        description: the charge effect of the charged runs, without amount (set per point from G, per ring)
        properties:
          model: {type: string, enum: [points, sites], default: sites}
          n_sites: {$ref: "#/$defs/n_sites", default: auto}
          cutoff: {$ref: "#/$defs/quantity", default: 20 cm}
      topologies:
        type: object
        additionalProperties: false
        minProperties: 1
        patternProperties:
          "^(J4|T6)$":
            type: object
            additionalProperties: false
            required: [scene, d_over_R]
            properties:
              scene:
                type: object
                description: >
                  the uncharged reference scene (lattice with cells, R, d, points; contact;
                  gravity; a compression): its sigma/d, epsilon/sigma and spacing/sigma hold
                  at every d/R
              d_over_R:
                type: array
                minItems: 1
                items: {type: number, exclusiveMinimum: 0}
                description: the d/R values, d = (d/R) R at the scene's R; each within the limit
              charge:
                type: object
                additionalProperties: false
                description: >
                  this topology's charge settings, over charge_map.charge key by key (no
                  defaults of its own), e.g. its own n_sites
                properties:
                  model: {type: string, enum: [points, sites]}
                  n_sites: {$ref: "#/$defs/n_sites"}
                  cutoff: {$ref: "#/$defs/quantity"}
              planned_cells:
                type: array
                items: {type: integer, minimum: 1}
                minItems: 3
                maxItems: 3
                description: the sample size of the planned map (charge_map_planned), e.g. the paper's
  results: {type: string, default: results}
  threads:
    type: integer
    minimum: 1
    default: 2
    description: >
      OpenMP threads of the LAMMPS loading stages (charge, compression, shear); 1 makes runs
      bit-reproducible (the summation order of 2 threads varies from run to run)
required: [scenes]
