# Sensitivity study, factor: energy.p, the energy one collection costs (spec 0.005). Levels x0.5 to x4:
# from a collection that costs 2 s of searching to one that costs 16 s.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_p
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  energy.p: [0.0025, 0.005, 0.01, 0.02]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
