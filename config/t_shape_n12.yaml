# The demo t_shape at 12 sites per ring, for a side-by-side with t_shape's 14 (README
# "Electrostatic actuation"): it shares t_shape's settle, so only the actuation differs.
#   snakemake --cores 1 results/t_shape_n12/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_n12.yaml
scenes:
  t_shape_n12:
    base: t_shape  # config/config.yaml's demo T-shape, with the keys below changed
    description: the demo t_shape at 12 charge sites per ring (auto until 20 Dec),
      beside the 14 of t_shape
    effects: {charge: {n_sites: 12}}
