# Sensitivity study, factor: stop.time_limit_s (spec 20000 s, the authors' 100000 ticks). Small swarms
# end at the limit, so it sets how much of the task they finish; x0.25 to x2.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_time_limit
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  stop.time_limit_s: [5000, 10000, 20000, 40000]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
