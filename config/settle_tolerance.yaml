# Settle tolerance (README, "Rest state"): the demo Fig. 3 cells settled overdamped (TDAMP
# 100 us, which reaches the paper's TDAMP 10 us rest state at 25x fewer steps) until the force
# left on a ring is below 2 %, 1 %, 0.5 % or 0.2 % of its weight (settle.residual_force), then
# compressed at the paper's loading physics (TDAMP 10 us, 1 cm/s). The tightest is the
# reference of each sweep; the table gives every setting's modulus / peak / hysteresis error
# against it and the settle steps and wall time:
#   snakemake --cores 2 accuracy_cost --configfile config/settle_tolerance.yaml
#   -> results/settle_tolerance/study/settings.csv (docs/settle_tolerance.csv)
figures: {}
threads: 1
results: results/settle_tolerance
scenes:
  j4_cell:
    description: one J4 cell (the demo's j4_cell)
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, damping: 100 us, residual_force: 0.002, check_every: 10000,
             max_steps: 20000000, dump_every: 1000000}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}
  t6_layer:
    description: T6 2x2x1 cells (the demo's t6_layer)
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 2 us, damping: 100 us, residual_force: 0.002, check_every: 25000,
             max_steps: 50000000, dump_every: 2500000}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}
study:
  protocol: compression
  threads: 1
  set: {dynamics.damping: 10 us, protocols.compression.rate: 1 cm/s}
  presets: []
  preset_scenes: []
  sweeps:
    j4_cell:
      tolerance:
        labels: [f0.002, f0.005, f0.01, f0.02]
        values:
          - {settle.residual_force: 0.002}
          - {settle.residual_force: 0.005}
          - {settle.residual_force: 0.01}
          - {settle.residual_force: 0.02}
    t6_layer:
      tolerance:
        labels: [f0.002, f0.005, f0.01, f0.02]
        values:
          - {settle.residual_force: 0.002}
          - {settle.residual_force: 0.005}
          - {settle.residual_force: 0.01}
          - {settle.residual_force: 0.02}
