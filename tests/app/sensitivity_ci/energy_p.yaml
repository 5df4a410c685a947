# CI-sized sensitivity factor (tests/app/sensitivity_script_test.cpp): energy.p at two levels, the
# first the paper's default, so that the second factor's default runs are copied from this one.
name: ci_energy_p
base: ../../../configs/paper.yaml
run:
  stop: {time_limit_s: 300}
  output: {timeseries: false, rounds: false}
sweep:
  energy.p: [0.005, 0.02]
  method: [baseline, null]
  swarm.size: [4]
seeds: 2
