# The example plugins (examples/plugins) beside the built-in methods, as in docs/results/plugins/.
# Build the plugins first (docs/extending.md):
#   cmake -S examples/plugins -B examples/plugins/build && cmake --build examples/plugins/build
#   battswarm batch configs/plugins_compare.yaml -o out/plugins_compare && battswarm report out/plugins_compare
# fixed_threshold holds the adaptive methods' starting thresholds (E^L 0.3, C 0.5) for the whole
# run: what Eqs. 4-6 add over no adaptation. 5 x 2 x 5 = 50 runs of 8000 s, a few seconds on 2 cores.
name: plugins_compare
base: paper.yaml
run:
  stop: {time_limit_s: 8000}
  output: {timeseries: false}
sweep:
  method:
    - baseline
    - null
    - well
    - {plugin: ../examples/plugins/build/libfixed_threshold.so, name: fixed_threshold, params: {EL: 0.3, C: 0.5}}
    - {plugin: ../examples/plugins/build/libbandit_threshold.so, name: bandit_threshold}
  swarm.size: [4, 16]
seeds: 5
