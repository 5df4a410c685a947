# CI-sized sensitivity factor (tests/app/sensitivity_script_test.cpp): energy.initial_battery at
# the paper's rule (-1) and a full start for every method.
name: ci_initial_battery
base: ../../../configs/paper.yaml
run:
  stop: {time_limit_s: 300}
  output: {timeseries: false, rounds: false}
sweep:
  energy.initial_battery: [-1, 1.0]
  method: [baseline, null]
  swarm.size: [4]
seeds: 2
