# Settle-damping probe on the demo cubes (README, "Accuracy and cost", Settling): the demo's
# j4_cube and t6_cube, settle only (no protocols), with several settle dampings. Run:
#   snakemake --cores 2 --keep-going --configfile config/settle_probe.yaml
# (about 15 min; t6_cube_100us does not settle within its 4e6 steps and fails with that
# diagnosis, which is part of the measurement; --keep-going runs the rest). Output in
# results/settle_probe/; heights in <scene>/equilibrate/run.json (height_m, steps).
figures: {}
scenes:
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
