# Sensitivity study, factor: energy.nest_delay_s, the wait in the nest before charging (spec 20 s, the
# authors' 100 ticks). Levels x0.25 to x4; the delay costs time, not energy, so it moves eta more than eta'.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_nest_delay
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  energy.nest_delay_s: [5, 20, 40, 80]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
