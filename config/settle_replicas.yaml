# Is a settled state reproducible? (README, "Accuracy and cost", Settling.) The demo j4_cell,
# settled at four dampings to one rest criterion (settle.residual_force: 0.002, the force left
# on a ring below 0.2 % of its weight), each six times with the build height above the floor
# moved by 0, 5, ..., 25 um (lattice.floor_gap; a drop no experiment controls), then
# compressed at the paper's loading physics (TDAMP 10 us, 1 cm/s). Every replica is a study
# run; the table is results/settle_replicas/study/settings.csv (label <damping>_g<replica>).
#   snakemake --cores 2 accuracy_cost --configfile config/settle_replicas.yaml
# The spread per damping (README) comes from
#   python -c "import pandas as pd; t = pd.read_csv('results/settle_replicas/study/settings.csv');
#   print(t.groupby(t.label.str.split('_').str[0], sort=False)[['settle_height_m',
#   'settle_com_z_m', 'modulus_MPa', 'hysteresis_kJ_m3', 'equilibrate_steps']].agg(['min',
#   'max']))"
figures: {}
threads: 1
results: results/settle_replicas
scenes:
  j4_cell:
    description: one J4 cell (the demo's j4_cell)
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.002}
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
      d100us:
        labels: [100us_g0, 100us_g1, 100us_g2, 100us_g3, 100us_g4, 100us_g5]
        values:
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.89 mm}
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.895 mm}
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.90 mm}
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.905 mm}
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.91 mm}
          - {settle.damping: 100 us, settle.check_every: 10000, settle.max_steps: 10000000, lattice.floor_gap: 0.915 mm}
      d300us:
        labels: [300us_g0, 300us_g1, 300us_g2, 300us_g3, 300us_g4, 300us_g5]
        values:
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.89 mm}
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.895 mm}
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.90 mm}
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.905 mm}
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.91 mm}
          - {settle.damping: 300 us, settle.check_every: 3300, settle.max_steps: 4000000, lattice.floor_gap: 0.915 mm}
      d1ms:
        labels: [1ms_g0, 1ms_g1, 1ms_g2, 1ms_g3, 1ms_g4, 1ms_g5]
        values:
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.89 mm}
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.895 mm}
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.90 mm}
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.905 mm}
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.91 mm}
          - {settle.damping: 1 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.915 mm}
      d10ms:
        labels: [10ms_g0, 10ms_g1, 10ms_g2, 10ms_g3, 10ms_g4, 10ms_g5]
        values:
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.89 mm}
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.895 mm}
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.90 mm}
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.905 mm}
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.91 mm}
          - {settle.damping: 10 ms, settle.max_steps: 2000000, lattice.floor_gap: 0.915 mm}
