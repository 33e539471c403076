# The paper's scenes (Vivaldi & Fonseca), parameters from paper_values.yaml (pamflow/data/).
# Contact law: the paper's Eq. 1 (eq1) for loading; settling and charging use wca with the same
# eps and sigma (settle.contact_law), because eq1 has no rest state in discrete time: its force
# jumps by 12 eps/sigma at r = sigma, resting contacts chatter and the KE never falls below the
# threshold (measured on a 12-ring J4: 7e-3 J per ring at 5 us, 7e-4 J at 1 us). Plan with `snakemake -n --configfile config/paper.yaml`;
# a full run is long (see README "Cost of the paper's scenes"). The T6 samples are trimmed to a
# box as in the paper: 5a x 5a x 4a gives exactly 543 rings (Fig. 2); 3a x 3a x 3.5a gives 195
# rings (Fig. 3 reports 198). Each trim's upper bound sits ~0.4 % beyond the plane of ring centres
# it keeps, so rounding cannot change the count (tests/unit/test_paper_config.py). Shear strains are upper bounds: the health guard stops a stage
# where the rings' contacts are overrun (the paper found that limit by hand).
# Rest state: every scene settles overdamped at TDAMP 100 us until the force left on a ring is
# below 1 % of its weight: the paper's TDAMP 10 us state at 25x fewer steps (README "Rest
# state"; 1 % keeps the modulus within 1 % of 0.2 %, docs/tables/settle_tolerance.csv).

# Charge (Fig. 3): the paper's 1 nC on every point, carried by 14 (J4) / 24 (T6) sites per ring
# (model sites): force and torque within 0.5 % of every point charged in the settled samples
# the charges come on in, and the all-pairs Coulomb sum over 2.6e6 (J4) / 1.1e7 (T6) site
# pairs instead of 1.3e8 / 1.7e8 point pairs (README "Charge models"). The
# timestep stays the paper's 1 us: with Eq. 1 the `balanced` 2 us moves the peak stress by tens
# of % (README "Timestep with Eq. 1"). One thread per LAMMPS job: scenes run side by side on
# the 2 cores and reruns are bit-identical.
threads: 1

analysis: {fit_strain_max: 0.02}

scenes:
  fig2_J4:
    description: Fig. 2 J4, 384 rings x 952 points, uncharged
    paper: figure2
    lattice: {topology: J4, cells: [4, 4, 4], R: 0.62 mm, d: 0.37 mm, points: 952, mass: 10 g}
    effects:
      contact: {law: eq1, epsilon: 1 mJ, sigma: 0.09 mm, wall_epsilon: 1 J, wall_sigma: 0.89 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 0.1 us, damping: 10 us}
    settle: {timestep: 0.1 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 500000, max_steps: 1000000000, dump_every: 10000000}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 1000, dump_every: 20000}
      shear: {strain: 0.4, rate: 1 cm/s, output_every: 1000, dump_every: 20000}

  fig2_T6:
    description: Fig. 2 T6, 543 rings x 690 points, uncharged
    paper: figure2
    lattice:
      topology: T6
      trim: {lo: [0 mm, 0 mm, 0 mm], hi: [56.3 mm, 56.3 mm, 45.05 mm]}
      R: 4.13 mm
      d: 1.79 mm
      points: 690
      mass: 10 g
    effects:
      contact: {law: eq1, epsilon: 100 mJ, sigma: 0.35 mm, wall_epsilon: 1 J, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 0.1 us, damping: 10 us}
    settle: {timestep: 1 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 50000, max_steps: 100000000, dump_every: 1000000}
    protocols:
      compression: {strain: 0.1, rate: 2 cm/s, timestep: 1 us, output_every: 200, dump_every: 5000}
      shear: {strain: 0.3, rate: 1 cm/s, output_every: 1000, dump_every: 20000}

  fig3_J4:
    description: Fig. 3 J4, 162 rings x 100 points, uncharged
    paper: figure3
    replicas: 3  # independent realisations (README "Replicas and uncertainty"): mean and 95 % CI
    lattice: {topology: J4, cells: [3, 3, 3], R: 2.68 mm, d: 0.80 mm, points: 100, mass: 10 g}
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    # soft_floor: the first part of the settle on a 0.1 J floor at 15 us: on the J4 cell 2.9x
    # fewer steps to the 0.2 % rest state (README "Rest state"); on this cube 2.3x fewer steps,
    # but a compression 27 % softer than after the straight settle (README, Fig. 3 J4 and T6)
    settle: {timestep: 5 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 10000, max_steps: 20000000, dump_every: 1000000,
             soft_floor: {wall_epsilon: 0.1 J, timestep: 15 us}}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

  # Variants below start from a scene (`base`) and state only what they change
  # (config/README.md, "Variants of a scene").
  fig3_J4_charged:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, 1 nC per point (100 nC per ring on 14 sites)
    effects:
      # 14 sites, auto's count: the charges come on in the *settled* state, where linked rings
      # touch, and there 12 sites are 0.75 % off every point charged in torque, 14 are 0.25 %
      # (force 0.012 %; settled replicas 2 and 3; README "Charge models", settled states)
      charge: {model: sites, amount: 1 nC, per: point, cutoff: 20 cm, n_sites: 14}
    # the charged relax (a push of ~48 ring weights per neighbour: G in README "d/R x charge
    # map") may rearrange the sample; allow it 10 s simulated (2e6 steps of 5 us)
    charging: {max_steps: 2000000}

  fig3_T6:
    description: Fig. 3 T6, 195 rings x 95 points (paper 198), uncharged
    paper: figure3
    replicas: 3  # independent realisations (README "Replicas and uncertainty"): mean and 95 % CI
    lattice:
      topology: T6
      trim: {lo: [0 mm, 0 mm, 0 mm], hi: [17.0 mm, 17.0 mm, 19.85 mm]}
      R: 2.35 mm
      d: 0.37 mm
      points: 95
      mass: 10 g
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 0.50 mm, wall_sigma: 0.50 mm}
      gravity: {g: 9.81 m/s^2}
    dynamics: {timestep: 1 us, damping: 10 us}
    # soft_floor: the first part of the settle on a 0.03 J floor at 15 us: on the T6 layer 6.4x
    # fewer steps to the 0.2 % rest state (README "Rest state"); this sample settles in
    # 1.75e6 steps, where the straight settle had not settled after 5.1e6
    settle: {timestep: 2 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 25000, max_steps: 50000000, dump_every: 1000000,
             soft_floor: {wall_epsilon: 0.03 J, timestep: 15 us}}
    protocols:
      compression: {strain: 0.1, rate: 1 cm/s, output_every: 200, dump_every: 10000}

  fig3_T6_charged:
    base: fig3_T6
    description: Fig. 3 T6, 195 rings x 95 points, 1 nC per point (95 nC per ring on 24 sites)
    effects:
      # 24 sites, auto's count: in the collapsed, settled sample 18 sites are 1.1 % off every
      # point charged in torque, 24 are 0.37 % (force 0.03 %; README "Charge models", settled)
      charge: {model: sites, amount: 1 nC, per: point, cutoff: 20 cm, n_sites: 24}
    charging: {max_steps: 5000000}  # up to 10 s simulated at the settle's 2 us

  # What the paper-protocol stress is made of, on the same samples (they share the settles,
  # which use wca anyway). Eq. 1's force jumps by 12 eps/sigma = 107 N at r = sigma, so at a
  # finite timestep resting contacts chatter: in fig3_J4_r1's compression the rings carry
  # ~1e-4 J of KE each (0.15 m/s, 15x the wall speed) and a quasi-static hold never relaxes
  # (1.3e-4 J per ring against 1e-9 J after 1e5 steps). So the decomposition uses wca, the
  # contact with the same eps and sigma and a force that goes to zero at sigma:
  #   _wca: the paper protocol with wca contacts (rings and walls): Eq. 1's chatter vs wca;
  #   _qs:  wca, 10 strain steps per leg, each relaxed at TDAMP 100 us to 1e-9 J per ring
  #         (the study's J4 setting): no drag, no rate, only geometry and contacts.
  fig3_J4_wca:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, wca contacts, paper protocol
    effects: {contact: {law: wca}}

  # The paper protocol (Eq. 1, 1 cm/s, TDAMP 10 us) at 0.1, 0.25, 0.5 and 2 us instead of its 1 us, on
  # the same samples (fig3_J4's settles, shared): the dt dependence of Eq. 1 on a paper scene
  # (the 48-ring study is config/eq1_timestep.yaml). output_every keeps the stress intervals at
  # 200 us of simulated time, each the mean over its steps, as in fig3_J4.
  fig3_J4_dt05:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at dt 0.5 us
    protocols:
      compression: {timestep: 0.5 us, output_every: 400, dump_every: 20000}

  fig3_J4_dt01:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at dt 0.1 us
    protocols:
      compression: {timestep: 0.1 us, output_every: 2000, dump_every: 100000}

  fig3_J4_dt025:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at dt 0.25 us
    protocols:
      compression: {timestep: 0.25 us, output_every: 800, dump_every: 40000}

  fig3_J4_dt2:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at dt 2 us
    protocols:
      compression: {timestep: 2 us, output_every: 100, dump_every: 5000}

  # Three twins of fig3_J4 whose timestep is 1, 2 and 3 ppm longer than its 1 us: a change far
  # below any timestep error, which the chaotic contacts amplify. Their spread on one settle is
  # what a single run per dt cannot tell apart from a timestep trend (config/eq1_timestep.yaml
  # does the same on the 48-ring cube).
  fig3_J4_ppm1:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at a 1 ppm longer dt
    protocols:
      compression: {timestep: 1.000001 us}

  fig3_J4_ppm2:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at a 2 ppm longer dt
    protocols:
      compression: {timestep: 1.000002 us}

  fig3_J4_ppm3:
    base: fig3_J4
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, paper protocol at a 3 ppm longer dt
    protocols:
      compression: {timestep: 1.000003 us}

  fig3_J4_qs:
    base: fig3_J4_wca
    description: Fig. 3 J4, 162 rings x 100 points, uncharged, wca contacts, quasi-static
    protocols:
      compression:
        quasistatic: {increments: 10, ke_per_ring: 1e-9 J, check_every: 1000,
                      max_steps: 3000000, damping: 100 us}

  # the charged cube at rest: its settle and charge relax are fig3_J4_charged's (shared, the
  # same stage views), its compression wca and quasi-static like fig3_J4_qs; at 24 rings the
  # quasi-static stiffening is x43 [18, 242] (README "Convergence in sample size")
  fig3_J4_charged_qs:
    base: fig3_J4_charged
    description: Fig. 3 J4, 162 rings x 100 points, 1 nC per point, wca contacts, quasi-static
    effects: {contact: {law: wca}}
    protocols:
      compression:
        quasistatic: {increments: 10, ke_per_ring: 1e-9 J, check_every: 1000,
                      max_steps: 3000000, damping: 100 us}

  # The modulus at rest needs only its fit range (analysis.fit_strain_max, 2 %): the first two
  # 1 % increments of fig3_J4_charged_qs, then back, in a fifth of its cycle's steps (a charged
  # step is ~16x an uncharged one). Strain 0.02 in 2 increments moves the wall by the same 1 %
  # per increment, so the loading states are those of the whole cycle's first 2 %.
  fig3_J4_charged_qs_fit:
    base: fig3_J4_charged_qs
    description: Fig. 3 J4, 1 nC per point, wca, quasi-static to the modulus' fit range (2 %)
    protocols: {compression: {strain: 0.02, quasistatic: {increments: 2}}}

  fig3_J4_qs_fit:  # its uncharged twin, the same two increments
    base: fig3_J4_qs
    description: Fig. 3 J4, uncharged, wca, quasi-static to the modulus' fit range (2 %)
    protocols: {compression: {strain: 0.02, quasistatic: {increments: 2}}}

  # Is the modulus at rest converged in its relax criterion (a numerics knob)? 1e-9 J per ring
  # lets a 10 g ring drift at TDAMP 100 us under a drag of 0.46 of its weight; this twin
  # relaxes each increment until the drag is under 10 % of a weight (KE 4.8e-11 J, 21x lower)
  fig3_J4_qs_fit_tight:
    base: fig3_J4_qs_fit
    description: Fig. 3 J4, uncharged, wca, quasi-static to 2 %, relaxed to 10 % of a ring's weight
    protocols: {compression: {quasistatic: {residual_force: 0.1}}}

  fig3_J4_qs_fit_calm:  # and to 1 % of a weight (KE 4.8e-13 J), the settle's own criterion
    base: fig3_J4_qs_fit
    description: Fig. 3 J4, uncharged, wca, quasi-static to 2 %, relaxed to 1 % of a ring's weight
    protocols: {compression: {quasistatic: {residual_force: 0.01, max_steps: 5000000}}}

  # The hold's drag sets how fast it comes to rest, not where (a numerics knob if the rest
  # state is a force balance): overdamped, a collective mode of stiffness k over the sample's
  # mass M relaxes in M / (k TDAMP), about 0.5 s at 100 us for the 1.6 kg cube on its ~3e4 N/m.
  # This twin holds at TDAMP 1 ms, 10x less drag, to calm's residual force (1 % of a weight;
  # at 1 ms that is KE 4.8e-11 J per ring: the same drift force moves a ring 10x faster).
  fig3_J4_qs_fit_calm_1ms:
    base: fig3_J4_qs_fit
    description: Fig. 3 J4, uncharged, wca, quasi-static to 2 %, held at TDAMP 1 ms to 1 % of a ring's weight
    protocols:
      compression:
        quasistatic: {damping: 1 ms, residual_force: 0.01, max_steps: 5000000}

  # The same drag to 5 % of a weight (KE 1.2e-9 J): at 1 ms the 1 % hold creeps on for > 0.6 s
  # with rings drifting under 1-3 % of their weight while its stress moves by a few % only
  fig3_J4_qs_fit_1ms:
    base: fig3_J4_qs_fit
    description: Fig. 3 J4, uncharged, wca, quasi-static to 2 %, held at TDAMP 1 ms to 5 % of a ring's weight
    protocols:
      compression:
        quasistatic: {damping: 1 ms, residual_force: 0.05, max_steps: 5000000}

  # the charged twin of fig3_J4_qs_fit_tight, on fig3_J4_charged's settle and charge relax
  fig3_J4_charged_qs_fit_tight:
    base: fig3_J4_charged_qs_fit
    description: Fig. 3 J4, 1 nC per point, wca, quasi-static to 2 %, relaxed to 10 % of a ring's weight
    protocols: {compression: {quasistatic: {residual_force: 0.1}}}

  # and of fig3_J4_qs_fit_calm_1ms: the charged cube at rest at the drag that gets there 10x sooner
  fig3_J4_charged_qs_fit_calm_1ms:
    base: fig3_J4_charged_qs_fit
    description: Fig. 3 J4, 1 nC per point, wca, quasi-static to 2 %, held at TDAMP 1 ms to 1 % of a ring's weight
    protocols:
      compression:
        quasistatic: {damping: 1 ms, residual_force: 0.01, max_steps: 5000000}

  fig3_T6_wca:
    base: fig3_T6
    description: Fig. 3 T6, 195 rings x 95 points, uncharged, wca contacts, paper protocol
    effects: {contact: {law: wca}}

  fig3_T6_qs:
    base: fig3_T6_wca
    description: Fig. 3 T6, 195 rings x 95 points, uncharged, wca contacts, quasi-static
    protocols:
      compression:
        quasistatic: {increments: 10, ke_per_ring: 1e-9 J, check_every: 1000,
                      max_steps: 3000000, damping: 100 us}

  # fig3_T6_qs relaxed as far as the settle: 1e-9 J per ring at TDAMP 100 us lets a 10 g ring
  # drift under 0.46 of its weight, and in fig3_T6_qs_r2 the force balance (floor - weight -
  # wall) was 0.55-2.2 N at 1-2 % strain against wall forces of 1.0-1.5 N, and the sample
  # still sagging (2.3-3.9 N of its 19.1 N weight off the floor) while unloading (README).
  # residual_force 0.01 (KE 4.8e-13 J) is the settle's criterion: the relax's convergence.
  fig3_T6_qs_calm:
    base: fig3_T6_qs
    description: Fig. 3 T6, uncharged, wca, quasi-static, each increment relaxed to 1 % of a ring's weight
    protocols:
      compression: {quasistatic: {residual_force: 0.01, max_steps: 5000000}}

  fig3_T6_qs_calm_fit:  # its modulus' fit range only (2 %), as fig3_J4_qs_fit
    base: fig3_T6_qs_calm
    description: Fig. 3 T6, uncharged, wca, quasi-static to the fit range (2 %), relaxed to 1 % of a ring's weight
    protocols: {compression: {strain: 0.02, quasistatic: {increments: 2}}}

  # The same held at TDAMP 1 ms, to 1 % of a ring's weight as fig3_J4_qs_fit_calm_1ms: the
  # hold's drag sets how fast a hold comes to rest (~1/TDAMP, measured on the J4), and the
  # 100 us relax of fig3_T6_qs_calm_fit took 3.66 s for its first increment
  fig3_T6_qs_calm_fit_1ms:
    base: fig3_T6_qs_calm_fit
    description: Fig. 3 T6, uncharged, wca, quasi-static to 2 %, held at TDAMP 1 ms to 1 % of a ring's weight
    protocols: {compression: {quasistatic: {damping: 1 ms}}}

  # The charged T6 at rest, as fig3_J4_charged_qs_fit_calm_1ms: its settle and charge relax are
  # fig3_T6_charged's (shared), its compression fig3_T6_qs_calm_fit_1ms's (wca, 2 increments
  # to 2 %, each held at TDAMP 1 ms to 1 % of a ring's weight)
  fig3_T6_charged_qs_fit_calm_1ms:
    base: fig3_T6_charged
    description: Fig. 3 T6, 1 nC per point, wca, quasi-static to 2 %, held at TDAMP 1 ms to 1 % of a ring's weight
    effects: {contact: {law: wca}}
    protocols:
      compression:
        strain: 0.02
        quasistatic: {increments: 2, residual_force: 0.01, check_every: 1000,
                      max_steps: 5000000, damping: 1 ms}

  # The charge relax at a lighter drag: charging.damping 1 ms instead of the settle's 100 us,
  # to the same 1 % of a ring's weight at that damping. The relax is a Coulomb-driven swelling
  # held back by drag (the charged T6 replica 4 at 100 us: ~3 N of drag per ring, 35 ring
  # weights, at step 4e4), so a lighter drag reaches rest sooner: on the J4 replica 5 in 6x
  # fewer steps, at a rest state 0.17 mm RMS from the 100 us one (a 1 ppm change of the charge
  # moves it 3 nm): a model choice like settle.damping (README "Charge relax at a lighter drag").
  fig3_J4_charged_relax1ms:
    base: fig3_J4_charged
    description: Fig. 3 J4, 1 nC per point, its charge relax at TDAMP 1 ms (fig3_J4_charged 100 us)
    charging: {damping: 1 ms}
  # The same 1 ms relax with the charge 1 ppm larger: how far apart two runs of one relax land
  # when only a ppm perturbation tells them apart (the sample is chaotic), the yardstick for the
  # 1 ms vs 100 us difference
  fig3_J4_charged_relax1ms_q1ppm:
    base: fig3_J4_charged_relax1ms
    description: Fig. 3 J4, 1.000001 nC per point, its charge relax at TDAMP 1 ms (a 1 ppm twin)
    effects:
      charge: {model: sites, amount: 1.000001 nC, per: point, cutoff: 20 cm, n_sites: 14}
  # checked every 5 000 steps, not the settle's 25 000: its 3 calm checks are then 15 000 steps
  # (~35 min of a charged T6 core) past its first calm one, not 75 000 (~3 h)
  fig3_T6_charged_relax1ms:
    base: fig3_T6_charged
    description: Fig. 3 T6, 1 nC per point, its charge relax at TDAMP 1 ms (fig3_T6_charged 100 us)
    charging: {damping: 1 ms, check_every: 5000}
  # The charged J4 at rest on the 1 ms relax's state: fig3_J4_charged_qs_fit_calm_1ms's holds
  # after fig3_J4_charged_relax1ms's relax (shared). Paired with it on one settle, it measures
  # what the relax's drag, a model choice, does to the stress at rest
  fig3_J4_charged_relax1ms_qs_fit_calm_1ms:
    base: fig3_J4_charged_qs_fit_calm_1ms
    description: Fig. 3 J4, 1 nC per point, charge relax at TDAMP 1 ms, wca, quasi-static to 2 %, held at TDAMP 1 ms to 1 % of a ring's weight
    charging: {damping: 1 ms}

  # Electrostatic actuation (the paper's supplementary videos). The paper does not say whether
  # its charge is per ring or per structure; these files use per ring, the reading that gives
  # the paper's actuation times: with TDAMP = 10 us a ring drifts at a * TDAMP, i.e. ~1-4 m/s
  # (T-shape) and ~5 cm/s (ladder) per ring, ms and tens of ms over mm-cm, while 1 uC shared by
  # the whole T-shape (5 nC per ring) barely lifts a ring against gravity (config/README.md).
  # The shapes lie flat on the floor; the paper does not give them, the cell boxes below give
  # its ring counts. 14 charge sites per ring (n_sites auto) instead of every point charged.
  T_shape:
    description: J4 T-shape, 192 rings x 952 points, 1 uC per ring on 14 sites, free actuation
    paper: T_shape
    lattice:
      topology: J4
      boxes: [[[2, 0, 0], [3, 4, 2]], [[0, 4, 0], [6, 6, 2]]]  # stem 1x4 cells, bar 6x2, 2 thick
      R: 6.2 mm
      d: 3.7 mm
      points: 952
      mass: 2 g
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    # soft_floor: the floor (omega*dt 0.63 at 2 us) caps the settle timestep, the ring contacts
    # are 9x softer; 0.02 J puts the soft floor at omega*dt 0.67 at 15 us, the Fig. 3 cubes'
    # soft-floor setting (0.66 J4, 0.65 T6), which on the cells landed on the 0.2 % rest state
    settle: {timestep: 2 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 25000, max_steps: 50000000, dump_every: 1000000,
             soft_floor: {wall_epsilon: 0.02 J, timestep: 15 us}}
    protocols:
      actuation: {duration: 20 ms, output_every: 100, dump_every: 500}

  # T_shape from a looser rest state: its settle to 1 % of a ring's weight takes more than 11 h
  # of a core. On the demo t_shape a settle to 10 % took 0.59x the steps and moved the actuation
  # times (Rg, centre height, lambda3) by <= 4 % (config/t_shape_rest.yaml, n = 1 per rest
  # state, README "Electrostatic actuation"): a model choice (the rest state), stated as such.
  T_shape_rest10:
    base: T_shape
    description: the paper T-shape, settled to 10 % of a ring's weight (T_shape 1 %), for its actuation time
    settle: {residual_force: 0.1}

  # The paper T-shape (192 rings) with 400 points per ring instead of 952: a model choice (a
  # coarser ring surface, 1.2 mm between points against 0.7 mm; sigma 1.12 mm), ~2x cheaper
  # per settle step (8-12 against 20-24 ms on one shared core, 22 Dec), so that the paper-size
  # T actuates within one session. What the point count does
  # on the demo t_shape: config/t_shape_points.yaml (README "Electrostatic actuation").
  T_shape_rest10_p400:
    base: T_shape_rest10
    description: the paper T-shape at 400 points per ring (T_shape 952), settled to 10 % of a ring's weight
    lattice: {points: 400}

  # T_shape_rest10_p400 creeps at 9-11x its threshold from step 2.5e5 on (22 Dec), like the
  # collapsed T6 pile; the Coulomb push (~5e3x a ring's weight between two rings 1 cm apart)
  # dwarfs a residual of half a ring's weight, and on the demo t_shape a settle to 50 % moved the
  # actuation times by <= 12 % (t_shape_rest50, config/t_shape_rest.yaml). A model choice, stated.
  T_shape_rest50_p400:
    base: T_shape_rest10_p400
    description: the paper T-shape at 400 points per ring, settled to 50 % of a ring's weight
    settle: {residual_force: 0.5}

  # T_shape_rest50_p400 actuated at a drag time of 1 ms instead of 10 us: the paper gives no
  # TDAMP for its actuation runs, and on the demo t_shape 1 ms gave the paper's 2 ms
  # (config/t_shape_damping.yaml). The settle does not read the actuation's TDAMP, so this
  # scene starts from T_shape_rest50_p400's settle (one run, shared).
  T_shape_rest50_p400_tdamp1ms:
    base: T_shape_rest50_p400
    description: the paper T-shape at 400 points per ring, settled to 50 %, actuated at TDAMP 1 ms
    dynamics: {damping: 1 ms}

  # The paper T-shape at its own 952 points per ring, settled to 50 % as the 400-point pair
  # above, actuated at TDAMP 10 us and 1 ms from one shared settle.
  T_shape_rest50:
    base: T_shape
    description: the paper T-shape (192 x 952), settled to 50 % of a ring's weight
    settle: {residual_force: 0.5}
  T_shape_rest50_tdamp1ms:
    base: T_shape_rest50
    description: the paper T-shape (192 x 952), settled to 50 %, actuated at TDAMP 1 ms
    dynamics: {damping: 1 ms}

  ladder:
    description: J4 ladder, 540 rings x 100 points (two 30-cell rails, 15 rungs), 0.1 uC per ring on 14 sites
    paper: ladder
    lattice:
      topology: J4
      boxes: [[[0, 0, 0], [30, 1, 1]], [[0, 3, 0], [30, 4, 1]],
              [[0, 1, 0], [1, 3, 1]], [[2, 1, 0], [3, 3, 1]], [[4, 1, 0], [5, 3, 1]], [[6, 1, 0], [7, 3, 1]], [[8, 1, 0], [9, 3, 1]], [[10, 1, 0], [11, 3, 1]], [[12, 1, 0], [13, 3, 1]], [[14, 1, 0], [15, 3, 1]], [[16, 1, 0], [17, 3, 1]], [[18, 1, 0], [19, 3, 1]], [[20, 1, 0], [21, 3, 1]], [[22, 1, 0], [23, 3, 1]], [[24, 1, 0], [25, 3, 1]], [[26, 1, 0], [27, 3, 1]], [[28, 1, 0], [29, 3, 1]]]
      R: 2.68 mm
      d: 0.80 mm
      points: 100
      mass: 1 g
    effects:
      contact: {law: eq1, epsilon: 0.01 J, sigma: 1.12 mm}
      gravity: {g: 9.81 m/s^2}
      charge: {model: sites, amount: 0.1 uC, per: ring, cutoff: 20 cm}
    dynamics: {timestep: 1 us, damping: 10 us}
    # soft_floor as T_shape's: 0.01 J, omega*dt 0.67 at 15 us (ring contacts 0.75)
    settle: {timestep: 2 us, damping: 100 us, residual_force: 0.01, contact_law: wca,
             check_every: 25000, max_steps: 50000000, dump_every: 1000000,
             soft_floor: {wall_epsilon: 0.01 J, timestep: 15 us}}
    protocols:
      actuation: {duration: 300 ms, output_every: 500, dump_every: 5000}

figures:
  figure2: {J4: fig2_J4, T6: fig2_T6}
  figure3:
    J4: {uncharged: fig3_J4, charged: fig3_J4_charged}
    T6: {uncharged: fig3_T6, charged: fig3_T6_charged}
