# Tuned Null against the tuned baseline at 64 robots (issue 19, item 6; docs/tune.md "Fair both ways"):
# Null at its best from null_64.yaml, the baseline at its best threshold from baseline_64.yaml
# (reference_run), one evaluation; every run is a copy with --reuse of those two tune folders.
name: null_vs_tuned_baseline_64
base: ../paper.yaml
run:
  output: {timeseries: false, rounds: false}   # the objective reads summaries only
objective: {measure: eta_prime, statistic: ratio, method: null, reference: baseline, reference_run: {baseline: {retreat_below: 0.0254321}}, swarm_size: 64}
search:                        # starts: the best of null_64.yaml
  adaptive.EL_init: {range: [0.1, 0.4], start: 0.276663}
  adaptive.C_init: {range: [0.05, 0.6], start: 0.504627}
  adaptive.w1: {range: [0, 1], start: 0.304725}
  adaptive.w2: {range: [0, 0.5], start: 0.0903816}
  adaptive.w3: {range: [0, 0.05], start: 0.00880397}
  adaptive.w1C: {range: [0, 1], start: 0.195812}
search_seeds: 10
validation_seeds: {first: 1000, count: 20}
algorithm: LN_BOBYQA
max_evaluations: 1
