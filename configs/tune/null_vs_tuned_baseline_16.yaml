# Tuned Null against the tuned baseline at 16 robots (issue 19, item 6; docs/tune.md "Fair both ways"):
# Null at its best from null_16.yaml, the baseline at its best threshold from baseline_16.yaml
# (reference_run), one evaluation; every run is a copy with --reuse of those two tune folders.
name: null_vs_tuned_baseline_16
base: ../paper.yaml
run:
  output: {timeseries: false, rounds: false}   # the objective reads summaries only
objective: {measure: eta_prime, statistic: ratio, method: null, reference: baseline, reference_run: {baseline: {retreat_below: 0.0362963}}, swarm_size: 16}
search:                        # starts: the best of null_16.yaml
  adaptive.EL_init: {range: [0.1, 0.4], start: 0.290115}
  adaptive.C_init: {range: [0.05, 0.6], start: 0.533012}
  adaptive.w1: {range: [0, 1], start: 0.0101775}
  adaptive.w2: {range: [0, 0.5], start: 0.0789314}
  adaptive.w3: {range: [0, 0.05], start: 0.00438063}
  adaptive.w1C: {range: [0, 1], start: 0.0911864}
search_seeds: 10
validation_seeds: {first: 1000, count: 20}
algorithm: LN_BOBYQA
max_evaluations: 1
