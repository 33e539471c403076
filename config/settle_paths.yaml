# Settle paths (README, "Accuracy and cost", Settling): the demo j4_cell settled at six
# Langevin dampings to one rest criterion, the force left on a ring below 0.2 % of its
# weight (settle.residual_force: 0.002), settle only. Checks come at equal rescaled times, to 1 %
# (every 0.05 s x 100 us / TDAMP of simulated time). Overdamped (TDAMP <= 100 us here) the
# rings follow one path whatever TDAMP, at a speed proportional to TDAMP: heavier damping
# costs steps, not accuracy. Run:
#   snakemake --cores 2 --keep-going --configfile config/settle_paths.yaml
#   python benchmarks/settle_paths.py       # table and docs/figures/settle_paths.png
# TDAMP 10 us alone takes ~1.4e8 steps of 2 us (about 45 min on one core); the rest ~12 min
# on the other. Output in results/settle_paths/<scene>/equilibrate/ (series.txt, run.json).
figures: {}
threads: 1
results: results/settle_paths
scenes:
  j4_cell_10us:
    description: settle path of the demo j4_cell at TDAMP 10 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 10 us, timestep: 2 us, residual_force: 0.002, check_every: 250000,
             max_steps: 250000000, dump_every: 1000000}
  j4_cell_30us:
    description: settle path of the demo j4_cell at TDAMP 30 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 30 us, timestep: 5 us, residual_force: 0.002, check_every: 33000,
             max_steps: 40000000, dump_every: 1000000}
  j4_cell_50us:
    description: settle path of the demo j4_cell at TDAMP 50 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 50 us, timestep: 5 us, residual_force: 0.002, check_every: 20000,
             max_steps: 20000000, dump_every: 1000000}
  j4_cell_100us:
    description: settle path of the demo j4_cell at TDAMP 100 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 100 us, timestep: 5 us, residual_force: 0.002, check_every: 10000,
             max_steps: 10000000, dump_every: 1000000}
  j4_cell_300us:
    description: settle path of the demo j4_cell at TDAMP 300 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 300 us, timestep: 5 us, residual_force: 0.002, check_every: 3300,
             max_steps: 4000000, dump_every: 1000000}
  j4_cell_1ms:
    description: settle path of the demo j4_cell at TDAMP 1 ms
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {damping: 1 ms, timestep: 5 us, residual_force: 0.002, check_every: 1000,
             max_steps: 2000000, dump_every: 1000000}
