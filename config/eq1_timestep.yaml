# Timestep dependence of Eq. 1 (issue 15 item 8): the paper's Fig. 3 J4 rings (R 2.68 mm,
# d 0.80 mm, 100 points, 10 g) with the paper's contact law, Eq. 1 (rings eps 0.01 J,
# sigma 1.12 mm; walls 1 J, 0.89 mm), in a 2x2x2 J4 cube, compressed to 10 % at the paper's
# loading (TDAMP 10 us, 1 cm/s) at dt = 0.1, 0.25, 0.5, 1 and 2 us. The scenes differ only in
# dt (protocols.compression.timestep): they share one lattice and one settle (wca, the demo's TDAMP 1 ms to 1 % of the
# weight), and sample at the same simulated times (every 100 us, dumps every 2 ms). One run
# per dt: the runs are deterministic (one LAMMPS thread), so this is a numerics question,
# not a statistical one.
#   snakemake --cores 1 --configfile config/eq1_timestep.yaml --directory DIR
# (the scenes share the settle; the ppm twins below measure the chaotic spread at one dt)
#   python benchmarks/eq1_timestep_table.py DIR > docs/tables/eq1_timestep.csv
# Results: README "Accuracy and cost", "Timestep with Eq. 1".
x-scene: &scene
  paper: figure3
  lattice: {topology: J4, cells: [2, 2, 2], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
  effects:
    contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
    gravity: {g: 9.81 m/s^2}
  dynamics: {timestep: 1 us, damping: 10 us}  # the protocols set their own timestep
  settle: {timestep: 5 us, damping: 1 ms, residual_force: 0.01, contact_law: wca,
           max_steps: 4000000}

scenes:
  eq1_dt0_1us:
    <<: *scene
    description: fig3-ring J4 2x2x2 cube, Eq. 1, compression at dt 0.1 us
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 0.1 us, output_every: 1000,
                    dump_every: 20000}
  eq1_dt0_25us:
    <<: *scene
    description: fig3-ring J4 2x2x2 cube, Eq. 1, compression at dt 0.25 us
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 0.25 us, output_every: 400,
                    dump_every: 8000}
  eq1_dt0_5us:
    <<: *scene
    description: fig3-ring J4 2x2x2 cube, Eq. 1, compression at dt 0.5 us
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 0.5 us, output_every: 200,
                    dump_every: 4000}
  eq1_dt1us:
    <<: *scene
    description: fig3-ring J4 2x2x2 cube, Eq. 1, compression at dt 1 us
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 1 us, output_every: 100,
                    dump_every: 2000}
  # Three twins of eq1_dt1us whose timestep is 1, 2 and 3 ppm longer: a change far below any
  # timestep error, which the chaotic contacts amplify. Their spread is what one run per dt
  # cannot tell apart from a timestep trend.
  eq1_dt1us_ppm1:
    <<: *scene
    description: eq1_dt1us with a 1 ppm longer timestep (a rounding-sized perturbation)
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 1.000001 us, output_every: 100,
                    dump_every: 2000}
  eq1_dt1us_ppm2:
    <<: *scene
    description: eq1_dt1us with a 2 ppm longer timestep (a rounding-sized perturbation)
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 1.000002 us, output_every: 100,
                    dump_every: 2000}
  eq1_dt1us_ppm3:
    <<: *scene
    description: eq1_dt1us with a 3 ppm longer timestep (a rounding-sized perturbation)
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 1.000003 us, output_every: 100,
                    dump_every: 2000}
  eq1_dt2us:
    <<: *scene
    description: fig3-ring J4 2x2x2 cube, Eq. 1, compression at dt 2 us
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, timestep: 2 us, output_every: 50,
                    dump_every: 1000}
