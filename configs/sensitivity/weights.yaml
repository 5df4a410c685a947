# Sensitivity study, factor: Table 2's six weights (w1, w2, w3 of Eq. 5 and w1C, w2C, w3C of Eq. 4)
# scaled together by x0.25, x0.5, x1, x2: slower or faster adaptation of E^L and C. A zip: the level is
# adaptive.w1 (0.3 at x1). Baseline, Labella and Liu do not read the weights.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_weights
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  zip:
    adaptive.w1: [0.075, 0.15, 0.3, 0.6]
    adaptive.w2: [0.025, 0.05, 0.1, 0.2]
    adaptive.w3: [0.00125, 0.0025, 0.005, 0.01]
    adaptive.w1C: [0.05, 0.1, 0.2, 0.4]
    adaptive.w2C: [0.025, 0.05, 0.1, 0.2]
    adaptive.w3C: [0.00125, 0.0025, 0.005, 0.01]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
