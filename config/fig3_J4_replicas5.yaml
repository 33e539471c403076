# fig3_J4 with 5 replicas instead of config/paper.yaml's 3: replicas 4 and 5 narrow the CI of
# the paper-protocol modulus (at n = 3 its 95 % t interval is 55-171 MPa). Replicas 1-3 are the
# same realisations either way (replica k is seeded by dynamics.seed and k). Its variants take
# 5 too, which only lengthens the plan: run the targets you need, e.g.
#   snakemake --cores 1 --configfile config/paper.yaml config/fig3_J4_replicas5.yaml \
#       results/fig3_J4_r4/compression/summary.json
scenes:
  fig3_J4: {replicas: 5}
