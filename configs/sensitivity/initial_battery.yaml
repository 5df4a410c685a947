# Sensitivity study, factor: energy.initial_battery, the starting charge. -1 is the spec's rule (each
# method starts at its own E^U: 0.8 adaptive, 1 for baseline, Labella and Liu); 0.5, 0.8 and 1.0 start every
# robot of every method at that charge. At 256 robots the starting charges are most of all energy put in,
# so this choice alone can explain an eta' gain; 0.5 is the scarce end (above every E^L_init).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_initial_battery
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  energy.initial_battery: [-1, 0.5, 0.8, 1.0]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
