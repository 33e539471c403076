# Settle-damping probe (README, "Accuracy and cost", Settling): settle only (no protocols).
# The demo's j4_cell at the dampings the study cannot include (they do not finish) and the
# demo's j4_cube and t6_cube at several dampings. Run:
#   snakemake --cores 2 --keep-going --configfile config/settle_probe.yaml
# (about 30 min). j4_cell_10us, j4_cell_30us, j4_cell_100ms and t6_cube_100us fail with
# "not settled after N steps" and the KE they reached: that is the measurement, and
# --keep-going runs the rest. Output in results/settle_probe/: heights and steps in
# <scene>/equilibrate/run.json; a failed settle's last state in its series.txt.
figures: {}
scenes:
  j4_cell_10us_default:
    description: 'settle probe: the demo j4_cell, TDAMP 10 us with the default 1e-10
      J threshold (ends at once: the creep is below it)'
    paper: figure3
    lattice:
      topology: J4
      cells:
      - 1
      - 1
      - 1
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 10 g
    effects:
      contact:
        law: wca
        epsilon: 0.01 J
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    dynamics:
      timestep: 1 us
      damping: 100 us
    settle:
      timestep: 1 us
      damping: 10 us
      max_steps: 20000000
    protocols: {}
  j4_cell_10us:
    description: 'settle probe: the demo j4_cell, TDAMP 10 us to 1e-14 J (fails: still
      creeping after 3e7 steps)'
    paper: figure3
    lattice:
      topology: J4
      cells:
      - 1
      - 1
      - 1
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 10 g
    effects:
      contact:
        law: wca
        epsilon: 0.01 J
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    dynamics:
      timestep: 1 us
      damping: 100 us
    settle:
      timestep: 2 us
      damping: 10 us
      ke_per_ring: 1e-14 J
      check_every: 10000
      max_steps: 30000000
    protocols: {}
  j4_cell_30us:
    description: 'settle probe: the demo j4_cell, TDAMP 30 us to 1e-14 J (fails: still
      creeping after 1e7 steps)'
    paper: figure3
    lattice:
      topology: J4
      cells:
      - 1
      - 1
      - 1
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 10 g
    effects:
      contact:
        law: wca
        epsilon: 0.01 J
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    dynamics:
      timestep: 1 us
      damping: 100 us
    settle:
      timestep: 5 us
      damping: 30 us
      ke_per_ring: 1e-14 J
      check_every: 10000
      max_steps: 10000000
    protocols: {}
  j4_cell_100ms:
    description: 'settle probe: the demo j4_cell, TDAMP 100 ms (fails: never comes
      to rest)'
    paper: figure3
    lattice:
      topology: J4
      cells:
      - 1
      - 1
      - 1
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 10 g
    effects:
      contact:
        law: wca
        epsilon: 0.01 J
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    dynamics:
      timestep: 1 us
      damping: 100 us
    settle:
      timestep: 5 us
      damping: 100 ms
      max_steps: 4000000
    protocols: {}
  j4_cube_100us:
    description: 'settle probe: the demo j4_cube, settled with TDAMP 100us'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.68 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.80 mm
      mass: 10 g
      points: 60
      topology: J4
    settle:
      damping: 100 us
      max_steps: 4000000
      timestep: 5 us
  j4_cube_10ms:
    description: 'settle probe: the demo j4_cube, settled with TDAMP 10ms'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.68 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.80 mm
      mass: 10 g
      points: 60
      topology: J4
    settle:
      damping: 10 ms
      timestep: 5 us
  j4_cube_3ms:
    description: 'settle probe: the demo j4_cube, settled with TDAMP 3ms'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 1.12 mm
        wall_epsilon: 1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.68 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.80 mm
      mass: 10 g
      points: 60
      topology: J4
    settle:
      damping: 3 ms
      timestep: 5 us
  t6_cube_100us:
    description: 'settle probe: the demo t6_cube, settled with TDAMP 100us'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 0.50 mm
        wall_epsilon: 1 J
        wall_sigma: 0.50 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.35 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.37 mm
      mass: 10 g
      points: 95
      topology: T6
    settle:
      damping: 100 us
      max_steps: 4000000
      timestep: 2 us
  t6_cube_10ms:
    description: 'settle probe: the demo t6_cube, settled with TDAMP 10ms'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 0.50 mm
        wall_epsilon: 1 J
        wall_sigma: 0.50 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.35 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.37 mm
      mass: 10 g
      points: 95
      topology: T6
    settle:
      damping: 10 ms
      timestep: 2 us
  t6_cube_3ms:
    description: 'settle probe: the demo t6_cube, settled with TDAMP 3ms'
    dynamics:
      damping: 100 us
      timestep: 1 us
    effects:
      contact:
        epsilon: 0.01 J
        law: wca
        sigma: 0.50 mm
        wall_epsilon: 1 J
        wall_sigma: 0.50 mm
      gravity:
        g: 9.81 m/s^2
    lattice:
      R: 2.35 mm
      cells:
      - 2
      - 2
      - 2
      d: 0.37 mm
      mass: 10 g
      points: 95
      topology: T6
    settle:
      damping: 3 ms
      timestep: 2 us
threads: 1
results: results/settle_probe
