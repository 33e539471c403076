# The demo t_shape actuated at three drag times: TDAMP 10 us (t_shape, the paper's Fig. 2 value,
# our assumption for the actuation), 100 us and 1 ms. The paper does not give the TDAMP of its
# actuation runs. With TDAMP 10 us a ring pushed by the Coulomb force F drifts at F TDAMP / m
# (drag-limited); with a drag time longer than the motion it accelerates freely. Which regime
# sets the actuation time is what this measures (README "Electrostatic actuation"). The drag
# time is a model choice (the paper's Langevin drag), not numerics; the settle is the same in
# all three (settle.damping 10 ms), so each scene starts from the same rest state.
#   snakemake --cores 2 results/t_shape/actuation/summary.json \
#       results/t_shape_tdamp100us/actuation/summary.json \
#       results/t_shape_tdamp1ms/actuation/summary.json \
#       --configfile config/config.yaml config/t_shape_damping.yaml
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
  settle: {timestep: 5 us, damping: 10 ms, residual_force: 0.01}
  protocols:
    actuation: {duration: 60 ms, output_every: 100, dump_every: 1200}

scenes:
  t_shape_tdamp100us:
    <<: *t_shape
    description: the demo t_shape actuated at TDAMP 100 us (t_shape 10 us)
    dynamics: {timestep: 1 us, damping: 100 us}
  t_shape_tdamp1ms:
    <<: *t_shape
    description: the demo t_shape actuated at TDAMP 1 ms (t_shape 10 us)
    dynamics: {timestep: 1 us, damping: 1 ms}
