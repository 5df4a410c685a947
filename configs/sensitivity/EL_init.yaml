# Sensitivity study, factor: adaptive.EL_init, the initial retreat threshold E^L (spec 0.3), with C_init
# at 0.5. The levels keep EL_init >= EL_min (0.1) and EL_init + C_init <= 1; they also move the adaptive
# methods' starting charge E^U = EL_init + C_init (0.6 to 0.9) unless energy.initial_battery is set.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_EL_init
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  adaptive.EL_init: [0.1, 0.2, 0.3, 0.4]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
