# The demo t_shape at 12 sites per ring, for a side-by-side with t_shape's 14 (README
# "Electrostatic actuation"): it shares t_shape's settle, so only the actuation differs.
#   snakemake --cores 1 results/t_shape_n12/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_n12.yaml
scenes:
  t_shape_n12:
    description: the demo t_shape at 12 charge sites per ring (auto until 20 Dec),
      beside the 14 of t_shape
    paper: T_shape
    lattice:
      topology: J4
      boxes:
      - - - 1
          - 0
          - 0
        - - 2
          - 2
          - 1
      - - - 0
          - 2
          - 0
        - - 3
          - 3
          - 1
      R: 6.2 mm
      d: 3.7 mm
      points: 400
      mass: 2 g
    effects:
      contact:
        law: wca
        epsilon: 0.01 J
        sigma: 1.12 mm
        wall_epsilon: 0.1 J
        wall_sigma: 0.89 mm
      gravity:
        g: 9.81 m/s^2
      charge:
        model: sites
        amount: 1 uC
        per: ring
        cutoff: 20 cm
        n_sites: 12
    dynamics:
      timestep: 1 us
      damping: 10 us
    settle:
      timestep: 5 us
      damping: 10 ms
      residual_force: 0.01
    protocols:
      actuation:
        duration: 60 ms
        output_every: 100
        dump_every: 1200
