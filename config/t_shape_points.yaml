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
    base: t_shape  # config/config.yaml's demo T-shape, with the keys below changed
    description: the demo t_shape (30 rings) at the paper's 952 points per ring (t_shape 400)
    lattice: {points: 952}
