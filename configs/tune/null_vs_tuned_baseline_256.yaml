# Tuned Null against the tuned baseline at 256 robots (issue 19, item 6; docs/tune.md "Fair both ways"):
# Null at its best from null_256.yaml, the baseline at its best threshold from baseline_256.yaml
# (reference_run), one evaluation; every run is a copy with --reuse of those two tune folders.
name: null_vs_tuned_baseline_256
base: ../paper.yaml
run:
  output: {timeseries: false, rounds: false}   # the objective reads summaries only
objective: {measure: eta_prime, statistic: ratio, method: null, reference: baseline, reference_run: {baseline: {retreat_below: 0.166667}}, swarm_size: 256}
search:                        # starts: the best of null_256.yaml
  adaptive.EL_init: {range: [0.1, 0.4], start: 0.1}
  adaptive.C_init: {range: [0.05, 0.6], start: 0.495899}
  adaptive.w1: {range: [0, 1], start: 0}
  adaptive.w2: {range: [0, 0.5], start: 0.0976536}
  adaptive.w3: {range: [0, 0.05], start: 0.00817651}
  adaptive.w1C: {range: [0, 1], start: 0.120355}
search_seeds: 10
validation_seeds: {first: 1000, count: 20}
algorithm: LN_BOBYQA
max_evaluations: 1
