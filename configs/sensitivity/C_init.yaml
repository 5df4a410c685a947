# Sensitivity study, factor: adaptive.C_init, the initial foraging capacity C (spec 0.5), with EL_init at
# 0.3. The levels keep C_init >= C_min (0.05) and EL_init + C_init <= 1 (at 0.7 a robot starts at E^U = 1,
# not yet in the endgame); they also move the adaptive methods' starting charge E^U (0.4 to 1).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_C_init
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  adaptive.C_init: [0.1, 0.3, 0.5, 0.7]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
