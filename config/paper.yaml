# The paper's scenes (Vivaldi & Fonseca), parameters from paper_values.yaml (pamflow/data/).
# Contact law: the paper's Eq. 1 (eq1) for loading; settling and charging use wca with the same
# eps and sigma (settle.contact_law), because eq1 has no rest state in discrete time: its force
# jumps by 12 eps/sigma at r = sigma, resting contacts chatter and the KE never falls below the
# threshold (measured on a 12-ring J4: 7e-3 J per ring at 5 us, 7e-4 J at 1 us). Plan with `snakemake -n --configfile config/paper.yaml`;
# a full run is long (see README "Cost of the paper's scenes"). The T6 samples are trimmed to a
# box as in the paper: 5a x 5a x 4a gives exactly 543 rings (Fig. 2); 3a x 3a x 3.5a gives 195
# rings (Fig. 3 reports 198). Each trim's upper bound sits ~0.4 % beyond the plane of ring centres
# it keeps, so rounding cannot change the count (tests/unit/test_paper_config.py). Shear strains are upper bounds: the health guard stops a stage
# where the rings' contacts are overrun (the paper found that limit by hand).

analysis: {fit_strain_max: 0.02}

scenes:
  fig2_J4:
    description: Fig. 2 J4, 384 rings x 952 points, uncharged
    paper: figure2
    lattice: {topology: J4, cells: [4, 4, 4], R: 0.62 mm, d: 0.37 mm, points: 952, mass: 10 g}
    effects:
      contact: {law: eq1, epsilon: 1 mJ, sigma: 0.09 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 0.1 us, damping: 10 us}
    settle: {timestep: 0.1 us, damping: 2 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 1000, dump_every: 20000}
      shear: {strain: 0.4, rate: 1 cm/s, output_every: 1000, dump_every: 20000}

  fig2_T6:
    description: Fig. 2 T6, 543 rings x 690 points, uncharged
    paper: figure2
    lattice:
      topology: T6
      trim: {lo: [0 mm, 0 mm, 0 mm], hi: [56.3 mm, 56.3 mm, 45.05 mm]}
      R: 4.13 mm
      d: 1.79 mm
      points: 690
      mass: 10 g
    effects:
      contact: {law: eq1, epsilon: 100 mJ, sigma: 0.35 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 0.1 us, damping: 10 us}
    settle: {timestep: 1 us, damping: 10 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 2 cm/s, timestep: 1 us, output_every: 200, dump_every: 5000}
      shear: {strain: 0.3, rate: 1 cm/s, output_every: 1000, dump_every: 20000}

  fig3_J4:
    description: Fig. 3 J4, 162 rings x 100 points, uncharged
    paper: figure3
    lattice: {topology: J4, cells: [3, 3, 3], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 5 us, damping: 10 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

  fig3_J4_charged:
    description: Fig. 3 J4, 162 rings x 100 points, 1 nC on every point
    paper: figure3
    lattice: {topology: J4, cells: [3, 3, 3], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: points, amount: 1 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 5 us, damping: 10 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

  fig3_T6:
    description: Fig. 3 T6, 195 rings x 95 points (paper 198), uncharged
    paper: figure3
    lattice:
      topology: T6
      trim: {lo: [0 mm, 0 mm, 0 mm], hi: [17.0 mm, 17.0 mm, 19.85 mm]}
      R: 2.35 mm
      d: 0.37 mm
      points: 95
      mass: 10 g
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 2 us, damping: 10 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

  fig3_T6_charged:
    description: Fig. 3 T6, 195 rings x 95 points, 1 nC on every point
    paper: figure3
    lattice:
      topology: T6
      trim: {lo: [0 mm, 0 mm, 0 mm], hi: [17.0 mm, 17.0 mm, 19.85 mm]}
      R: 2.35 mm
      d: 0.37 mm
      points: 95
      mass: 10 g
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: points, amount: 1 nC, per: point, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 2 us, damping: 10 ms, contact_law: wca}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

figures:
  figure2: {J4: fig2_J4, T6: fig2_T6}
  figure3:
    J4: {uncharged: fig3_J4, charged: fig3_J4_charged}
    T6: {uncharged: fig3_T6, charged: fig3_T6_charged}
