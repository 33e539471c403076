# pamflow demo config: small scenes that run end to end with `snakemake --cores 2` in minutes.
# Geometry and contact values are the paper's Fig. 3 rings (paper_values.yaml); the samples
# are smaller and loading is faster than in the paper so the demo stays short. Every key is
# documented in config/README.md; config/paper.yaml holds the paper's own scenes.

scenes:
  j4_cube:
    description: uncharged J4 (NbO) cube, compression and shear cycles
    lattice: {topology: J4, cells: [2, 2, 2], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, damping: 10 ms}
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
    settle: {timestep: 2 us, damping: 10 ms}  # wall sigma 0.5 mm: stiffer floor contact
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}
      shear: {strain: 0.5, rate: 10 cm/s, to_failure: true}  # cycle to 0.9 x the max sustainable strain

  j4_cell:
    description: one J4 cell, uncharged twin of j4_charged (stiffening reference)
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, damping: 10 ms}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  j4_charged:
    description: one J4 cell, 1 nC on every point (the paper's charge model), compression
    paper: figure3
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: points, amount: 1 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 5 us, damping: 10 ms}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  t6_layer:
    description: T6 2x2x1 cells (12 rings), uncharged twin of t6_charged
    paper: figure3
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 2 us, damping: 10 ms}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

  t6_charged:
    description: T6 2x2x1 cells, 0.3 nC on every point (1 nC blows this small sample apart), compression
    paper: figure3
    lattice: {topology: T6, cells: [2, 2, 1], R: 2.35 mm, d: 0.37 mm, points: 60, mass: 10 g}
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 0.50 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: points, amount: 0.3 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 100 us}
    settle: {timestep: 2 us, damping: 10 ms}
    protocols:
      compression: {strain: 0.1, rate: 5 cm/s}

# Composite figures (and stiffening.csv) from the scenes above.
figures:
  figure2: {J4: j4_cube, T6: t6_cube}
  figure3:
    J4: {uncharged: j4_cell, charged: j4_charged}
    T6: {uncharged: t6_layer, charged: t6_charged}
