# The starting-charge rule (energy.initial_rule) and the measures that leave the starting charge
# out (eta_charged, eta_charged_equal_work): a wrong rule, a rule without a level, and a measure an
# older runs.csv cannot give are one line each (exit 2), with nothing written.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {timeseries: false, rounds: false}\n"
    old/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,25,5,time_limit,0,0.0125,1.9875,2,0,0,0,0,0\n"
  run: [check, x.yaml]
  absent: [out]
cases:
  - name: rule_unknown
    files: {x.yaml: "energy: {initial_rule: equal, initial_battery: 0.8}\n"}
    message: "x.yaml:1:24: energy.initial_rule: unknown name (got \"equal\", expected one of auto, own, same)"
  - name: rule_not_a_string
    files: {x.yaml: "energy: {initial_rule: [own]}\n"}
    regex: "^x\\.yaml:1:24: energy\\.initial_rule: "
  - name: own_without_level
    files: {x.yaml: "energy:\n  initial_rule: own\n"}
    message: "x.yaml:2:17: energy.initial_rule: initial_rule own needs a starting level (got initial_battery -1, expected initial_battery in (0, 1], or initial_rule auto)"
  - name: same_with_level_minus_one_override
    run: [check, base.yaml, energy.initial_rule=same, energy.initial_battery=-1]
    message: "<override>:2:24: energy.initial_battery: initial_rule same needs a starting level (got initial_battery -1"
  - name: own_with_empty_level
    files: {x.yaml: "energy: {initial_rule: own, initial_battery: 0}\n"}
    message: "x.yaml:1:46: energy.initial_battery: a robot cannot start empty (got 0, expected -1 for each method's own E^U, or a value in (0, 1])"
  - name: own_level_over_one
    files: {x.yaml: "energy: {initial_rule: own, initial_battery: 1.25}\n"}
    message: "x.yaml:1:46: energy.initial_battery: out of range (got 1.25, expected a value in [-1, 1])"
  - name: batch_sweeps_a_bad_rule
    files:
      b.yaml: "base: base.yaml\nsweep:\n  energy.initial_rule: [own, mine]\n  energy.initial_battery: [0.5]\n"
    run: [check, b.yaml]
    regex: "energy\\.initial_rule: unknown name \\(got \"mine\", expected one of auto, own, same\\).*\\[in run "
  - name: plot_eta_charged_of_an_old_batch
    run: [plot, old, --x, method, --y, eta_charged]
    message: "battswarm plot: --y: eta_charged needs the energy_start and energy_charged columns, which old/runs.csv lacks (an older batch); choose another measure or rerun the batch"
    absent: [old/figures]
  - name: plot_eta_charged_equal_work_of_an_old_batch
    run: [plot, old, --x, method, --y, eta_charged_equal_work]
    message: "battswarm plot: --y: eta_charged_equal_work needs the energy_start and energy_charged columns, which old/runs.csv lacks"
    absent: [old/figures]
  - name: measure_misspelt_in_a_declaration
    files:
      b.yaml: "base: base.yaml\nseeds: 2\nsweep:\n  method: [baseline, null]\nanalysis:\n  also_measures: [eta_charge]\n"
    run: [check, b.yaml]
    regex: "^b\\.yaml:6:18: analysis\\.also_measures: unknown measure \\(got \"eta_charge\", expected one of .*eta_charged, eta_used, eta_charged_equal_work\\)"
