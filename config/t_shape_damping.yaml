# The demo t_shape actuated at three drag times: TDAMP 10 us (t_shape, the paper's Fig. 2 value,
# our assumption for the actuation), 100 us and 1 ms. The paper does not give the TDAMP of its
# actuation runs. With TDAMP 10 us a ring pushed by the Coulomb force F drifts at F TDAMP / m
# (drag-limited); with a drag time longer than the motion it accelerates freely. Which regime
# sets the actuation time is what this measures (README "Electrostatic actuation"). The drag
# time is a model choice (the paper's Langevin drag), not numerics; the settle does not read it,
# so the three scenes start from one shared settle (settle.damping 10 ms), one rest state.
#   snakemake --cores 2 results/t_shape/actuation/summary.json \
#       results/t_shape_tdamp100us/actuation/summary.json \
#       results/t_shape_tdamp1ms/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_damping.yaml
scenes:
  t_shape_tdamp100us:
    base: t_shape  # config/config.yaml's demo T-shape, with the keys below changed
    description: the demo t_shape actuated at TDAMP 100 us (t_shape 10 us)
    dynamics: {damping: 100 us}
  t_shape_tdamp1ms:
    base: t_shape
    description: the demo t_shape actuated at TDAMP 1 ms (t_shape 10 us)
    dynamics: {damping: 1 ms}
