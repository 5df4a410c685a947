# Sensitivity study, factor: the energy costs of moving, energy.alpha_s and energy.alpha_r together
# (x0.5, x1, x2, x4 of the spec's 0.00125 and 0.001 per second), so that energy is more or less scarce
# against the fixed trip to the source band. A zip: the level is alpha_s (alpha_r = 0.8 alpha_s).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_alpha
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  zip:
    energy.alpha_s: [0.000625, 0.00125, 0.0025, 0.005]
    energy.alpha_r: [0.0005, 0.001, 0.002, 0.004]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
