# `render` of several runs, a batch selection and the render's own keys (from=, to=, speed=,
# crf=, strip=, trail_s=, -o, --force): each refused in one line, exit 2, nothing written.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 10}\noutput: {trajectory: true}\n"
    b.yaml: "base: base.yaml\nsweep: {method: [baseline, \"null\"]}\nseeds: 2\n"
  setup: [[run, base.yaml, -o, r, --quiet], [run, base.yaml, -o, s, --quiet, method=null]]
  unchanged: [r, s]
cases:
  - name: comparison_without_o
    run: [render, r, s]
    message: "battswarm render: a comparison of 2 runs needs -o FILE.mp4"
  - name: five_runs
    run: [render, r, s, r, s, r, -o, x.mp4]
    message: "battswarm render: at most 4 runs side by side (got 5)"
    absent: [x.mp4]
  - name: o_not_mp4
    run: [render, r, -o, x.avi]
    message: "battswarm render: -o x.avi: expected a file name ending in .mp4"
  - name: o_without_a_file
    run: [render, r, -o]
    message: "battswarm render: -o: expected a video file name (FILE.mp4)"
  - name: to_before_from
    run: [render, r, -o, x.mp4, from=5, to=2]
    message: "battswarm render: to: not after from= (got from=5, to=2)"
    absent: [x.mp4]
  - name: from_not_a_number
    run: [render, r, -o, x.mp4, from=soon]
    message: "battswarm render: from: not a time in seconds >= 0 (got 'soon')"
  - name: speed_zero
    run: [render, r, -o, x.mp4, speed=0]
    message: "battswarm render: speed: not a speed factor > 0 (simulated seconds per video second) (got '0')"
  - name: crf_out_of_range
    run: [render, r, -o, x.mp4, crf=60]
    message: "battswarm render: crf: not a constant rate factor 0-51 (got '60')"
  - name: crf_not_whole
    run: [render, r, -o, x.mp4, crf=20.5]
    message: "battswarm render: crf: not a whole number 0-51 (got '20.5')"
  - name: strip_not_bool
    run: [render, r, -o, x.mp4, strip=yes]
    message: "battswarm render: strip: not true or false (got 'yes')"
  - name: from_after_the_end
    run: [render, r, s, -o, x.mp4, from=11]
    message: "battswarm render: from: after the end of the recording (got 11 s, expected <= 10 s); nothing rendered (x.mp4 left as it was)"
    absent: [x.mp4]
  - name: o_exists
    after_setup: {talk.mp4: "my talk\n"}
    run: [render, r, s, -o, talk.mp4]
    message: "battswarm render: talk.mp4: exists; a render does not replace a video (give -o another file, or --force)"
    unchanged: [r, s, talk.mp4]
  - name: unknown_option
    run: [render, r, --fast]
    message: "battswarm render: unknown option '--fast' (see battswarm render --help)"
  - name: where_on_two_folders
    run: [render, r, s, --where, seed=0, -o, x.mp4]
    message: "battswarm render: --where and --by take one batch folder (got 2 folders)"
  - name: where_on_a_run_folder
    run: [render, r, --where, seed=0, -o, x.mp4]
    message: "battswarm render: r: not a batch folder (no version.yaml written by battswarm batch)"
  - name: where_unknown_key
    setup: [[batch, b.yaml, -o, bt]]
    unchanged: [bt]
    run: [render, bt, --where, sed=0, --by, method, -o, x.mp4]
    message: "battswarm render: --where: unknown key 'sed' (did you mean seed?)"
  - name: by_unknown_key
    setup: [[batch, b.yaml, -o, bt]]
    unchanged: [bt]
    run: [render, bt, --where, seed=0, --by, metod, -o, x.mp4]
    message: "battswarm render: --by metod: not a key of the batch (expected one of method, seed); did you mean method?"
  - name: by_value_twice
    setup: [[batch, b.yaml, -o, bt]]
    unchanged: [bt]
    run: [render, bt, --where, "method=null", --by, method, -o, x.mp4]
    message: "battswarm render: --where method=null: several runs have method=null ("
  - name: where_matches_nothing
    setup: [[batch, b.yaml, -o, bt]]
    unchanged: [bt]
    run: [render, bt, --where, seed=7, --by, method, -o, x.mp4]
    message: "battswarm render: bt: no finished run matches --where seed=7"
