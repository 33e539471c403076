# The demo ladder actuated at a drag time of 1 ms beside its 10 us (config/config.yaml): the
# demo T-shape actuates in the paper's 2 ms at 1 ms and 18-31x slower at 10 us
# (config/t_shape_damping.yaml); does one drag time give both of the paper's numbers, the
# T-shape's 2 ms and the ladder's 80 ms? A model choice (the paper gives no TDAMP for its
# actuation runs), not numerics; the settle is the ladder's own, the same deck.
#   snakemake --cores 2 results/ladder/actuation/summary.json \
#       results/ladder_tdamp1ms/actuation/summary.json \
#       --configfile config/config.yaml config/ladder_damping.yaml
scenes:
  ladder_tdamp1ms:
    description: the demo ladder actuated at TDAMP 1 ms (ladder 10 us)
    paper: ladder
    lattice:
      topology: J4
      boxes: [[[0, 0, 0], [5, 1, 1]], [[0, 2, 0], [5, 3, 1]],
              [[0, 1, 0], [1, 2, 1]], [[2, 1, 0], [3, 2, 1]], [[4, 1, 0], [5, 2, 1]]]
      R: 2.68 mm
      d: 0.80 mm
      points: 60
      mass: 1 g
    effects:
      contact: {law: wca, epsilon: 0.01 J, sigma: 1.12 mm, wall_epsilon: 0.1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 0.1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 1 ms}
    settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.01}
    protocols:
      actuation: {duration: 120 ms, output_every: 500, dump_every: 4000}
