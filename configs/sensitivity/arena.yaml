# Sensitivity study, factor: the arena scale. The arena, the nest (centre and size) and the single source
# band are scaled together by x0.55, x1, x1.5, x2 (robots, resources and the wall margin keep their size),
# so the trip to the source is shorter or longer. x0.55, not the issue's x0.5: at x0.5 the 256 robots break
# the loader's packing rule (9.4 m^2 needed, 9 m^2 allowed in a 6 m x 3 m arena); x0.55 is about the
# smallest scale they fit. A zip: the level is arena.size_x (12 m at x1).
# 4 levels x 8 methods x 4 sizes x 10 seeds = 1280 runs; run all factors with scripts/sensitivity.sh.
name: sensitivity_arena
base: ../paper.yaml
run:                   # the study reads summaries only (identical in every factor, so runs are reusable)
  output: {timeseries: false, rounds: false}
sweep:
  zip:
    arena.size_x: [6.6, 12, 18, 24]
    arena.size_y: [3.3, 6, 9, 12]
    arena.nest_center.x: [1.1, 2, 3, 4]
    arena.nest_center.y: [1.65, 3, 4.5, 6]
    arena.nest_size.x: [0.55, 1, 1.5, 2]
    arena.nest_size.y: [2.2, 4, 6, 8]
    resources.band_x_min: [5.28, 9.6, 14.4, 19.2]
    resources.band_x_max: [5.94, 10.8, 16.2, 21.6]
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16, 64, 256]
seeds: 10
# the paper's four claims, judged in the report (configs/analyses/paper_claims.yaml)
analysis:
  include: [paper_claims]
