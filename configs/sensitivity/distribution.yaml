# Sensitivity study, factor: resources.distribution, where the resources lie: the paper's single source
# band, uniform over the floor, 3 Gaussian clusters, or clusters with power-law weights (docs/method.md).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_distribution
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  resources.distribution: [single_source, uniform, clusters, powerlaw]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
