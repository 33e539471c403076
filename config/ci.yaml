# CI regression scenes: tiny (a few rings, 40 points), seconds each, covering J4 and T6,
# compression and shear, uncharged and charged (points and sites), settled like the demo
# (TDAMP 1 ms to 1 % of the weight). tests/regression compares every run's moduli and
# hysteresis with tests/regression/reference_moduli.csv (the bit-exact sentinel) and the
# resolved ensemble means of ci_j4_ens (4 replicas) with reference_summary.csv, within a
# tolerance from their replica spread; `make regression-reference` regenerates both on
# purpose. One LAMMPS thread per stage: bit-reproducible runs.

threads: 1

x-common: &common
  dynamics: {timestep: 1 us, damping: 100 us}
  settle: {timestep: 5 us, damping: 1 ms, residual_force: 0.01, max_steps: 3000000}
  charging: {steps: 2000}
# The charged sentinels settle and relax lightly (TDAMP 20 ms to 1e-9 J per ring, a chaotic
# rest state, fine for a bit-exact sentinel): at TDAMP 1 ms their charge relax was still 45 x
# (J4) / 1.4 x (T6) above even a 5 % criterion after 2e5 steps (0.8 ms/step every point charged).
x-loose: &loose {timestep: 5 us, damping: 20 ms, ke_per_ring: 1e-9 J, max_steps: 400000}
x-loose-t6: &loose_t6 {timestep: 2 us, damping: 20 ms, ke_per_ring: 1e-9 J, max_steps: 400000}

scenes:
  ci_j4:
    <<: *common
    lattice: {topology: J4, cells: [1, 1, 2], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}
      shear: {strain: 0.05, rate: 20 cm/s, layer: 0.3, output_every: 20}

  ci_j4_charged:
    <<: *common
    settle: *loose
    lattice: {topology: J4, cells: [1, 1, 2], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {amount: 0.3 nC, per: point}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}

  ci_j4_sites:  # the charged J4 with the charge on 12 sites per ring (model sites)
    <<: *common
    settle: *loose
    lattice: {topology: J4, cells: [1, 1, 2], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, n_sites: 12, amount: 0.3 nC, per: point}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}

  ci_t6:
    <<: *common
    settle: {timestep: 2 us, damping: 1 ms, residual_force: 0.01, max_steps: 6000000}
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm, wall_epsilon: 0.05 J}
      gravity: {g: 9.81 m/s^2}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}
      shear: {strain: 0.05, rate: 20 cm/s, layer: 0.3, output_every: 20}

  ci_t6_charged:
    <<: *common
    settle: *loose_t6
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm, wall_epsilon: 0.05 J}
      gravity: {g: 9.81 m/s^2}
      charge: {amount: 0.1 nC, per: point}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}

  ci_j4_ens:  # an ensemble: the resolved means are pinned with a tolerance from their spread
    <<: *common
    replicas: 4
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s, output_every: 20}
      shear: {strain: 0.05, rate: 20 cm/s, layer: 0.3, output_every: 20}

figures:
  figure2: {J4: ci_j4, T6: ci_t6}
  figure3:
    J4: {uncharged: ci_j4, charged: ci_j4_charged}
    T6: {uncharged: ci_t6, charged: ci_t6_charged}
