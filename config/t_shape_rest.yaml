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
scenes:
  t_shape_rest10:
    base: t_shape  # config/config.yaml's demo T-shape, with the keys below changed
    description: the demo t_shape, settled to 10 % of a ring's weight (t_shape 1 %)
    settle: {residual_force: 0.1}
  t_shape_rest30:
    base: t_shape
    description: the demo t_shape, settled to 30 % of a ring's weight (t_shape 1 %)
    settle: {residual_force: 0.3}
  t_shape_rest50:
    base: t_shape
    description: the demo t_shape, settled to 50 % of a ring's weight (t_shape 1 %)
    settle: {residual_force: 0.5}
