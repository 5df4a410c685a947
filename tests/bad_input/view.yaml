# `view`: a recording cut short or foreign (the same located errors as render), bad CSVs beside
# it, a folder that is not a run's, and options the recording cannot meet. Nothing is written.
defaults:
  files:
    base.yaml: "swarm: {size: 4}\nstop: {time_limit_s: 10}\n"
  setup: [[run, base.yaml, -o, r, --quiet, output.trajectory=true]]
  unchanged: [r]
  absent: [r/view.html]
cases:
  - name: view_cut_at_a_record_boundary  # the end record cut off: the records left look whole
    truncate: {r/trajectory.bin: 36}
    run: [view, r]
    regex: "^battswarm view: r/trajectory\\.bin: record 21 at byte \\d+: no end record: the file ends after 21 whole records \\(cut short, or its run did not finish\\); nothing written\n"
  - name: view_cut_mid_record
    truncate: {r/trajectory.bin: 100}
    run: [view, r]
    regex: "^battswarm view: r/trajectory\\.bin: record 20 at byte \\d+: truncated record \\(expected \\d+ bytes, file has \\d+; the file is cut short\\); nothing written\n"
  - name: view_foreign_file  # a PNG where the trajectory should be
    generate: {r/trajectory.bin: {hex: "89504e470d0a1a0a0000000d494844520000000100000001080200000090775350"}}
    unchanged: []
    run: [view, r]
    message: "battswarm view: r/trajectory.bin: not a battswarm trajectory (bad magic); nothing written"
  - name: view_record_claims_260_mb
    generate: {r/trajectory.bin: {hex: "4253575452414a000200000004000000000000000000e03f0800626173656c696e65534e415000497f0f00000000000000000000000000000000"}}
    unchanged: []
    run: [view, r]
    message: "battswarm view: r/trajectory.bin: record 0 at byte 34: implausible record size (got 260000000 bytes, expected 40 to 521 for 4 robots and at most 29 resources); nothing written"
  - name: view_not_the_configs_recording  # config.yaml says 8 robots, the recording has 4
    after_setup: {r/config.yaml: "swarm: {size: 8}\nstop: {time_limit_s: 10}\noutput: {trajectory: true}\n"}
    unchanged: []
    run: [view, r]
    message: "battswarm view: r/trajectory.bin: header at byte 12: swarm size 4 does not match the config (got swarm.size 8, expected 4, the size of the recorded run); nothing written"
  - name: view_no_trajectory
    setup: [[run, base.yaml, -o, r, --quiet]]
    run: [view, r]
    message: "battswarm view: r/trajectory.bin: no such file (record it with output.trajectory=true)"
  - name: view_not_a_run_folder
    setup: []
    unchanged: []
    dirs: [r]
    run: [view, r]
    message: "battswarm view: r/config.yaml: no such file (is r a run folder?)"
  - name: view_a_batch_folder_without_where
    setup: []
    unchanged: []
    files: {b/manifest.csv: "run_id,seed\nseed=1,1\n"}
    run: [view, b]
    message: "battswarm view: b is a batch folder: pick one of its runs with --where KEY=VALUE,... (or give a run folder, b/runs/<run_id>)"
  - name: view_where_matches_two_runs
    files: {b.yaml: "name: b\nbase: base.yaml\nrun: {output: {trajectory: true}}\nsweep: {method: [baseline, null]}\nseeds: 2\n"}
    setup: [[batch, b.yaml, -j, "2", -o, bb]]
    unchanged: [bb/runs]
    run: [view, bb, --where, method=null]
    message: "battswarm view: --where method=null: 2 finished runs of bb match (expected exactly one; add keys: method=null,seed=0, method=null,seed=1)"
  - name: view_where_matches_none
    files: {b.yaml: "name: b\nbase: base.yaml\nrun: {output: {trajectory: true}}\nsweep: {method: [baseline, null]}\nseeds: 1\n"}
    setup: [[batch, b.yaml, -j, "2", -o, bb]]
    unchanged: [bb/runs]
    run: [view, bb, --where, "method=liu"]
    message: "battswarm view: --where method=liu: 0 finished runs of bb match (expected exactly one)"
  - name: view_where_unknown_key
    files: {b.yaml: "name: b\nbase: base.yaml\nrun: {output: {trajectory: true}}\nsweep: {method: [baseline, null]}\nseeds: 1\n"}
    setup: [[batch, b.yaml, -j, "2", -o, bb]]
    unchanged: [bb/runs]
    run: [view, bb, --where, "methd=null"]
    message: "battswarm view: --where: unknown key 'methd' (did you mean method?); this batch's keys are method, seed"
  - name: view_where_on_a_run_folder
    run: [view, r, --where, seed=0]
    message: "battswarm view: --where: r is not a batch folder (no manifest.csv; --where picks a run of a batch)"
  - name: view_timeseries_cut_short  # its last line without its newline
    truncate: {r/timeseries.csv: 1}
    unchanged: []
    run: [view, r]
    regex: "^battswarm view: r/timeseries\\.csv:\\d+: .*; nothing written\n"
  - name: view_rounds_robot_not_in_the_run
    after_setup: {r/rounds.csv: "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,nest_delay_s\n9,0,0,5,1,0,0.1,0.3,0.5,0.3,0.5,0.8,0,20\n"}
    unchanged: []
    run: [view, r]
    message: "battswarm view: r/rounds.csv:2: column 'robot': robot 9 is not in the run (expected 0 to 3); nothing written"
  - name: view_stride_not_a_number
    run: [view, r, --stride, abc]
    message: "battswarm view: --stride: not a time step (got 'abc', expected seconds > 0)"
  - name: view_stride_nan
    run: [view, r, --stride, nan]
    message: "battswarm view: --stride: not a time step (got 'nan', expected seconds > 0)"
  - name: view_window_backwards
    run: [view, r, --window, "5:2"]
    message: "battswarm view: --window: not a time window (got '5:2', expected A:B seconds, 0 <= A < B)"
  - name: view_window_after_the_recording
    run: [view, r, --window, "50:60"]
    message: "battswarm view: --window: starts after the end of the recording (got 50 s, expected <= 10 s, the last sample of r/trajectory.bin); nothing written"
  - name: view_robots_range_down
    run: [view, r, --robots, "3-1"]
    message: "battswarm view: --robots: a range that goes down (got '3-1', expected ids and ranges such as 0-15,40)"
  - name: view_robots_not_in_the_run
    run: [view, r, --robots, "0,7"]
    message: "battswarm view: --robots: robot 7 is not in the run (got 7, expected 0 to 3); nothing written"
  - name: view_max_mb_zero
    run: [view, r, --max-mb, "0"]
    message: "battswarm view: --max-mb: not a page size (got '0', expected megabytes from 1 to 2000)"
  - name: view_unknown_option
    run: [view, r, --fps, "30"]
    message: "battswarm view: unknown option '--fps' (expected -o, --force, --stride, --window, --robots, --max-mb, --where; battswarm help view)"
  - name: view_missing_value
    run: [view, r, -o]
    message: "battswarm view: -o: missing value"
  - name: view_two_run_folders
    run: [view, r, r]
    message: "battswarm view: unexpected argument 'r' (expected one RUN_DIR)"
  - name: view_unwritable_output  # a folder that does not exist: an output failure, exit 1
    run: [view, r, -o, nowhere/x.html]
    exit: 1
    message: "battswarm view: nowhere/x.html: cannot write file"
    absent: [nowhere]
