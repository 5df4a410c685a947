# Sensitivity study, factor: Liu's searching-time limit, liu.Ts_init_s and liu.Ts_max_s together (spec
# 800 s both, with Ts_min_s 100 s). At 800 s the limit rarely binds before the battery does (C = 0.5 lasts
# 400 s of searching, the baseline's 0.7 lasts 560 s), so three levels lie below it. A zip: the level is
# liu.Ts_init_s. Only liu and liu+null read it; the other methods repeat the same runs at every level.
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_liu_Ts
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  zip:
    liu.Ts_init_s: [200, 300, 400, 800]
    liu.Ts_max_s: [200, 300, 400, 800]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
