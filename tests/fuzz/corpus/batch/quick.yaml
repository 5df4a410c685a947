# A small batch to try the whole pipeline in about a minute on a 2-core machine: every
# method the figures use, 4 and 16 robots, 3 seeds, a shortened run. 8 x 2 x 3 = 48 runs.
#   battswarm batch configs/quick.yaml        # -> out/quick/runs.csv
#   battswarm plot out/quick
name: quick
base: base.yaml
run:
  stop: {time_limit_s: 2000}
  render: {width: 640, height: 360, stride_s: 2}  # the one video stays cheap: 1000 small frames
sweep:
  method: [baseline, well, ill, null, labella, liu, labella+null, liu+null]
  swarm.size: [4, 16]
seeds: 3
videos:
  - {method: null, swarm.size: 16, seed: 0}
