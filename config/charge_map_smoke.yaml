# The smallest charge map (`snakemake --cores 2 charge_map --configfile
# config/charge_map_smoke.yaml`, a few minutes): one J4 cell at one d/R, uncharged and at
# one charge group, 2 replicas (too few for a CI: every cell comes out not resolved), light
# settles. It checks the wiring end to end, not the physics.
threads: 1
scenes:
  unused:  # a config needs one scene; the charge_map target does not run it
    lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
    protocols:
      compression: {strain: 0.05, rate: 20 cm/s}
charge_map:
  replicas: 2
  groups: [2]
  topologies:
    J4:
      scene:
        lattice: {topology: J4, cells: [1, 1, 1], R: 2.68 mm, d: 0.80 mm, points: 40, mass: 10 g}
        dynamics: {timestep: 1 us, damping: 100 us}
        settle: {timestep: 5 us, check_every: 1000, ke_per_ring: 1e-9 J}
        charging: {ke_per_ring: 1e-9 J, max_steps: 300000}
        protocols:
          compression: {strain: 0.05, rate: 20 cm/s, output_every: 50}
      d_over_R: [0.24]
