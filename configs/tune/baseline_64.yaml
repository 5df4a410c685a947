# The baseline's own best at 64 robots (issue 19, item 6; docs/tune.md): its fixed retreat
# threshold searched by NLopt's GN_DIRECT_L for the largest mean eta', so that Null is compared
# with a tuned baseline too (null_vs_tuned_baseline_64.yaml). Seeds as in null_64.yaml.
name: baseline_64
base: ../paper.yaml
run:
  output: {timeseries: false, rounds: false}
objective: {measure: eta_prime, statistic: mean, method: baseline, swarm_size: 64}
search:
  baseline.retreat_below: [0.02, 0.9]   # start: the paper's 0.3
search_seeds: 10
validation_seeds: {first: 1000, count: 20}
algorithm: GN_DIRECT_L
max_evaluations: 15
