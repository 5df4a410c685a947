# Sensitivity study, factor: robot.heading_noise, the random walk's heading noise (spec 0.1 rad per
# tick). Levels x0.25 to x2: straighter or more diffusive search; the spec notes that at 0.3 rad most rounds
# never reach the source band, so the top level stays below that.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_heading_noise
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  robot.heading_noise: [0.025, 0.05, 0.1, 0.2]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
