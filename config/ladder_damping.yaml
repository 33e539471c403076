# The demo ladder actuated at a drag time of 1 ms beside its 10 us (config/config.yaml): the
# demo T-shape actuates in the paper's 2 ms at 1 ms and 18-31x slower at 10 us
# (config/t_shape_damping.yaml); does one drag time give both of the paper's numbers, the
# T-shape's 2 ms and the ladder's 80 ms? A model choice (the paper gives no TDAMP for its
# actuation runs), not numerics; the variant starts from the ladder's own settle (shared).
#   snakemake --cores 2 results/ladder/actuation/summary.json \
#       results/ladder_tdamp1ms/actuation/summary.json \
#       --configfile config/config.yaml config/ladder_damping.yaml
scenes:
  ladder_tdamp1ms:
    base: ladder  # config/config.yaml's demo ladder, with the keys below changed
    description: the demo ladder actuated at TDAMP 1 ms (ladder 10 us)
    dynamics: {damping: 1 ms}
