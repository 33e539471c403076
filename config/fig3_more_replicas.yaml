# More replicas of the uncharged Fig. 3 scenes than config/paper.yaml's 3, to narrow the CIs of
# their paper-protocol modulus and peak stress (fig3_J4 at n = 3: a 95 % t interval of 55-171
# MPa). Replicas 1-3 are the same realisations either way (replica k is seeded by
# dynamics.seed and k), so the new ones pool with them. Their variants (`base:`) take these
# counts too, which only lengthens the plan: run the targets you need, e.g.
#   snakemake --cores 1 --configfile config/paper.yaml config/fig3_more_replicas.yaml \
#       results/fig3_J4_r5/compression/summary.json
scenes:
  fig3_J4: {replicas: 8}
  fig3_T6: {replicas: 5}
