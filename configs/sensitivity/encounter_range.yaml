# Sensitivity study, factor: robot.encounter_range, the hull-to-hull distance at which another robot
# counts as an encounter (v in Eqs. 4-5; spec 0.15 m, the IR range, which stays 0.15 m here). Levels from a
# near touch to 0.25 m; the loader needs 2 r + range below the 0.4 m re-arm distance (range < 0.284 m).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_encounter_range
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  robot.encounter_range: [0.05, 0.1, 0.15, 0.25]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
