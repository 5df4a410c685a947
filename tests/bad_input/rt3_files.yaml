# A file or folder name holding a newline is quoted escaped, so the refusal stays on one line
# whichever verb gives it (batch, run, report, plot, render), and the user's file is left as it is.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {trajectory: false}\n"
    tiny.yaml: "base: base.yaml\nsweep:\n  method: [null, baseline]\nseeds: 1\n"
    "a\nb": "a user's file\n"
    "c\nd/mine.txt": "a user's file\n"
cases:
  - name: batch_out_a_file_named_with_a_newline
    run: [batch, tiny.yaml, -o, "a\nb", -j, "1"]
    message: "battswarm batch: a\\nb: not a folder; give a folder for -o"
    unchanged: ["a\nb"]
  - name: batch_out_a_users_folder_named_with_a_newline
    run: [batch, tiny.yaml, -o, "c\nd", -j, "1"]
    message: "battswarm batch: c\\nd: the folder is not empty and holds no batch"
    unchanged: ["c\nd"]
  - name: run_out_a_file_named_with_a_newline
    run: [run, base.yaml, -o, "a\nb", -q]
    message: "battswarm run: a\\nb: exists and is not a folder"
    unchanged: ["a\nb"]
  - name: run_force_over_a_users_folder_named_with_a_newline
    run: [run, base.yaml, -o, "c\nd", -q, --force]
    message: "and this one holds c\\nd/mine.txt; remove it yourself"
    unchanged: ["c\nd"]
  - name: report_out_a_users_file_named_with_a_newline
    setup: [[run, base.yaml, -o, r, -q]]
    run: [report, r, -o, "a\nb"]
    message: "battswarm report: a\\nb: exists and is not a battswarm report"
    unchanged: ["a\nb"]
  - name: plot_out_a_file_named_with_a_newline
    setup: [[run, base.yaml, -o, r, -q]]
    run: [plot, r, -o, "a\nb"]
    message: "battswarm plot: a\\nb: exists and is not a folder"
    unchanged: ["a\nb"]
  - name: render_out_not_an_mp4_named_with_a_newline
    setup: [[run, base.yaml, -o, r, -q]]
    run: [render, r, -o, "a\nb"]
    message: "battswarm render: -o a\\nb: expected a file name ending in .mp4"
    unchanged: ["a\nb"]
  # a folder is tune's only when it holds nothing but what tune writes: the same tune.yaml there
  # may be the user's tune file itself (`tune tune.yaml -o .` in a project folder)
  - name: tune_out_the_folder_of_its_own_tune_file
    files:
      tune.yaml: "base: base.yaml\nobjective: {measure: resources_collected, statistic: mean, method: baseline, swarm_size: 2}\nsearch:\n  baseline.retreat_below: {range: [0.05, 0.95], start: 0.5}\nsearch_seeds: 1\nvalidation_seeds: {first: 100, count: 2}\nmax_evaluations: 2\n"
    run: [tune, tune.yaml, -o, ., -j, "1"]
    message: "which tune does not write, so it is not a tune's folder (its tune.yaml may be your tune file itself); give a new or empty folder"
    unchanged: [tune.yaml, base.yaml, tiny.yaml]
    absent: [tune.csv, tune.md, evals, method.yaml, provenance.json]
  # -o followed by an option is a forgotten folder, never a folder named like the option (which
  # would also drop the option: `run -o --force` forced nothing); ./--force names such a folder
  - name: run_out_followed_by_an_option
    run: [run, base.yaml, -o, --force, -q]
    message: "battswarm run: -o needs a folder, and got the option '--force' (a name that starts with '-' is given as ./--force)"
    absent: ["--force"]
  - name: multirun_out_followed_by_an_option
    run: [run, base.yaml, -m, "method=null,baseline", -o, -j, "1"]
    message: "battswarm run: -o needs a folder, and got the option '-j'"
    absent: ["-j"]
  - name: batch_out_followed_by_an_option
    run: [batch, tiny.yaml, -o, --resume]
    message: "battswarm batch: -o needs a folder, and got the option '--resume'"
    absent: ["--resume"]
  - name: report_out_followed_by_an_option
    setup: [[run, base.yaml, -o, r, -q]]
    run: [report, r, -o, --analysis]
    message: "battswarm report: -o needs a file name, and got the option '--analysis'"
    absent: ["--analysis", r/report.md]
  - name: plot_out_followed_by_an_option
    setup: [[run, base.yaml, -o, r, -q]]
    run: [plot, r, --out=--format]
    message: "battswarm plot: --out needs a folder, and got the option '--format'"
    absent: ["--format", r/figures]
  - name: tune_out_followed_by_an_option
    files:
      t.yaml: "base: base.yaml\nobjective: {measure: resources_collected, statistic: mean, method: baseline, swarm_size: 2}\nsearch:\n  baseline.retreat_below: {range: [0.05, 0.95], start: 0.5}\nsearch_seeds: 1\nvalidation_seeds: {first: 100, count: 2}\nmax_evaluations: 2\n"
    run: [tune, t.yaml, -o, --reuse]
    message: "battswarm tune: -o needs a folder, and got the option '--reuse'"
    absent: ["--reuse", out]
