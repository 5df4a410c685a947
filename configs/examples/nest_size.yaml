# A researcher's own question, answered by one batch, one report and one plot:
# "does a larger nest change Null's advantage over the baseline at 32 robots?"
# 4 nest sizes (x and y zipped) x 2 methods x 6 seeds = 48 runs, about a minute on 2 cores.
#   battswarm batch configs/examples/nest_size.yaml      # -> out/nest_size/
#   battswarm report out/nest_size                        # the declared analyses lead report.md
#   battswarm plot out/nest_size --x arena.nest_size.x --y eta_prime --by method
name: nest_size
base: ../paper.yaml
run:
  swarm: {size: 32}
sweep:
  method: [baseline, null]
  zip:
    arena.nest_size.x: [0.5, 1, 1.5, 2]
    arena.nest_size.y: [2, 4, 5, 6]
seeds: 6
analysis:
  comparisons:
    # Null against the baseline at each nest size, Holm over the four, Welch deciding
    - name: null_beats_baseline
      statement: Null beats the baseline on η′ at every nest size
      treatment: {method: null}
      reference: {method: baseline}
      holds: all
  factor_effects:
    # the gain (ratio of mean η′) at each nest size, its change between sizes, the trend, and
    # the method x nest-size interaction on log η′
    - name: nest_changes_gain
      statement: the nest's size changes Null's gain over the baseline
      treatment: {method: null}
      reference: {method: baseline}
      factor: arena.nest_size.x
      gain: ratio
  equivalence:
    # Null at the largest nest against Null at the paper's nest (1 m x 4 m), within 5 %
    - name: null_largest_vs_paper_nest
      statement: Null's η′ at a 2 m x 6 m nest is within 5 % of its η′ at the paper's nest
      treatment: {method: null, arena.nest_size.x: 2}
      reference: {method: null, arena.nest_size.x: 1}
      margin: 0.05
      relative: true
