# The starting charge, settled (issue 19): is Null's gain over the baseline made by the starting *level*,
# or by the spec's unequal starts (the adaptive methods at E^U = EL_init + C_init = 0.8, the baseline
# at 1)? A two-factor study: the rule (own: every method at the level times its own E^U, so own at 1.0
# is the spec; same: every method at the level) against the level (0.5, 0.8, 1.0), at 16, 64 and 256
# robots, Fig. 1's four methods. For the baseline (E^U = 1) both rules start at the level, so its runs
# under own and same are the same runs twice; the rule moves only the adaptive methods' starts.
# 2 rules x 3 levels x 4 methods x 3 sizes x 10 seeds = 720 runs (seeds: 20 doubles it; 10 fitted the
# time this study had: docs/results/starting_charge.md).
#   battswarm batch configs/starting_charge.yaml -o out/starting_charge
#   battswarm report out/starting_charge
# Seeds are innermost, so `--shard K/N` (N seeds) runs seed K at every cell (shards add up in one -o folder).
name: starting_charge
base: paper.yaml
run:                   # the analysis reads summaries only
  output: {timeseries: false, rounds: false}
sweep:
  energy.initial_rule: [own, same]
  energy.initial_battery: [0.5, 0.8, 1.0]
  method: [baseline, well, ill, null]
  swarm.size: [16, 64, 256]
seeds: 10
# the gain of each adaptive method over the baseline (ratio of mean eta'), followed over the level
# under each rule and over the rule at each level (split by the other swept keys), each with the
# interaction F test of side x factor on log eta'; judged again on the measures that leave the
# starting charge out: eta_charged (r / energy charged after the start) and eta_used (r / E_d)
analysis:
  also_measures: [eta_charged, eta_used]
  factor_effects:
    - name: null_gain_by_level
      statement: null's gain over the baseline changes with the starting level
      treatment: {method: null}
      reference: {method: baseline}
      factor: energy.initial_battery
      gain: ratio
      scale: linear
    - name: null_gain_by_rule
      statement: null's gain over the baseline changes with the starting rule
      treatment: {method: null}
      reference: {method: baseline}
      factor: energy.initial_rule
      gain: ratio
      scale: index
    - name: well_gain_by_level
      statement: well's gain over the baseline changes with the starting level
      treatment: {method: well}
      reference: {method: baseline}
      factor: energy.initial_battery
      gain: ratio
      scale: linear
    - name: well_gain_by_rule
      statement: well's gain over the baseline changes with the starting rule
      treatment: {method: well}
      reference: {method: baseline}
      factor: energy.initial_rule
      gain: ratio
      scale: index
    - name: ill_gain_by_level
      statement: ill's gain over the baseline changes with the starting level
      treatment: {method: ill}
      reference: {method: baseline}
      factor: energy.initial_battery
      gain: ratio
      scale: linear
    - name: ill_gain_by_rule
      statement: ill's gain over the baseline changes with the starting rule
      treatment: {method: ill}
      reference: {method: baseline}
      factor: energy.initial_rule
      gain: ratio
      scale: index
