# Settle timestep (issue: the paper's scenes at paper size): at the paper configs' settle
# damping, TDAMP 100 us, is a longer settle timestep the same rest state for fewer steps? The
# Fig. 3 rings of config/paper.yaml (100 / 95 points, its contacts and walls) in a small
# sample (J4 1 cell, 6 rings; T6 2x2x1 cells, 12 rings), settled with wca to 1 % residual force
# at dt 5 and 10 us (J4) and 2, 4 and 6 us (T6, whose paper.yaml settle uses 2 us): TDAMP >= 5 dt
# would allow 20 us, but the default floor wall (1 J) caps J4 at 14 us and T6 at 8 us
# (omega dt < 2). Checks at equal simulated times (every 50 ms). The timestep is numerics: a
# rest state that moves with it is an error. Run:
#   snakemake --cores 2 --keep-going --configfile config/settle_timestep.yaml
#   python benchmarks/settle_paths.py --config config/settle_timestep.yaml \
#       --reference <the smallest-dt scene of each net> --out docs/figures/settle_timestep.png
figures: {}
threads: 1
results: results/settle_timestep
scenes:
  j4_dt5us:
    description: fig3 J4 rings, 1 cell, settle dt 5 us at TDAMP 100 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 5 us, damping: 100 us, residual_force: 0.01, check_every: 10000,
             max_steps: 20000000, dump_every: 1000000}
  j4_dt10us:
    description: fig3 J4 rings, 1 cell, settle dt 10 us at TDAMP 100 us
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 10 us, damping: 100 us, residual_force: 0.01, check_every: 5000,
             max_steps: 10000000, dump_every: 500000}
  t6_dt2us:
    description: fig3 T6 rings, 2x2x1 cells, settle dt 2 us at TDAMP 100 us
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 95, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 2 us, damping: 100 us, residual_force: 0.01, check_every: 25000,
             max_steps: 50000000, dump_every: 2500000}
  t6_dt4us:
    description: fig3 T6 rings, 2x2x1 cells, settle dt 4 us at TDAMP 100 us
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 95, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 4 us, damping: 100 us, residual_force: 0.01, check_every: 12500,
             max_steps: 25000000, dump_every: 1250000}
  t6_dt6us:
    description: fig3 T6 rings, 2x2x1 cells, settle dt 6 us at TDAMP 100 us
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 95, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 6 us, damping: 100 us, residual_force: 0.01, check_every: 8333,
             max_steps: 16666666, dump_every: 833333}
