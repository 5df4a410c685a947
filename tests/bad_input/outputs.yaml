# Outputs written at a path the user names replace only what battswarm wrote there before: a
# report replaces an earlier report (its first line says so), never a user's file.
defaults:
  files:
    base.yaml: "swarm: {size: 2}\nstop: {time_limit_s: 2}\noutput: {timeseries: false, rounds: false}\n"
    tiny.yaml: "base: base.yaml\nseeds: 2\n"
cases:
  - name: report_o_a_users_file
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    after_setup: {thesis.md: "# My thesis\n\nchapter one\n"}
    run: [report, done, -o, thesis.md]
    message: "battswarm report: thesis.md: exists and is not a battswarm report, so it is not replaced; give another -o FILE or remove it"
    unchanged: [thesis.md]
    absent: [done/report.md]
  - name: report_o_a_folder
    setup: [[batch, tiny.yaml, -o, done, -j, "1"]]
    dirs: [notes.md]
    run: [report, done, -o, notes.md]
    message: "battswarm report: notes.md: exists and is not a file; give another -o FILE"
  - name: report_over_a_users_report_md
    setup: [[run, base.yaml, -o, r]]
    after_setup: {r/report.md: "my own notes on this run\n"}
    run: [report, r]
    message: "battswarm report: r/report.md: exists and is not a battswarm report, so it is not replaced"
    unchanged: [r/report.md]
  - name: report_replaces_its_own_report
    setup: [[run, base.yaml, -o, r], [report, r]]
    run: [report, r]
    exit: 0
    message: "wrote r/report.md"
