# The best Null can reach over the baseline at 16 robots (issue 19, item 6; docs/tune.md): Null's
# free parameters searched by NLopt's LN_BOBYQA for the largest eta' ratio of means over the
# baseline at its fixed threshold 0.3, on the paper's base config (planar fidelity). The same 10
# search seeds for every evaluation (common random numbers), 20 fresh seeds for validation.
name: oldbest_16
base: ../paper.yaml
run:
  output: {timeseries: false, rounds: false}   # the objective reads summaries only
objective: {measure: eta_prime, statistic: ratio, method: null, reference: baseline, swarm_size: 16}
search:                        # starts: Table 2's values (the base config's)
  adaptive.EL_init: {range: [0.1, 0.4], start: 0.315974}   # E^L_init + C_init <= 1 in the whole box
  adaptive.C_init: {range: [0.05, 0.6], start: 0.5109}
  adaptive.w1: {range: [0, 1], start: 0.0360376}
  adaptive.w2: {range: [0, 0.5], start: 0.158034}
  adaptive.w3: {range: [0, 0.05], start: 0.00462188}
  adaptive.w1C: {range: [0, 1], start: 0.150248}
search_seeds: 10
validation_seeds: {first: 1000, count: 20}
algorithm: LN_BOBYQA
max_evaluations: 1
