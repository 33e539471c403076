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

  # Does the ladder's actuation time at 1 ms grow with its length? The paper's ladder has
  # 30-cell rails (540 rings), six times the demo's 5; the same pattern (rungs at every other
  # cell) at 10 cells gives a second length. A model choice (sample size), not numerics.
  #   snakemake --cores 1 results/ladder10_tdamp1ms/actuation/summary.json \
  #       --configfile config/config.yaml config/ladder_damping.yaml
  ladder10_tdamp1ms:
    base: ladder_tdamp1ms
    description: the demo ladder at 10-cell rails (5 rungs), actuated at TDAMP 1 ms
    lattice:
      boxes: [[[0, 0, 0], [10, 1, 1]], [[0, 2, 0], [10, 3, 1]],
              [[0, 1, 0], [1, 2, 1]], [[2, 1, 0], [3, 2, 1]], [[4, 1, 0], [5, 2, 1]],
              [[6, 1, 0], [7, 2, 1]], [[8, 1, 0], [9, 2, 1]]]
    protocols: {actuation: {duration: 40 ms}}
