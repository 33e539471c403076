# The demo t_shape at the paper's 952 points per ring, beside t_shape's own 400: does the point
# count of a ring's surface move the actuation times? A model choice (the ring surface: 1.2 mm
# between points at 400, 0.7 mm at 952, with sigma 1.12 mm), not numerics; measured here
# because the paper-size T-shape runs at 400 points (config/paper.yaml, T_shape_rest10_p400)
# to fit in a session (README "Electrostatic actuation").
#   snakemake --cores 2 results/t_shape/actuation/summary.json \
#       results/t_shape_p952/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_points.yaml
scenes:
  t_shape_p952:
    paper: T_shape
    description: the demo t_shape (30 rings) at the paper's 952 points per ring (t_shape 400)
    lattice:
      topology: J4
      boxes: [[[1, 0, 0], [2, 2, 1]], [[0, 2, 0], [3, 3, 1]]]
      R: 6.2 mm
      d: 3.7 mm
      points: 952
      mass: 2 g
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 0.1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.01}
    protocols:
      actuation: {duration: 60 ms, output_every: 100, dump_every: 1200}
