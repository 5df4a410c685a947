# `battswarm tune` refuses a bad tune file in one line, FILE:LINE:COL: key: what, exit 2, and
# writes nothing (no out/ folder).
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 30}\n"
  absent: [out]
cases:
  - name: unknown_top_key
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\nmax_evals: 3\n"
    run: [tune, t.yaml]
    message: "t.yaml:6:1: max_evals: unknown tune key (expected one of name, base, run, objective, search, search_seeds, validation_seeds, algorithm, max_evaluations)"
  - name: validation_seeds_overlap
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 10\nvalidation_seeds: {first: 5, count: 20}\n"
    run: [tune, t.yaml]
    message: "t.yaml:5:19: validation_seeds: overlaps search_seeds (got seed 5 in both"
  - name: not_derivative_free
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\nalgorithm: LD_LBFGS\n"
    run: [tune, t.yaml]
    message: "t.yaml:6:12: algorithm: not an NLopt derivative-free algorithm a tune takes (got \"LD_LBFGS\""
  - name: bobyqa_one_key
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, statistic: mean, method: baseline, swarm_size: 4}\nsearch: {baseline.retreat_below: [0.05, 0.9]}\nsearch_seeds: 2\nvalidation_seeds: [5]\nalgorithm: LN_BOBYQA\n"
    run: [tune, t.yaml]
    message: "t.yaml:6:12: algorithm: LN_BOBYQA needs at least 2 search keys"
  - name: empty_range
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  adaptive.w1: [0.5, 0.5]\n  adaptive.w2: [0, 1]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:4:16: search.adaptive.w1: expected lo < hi (got [0.5, 0.5])"
  - name: range_outside_the_keys_own
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  adaptive.w1: [-1, 1]\n  adaptive.w2: [0, 1]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:4:17: adaptive.w1: out of range (got -1, expected a value in [0, 100])"
  - name: start_outside_range
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  adaptive.w1: {range: [0.5, 0.9], start: 0.2}\n  adaptive.w2: [0, 1]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:4:43: search.adaptive.w1.start: the start lies outside the range (got 0.2, expected within [0.5, 0.9])"
  - name: box_reaches_invalid_configs
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  adaptive.EL_init: [0.1, 0.5]\n  adaptive.C_init: [0.05, 0.6]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:4:3: search: the ranges reach configs the run loader refuses (at adaptive.EL_init = 0.5, adaptive.C_init = 0.6: adaptive.EL_init: EL_init + C_init exceeds a full battery (got 0.5 + 0.6 = 1.1, expected <= 1); expected ranges whose every combination is valid)"
  - name: not_a_numeric_key
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  swarm.placement: [0, 1]\n  adaptive.wl: [0, 1]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:4:3: search.swarm.placement: not a numeric run config key"
  - name: misspelt_key
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch:\n  adaptive.wl: [0, 1]\n  adaptive.w2: [0, 1]\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "did you mean adaptive.w1?"
  - name: ratio_without_reference
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:2:12: objective.reference: missing (statistic: ratio divides"
  - name: unknown_measure
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prim, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:2:22: objective.measure: unknown measure (got \"eta_prim\""
  - name: unknown_method
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: nul, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:2:"
  - name: missing_validation_seeds
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\n"
    run: [tune, t.yaml]
    message: "t.yaml:1:1: validation_seeds: missing"
  - name: zero_evaluations
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\nmax_evaluations: 0\n"
    run: [tune, t.yaml]
    message: "t.yaml:6:18: max_evaluations: expected an integer from 1 to 10000 (got 0)"
  - name: bad_jobs
    files:
      t.yaml: "base: base.yaml\n"
    run: [tune, t.yaml, -j, "0"]
    message: "battswarm tune: -j: expected a number of workers from 1 to 1024 (got \"0\")"
  - name: folder_of_something_else
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
      busy/notes.txt: "mine\n"
    run: [tune, t.yaml, -o, busy]
    unchanged: [busy]
    message: "battswarm tune: busy: the folder is not empty and holds no tune; give a new or empty folder"
  - name: missing_base_names_every_place
    # a tune finds its base as a batch does: next to it, then configs/, then BATTSWARM_CONFIG_PATH
    files:
      t.yaml: "base: nope.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:1:7: base: no such run config file (got \"nope.yaml\", looked in ./nope.yaml, @SRC@/configs/nope.yaml; BATTSWARM_CONFIG_PATH adds folders)"
  - name: base_from_configs
    # configs/paper.yaml is found on the search path: the tune file is then checked further
    files:
      t.yaml: "base: paper.yaml\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\nmax_evals: 3\n"
    run: [tune, t.yaml]
    message: "t.yaml:6:1: max_evals: unknown tune key"
  - name: base_not_a_string
    files:
      t.yaml: "base: [a.yaml]\nobjective: {measure: eta_prime, method: null, reference: baseline, swarm_size: 4}\nsearch: {adaptive.w1: [0, 1], adaptive.w2: [0, 1]}\nsearch_seeds: 2\nvalidation_seeds: [5]\n"
    run: [tune, t.yaml]
    message: "t.yaml:1:7: base: expected a run config file name (got a list)"
  - name: batch_base_empty
    files: {b.yaml: "base: ''\nsweep: {method: [null]}\n"}
    run: [check, b.yaml]
    message: "b.yaml:1:7: base: expected a run config file name (got "
