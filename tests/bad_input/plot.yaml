# plot --x/--y/--by/--facet, --figure gain and -o: a wrong name is one line naming what the batch
# has (exit 2); -o never writes into a user's file or folder, and nothing is written when refused.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {timeseries: false, rounds: false}\n"
    sweep.yaml: "base: base.yaml\nseeds: 2\nsweep:\n  method: [baseline, null]\n  arena.nest_size.x: [0.5, 1]\n"
  setup: [[batch, sweep.yaml, -o, done, -j, "1"]]
  absent: [done/figures]
cases:
  - name: x_not_a_key
    run: [plot, done, --x, arena.nest_size, --y, eta_prime]
    message: "battswarm plot: --x: 'arena.nest_size' is not a key of done/runs.csv (choose from method, swarm.size, arena.nest_size.x)"
  - name: seed_is_not_a_key
    run: [plot, done, --x, seed, --y, eta_prime]
    message: "battswarm plot: --x: 'seed' is not a key of done/runs.csv (choose from"
  - name: y_not_a_measure
    run: [plot, done, --x, arena.nest_size.x, --y, efficiency]
    message: "battswarm plot: --y: 'efficiency' is not a measure (choose from eta_prime, eta, resources_collected,"
  - name: facet_same_as_x
    run: [plot, done, --x, arena.nest_size.x, --y, eta, --facet, arena.nest_size.x]
    message: "battswarm plot: --facet: 'arena.nest_size.x' is already --x; give another key"
  - name: by_method_in_gain
    run: [plot, done, --figure, gain, --of, "null", --over, baseline, --x, arena.nest_size.x, --by, method]
    message: "battswarm plot: --by: the gain figure compares two methods already (--of, --over); choose another key (choose from swarm.size, arena.nest_size.x)"
  - name: gain_over_itself
    run: [plot, done, --figure, gain, --of, "null", --over, "null", --x, arena.nest_size.x]
    message: "battswarm plot: --over: 'null' is also --of"
  - name: gain_without_of
    run: [plot, done, --figure, gain, --over, baseline, --x, arena.nest_size.x]
    message: "battswarm plot: --figure gain needs --of METHOD --over METHOD --x KEY"
  - name: of_without_gain
    run: [plot, done, --x, method, --y, eta, --of, "null"]
    message: "battswarm plot: --of and --over belong to --figure gain"
  - name: x_on_a_run_folder
    setup: [[run, base.yaml, -o, r]]
    run: [plot, r, --x, method, --y, eta]
    message: "battswarm plot: r: --x and --figure gain draw a batch folder's runs (runs.csv), and r has none"
    absent: [r/figures]
  - name: completion_of_an_old_batch
    setup: []
    files:
      old/runs.csv: "run_id,status,method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,energy_in,eta,eta_prime,robots_lost,robots_retired,rounds\nseed=0,ok,baseline,2,0,25,5,time_limit,0,0.0125,1.9875,2,0,0,0,0,0\n"
    run: [plot, old, --x, method, --y, completion]
    message: "battswarm plot: --y: completion needs the resources_existed column, which old/runs.csv lacks (an older batch); choose another measure or rerun the batch"
    absent: [old/figures]
  - name: o_a_users_file
    after_setup: {thesis.pdf: "%PDF my thesis\n"}
    run: [plot, done, --x, method, --y, eta, -o, thesis.pdf]
    message: "battswarm plot: thesis.pdf: exists and is not a folder; give another -o DIR"
    unchanged: [thesis.pdf]
  - name: o_a_users_folder
    after_setup: {paper/fig1.png: "my own figure\n"}
    run: [plot, done, -o, paper]
    message: "battswarm plot: paper: holds paper/fig1.png, which no earlier battswarm plot wrote; -o writes into a new or empty folder or one of earlier battswarm figures (it never replaces a user's file), so give another -o DIR"
    unchanged: [paper]
  - name: o_earlier_figures_and_a_users_file
    setup: [[batch, sweep.yaml, -o, done, -j, "1"], [plot, done, --figure, eta, -o, figs]]
    after_setup: {figs/caption.txt: "mine\n"}
    run: [plot, done, --x, method, --y, eta, -o, figs]
    message: "battswarm plot: figs: holds figs/caption.txt, which no earlier battswarm plot wrote"
    unchanged: [figs]
  - name: o_replaces_its_own_figures
    setup: [[batch, sweep.yaml, -o, done, -j, "1"], [plot, done, --figure, eta, -o, figs]]
    run: [plot, done, --figure, eta, -o, figs, --format, svg]
    exit: 0
    lines: 3
    message: "wrote figs/eta.svg"
  - name: o_with_a_folder_of_batches
    setup: [[batch, sweep.yaml, -o, study/a, -j, "1"], [batch, sweep.yaml, -o, study/b, -j, "1"]]
    run: [plot, study, -o, figs]
    message: "battswarm plot: study: -o takes the figures of one batch or run folder, and study holds 2 batches; plot each with its own -o"
    absent: [figs, study/a/figures]
  - name: x_with_an_unknown_format
    run: [plot, done, --x, method, --y, eta, --format, "svg,jpg"]
    message: "battswarm plot: unknown figure format 'jpg'; choose from png, svg, pdf"
