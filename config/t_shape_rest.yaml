# The demo t_shape actuated from looser rest states, beside t_shape's own (settle residual
# force 1 % of a ring's weight): does the rest state's tolerance move the actuation times?
# Two rings of 1 uC 1 cm apart repel with 90 N, ~5e3 x a ring's weight (2 g), so the force a
# settle leaves (1-30 % of the weight) might not matter; this measures it (README "Electrostatic
# actuation"; the table: benchmarks/actuation_rest_table.py, docs/tables/t_shape_rest_tolerance.csv).
# The rest state is a model choice, not numerics: each scene here is another start of one
# lattice (the same settle, stopped earlier), and only the actuation times are compared.
#   snakemake --cores 2 results/t_shape/actuation/summary.json \
#       results/t_shape_rest10/actuation/summary.json results/t_shape_rest30/actuation/summary.json \
#       results/t_shape_rest50/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_rest.yaml
x-t-shape: &t_shape
  paper: T_shape
  lattice:
    topology: J4
    boxes: [[[1, 0, 0], [2, 2, 1]], [[0, 2, 0], [3, 3, 1]]]
    R: 6.2 mm
    d: 3.7 mm
    points: 400
    mass: 2 g
  effects:
    contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 0.1 J, wall_sigma: 0.89 mm}
    gravity: {g: 9.81 m/s^2}
    charge: {model: sites, amount: 1 uC, per: ring, cutoff: 20 cm}
  dynamics: {timestep: 1 us, damping: 10 us}
  protocols:
    actuation: {duration: 60 ms, output_every: 100, dump_every: 1200}

scenes:
  t_shape_rest10:
    <<: *t_shape
    description: the demo t_shape, settled to 10 % of a ring's weight (t_shape 1 %)
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.1}
  t_shape_rest30:
    <<: *t_shape
    description: the demo t_shape, settled to 30 % of a ring's weight (t_shape 1 %)
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.3}
  t_shape_rest50:
    <<: *t_shape
    description: the demo t_shape, settled to 50 % of a ring's weight (t_shape 1 %)
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.5}
